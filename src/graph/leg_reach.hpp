// Shared by the node kinds that move feet (foot locks, stride warps; docs/graph-format.md gives
// the formulas under "Foot locks", steps 5-6): a leg's reach, the pelvis drop a target needs, the
// pelvis lowered, a target clamped to the reach, and the leg's two-bone IK in its knee plane with
// the ankle keeping its animated model rotation. All in model space, asset units, +Y up. Also the
// joint lists (made at bind) through which these kinds and orientation warps compute the model
// matrices of only the joints they read, with local_to_model_joints.
#pragma once

#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew::graph::detail {

inline constexpr glm::vec3 kModelUp(0.0f, 1.0f, 0.0f);

// One leg as the input animated it, and where its ankle should go.
struct LegGoal {
  glm::vec3 target{0.0f};               // the ankle's target, model space
  float length = 0.0f;                  // |knee - hip| + |ankle - knee| in the input
  float reach = 0.0f;                   // max_extension * length
};

// `joints` (kNoJoint entries skipped) and every ancestor of them, once each, sorted by index: a
// list local_to_model_joints computes those joints' model matrices through (parents first).
std::vector<JointIndex> with_ancestors(std::span<const JointIndex> parents, std::span<const JointIndex> joints);

// The entries of `list` that are `top` or below it, in list order: what a change to `top`'s local
// transform moves.
std::vector<JointIndex> at_or_below(std::span<const JointIndex> parents, std::span<const JointIndex> list, JointIndex top);

// A node moving legs (foot locks, stride warps): `model_joints`, with_ancestors of the pelvis's
// parent and each leg's hip, knee, ankle and foot, and `below_pelvis`, those at or below the pelvis.
void list_leg_joints(std::span<const JointIndex> parents, JointIndex pelvis, std::span<const TwoBoneChain> legs,
                     std::span<const JointIndex> feet, std::vector<JointIndex>& model_joints,
                     std::vector<JointIndex>& below_pelvis);

// The model rotation of a joint's matrix (its scale taken out).
glm::quat model_rotation(const glm::mat4& m);

// The leg of `chain` in `model`; its target starts at the animated ankle.
LegGoal read_leg(const TwoBoneChain& chain, float max_extension, std::span<const glm::mat4> model);

// How far the pelvis must go down (along -Y) for a hip at `hip` to reach `goal.target` within
// `goal.reach`: with v = target - hip and h2 = v.x^2 + v.z^2, -v.y - sqrt(reach^2 - h2) when
// h2 < reach^2, else -v.y. It may be negative (no drop needed).
float pelvis_drop_needed(const glm::vec3& hip, const LegGoal& goal);

// Moves `pelvis` down by `drop` in model space (its local translation through its parent's model
// matrix), and the model matrices of `moved` (the joints read at or below the pelvis: at_or_below
// of the node's list) with it: their translations by (0, -drop, 0), the rest unchanged.
void lower_pelvis(std::span<const JointIndex> parents, JointIndex pelvis, float drop, std::span<const JointIndex> moved,
                  std::span<Transform> local, std::span<glm::mat4> model);

// Pulls `goal.target` to within `goal.reach` of `hip` along the line between them; returns the
// distance |target - hip| before the pull.
float clamp_to_reach(const glm::vec3& hip, LegGoal& goal);

// Two-bone IK of `chain` toward `goal.target` in the plane of the leg (TwoBoneBend::kPlane), then
// the ankle's model rotation set back to the one it has in `model` (the input's: lowering the
// pelvis turns nothing). Reads `model` (the pose before the IK), writes `local`.
void reach_ankle(const TwoBoneChain& chain, const LegGoal& goal, std::span<const glm::mat4> model,
                 std::span<Transform> local);

}  // namespace sinew::graph::detail
