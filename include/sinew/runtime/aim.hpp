// Aim / look-at: turn a joint so that one of its axes points at a target, within a cone around
// the direction the animation gave it, optionally spread over a chain of its ancestors with
// per-joint shares. Algorithm: docs/pose-operations.md, "Aim".
#pragma once

#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

inline constexpr std::size_t kMaxAimChainJoints = 16;

// The chain, highest ancestor first; the last joint is the one that aims (e.g. spine2, neck,
// head). Each joint must be an ancestor of the next. `shares[k]` >= 0 is joint k's part of the
// turn; they are used relative to each other (the last joint takes whatever is left, so the
// aim is exact). Empty shares = everything on the last joint.
struct AimChain {
  std::span<const JointIndex> joints;
  std::span<const float> shares = {};
};

struct AimSettings {
  glm::vec3 aim_axis_local{0.0f, 0.0f, 1.0f};  // the aiming joint's axis, its own frame, unit
  // Largest angle, radians, between the final aim direction and the direction the input pose
  // gives the axis. >= pi means no limit.
  float max_angle_rad = 3.14159265358979f;
  float weight = 1.0f;  // 0..1: fraction of the (limited) turn
};

struct AimResult {
  glm::vec3 aim_direction_model{0.0f};  // the axis's direction after the solve, model space, unit
  float angle_from_input_rad = 0.0f;     // its angle from the input direction
  bool limited = false;                  // the cone clamped the direction
};

// The chain's joints by name, checked at bind time: 1..kMaxAimChainJoints joints that exist, each
// an ancestor of the next (errors name the joint: "aim: joint 'head' is not below 'hips'").
Result<std::vector<JointIndex>> make_aim_chain(const Skeleton& skeleton, std::span<const std::string> names);

// `model` holds local_to_model of `local` (only the chain's entries are read; not updated).
// Writes the chain joints' local rotations. At most kMaxAimChainJoints joints. Allocation-free.
AimResult solve_aim(const AimChain& chain, const glm::vec3& target_model, const AimSettings& settings,
                    std::span<const glm::mat4> model, std::span<Transform> local);

}  // namespace sinew
