// Additive poses: the difference between a pose and a reference pose, and that difference applied
// over another pose with a weight. Formulas: docs/pose-operations.md, "Additive".
//
// An additive pose is stored in a span<Transform> with these meanings per joint:
//   translation  t_d = t - t_ref                     (parent space, metres)
//   rotation     q_d = q_ref^-1 * q  (local space)   or  R * R_ref^-1 (model space), w >= 0
//   scale        r   = s / s_ref, per component      (a ratio; s_ref components must not be 0)
#pragma once

#include <span>

#include <glm/gtc/quaternion.hpp>

#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

enum class AdditiveSpace {
  kLocal,  // rotation deltas in the joint's own frame: q = q_base * q_d
  kModel,  // rotation deltas in model space: R = q_d * R_base (translations and scales as kLocal)
};

// out_additive = pose - reference per joint, in the given rotation space. `scratch` is needed
// for kModel only: 2 quaternions per joint. `out_additive` may alias `pose`.
void make_additive(std::span<const JointIndex> parents, std::span<const Transform> pose,
                   std::span<const Transform> reference, AdditiveSpace space, std::span<Transform> out_additive,
                   std::span<glm::quat> scratch = {});

// out = base + weight * additive, per joint:
//   t = t_base + w t_d
//   s = s_base * (1 + w (r - 1))          per component
//   q = q_base * q_d^w  (kLocal)  or  R = q_d^w * R_base  (kModel)
// q_d^w turns by w times q_d's angle about its axis (w = 0 identity, 1 the delta, 2 twice, < 0 the
// opposite way). `joint_weights`, when not empty, scales w per joint (a bone mask). `scratch`:
// kModel only, 2 quaternions per joint. `out` may alias `base`. Allocation-free.
void apply_additive(std::span<const JointIndex> parents, std::span<const Transform> base,
                    std::span<const Transform> additive, float weight, AdditiveSpace space,
                    std::span<Transform> out, std::span<const float> joint_weights = {},
                    std::span<glm::quat> scratch = {});

inline std::size_t additive_scratch_size(std::size_t joint_count) { return 2 * joint_count; }

}  // namespace sinew
