#include "nodes/blend_space/math.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::graph::detail {
namespace {

using Point = std::array<double, 2>;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// > 0 when d is strictly inside the circumcircle of the counter-clockwise triangle abc.
double in_circle(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double ax = a[0] - d[0], ay = a[1] - d[1];
  const double bx = b[0] - d[0], by = b[1] - d[1];
  const double cx = c[0] - d[0], cy = c[1] - d[1];
  return (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
         (cx * cx + cy * cy) * (ax * by - bx * ay);
}

}  // namespace

bool triangulate(std::span<const Point> input, std::vector<std::array<std::uint32_t, 3>>& triangles,
                 std::vector<std::array<std::uint32_t, 2>>& hull, std::string& problem) {
  const std::size_t n = input.size();
  if (n < 3) {
    problem = "a 2D blend space needs at least 3 samples";
    return false;
  }
  double lo_x = input[0][0], hi_x = lo_x, lo_y = input[0][1], hi_y = lo_y;
  for (const Point& p : input) {
    lo_x = std::min(lo_x, p[0]);
    hi_x = std::max(hi_x, p[0]);
    lo_y = std::min(lo_y, p[1]);
    hi_y = std::max(hi_y, p[1]);
  }
  const double size = std::max(hi_x - lo_x, hi_y - lo_y);
  bool collinear = true;
  for (std::size_t k = 2; k < n && collinear; ++k) {
    for (std::size_t j = 1; j < k && collinear; ++j) {
      collinear = std::fabs(cross(input[0], input[j], input[k])) <= 1e-12 * size * size;
    }
  }
  if (collinear) {
    problem = "the samples of a 2D blend space must not all lie on one line";
    return false;
  }
  // The points, then a super-triangle far outside them.
  std::vector<Point> points(input.begin(), input.end());
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y), big = 1e4 * size;
  points.push_back({cx - big, cy - big});
  points.push_back({cx + big, cy - big});
  points.push_back({cx, cy + big});
  const auto s = static_cast<std::uint32_t>(n);
  std::vector<std::array<std::uint32_t, 3>> tris{{s, s + 1, s + 2}};
  const double epsilon = 1e-10 * size * size * size * size;
  std::vector<std::array<std::uint32_t, 2>> edges;
  for (std::uint32_t p = 0; p < n; ++p) {
    edges.clear();
    std::vector<std::array<std::uint32_t, 3>> kept;
    for (const auto& t : tris) {
      if (in_circle(points[t[0]], points[t[1]], points[t[2]], points[p]) > epsilon) {
        for (int e = 0; e < 3; ++e) edges.push_back({t[e], t[(e + 1) % 3]});
      } else {
        kept.push_back(t);
      }
    }
    // The cavity's boundary: edges of removed triangles not shared by two of them.
    for (const auto& e : edges) {
      const bool shared = std::count_if(edges.begin(), edges.end(), [&](const auto& f) {
                            return f[0] == e[1] && f[1] == e[0];
                          }) != 0;
      if (!shared) kept.push_back({e[0], e[1], p});
    }
    tris = std::move(kept);
  }
  triangles.clear();
  for (const auto& t : tris) {
    if (t[0] < n && t[1] < n && t[2] < n) triangles.push_back(t);
  }
  hull.clear();
  for (const auto& t : triangles) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[e], b = t[(e + 1) % 3];
      const bool inner = std::any_of(triangles.begin(), triangles.end(), [&](const auto& u) {
        for (int f = 0; f < 3; ++f) {
          if (u[f] == b && u[(f + 1) % 3] == a) return true;
        }
        return false;
      });
      if (!inner) hull.push_back({a, b});
    }
  }
  // The triangles must cover the convex hull (a super-triangle vertex too close would cut it).
  double area = 0.0;
  for (const auto& t : triangles) area += cross(points[t[0]], points[t[1]], points[t[2]]);
  std::vector<Point> sorted(input.begin(), input.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<Point> chain;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = chain.size();
    for (const Point& p : sorted) {
      while (chain.size() >= base + 2 && cross(chain[chain.size() - 2], chain.back(), p) <= 0.0) chain.pop_back();
      chain.push_back(p);
    }
    chain.pop_back();
    std::reverse(sorted.begin(), sorted.end());
  }
  double hull_area = 0.0;
  for (std::size_t k = 1; k + 1 < chain.size(); ++k) hull_area += cross(chain[0], chain[k], chain[k + 1]);
  if (std::fabs(area - hull_area) > 1e-9 * std::max(1.0, hull_area)) {
    problem = "the samples could not be triangulated (nearly collinear on the hull?)";
    return false;
  }
  return true;
}

void weights_1d(const BlendSpaceLayout& layout, double x, std::span<float> out) {
  std::fill(out.begin(), out.end(), 0.0f);
  const auto& order = layout.order;
  const auto pos = [&](std::size_t k) { return layout.positions[order[k]][0]; };
  if (!(x > pos(0))) {  // NaN reads as the first sample
    out[order[0]] = 1.0f;
    return;
  }
  if (x >= pos(order.size() - 1)) {
    out[order.back()] = 1.0f;
    return;
  }
  std::size_t k = 0;
  while (x > pos(k + 1)) ++k;
  const double w = (x - pos(k)) / (pos(k + 1) - pos(k));
  out[order[k]] = static_cast<float>(1.0 - w);
  out[order[k + 1]] = static_cast<float>(w);
}

