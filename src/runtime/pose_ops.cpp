#include "sinew/runtime/pose_ops.hpp"

#include "matrix_kernels.hpp"

#include <cassert>
#include <cstddef>
#include <cmath>

namespace sinew {
namespace {

inline float dot4(const glm::quat& a, const glm::quat& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

inline glm::quat normalized(const glm::quat& q) {
  const float len2 = dot4(q, q);
  if (len2 <= 0.0f) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  const float inv = 1.0f / std::sqrt(len2);
  return glm::quat(q.w * inv, q.x * inv, q.y * inv, q.z * inv);
}

}  // namespace

void blend_two(std::span<const Transform> a, std::span<const Transform> b, float weight_b,
               std::span<Transform> out) {
  assert(a.size() == b.size() && a.size() == out.size());
  kernels::active().blend_two(a.data(), b.data(), weight_b, out.data(), out.size());
}

void blend_weighted(std::span<const WeightedPose> poses, std::span<Transform> out) {
  assert(!poses.empty());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Transform& first = poses[0].local[i];
    glm::vec3 translation(0.0f), scale(0.0f);
    glm::quat rotation(0.0f, 0.0f, 0.0f, 0.0f);
    float total = 0.0f;
    for (const WeightedPose& p : poses) {
      assert(p.local.size() == out.size());
      const float w = p.joint_weights.empty() ? p.weight : p.weight * p.joint_weights[i];
      if (w <= 0.0f) continue;
      const Transform& t = p.local[i];
      const float wq = dot4(first.rotation, t.rotation) < 0.0f ? -w : w;
      translation += t.translation * w;
      scale += t.scale * w;
      rotation = glm::quat(rotation.w + wq * t.rotation.w, rotation.x + wq * t.rotation.x,
                           rotation.y + wq * t.rotation.y, rotation.z + wq * t.rotation.z);
      total += w;
    }
    if (total <= 0.0f) {
      out[i] = first;
      continue;
    }
    const float inv = 1.0f / total;
    out[i].translation = translation * inv;
    out[i].scale = scale * inv;
    out[i].rotation = normalized(rotation);
  }
}

void local_to_model(std::span<const JointIndex> parents, std::span<const Transform> local,
                    std::span<glm::mat4> out_model, const glm::mat4& model_from_root) {
  assert(parents.size() == local.size() && local.size() == out_model.size());
  kernels::active().local_to_model(parents.data(), local.data(), out_model.data(), local.size(), model_from_root);
}

void local_to_model_joints(std::span<const JointIndex> parents, std::span<const JointIndex> joints,
                           std::span<const Transform> local, std::span<glm::mat4> out_model, const glm::mat4& model_from_root) {
  assert(parents.size() == local.size() && local.size() == out_model.size());
  kernels::active().local_to_model_listed(parents.data(), joints.data(), joints.size(), local.data(), out_model.data(),
                                          model_from_root);
}

}  // namespace sinew
