// Mirroring a pose across a plane of the model (docs/pose-operations.md, "Mirror"): each joint
// takes its left/right counterpart's model-space transform reflected across the plane, its frame
// turned by the axis permutation that the rest pose shows between its bone frame and the
// reflection of its counterpart's (rigs whose left and right frames are not mirror images).
//
// Set-up (allocates, once per skeleton): mirror_counterparts pairs joints by name, MirrorRig holds
// the pairs and the rest corrections. Per frame, mirror_pose is allocation-free: its scratch is
// two poses the caller owns.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// The plane is normal to this model axis: kX mirrors across the YZ plane (x -> -x).
enum class MirrorAxis : std::uint8_t { kX, kY, kZ };

// The name `name` would have on the other side, by the first rule that changes it:
// 1. every "Left"/"Right" (also "left"/"right", "LEFT"/"RIGHT") that is a word part swapped;
// 2. every "L"/"R"/"l"/"r" token between separators ('_', '.', ' ', '-', ':') or the ends swapped;
// 3. a trailing "L"/"R" after a lowercase letter or a digit swapped ("UpperLegL").
// Unchanged when no rule applies. The rules are an involution: the mirror of the mirror is the name.
std::string mirrored_joint_name(std::string_view name);

// Per joint, its counterpart (itself when it has none): joint j pairs with the joint named
// mirrored_joint_name(j) (else one whose name equals it ignoring ASCII case; the k-th joint of a
// repeated name with the k-th of the other) when the pairing is mutual. `pairs` (joint names,
// in order) then pair two joints explicitly, each first unpaired from what the names gave it.
// Errors name the pair's element: an unknown joint ("pairs/3/1: unknown joint 'x'"), a pair
// naming one joint twice, a joint in two pairs ("pairs/3/0: joint 'x' is already in pair 1").
Result<std::vector<JointIndex>> mirror_counterparts(const Skeleton& skeleton,
                                                   std::span<const std::pair<std::string, std::string>> pairs = {});

// The reflection of a quaternion's rotation: S R S for the reflection S across the plane.
glm::quat mirror_rotation(const glm::quat& q, MirrorAxis axis);
// S v.
glm::vec3 mirror_vector(const glm::vec3& v, MirrorAxis axis);

// Of the 24 rotations that map the coordinate axes onto the axes (+-), the one nearest to `q`
// (largest |dot|; ties to the first in the order of docs/pose-operations.md, "Mirror").
glm::quat nearest_axis_rotation(const glm::quat& q);

struct MirrorRig {
  MirrorAxis axis = MirrorAxis::kX;
  std::vector<JointIndex> counterpart;     // per joint
  // Per joint: nearest_axis_rotation(mirror(Qrest_c)^-1 * Qrest_j), Qrest the rest's model
  // rotations: how j's bone frame differs from the reflection of c's, an axis permutation.
  std::vector<glm::quat> rest_correction;
};
// The rig of `skeleton` for `counterpart` (one per joint, an involution).
MirrorRig make_mirror_rig(const Skeleton& skeleton, std::span<const JointIndex> counterpart, MirrorAxis axis);

// Writes into `out` the mirror of local pose `in` (same length as the rig's joints; `out` may
// alias `in`). `model_in` and `model_out` are scratch poses of that length that hold model-space
// transforms (translation = position, rotation, scale = the product of local scales).
void mirror_pose(const MirrorRig& rig, std::span<const JointIndex> parents, std::span<const Transform> in,
                 std::span<Transform> model_in, std::span<Transform> model_out, std::span<Transform> out);

}  // namespace sinew
