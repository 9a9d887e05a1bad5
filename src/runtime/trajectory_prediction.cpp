// The spring-damper's closed form and the root history ring (docs/motion-matching.md,
// "Trajectory prediction").
#include "sinew/runtime/trajectory_prediction.hpp"

#include <cmath>

namespace sinew {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLn2 = 0.69314718055994530942;

bool finite(float v) { return std::isfinite(v); }

std::optional<Error> check_halflife(float h, const std::string& field) {
  if (!(h >= 1e-3f && h <= 1e3f)) return Error{field + ": halflife " + std::to_string(h) + " s is not in [0.001, 1000]"};
  return std::nullopt;
}

}  // namespace

double wrap_angle_rad(double a) {
  if (!std::isfinite(a)) return a;
  double r = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

TrajectoryState predict_trajectory(const TrajectoryState& s, const TrajectoryGoal& goal, const TrajectorySprings& springs,
                                   double t) {
  TrajectoryState out;
  {
    const double y = 2.0 * kLn2 / static_cast<double>(springs.velocity_halflife_s);
    const double e = std::exp(-y * t);
    for (int i = 0; i < 2; ++i) {
      const auto x0 = static_cast<double>(s.position[i]), v0 = static_cast<double>(s.velocity[i]);
      const auto a0 = static_cast<double>(s.acceleration[i]), vg = static_cast<double>(goal.velocity[i]);
      const double j0 = v0 - vg;
      const double j1 = a0 + y * j0;
      out.position[i] = static_cast<float>(x0 + vg * t + j0 / y + j1 / (y * y) - e * (j1 / (y * y) + (j0 + j1 * t) / y));
      out.velocity[i] = static_cast<float>(e * (j0 + j1 * t) + vg);
      out.acceleration[i] = static_cast<float>(e * (a0 - y * j1 * t));
    }
  }
  {
    const double y = 2.0 * kLn2 / static_cast<double>(springs.facing_halflife_s);
    const double e = std::exp(-y * t);
    const auto fg = static_cast<double>(goal.facing_rad);
    const double j0 = wrap_angle_rad(static_cast<double>(s.facing_rad) - fg);
    const double j1 = static_cast<double>(s.turn_rate_rad_s) + y * j0;
    out.facing_rad = static_cast<float>(wrap_angle_rad(fg + e * (j0 + j1 * t)));
    out.turn_rate_rad_s = static_cast<float>(e * (static_cast<double>(s.turn_rate_rad_s) - y * j1 * t));
  }
  return out;
}

std::optional<Error> check_trajectory_goal(const TrajectoryGoal& goal, const char* what_text) {
  if (finite(goal.velocity.x) && finite(goal.velocity.y) && finite(goal.facing_rad) && std::abs(goal.velocity.x) <= 1e6f &&
      std::abs(goal.velocity.y) <= 1e6f) {
    return std::nullopt;
  }
  const std::string what = what_text;
  if (!finite(goal.velocity.x)) return Error{what + "velocity.x: not a finite number"};
  if (!finite(goal.velocity.y)) return Error{what + "velocity.z: not a finite number"};
  if (!finite(goal.facing_rad)) return Error{what + "facing: not a finite number"};
  if (std::abs(goal.velocity.x) > 1e6f || std::abs(goal.velocity.y) > 1e6f) {
    return Error{what + "velocity: " + std::to_string(goal.velocity.x) + ", " + std::to_string(goal.velocity.y) +
                 " is beyond 1e6 units per second"};
  }
  return std::nullopt;
}

std::optional<Error> check_trajectory_springs(const TrajectorySprings& springs, const std::string& what) {
  if (auto e = check_halflife(springs.velocity_halflife_s, what + "velocity_halflife_s")) return e;
  return check_halflife(springs.facing_halflife_s, what + "facing_halflife_s");
}

RootHistory::RootHistory(std::uint32_t capacity, double step_s) : samples_(capacity < 1 ? 1 : capacity) {
  ring_.step_s = step_s > 0.0 ? step_s : 1.0 / 60.0;
}

void RootHistoryRing::reset(std::span<RootHistorySample> samples, double t_s, const GroundPlacement& placement) {
  size = 0;
  head = 0;
  now_s = t_s;
  now = placement;
  record(samples, t_s, placement);
}

namespace {
const RootHistorySample& sample_aged(std::span<const RootHistorySample> ring, std::uint32_t head, std::uint32_t age) {
  const auto n = static_cast<std::uint32_t>(ring.size());
  return ring[(head + n - 1 - age) % n];  // age 0 = the newest stored
}
}  // namespace

void RootHistoryRing::record(std::span<RootHistorySample> samples, double t_s, const GroundPlacement& placement) {
  now_s = t_s;
  now = placement;
  if (size > 0 && t_s - sample_aged(samples, head, 0).time_s < step_s - 1e-9) return;
  samples[head] = {t_s, placement};
  head = (head + 1) % static_cast<std::uint32_t>(samples.size());
  if (size < samples.size()) ++size;
}

GroundPlacement RootHistoryRing::at(std::span<const RootHistorySample> samples, double t_s) const {
  if (size == 0 || t_s >= now_s) return now;
  // Walk from the newest: the current placement, then the stored samples.
  double later_t = now_s;
  GroundPlacement later = now;
  for (std::uint32_t age = 0; age < size; ++age) {
    const RootHistorySample& s = sample_aged(samples, head, age);
    if (s.time_s <= t_s) {
      const double span = later_t - s.time_s;
      const double w = span > 0.0 ? (t_s - s.time_s) / span : 0.0;
      const double turn = wrap_angle_rad(static_cast<double>(later.facing_rad) - static_cast<double>(s.placement.facing_rad));
      GroundPlacement out;
      const auto lerp = [w](float a, float b) { return static_cast<float>(static_cast<double>(a) + w * (static_cast<double>(b) - static_cast<double>(a))); };
      out.position = glm::vec2(lerp(s.placement.position.x, later.position.x), lerp(s.placement.position.y, later.position.y));
      out.facing_rad = static_cast<float>(wrap_angle_rad(static_cast<double>(s.placement.facing_rad) + w * turn));
      return out;
    }
    later_t = s.time_s;
    later = s.placement;
  }
  return later;  // before the oldest sample
}

}  // namespace sinew
