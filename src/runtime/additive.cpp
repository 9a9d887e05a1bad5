#include "sinew/runtime/additive.hpp"

#include <cassert>

#include "rotation_math.hpp"

namespace sinew {
namespace {

using rotation::inverse;
using rotation::normalized;
using rotation::positive_w;

// Model-space rotations (rotation only): M[i] = M[parent] * q[i], identity above the roots.
void model_rotations(std::span<const JointIndex> parents, std::span<const Transform> local, std::span<glm::quat> out) {
  for (std::size_t i = 0; i < local.size(); ++i) {
    const JointIndex p = parents[i];
    out[i] = p == kNoJoint ? local[i].rotation : normalized(out[static_cast<std::size_t>(p)] * local[i].rotation);
  }
}

glm::vec3 ratio(const glm::vec3& s, const glm::vec3& s_ref) {
  return {s.x / s_ref.x, s.y / s_ref.y, s.z / s_ref.z};
}

}  // namespace

void make_additive(std::span<const JointIndex> parents, std::span<const Transform> pose,
                   std::span<const Transform> reference, AdditiveSpace space, std::span<Transform> out_additive,
                   std::span<glm::quat> scratch) {
  const std::size_t n = pose.size();
  assert(reference.size() == n && out_additive.size() == n);
  if (space == AdditiveSpace::kLocal) {
    for (std::size_t i = 0; i < n; ++i) {
      const Transform& p = pose[i];
      const Transform& r = reference[i];
      assert(r.scale.x != 0.0f && r.scale.y != 0.0f && r.scale.z != 0.0f);
      out_additive[i] = {p.translation - r.translation, positive_w(normalized(inverse(r.rotation) * p.rotation)),
                         ratio(p.scale, r.scale)};
    }
    return;
  }
  assert(parents.size() == n && scratch.size() >= additive_scratch_size(n));
  const std::span<glm::quat> pose_model = scratch.first(n), ref_model = scratch.subspan(n, n);
  model_rotations(parents, pose, pose_model);
  model_rotations(parents, reference, ref_model);
  for (std::size_t i = 0; i < n; ++i) {
    const Transform& p = pose[i];
    const Transform& r = reference[i];
    assert(r.scale.x != 0.0f && r.scale.y != 0.0f && r.scale.z != 0.0f);
    out_additive[i] = {p.translation - r.translation, positive_w(normalized(pose_model[i] * inverse(ref_model[i]))),
                       ratio(p.scale, r.scale)};
  }
}

void apply_additive(std::span<const JointIndex> parents, std::span<const Transform> base,
                    std::span<const Transform> additive, float weight, AdditiveSpace space,
                    std::span<Transform> out, std::span<const float> joint_weights, std::span<glm::quat> scratch) {
  const std::size_t n = base.size();
  assert(additive.size() == n && out.size() == n && (joint_weights.empty() || joint_weights.size() == n));
  const auto delta_rotation = [](const glm::quat& q_d, float w) {
    return w == 1.0f ? q_d : rotation::power(q_d, w);
  };
  if (space == AdditiveSpace::kLocal) {
    for (std::size_t i = 0; i < n; ++i) {
      const float w = joint_weights.empty() ? weight : weight * joint_weights[i];
      const Transform& b = base[i];
      const Transform& d = additive[i];
      out[i] = {b.translation + w * d.translation, normalized(b.rotation * delta_rotation(d.rotation, w)),
                b.scale * (glm::vec3(1.0f) + w * (d.scale - glm::vec3(1.0f)))};
    }
    return;
  }
  // Model space, parents first. base_model[i] is the base's model rotation (M = M_parent * q);
  // out_model[i] the result's: R_i = q_d^w * base_model[i], and the local rotation written back
  // is out_model[parent]^-1 * R_i.
  assert(parents.size() == n && scratch.size() >= additive_scratch_size(n));
  const std::span<glm::quat> base_model = scratch.first(n), out_model = scratch.subspan(n, n);
  model_rotations(parents, base, base_model);
  for (std::size_t i = 0; i < n; ++i) {
    const float w = joint_weights.empty() ? weight : weight * joint_weights[i];
    const Transform& b = base[i];
    const Transform& d = additive[i];
    const JointIndex p = parents[i];
    out_model[i] = normalized(delta_rotation(d.rotation, w) * base_model[i]);
    const glm::quat parent_out = p == kNoJoint ? rotation::kIdentity : out_model[static_cast<std::size_t>(p)];
    out[i] = {b.translation + w * d.translation, normalized(inverse(parent_out) * out_model[i]),
              b.scale * (glm::vec3(1.0f) + w * (d.scale - glm::vec3(1.0f)))};
  }
}

}  // namespace sinew
