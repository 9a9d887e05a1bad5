// Trajectory prediction for motion matching (docs/motion-matching.md, "Trajectory prediction"):
// the desired ground velocity and facing (parameters: keys, a script) drive a critically damped
// spring-damper on the character's simulated position and facing, as in D. Holden's controller
// ("Spring-It-On", 2021); its closed form gives the state after any time, so the future
// trajectory at a schema's offsets is read off directly. The past comes from the character's
// recorded placements (RootHistory). Ground vectors are (x, z) of model space, +Y up; a facing is
// a yaw in radians about +Y, 0 facing +Z, direction (sin yaw, cos yaw). Nothing here allocates
// after construction.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "sinew/runtime/result.hpp"

namespace sinew {

// The spring's state: where the simulated character is, how it moves and turns.
struct TrajectoryState {
  glm::vec2 position{0.0f};      // (x, z), model units
  glm::vec2 velocity{0.0f};      // per second
  glm::vec2 acceleration{0.0f};  // per second squared
  float facing_rad = 0.0f;       // yaw about +Y, wrapped to (-pi, pi]
  float turn_rate_rad_s = 0.0f;  // yaw per second
};

// What the parameters ask for.
struct TrajectoryGoal {
  glm::vec2 velocity{0.0f};  // desired ground velocity (x, z), model units per second
  float facing_rad = 0.0f;   // desired facing (yaw)
};

// Halflives of the two springs, in Holden's convention: damping 4 ln 2 / halflife, so y (below) =
// 2 ln 2 / halflife (from rest, the distance to the goal is e (1 + y t) of the start: 0.60 of it
// after one halflife, 0.14 after two). In [0.001, 1000] s.
struct TrajectorySprings {
  float velocity_halflife_s = 0.27f;
  float facing_halflife_s = 0.27f;
};

// `a` wrapped to (-pi, pi] (double).
double wrap_angle_rad(double a);

// The closed form after t_s >= 0 seconds towards a constant goal (every formula in the docs):
// with y = 2 ln 2 / halflife and e = exp(-y t),
//   velocity: j0 = v0 - vg, j1 = a0 + y j0; v = e (j0 + j1 t) + vg; a = e (a0 - y j1 t);
//             x = x0 + vg t + j0 / y + j1 / y^2 - e (j1 / y^2 + (j0 + j1 t) / y);
//   facing:   j0 = wrap(f0 - fg), j1 = w0 + y j0; f = wrap(fg + e (j0 + j1 t)); w = e (w0 - y j1 t).
// Computed in double, rounded to float once.
TrajectoryState predict_trajectory(const TrajectoryState& state, const TrajectoryGoal& goal, const TrajectorySprings& springs,
                                   double t_s);

// Checks a goal and spring settings as they come from parameters: every value finite, halflives
// in [1e-3, 1e3] s. The error names the field (`what` + "velocity.x", "facing_rad", ...).
std::optional<Error> check_trajectory_goal(const TrajectoryGoal& goal, const char* what);  // allocates only on error
std::optional<Error> check_trajectory_springs(const TrajectorySprings& springs, const std::string& what);

// A placement of the character on the ground at a time.
struct GroundPlacement {
  glm::vec2 position{0.0f};
  float facing_rad = 0.0f;
};

// One recorded placement of the character.
struct RootHistorySample {
  double time_s = 0.0;
  GroundPlacement placement;
};

// The bookkeeping of a ring of RootHistorySample, kept apart from the samples so that a
// per-character block (the graph's motion-matching node) holds both and copies them bytewise:
// trivially copyable, the samples passed to every call (the same span each time).
struct RootHistoryRing {
  std::uint32_t head = 0, size = 0;  // head: where the next sample goes
  double step_s = 1.0 / 60.0;
  double now_s = 0.0;
  GroundPlacement now;

  void reset(std::span<RootHistorySample> samples, double now_s, const GroundPlacement& placement);
  void record(std::span<RootHistorySample> samples, double now_s, const GroundPlacement& placement);
  GroundPlacement at(std::span<const RootHistorySample> samples, double t_s) const;
};

// The character's recorded placements for the past trajectory: a ring of `capacity` samples, one
// taken whenever `step_s` has passed since the last one (so it reaches capacity * step_s back at
// any update rate). `at(t)` for t <= now interpolates between the two samples around t (the
// newest being the current placement), linearly in position and along the shorter way in facing;
// before the oldest sample it returns the oldest.
class RootHistory {
 public:
  RootHistory() = default;
  RootHistory(std::uint32_t capacity, double step_s);  // capacity >= 1, step_s > 0

  // Forget everything: the character stands at `placement` at time `now_s`.
  void reset(double now_s, const GroundPlacement& placement) { ring_.reset(samples_, now_s, placement); }
  // The character is at `placement` at time `now_s` (>= the previous call's).
  void record(double now_s, const GroundPlacement& placement) { ring_.record(samples_, now_s, placement); }
  // The placement at `t_s` (<= now; later times read now).
  GroundPlacement at(double t_s) const { return ring_.at(samples_, t_s); }
  double now_s() const { return ring_.now_s; }
  std::uint32_t size() const { return ring_.size; }

 private:
  std::vector<RootHistorySample> samples_{1};
  RootHistoryRing ring_;
};

}  // namespace sinew
