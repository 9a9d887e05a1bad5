#include "sinew/runtime/pose_ops.hpp"

#include "simd4.hpp"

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

// out = parent * TRS(local), for an affine parent. The rotation matrix's columns come from the
// quaternion with 4-wide arithmetic: column c = e_c + a * u + b * v, with u and v lane-permuted,
// sign-flipped copies of 2q (e.g. column 0 = e_0 + y (-2y, 2x, -2w, 0) + z (-2z, 2w, 2x, 0)).
inline void compose(const glm::mat4& parent, const Transform& local, glm::mat4& out) {
  using simd::f4;
  using simd::splat;
  const f4 q = simd::load(&local.rotation.x);  // x, y, z, w
  const f4 q2 = q + q;
  const f4 x = splat(local.rotation.x), y = splat(local.rotation.y), z = splat(local.rotation.z);
  const f4 r0 = f4{1, 0, 0, 0} + y * (__builtin_shufflevector(q2, q2, 1, 0, 3, 3) * f4{-1, 1, -1, 0}) +
                z * (__builtin_shufflevector(q2, q2, 2, 3, 0, 3) * f4{-1, 1, 1, 0});
  const f4 r1 = f4{0, 1, 0, 0} + x * (__builtin_shufflevector(q2, q2, 1, 0, 3, 3) * f4{1, -1, 1, 0}) +
                z * (__builtin_shufflevector(q2, q2, 3, 2, 1, 3) * f4{-1, -1, 1, 0});
  const f4 r2 = f4{0, 0, 1, 0} + x * (__builtin_shufflevector(q2, q2, 2, 3, 0, 3) * f4{1, -1, -1, 0}) +
                y * (__builtin_shufflevector(q2, q2, 3, 2, 1, 3) * f4{1, 1, -1, 0});
  const f4 p0 = simd::load(&parent[0].x), p1 = simd::load(&parent[1].x);
  const f4 p2 = simd::load(&parent[2].x), p3 = simd::load(&parent[3].x);
  const glm::vec3& s = local.scale;
  const f4 c0 = (p0 * r0[0] + p1 * r0[1] + p2 * r0[2]) * s.x;
  const f4 c1 = (p0 * r1[0] + p1 * r1[1] + p2 * r1[2]) * s.y;
  const f4 c2 = (p0 * r2[0] + p1 * r2[1] + p2 * r2[2]) * s.z;
  const glm::vec3& t = local.translation;
  const f4 c3 = p0 * t.x + p1 * t.y + p2 * t.z + p3;
  simd::store(&out[0].x, c0);
  simd::store(&out[1].x, c1);
  simd::store(&out[2].x, c2);
  simd::store(&out[3].x, c3);
}

}  // namespace

void blend_two(std::span<const Transform> a, std::span<const Transform> b, float weight_b,
               std::span<Transform> out) {
  using simd::f4;
  assert(a.size() == b.size() && a.size() == out.size());
  // Transform is translation (bytes 0-11), rotation x y z w (12-27), scale (28-39). Translation is
  // blended as the 4 floats at byte 0 and scale as the 4 at byte 24; the lanes that overlap the
  // rotation are overwritten by the rotation, stored last.
  static_assert(sizeof(Transform) == 40 && offsetof(Transform, rotation) == 12 && offsetof(Transform, scale) == 28);
  const float wa = 1.0f - weight_b;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const float* pa = &a[i].translation.x;
    const float* pb = &b[i].translation.x;
    const f4 qa = simd::load(pa + 3), qb = simd::load(pb + 3);
    const f4 t = simd::load(pa) * wa + simd::load(pb) * weight_b;
    const f4 s = simd::load(pa + 6) * wa + simd::load(pb + 6) * weight_b;
    const float wb = simd::dot(qa, qb) < 0.0f ? -weight_b : weight_b;
    f4 q = qa * wa + qb * wb;
    const float len2 = simd::dot(q, q);
    q = len2 > 0.0f ? q * (1.0f / std::sqrt(len2)) : f4{0, 0, 0, 1};
    float* po = &out[i].translation.x;
    simd::store(po, t);
    simd::store(po + 6, s);
    simd::store(po + 3, q);
  }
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
  const std::size_t n = local.size();
  const JointIndex* __restrict parent_of = parents.data();
  const Transform* __restrict in = local.data();
  glm::mat4* __restrict out = out_model.data();
  for (std::size_t i = 0; i < n; ++i) {
    const JointIndex p = parent_of[i];
    const glm::mat4& parent = p == kNoJoint ? model_from_root : out[static_cast<std::size_t>(p)];
    compose(parent, in[i], out[i]);
  }
}

}  // namespace sinew