void weights_2d(const BlendSpaceLayout& layout, double x, double y, std::span<float> out) {
  std::fill(out.begin(), out.end(), 0.0f);
  const Point p{x, y};
  const auto& pts = layout.positions;
  for (const auto& t : layout.triangles) {
    const double area = cross(pts[t[0]], pts[t[1]], pts[t[2]]);
    double l[3] = {cross(pts[t[1]], pts[t[2]], p) / area, cross(pts[t[2]], pts[t[0]], p) / area, 0.0};
    l[2] = 1.0 - l[0] - l[1];
    if (l[0] < -1e-9 || l[1] < -1e-9 || l[2] < -1e-9) continue;
    double sum = 0.0;
    for (double& v : l) sum += v = std::max(v, 0.0);
    for (int k = 0; k < 3; ++k) out[t[k]] = static_cast<float>(l[k] / sum);
    return;
  }
  // Outside: the nearest point on the hull, interpolated along its edge.
  double best = 0.0, best_u = 0.0;
  std::size_t best_edge = 0;
  for (std::size_t e = 0; e < layout.hull.size(); ++e) {
    const Point& a = pts[layout.hull[e][0]];
    const Point& b = pts[layout.hull[e][1]];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double u = std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    const double ex = a[0] + u * dx - x, ey = a[1] + u * dy - y;
    const double d2 = ex * ex + ey * ey;
    if (e == 0 || d2 < best) {
      best = d2;
      best_u = u;
      best_edge = e;
    }
  }
  if (layout.hull.empty() || !std::isfinite(best)) {
    out[0] = 1.0f;
    return;
  }
  out[layout.hull[best_edge][0]] = static_cast<float>(1.0 - best_u);
  out[layout.hull[best_edge][1]] += static_cast<float>(best_u);
}

namespace {

// Blended length in graph seconds of interval k: sum over samples of weight * own length / speed.
double interval_length(const BlendSpaceLayout& layout, std::span<const float> weights, std::span<const double> speeds,
                       std::uint32_t k) {
  double length = 0.0;
  for (std::size_t s = 0; s < weights.size(); ++s) {
    if (weights[s] <= 0.0f) continue;
    const auto m = layout.sample_markers(s);
    length += static_cast<double>(weights[s]) * (m[k + 1] - m[k]) / speeds[s];
  }
  return length;
}

}  // namespace

PhaseStep advance_phase(const BlendSpaceLayout& layout, std::span<const float> weights, std::span<const double> speeds,
                        double phase, double dt_s, double rate) {
  const std::uint32_t count = layout.marker_count;
  PhaseStep step{phase, 0};
  double remaining = dt_s * std::fabs(rate);
  if (!(remaining > 0.0)) return step;
  double cycle = 0.0;
  for (std::uint32_t k = 0; k < count; ++k) cycle += interval_length(layout, weights, speeds, k);
  if (!(cycle > 0.0)) return step;
  const double whole = std::floor(remaining / cycle);
  remaining -= whole * cycle;
  step.cycles = static_cast<std::int64_t>(std::min(whole, 9.0e18));
  const bool forward = rate > 0.0;
  if (!forward) step.cycles = -step.cycles;
  auto k = static_cast<std::uint32_t>(std::min<double>(std::floor(phase), count - 1));
  double f = phase - k;
  // At most count + 1 intervals are touched: less than one cycle remains.
  for (std::uint32_t guard = 0; remaining > 0.0 && guard <= count + 1; ++guard) {
    const double length = interval_length(layout, weights, speeds, k);
    if (forward) {
      const double to_end = (1.0 - f) * length;
      if (remaining < to_end) {
        f += remaining / length;
        remaining = 0.0;
      } else {
        remaining -= to_end;
        f = 0.0;
        if (++k == count) {
          k = 0;
          ++step.cycles;
        }
      }
    } else {
      const double to_start = f * length;
      if (remaining < to_start) {
        f -= remaining / length;
        remaining = 0.0;
      } else {
        remaining -= to_start;
        f = 1.0;
        if (k == 0) {
          k = count - 1;
          --step.cycles;
        } else {
          --k;
        }
      }
    }
  }
  if (f >= 1.0) {
    f = 0.0;
    if (++k == count) {
      k = 0;
      ++step.cycles;
    }
  }
  step.phase = k + std::clamp(f, 0.0, 1.0);
  return step;
}

double sample_time_at(const BlendSpaceLayout& layout, std::size_t sample, double phase) {
  const std::uint32_t count = layout.marker_count;
  const auto k = static_cast<std::uint32_t>(std::clamp(std::floor(phase), 0.0, static_cast<double>(count - 1)));
  const double f = phase - k;
  const auto m = layout.sample_markers(sample);
  return m[k] + f * (m[k + 1] - m[k]);
}

double phase_at_time(const BlendSpaceLayout& layout, std::size_t sample, double time_s, double duration_s) {
  const auto m = layout.sample_markers(sample);
  // Unfold t into [m0, m0 + duration).
  double t = time_s;
  while (t < m[0]) t += duration_s;
  while (t >= m[0] + duration_s) t -= duration_s;
  for (std::uint32_t k = 0; k < layout.marker_count; ++k) {
    if (t < m[k + 1]) return k + (t - m[k]) / (m[k + 1] - m[k]);
  }
  return 0.0;
}

}  // namespace sinew::graph::detail
