// Analytic two-bone IK (law of cosines) on a model-space chain root -> mid -> end (hip, knee,
// ankle; shoulder, elbow, wrist), writing the root's and mid's local rotations back. The
// algorithm step by step: docs/pose-operations.md, "Two-bone IK".
#pragma once

#include <span>
#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// The three joints. `mid` is a descendant of `root` and `end` of `mid`; joints between them (twist
// bones) are carried along unchanged.
struct TwoBoneChain {
  JointIndex root = kNoJoint;
  JointIndex mid = kNoJoint;
  JointIndex end = kNoJoint;
};

enum class TwoBoneBend {
  kPole,   // the mid joint bends toward `pole_model` (a point in model space, e.g. ahead of the knee)
  kHinge,  // the mid joint turns only about `hinge_axis_mid` (unit, in the mid joint's own frame);
           // a positive turn about it bends the chain. The root swings the shortest way.
  kPlane,  // bend in the plane the chain has in the input pose (the animation's knee direction);
           // the root swings the shortest way. A straight input chain uses `pole_model` for the plane.
};

struct TwoBoneIkSettings {
  TwoBoneBend bend = TwoBoneBend::kPole;
  glm::vec3 pole_model{0.0f, 0.0f, 1.0f};       // model space, metres (kPole)
  glm::vec3 hinge_axis_mid{1.0f, 0.0f, 0.0f};   // mid joint's frame, unit (kHinge)
  // kPlane only, when non-zero (model space, any length): the side of the line root -> end the mid
  // joint bends to. An input chain whose mid joint lies on the other side (a hyperextended knee,
  // with this set to the knee's forward) bends through straight to this side, in its own plane, so
  // the bend does not flip as the input crosses straight. Zero: the input's own side.
  glm::vec3 bend_side_model{0.0f, 0.0f, 0.0f};
  // Fraction of the full reach (upper + lower length) where the soft limit starts, in (0, 1].
  // 1 = hard clamp at full reach. Below it the target is reached exactly; above it the distance
  // d becomes d_s + (L - d_s)(1 - exp(-(d - d_s) / (L - d_s))), d_s = soft_start * L.
  float soft_start = 1.0f;
  // 0 = the input pose, 1 = solved; the root's and mid's model-space turns are scaled by it.
  float weight = 1.0f;
};

struct TwoBoneIkResult {
  glm::vec3 end_model{0.0f};          // where the end joint is now, model space
  glm::quat end_rotation_model{1.0f, 0.0f, 0.0f, 0.0f};  // its model-space rotation now
  glm::quat end_rotation_input{1.0f, 0.0f, 0.0f, 0.0f};  // its model-space rotation in `model` (before)
  float target_distance = 0.0f;       // |target - root| asked, metres
  float solved_distance = 0.0f;       // |end - root| used after the reach limits, metres
  bool reached = false;               // solved_distance == target_distance (and weight 1)
};

// `model` holds the model-space matrices of `local` (local_to_model of it); only the chain's three
// entries are read, and it is not updated: recompute the model pose of the chain's descendants
// afterwards. Writes local[root].rotation and local[mid].rotation. Allocation-free.
TwoBoneIkResult solve_two_bone_ik(const TwoBoneChain& chain, const glm::vec3& target_model,
                                  const TwoBoneIkSettings& settings, std::span<const glm::mat4> model,
                                  std::span<Transform> local);

// The chain by joint names, checked at bind time: each joint exists, mid is a descendant of root
// and end of mid (errors name the joint: "two-bone IK: joint 'knee' is not below 'hip'").
Result<TwoBoneChain> make_two_bone_chain(const Skeleton& skeleton, std::string_view root, std::string_view mid,
                                         std::string_view end);

// The reach limit alone: the distance the chain is asked to span for a target at `distance`,
// given the bone lengths (the curve above, and at least |upper - lower|).
float two_bone_reach(float distance, float upper_length, float lower_length, float soft_start);

}  // namespace sinew
