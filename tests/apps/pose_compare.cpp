#include "pose_compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace sinew::test {
namespace {

using M3 = std::array<double, 9>;  // column-major

double det3(const M3& a) {
  return a[0] * (a[4] * a[8] - a[7] * a[5]) - a[3] * (a[1] * a[8] - a[7] * a[2]) + a[6] * (a[1] * a[5] - a[4] * a[2]);
}
M3 inv_transpose(const M3& a) {
  const double d = det3(a);
  // cofactor matrix / det = (A^-1)^T
  M3 c{};
  c[0] = (a[4] * a[8] - a[5] * a[7]) / d;
  c[1] = -(a[3] * a[8] - a[5] * a[6]) / d;
  c[2] = (a[3] * a[7] - a[4] * a[6]) / d;
  c[3] = -(a[1] * a[8] - a[2] * a[7]) / d;
  c[4] = (a[0] * a[8] - a[2] * a[6]) / d;
  c[5] = -(a[0] * a[7] - a[1] * a[6]) / d;
  c[6] = (a[1] * a[5] - a[2] * a[4]) / d;
  c[7] = -(a[0] * a[5] - a[2] * a[3]) / d;
  c[8] = (a[0] * a[4] - a[1] * a[3]) / d;
  return c;
}
M3 mul_tn(const M3& a, const M3& b) {  // a^T * b
  M3 o{};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      double v = 0;
      for (int k = 0; k < 3; ++k) v += a[r * 3 + k] * b[c * 3 + k];
      o[c * 3 + r] = v;
    }
  return o;
}
double frob(const M3& a) {
  double s = 0;
  for (double v : a) s += v * v;
  return std::sqrt(s);
}

struct Polar {
  bool ok = false;
  M3 q{}, s{};
  double det = 0;
};
Polar polar(const M3& a) {
  Polar p;
  p.det = det3(a);
  const double f = frob(a);
  if (!(f > 0) || std::abs(p.det) < 1e-10 * f * f * f) return p;
  M3 q = a;
  for (int it = 0; it < 100; ++it) {
    const M3 qit = inv_transpose(q);
    const double g = std::sqrt(frob(qit) / frob(q));
    double diff = 0;
    for (int i = 0; i < 9; ++i) {
      const double next = 0.5 * (g * q[i] + qit[i] / g);
      diff = std::max(diff, std::abs(next - q[i]));
      q[i] = next;
    }
    if (diff < 1e-15) break;
  }
  p.q = q;
  p.s = mul_tn(q, a);
  p.ok = true;
  return p;
}
double rotation_angle(const M3& r) {
  const double tr = r[0] + r[4] + r[8];
  const double sx = r[5] - r[7], sy = r[6] - r[2], sz = r[1] - r[3];
  return std::atan2(0.5 * std::sqrt(sx * sx + sy * sy + sz * sz), 0.5 * (tr - 1));
}

M3 linear(const nlohmann::json& m) {
  M3 o{};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) o[c * 3 + r] = m[c * 4 + r].get<double>();
  return o;
}

