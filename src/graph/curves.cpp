// Curves: sampling a scalar key series, and a clip node's curves (docs/graph-format.md, "Curves").
#include "sinew/graph/curves.hpp"

#include <algorithm>

#include "curves_eval.hpp"
#include "sinew/graph/contacts.hpp"

namespace sinew::graph {

float sample_scalar_keys(const ScalarKeys& keys, float time_s) {
  const std::uint32_t n = keys.key_count;
  if (n == 0) return 0.0f;
  const bool cubic = keys.interpolation == Interpolation::kCubicSpline;
  const std::uint32_t parts = cubic ? 3 : 1;
  const auto at = [&](std::uint32_t key, std::uint32_t part) {
    return keys.values[(key * parts + part) * keys.stride + keys.component];
  };
  const std::uint32_t value_part = cubic ? 1 : 0;
  if (n == 1 || !(time_s > keys.times[0])) return at(0, value_part);
  if (time_s >= keys.times[n - 1]) return at(n - 1, value_part);
  // The last key at or before the time: times[k] <= t < times[k + 1].
  const std::uint32_t k = static_cast<std::uint32_t>(std::upper_bound(keys.times, keys.times + n, time_s) - keys.times) - 1;
  if (keys.interpolation == Interpolation::kStep) return at(k, 0);
  const float dt = keys.times[k + 1] - keys.times[k];
  const float s = (time_s - keys.times[k]) / dt;
  if (!cubic) {
    const float a = at(k, 0), b = at(k + 1, 0);
    return a + (b - a) * s;
  }
  const float s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * at(k, 1) + (s3 - 2 * s2 + s) * dt * at(k, 2) + (-2 * s3 + 3 * s2) * at(k + 1, 1) +
         (s3 - s2) * dt * at(k + 1, 0);
}

namespace detail {

void write_clip_curves(const InstanceState& s, std::uint32_t clip, double time_s, std::span<float> out) {
  if (out.empty()) return;
  const auto defaults = s.binding->curve_defaults();
  std::copy(defaults.begin(), defaults.end(), out.begin());
  const auto t = static_cast<float>(time_s);
  for (const BoundCurveSource& src : s.binding->curve_sources(clip)) {
    out[src.curve] = src.foot != kNoCurve ? contact_at(s.binding->contact_ranges(clip, src.foot), time_s)
                                          : sample_scalar_keys(src.keys, t);
  }
}

}  // namespace detail
}  // namespace sinew::graph
