// Contacts: the derivation rule from a raw clip, and reading a curve (docs/graph-format.md,
// "Contacts").
#include "sinew/graph/contacts.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::graph {

std::vector<std::array<double, 2>> derive_contact_ranges(const Clip& clip, std::span<const Transform> rest_local,
                                                         std::span<const JointIndex> parents, JointIndex joint,
                                                         const ContactRuleDesc& rule, double meters_per_unit) {
  std::vector<std::array<double, 2>> ranges;
  const double d = static_cast<double>(clip.duration_s());
  if (!(d > 0.0) || !std::isfinite(d)) return ranges;
  // The grid: N intervals of h = d / N <= 1/60 s, samples t_k = k h, k = 0..N.
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(d * kContactSampleRate_hz - 1e-9)));
  const double h = d / static_cast<double>(n);
  std::vector<Transform> local(rest_local.size());
  std::vector<glm::mat4> model(rest_local.size());
  std::vector<glm::dvec3> p(n + 1);
  SamplingCache cache(clip);
  for (std::size_t k = 0; k <= n; ++k) {
    sample_clip(clip, rest_local, static_cast<float>(static_cast<double>(k) * h), cache, local);
    local_to_model(parents, local, model);
    p[k] = glm::dvec3(glm::vec3(model[joint][3]));
  }
  double lowest = p[0].y;
  for (const glm::dvec3& q : p) lowest = std::min(lowest, q.y);
  const double travel_m_s = std::hypot(p[n].x - p[0].x, p[n].z - p[0].z) / d * meters_per_unit;
  const double threshold_m_s = rule.speed_threshold_m_s + rule.speed_per_travel_speed * travel_m_s;
  std::vector<char> planted(n + 1, 0);
  for (std::size_t k = 0; k <= n; ++k) {
    const std::size_t a = k < n ? k : n - 1;
    const double speed_m_s = glm::length(p[a + 1] - p[a]) / h * meters_per_unit;
    const double above_m = (p[k].y - lowest) * meters_per_unit;
    planted[k] = speed_m_s < threshold_m_s && above_m <= rule.height_band_m ? 1 : 0;
  }
  for (std::size_t a = 0; a <= n;) {
    if (planted[a] == 0) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 <= n && planted[b + 1] != 0) ++b;
    const double length_s = static_cast<double>(b - a + 1) * h;
    if (length_s >= rule.min_run_s || a == 0 || b == n) {
      ranges.push_back({std::max(0.0, static_cast<double>(a) * h - 0.5 * h), std::min(d, static_cast<double>(b) * h + 0.5 * h)});
    }
    a = b + 1;
  }
  return ranges;
}

float contact_at(std::span<const std::array<float, 2>> ranges, double time_s) {
  // The first range ending at or after t: planted if it has started by t.
  const auto it = std::lower_bound(ranges.begin(), ranges.end(), time_s,
                                   [](const std::array<float, 2>& r, double t) { return static_cast<double>(r[1]) < t; });
  return it != ranges.end() && static_cast<double>((*it)[0]) <= time_s ? 1.0f : 0.0f;
}

}  // namespace sinew::graph