// Largest distance from a point of `a` to its nearest point of `b` (b sorted by x).
double one_sided(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b) {
  double worst = 0;
  for (const auto& p : a) {
    double best = std::numeric_limits<double>::infinity();
    auto it = std::lower_bound(b.begin(), b.end(), p[0], [](const auto& q, double x) { return q[0] < x; });
    for (auto f = it; f != b.end() && (f->at(0) - p[0]) * (f->at(0) - p[0]) < best; ++f) {
      const double dx = f->at(0) - p[0], dy = f->at(1) - p[1], dz = f->at(2) - p[2];
      best = std::min(best, dx * dx + dy * dy + dz * dz);
    }
    for (auto r = it; r != b.begin();) {
      --r;
      if ((p[0] - r->at(0)) * (p[0] - r->at(0)) >= best) break;
      const double dx = r->at(0) - p[0], dy = r->at(1) - p[1], dz = r->at(2) - p[2];
      best = std::min(best, dx * dx + dy * dy + dz * dz);
    }
    worst = std::max(worst, std::sqrt(best));
  }
  return worst;
}
std::vector<std::array<double, 3>> points(const nlohmann::json& vs) {
  std::vector<std::array<double, 3>> out;
  for (const auto& v : vs) out.push_back({v[0].get<double>(), v[1].get<double>(), v[2].get<double>()});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string PoseComparison::summary() const {
  std::ostringstream s;
  s << "max_pos_err=" << max_position << " max_rot_err_deg=" << max_rotation_deg << " max_scale_err=" << max_scale
    << " max_vert_err=" << max_vertex << (pass() ? " PASS" : " FAIL");
  for (std::size_t i = 0; i < problems.size() && i < 10; ++i) s << "\n  " << problems[i];
  return s.str();
}

PoseComparison compare_poses(const nlohmann::json& e, const nlohmann::json& a, const PoseTolerances& tol) {
  PoseComparison out;
  auto problem = [&](std::string s) {
    if (out.problems.size() < 50) out.problems.push_back(std::move(s));
  };
  const double de = e["clip"]["duration"].get<double>(), da = a["clip"]["duration"].get<double>();
  if (std::abs(de - da) > tol.duration_s) problem("clip duration: expected " + std::to_string(de) + ", actual " + std::to_string(da));
  if (e["clip"]["name"] != a["clip"]["name"]) problem("clip name differs: " + a["clip"]["name"].dump());

  const auto& ej = e["joints"];
  const auto& aj = a["joints"];
  std::map<long, std::size_t> by_node;
  for (std::size_t i = 0; i < aj.size(); ++i) {
    if (!aj[i]["node"].is_null()) by_node[aj[i]["node"].get<long>()] = i;
  }
  std::vector<long> match(ej.size(), -1);
  std::vector<bool> used(aj.size(), false);
  for (std::size_t i = 0; i < ej.size(); ++i) {
    if (ej[i]["node"].is_null()) continue;
    auto it = by_node.find(ej[i]["node"].get<long>());
    if (it != by_node.end()) {
      match[i] = static_cast<long>(it->second);
      used[it->second] = true;
    }
  }
  for (std::size_t i = 0; i < ej.size(); ++i) {
    if (match[i] < 0) problem("expected joint " + ej[i].dump() + " not found");
  }
  for (std::size_t i = 0; i < aj.size(); ++i) {
    if (!used[i]) problem("extra joint in actual: " + aj[i].dump());
  }
  for (std::size_t i = 0; i < ej.size(); ++i) {
    if (match[i] < 0) continue;
    const long ep = ej[i]["parent"].get<long>();
    const long want = ep == -1 ? -1 : match[static_cast<std::size_t>(ep)];
    if (aj[static_cast<std::size_t>(match[i])]["parent"].get<long>() != want) problem("parent mismatch for " + ej[i].dump());
  }
  const double diag = e["meta"]["bbox_diagonal"].get<double>();
  for (const auto& se : e["samples"]) {
    const double t = se["time"].get<double>();
    const nlohmann::json* sa = nullptr;
    for (const auto& s : a["samples"]) {
      if (std::abs(s["time"].get<double>() - t) <= 1e-6 * std::max(1.0, std::abs(t))) sa = &s;
    }
    if (sa == nullptr) {
      problem("sample time " + std::to_string(t) + " missing");
      continue;
    }
    for (std::size_t i = 0; i < ej.size(); ++i) {
      if (match[i] < 0) continue;
      const auto& me = se["model"][i];
      const auto& ma = (*sa)["model"][static_cast<std::size_t>(match[i])];
      const double affine = std::max({std::abs(ma[3].get<double>()), std::abs(ma[7].get<double>()),
                                      std::abs(ma[11].get<double>()), std::abs(ma[15].get<double>() - 1)});
      if (affine > 1e-6) problem("t=" + std::to_string(t) + " joint " + std::to_string(i) + ": bottom row is not 0 0 0 1");
      double pos = 0;
      for (int k = 12; k < 15; ++k) pos += std::pow(me[k].get<double>() - ma[k].get<double>(), 2);
      pos = std::sqrt(pos) / diag;
      const Polar pe = polar(linear(me)), pa = polar(linear(ma));
      double rot = 0, scale = 0;
      if (pe.ok && pa.ok) {
        rot = (pe.det > 0) != (pa.det > 0) ? 180.0 : rotation_angle(mul_tn(pe.q, pa.q)) * 180.0 / M_PI;
        double se_max = 0;
        for (int k = 0; k < 9; ++k) {
          scale = std::max(scale, std::abs(pe.s[k] - pa.s[k]));
          se_max = std::max(se_max, std::abs(pe.s[k]));
        }
        scale /= std::max(1.0, se_max);
      } else {
        const M3 le = linear(me), la = linear(ma);
        double m = 0;
        for (int k = 0; k < 9; ++k) {
          scale = std::max(scale, std::abs(le[k] - la[k]));
          m = std::max(m, std::abs(le[k]));
        }
        scale /= std::max(1.0, m);
      }
      out.max_position = std::max(out.max_position, pos);
      out.max_rotation_deg = std::max(out.max_rotation_deg, rot);
      out.max_scale = std::max(out.max_scale, scale);
      const std::string who = "t=" + std::to_string(t) + " joint " + ej[i]["name"].dump();
      if (pos > tol.position) problem(who + ": position error " + std::to_string(pos));
      if (rot > tol.rotation_deg) problem(who + ": rotation error " + std::to_string(rot) + " deg");
      if (scale > tol.scale) problem(who + ": scale error " + std::to_string(scale));
    }
    if (se.contains("vertices")) {
      if (!sa->contains("vertices")) {
        problem("t=" + std::to_string(t) + ": actual has no vertices");
        continue;
      }
      const auto pe = points(se["vertices"]), pa = points((*sa)["vertices"]);
      double d = (pe.empty() && pa.empty()) ? 0.0 : (pe.empty() || pa.empty()) ? std::numeric_limits<double>::infinity() : std::max(one_sided(pe, pa), one_sided(pa, pe));
      d /= diag;
      out.max_vertex = std::max(out.max_vertex, d);
      if (d > tol.vertex) problem("t=" + std::to_string(t) + ": vertex set distance " + std::to_string(d));
    }
  }
  return out;
}

}  // namespace sinew::test
