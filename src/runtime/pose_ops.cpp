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

// out = parent * TRS(local), for an affine parent, two columns per 8-wide vector. The rotation
// matrix's columns come from the quaternion: column c = e_c + a * u + b * v, with u and v
// lane-permuted, sign-flipped copies of 2q (e.g. column 0 = e_0 + y (-2y, 2x, -2w, .) +
// z (-2z, 2w, 2x, .)); lane 3 of each column is never read. Then [out_0 | out_1] =
// sum_k [p_k | p_k] * [R_0[k] s.x | R_1[k] s.y] and [out_2 | out_3] = [0 | p_3] +
// sum_k [p_k | p_k] * [R_2[k] s.z | t[k]].
inline void compose(const glm::mat4& parent, const Transform& local, glm::mat4& out) {
  using simd::f4;
  using simd::f8;
  static_assert(offsetof(Transform, rotation) == 12 && offsetof(Transform, scale) == 28);
  const f4 q = simd::load(&local.rotation.x);  // x, y, z, w
  const f4 q2 = q + q;
  const f8 r01 = simd::concat(f4{1, 0, 0, 0}, f4{0, 1, 0, 0}) +
                 simd::spread<1, 1, 1, 1, 0, 0, 0, 0>(q) *  // [y | x]
                     (simd::spread<1, 0, 3, 3, 1, 0, 3, 3>(q2) * simd::concat(f4{-1, 1, -1, 0}, f4{1, -1, 1, 0})) +
                 simd::spread<2, 2, 2, 2, 2, 2, 2, 2>(q) *  // [z | z]
                     (simd::spread<2, 3, 0, 3, 3, 2, 1, 3>(q2) * simd::concat(f4{-1, 1, 1, 0}, f4{-1, -1, 1, 0}));
  const f4 r2 = f4{0, 0, 1, 0} + simd::splat(local.rotation.x) * (simd::shuffle<2, 3, 0, 3>(q2) * f4{1, -1, -1, 0}) +
                simd::splat(local.rotation.y) * (simd::shuffle<3, 2, 1, 3>(q2) * f4{1, 1, -1, 0});
  const f8 pp0 = simd::load_dup(&parent[0].x), pp1 = simd::load_dup(&parent[1].x);
  const f8 pp2 = simd::load_dup(&parent[2].x);
  const f4 w_scale = simd::load(&local.rotation.w);  // w, s.x, s.y, s.z: inside the Transform
  const f8 scale_01 = simd::spread<1, 1, 1, 1, 2, 2, 2, 2>(w_scale);
  // Scale the local columns before the product: the chain from the parent's matrix (just
  // written by the previous joint) to this one's is then three fused multiply-adds.
  const f8 r01s = r01 * scale_01;
  const f8 r2ts = simd::concat(r2 * simd::shuffle<3, 3, 3, 3>(w_scale), simd::load(&local.translation.x));  // [R_2 s.z | t, (rotation.x)]
  const f8 c01 = pp0 * simd::shuffle_halves<0, 0, 0, 0>(r01s) + pp1 * simd::shuffle_halves<1, 1, 1, 1>(r01s) +
                 pp2 * simd::shuffle_halves<2, 2, 2, 2>(r01s);
  const f8 c23 = simd::concat(f4{0, 0, 0, 0}, simd::load(&parent[3].x)) + pp0 * simd::shuffle_halves<0, 0, 0, 0>(r2ts) +
                 pp1 * simd::shuffle_halves<1, 1, 1, 1>(r2ts) + pp2 * simd::shuffle_halves<2, 2, 2, 2>(r2ts);
  simd::store8(&out[0].x, c01);
  simd::store8(&out[2].x, c23);
}

}  // namespace

namespace {

// Transform is translation (bytes 0-11), rotation x y z w (12-27), scale (28-39). Translation is
// blended as the 4 floats at byte 0 and scale as the 4 at byte 24; the lanes that overlap the
// rotation are overwritten by the rotation, stored last.
static_assert(sizeof(Transform) == 40 && offsetof(Transform, rotation) == 12 && offsetof(Transform, scale) == 28);
constexpr std::size_t kFloatsPerTransform = 10;

inline simd::f4 normalized_or_identity(simd::f4 q) {
  const float len2 = simd::dot(q, q);
  return len2 > 0.0f ? q * (1.0f / std::sqrt(len2)) : simd::f4{0, 0, 0, 1};
}

// Two joints at once: joint i in the low half of each 8-wide vector, joint i + 1 in the high half.
inline void blend_pair(const float* pa, const float* pb, float wa, float wb, float* po) {
  using simd::f4;
  using simd::f8;
  constexpr std::size_t n = kFloatsPerTransform;
  auto pair = [](const float* p) { return simd::concat(simd::load(p), simd::load(p + n)); };
  // Per half, the sum of its four lanes in each of them.
  auto half_dots = [](f8 m) {
    m += simd::shuffle_halves<1, 0, 3, 2>(m);
    return m + simd::shuffle_halves<2, 3, 0, 1>(m);
  };
  const f8 qa = pair(pa + 3), qb = pair(pb + 3);
  const f8 t = pair(pa) * wa + pair(pb) * wb;
  const f8 s = pair(pa + 6) * wa + pair(pb + 6) * wb;
  const f8 signed_wb = simd::select(half_dots(qa * qb) < 0.0f, simd::splat8(-wb), simd::splat8(wb));  // hemisphere of a
  const f8 q = qa * wa + qb * signed_wb;
  const f8 len2 = half_dots(q * q);
  const f8 unit = simd::select(len2 > 0.0f, q * (1.0f / simd::sqrt(len2)), simd::concat(f4{0, 0, 0, 1}, f4{0, 0, 0, 1}));
  simd::store(po, simd::low(t));
  simd::store(po + n, simd::high(t));
  simd::store(po + 6, simd::low(s));
  simd::store(po + n + 6, simd::high(s));
  simd::store(po + 3, simd::low(unit));
  simd::store(po + n + 3, simd::high(unit));
}

}  // namespace

void blend_two(std::span<const Transform> a, std::span<const Transform> b, float weight_b,
               std::span<Transform> out) {
  using simd::f4;
  assert(a.size() == b.size() && a.size() == out.size());
  const float wa = 1.0f - weight_b;
  const std::size_t count = out.size();
  std::size_t i = 0;
  for (; i + 2 <= count; i += 2) {
    blend_pair(&a[i].translation.x, &b[i].translation.x, wa, weight_b, &out[i].translation.x);
  }
  if (i < count) {
    const float* pa = &a[i].translation.x;
    const float* pb = &b[i].translation.x;
    const f4 qa = simd::load(pa + 3), qb = simd::load(pb + 3);
    const f4 t = simd::load(pa) * wa + simd::load(pb) * weight_b;
    const f4 s = simd::load(pa + 6) * wa + simd::load(pb + 6) * weight_b;
    const float wb = simd::dot(qa, qb) < 0.0f ? -weight_b : weight_b;
    float* po = &out[i].translation.x;
    simd::store(po, t);
    simd::store(po + 6, s);
    simd::store(po + 3, normalized_or_identity(qa * wa + qb * wb));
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
