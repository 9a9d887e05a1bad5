// Operations on poses: blending local poses and converting local to model space.
#pragma once

#include <span>

#include <glm/mat4x4.hpp>

#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// One input of a weighted blend: a local pose and its weight (>= 0). `joint_weights`, when not
// empty, scales the weight per joint (a bone mask for layered blends).
struct WeightedPose {
  std::span<const Transform> local;
  float weight = 1.0f;
  std::span<const float> joint_weights = {};
};

// out = (1 - weight_b) * a + weight_b * b per joint: lerp of translation and scale, normalised
// quaternion lerp with the hemisphere of `a`. `out` may alias `a` or `b`.
void blend_two(std::span<const Transform> a, std::span<const Transform> b, float weight_b,
               std::span<Transform> out);

// Normalised weighted blend of any number of poses. Per joint the weights are divided by their
// sum; a joint whose weights sum to zero takes the first pose. Quaternions are brought to the
// hemisphere of the first pose before accumulation and normalised after.
void blend_weighted(std::span<const WeightedPose> poses, std::span<Transform> out);

// Model-space matrices from local transforms in one forward loop:
// model[i] = model[parent[i]] * TRS(local[i]), with `model_from_root` above the roots.
void local_to_model(std::span<const JointIndex> parents, std::span<const Transform> local,
                    std::span<glm::mat4> out_model, const glm::mat4& model_from_root = glm::mat4(1.0f));

// local_to_model for the joints of `joints` only, in that order: each listed joint's model matrix,
// the same bits local_to_model gives it, provided every listed joint's parent is listed before it
// or already holds its model matrix in `out_model` (a list sorted by index, closed under parents,
// always qualifies). Entries not listed are left as they are. For pose operations that read a few
// joints' model matrices (a leg, a spine) of a large skeleton.
void local_to_model_joints(std::span<const JointIndex> parents, std::span<const JointIndex> joints,
                           std::span<const Transform> local, std::span<glm::mat4> out_model,
                           const glm::mat4& model_from_root = glm::mat4(1.0f));

}  // namespace sinew
