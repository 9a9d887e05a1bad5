// Inertialization (D. Bollo, "Inertialization: High-Performance Animation Transitions in Gears of
// War", GDC 2018): at a switch from a source pose to a target pose, the per-joint offset between
// them and its velocity decay to zero with a quintic over the transition, added to the target;
// the source is not evaluated afterwards. The polynomial and its clamping:
// docs/pose-operations.md, "Inertialization".
#pragma once

#include <span>

#include <glm/vec3.hpp>

#include "sinew/runtime/transform.hpp"

namespace sinew {

// One decaying scalar along a fixed direction: x(t) = a t^5 + b t^4 + c t^3 + d t^2 + e t + f
// for 0 <= t < duration_s, exactly 0 from duration_s on (t in seconds since the switch).
struct InertialChannel {
  glm::vec3 direction{0.0f};  // unit offset direction (translation, scale) or rotation axis; 0 if none
  float duration_s = 0.0f;    // this channel's t1 (<= the transition's duration)
  float a = 0.0f, b = 0.0f, c = 0.0f, d = 0.0f, e = 0.0f, f = 0.0f;

  float value(float t_s) const {
    if (!(t_s < duration_s)) return 0.0f;
    const float t = t_s < 0.0f ? 0.0f : t_s;
    return ((((a * t + b) * t + c) * t + d) * t + e) * t + f;
  }
};

// Per joint: translation (metres, parent space), rotation (angle in radians about the axis, the
// offset applied on the left of the target rotation), scale (added to the target's).
struct InertialJoint {
  InertialChannel translation, rotation, scale;
};

// What to do when the offset approaches zero faster than the quintic can follow without crossing
// it (v0 < -5 x0 / t1).
enum class InertialOvershoot {
  kShortenDuration,  // Bollo: t1 = -5 x0 / v0, the velocity kept (continuous at the switch)
  kClampVelocity,    // v0 = -5 x0 / t1, the duration kept
};

// The channel for offset x0 >= 0 moving at v0 (units per second) decaying over duration_s > 0.
InertialChannel make_inertial_channel(float x0, float v0, float duration_s,
                                      InertialOvershoot overshoot = InertialOvershoot::kShortenDuration);

// At the switch. `source` is the pose the character showed this frame (the last output, which
// may itself be inertialized) and `source_prev` the one dt_s earlier; `target` the new motion at
// the switch and `target_prev` the new motion sampled dt_s earlier (pass `target` again if it has
// none: the output's velocity at the switch then is source velocity + target velocity). All the
// same joint count as `out_state`. dt_s > 0, duration_s > 0. Allocation-free.
void start_inertialization(std::span<const Transform> source_prev, std::span<const Transform> source,
                           std::span<const Transform> target_prev, std::span<const Transform> target, float dt_s,
                           float duration_s, std::span<InertialJoint> out_state,
                           InertialOvershoot overshoot = InertialOvershoot::kShortenDuration);

// Each frame after the switch: out = target + offset(elapsed_s), per joint
//   t = t_target + x_t(e) dir_t,  q = axis_angle(axis_r, x_r(e)) * q_target,  s = s_target + x_s(e) dir_s.
// From elapsed_s >= duration, out == target exactly. `out` may alias `target`. Allocation-free.
void apply_inertialization(std::span<const InertialJoint> state, float elapsed_s, std::span<const Transform> target,
                           std::span<Transform> out);

}  // namespace sinew
