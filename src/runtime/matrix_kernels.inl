// The matrix kernels of the frame (blend_two, local_to_model, the skinning palette), included by
// matrix_kernels.cpp for the runtime's own ISA level and, in a build below x86-64-v3, by
// matrix_kernels_v3.cpp compiled with -march=x86-64-v3, in the namespace SINEW_KERNELS_NS.
//
// Both copies end up in one binary, so nothing here may define a symbol the two could share: the
// helpers are in an unnamed namespace, the simd:: functions in an inline namespace named after the
// ISA (simd4.hpp), glm and the standard library are not called (matrices are read as 16 floats,
// square roots are __builtin_sqrtf). Otherwise the linker could keep the AVX2 copy of a shared
// inline function for the baseline code too, which would fault on a CPU without AVX2.
// tests/runtime/kernel_symbols.cmake checks that the v3 object defines no global or weak symbol
// outside sinew::kernels::x86_64_v3 and sinew::simd::avx2_fma.

#include "matrix_kernels.hpp"
#include "simd4.hpp"

#include <cstddef>

namespace sinew::kernels::SINEW_KERNELS_NS {
namespace {

// out = parent * TRS(local), for an affine parent, two columns per 8-wide vector. The rotation
// matrix's columns come from the quaternion: column c = e_c + a * u + b * v, with u and v
// lane-permuted, sign-flipped copies of 2q (e.g. column 0 = e_0 + y (-2y, 2x, -2w, .) +
// z (-2z, 2w, 2x, .)); lane 3 of each column is never read. Then [out_0 | out_1] =
// sum_k [p_k | p_k] * [R_0[k] s.x | R_1[k] s.y] and [out_2 | out_3] = [0 | p_3] +
// sum_k [p_k | p_k] * [R_2[k] s.z | t[k]].
inline void compose(const float* parent, const Transform& local, float* out) {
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
  const f8 pp0 = simd::load_dup(parent + 0), pp1 = simd::load_dup(parent + 4);
  const f8 pp2 = simd::load_dup(parent + 8);
  const f4 w_scale = simd::load(&local.rotation.w);  // w, s.x, s.y, s.z: inside the Transform
  const f8 scale_01 = simd::spread<1, 1, 1, 1, 2, 2, 2, 2>(w_scale);
  // Scale the local columns before the product: the chain from the parent's matrix (just
  // written by the previous joint) to this one's is then three fused multiply-adds.
  const f8 r01s = r01 * scale_01;
  const f8 r2ts = simd::concat(r2 * simd::shuffle<3, 3, 3, 3>(w_scale), simd::load(&local.translation.x));  // [R_2 s.z | t, (rotation.x)]
  const f8 c01 = pp0 * simd::shuffle_halves<0, 0, 0, 0>(r01s) + pp1 * simd::shuffle_halves<1, 1, 1, 1>(r01s) +
                 pp2 * simd::shuffle_halves<2, 2, 2, 2>(r01s);
  const f8 c23 = simd::concat(f4{0, 0, 0, 0}, simd::load(parent + 12)) + pp0 * simd::shuffle_halves<0, 0, 0, 0>(r2ts) +
                 pp1 * simd::shuffle_halves<1, 1, 1, 1>(r2ts) + pp2 * simd::shuffle_halves<2, 2, 2, 2>(r2ts);
  simd::store8(out, c01);
  simd::store8(out + 8, c23);
}


// Transform is translation (bytes 0-11), rotation x y z w (12-27), scale (28-39). Translation is
// blended as the 4 floats at byte 0 and scale as the 4 at byte 24; the lanes that overlap the
// rotation are overwritten by the rotation, stored last.
static_assert(sizeof(Transform) == 40 && offsetof(Transform, rotation) == 12 && offsetof(Transform, scale) == 28);
constexpr std::size_t kFloatsPerTransform = 10;

inline simd::f4 normalized_or_identity(simd::f4 q) {
  const float len2 = simd::dot(q, q);
  return len2 > 0.0f ? q * (1.0f / __builtin_sqrtf(len2)) : simd::f4{0, 0, 0, 1};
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

void blend_two(const Transform* a, const Transform* b, float weight_b, Transform* out, std::size_t count) {
  using simd::f4;
  const float wa = 1.0f - weight_b;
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

void local_to_model(const JointIndex* __restrict parents, const Transform* __restrict local, glm::mat4* __restrict model,
                    std::size_t count, const glm::mat4& model_from_root) {
  float* out = reinterpret_cast<float*>(model);
  const float* root = reinterpret_cast<const float*>(&model_from_root);
  for (std::size_t i = 0; i < count; ++i) {
    const JointIndex p = parents[i];
    compose(p == kNoJoint ? root : out + 16 * static_cast<std::size_t>(p), local[i], out + 16 * i);
  }
}

// out = m * ib two columns at a time: [out_c | out_c+1] = sum_r [m_r | m_r] * [ib_c[r] | ib_c+1[r]].
void skinning_palette(const JointIndex* __restrict joints, const glm::mat4* __restrict inverse_bind,
                      const glm::mat4* __restrict model, glm::mat4* __restrict palette, std::size_t count) {
  using simd::f8;
  const float* model_floats = reinterpret_cast<const float*>(model);
  const float* ib_floats = reinterpret_cast<const float*>(inverse_bind);
  float* out = reinterpret_cast<float*>(palette);
  for (std::size_t k = 0; k < count; ++k) {
    const float* m = model_floats + 16 * static_cast<std::size_t>(joints[k]);
    const f8 m0 = simd::load_dup(m);
    const f8 m1 = simd::load_dup(m + 4);
    const f8 m2 = simd::load_dup(m + 8);
    const f8 m3 = simd::load_dup(m + 12);
    for (std::size_t c = 0; c < 16; c += 8) {
      const f8 ib = simd::load8(ib_floats + 16 * k + c);
      simd::store8(out + 16 * k + c, m0 * simd::shuffle_halves<0, 0, 0, 0>(ib) + m1 * simd::shuffle_halves<1, 1, 1, 1>(ib) +
                                         m2 * simd::shuffle_halves<2, 2, 2, 2>(ib) + m3 * simd::shuffle_halves<3, 3, 3, 3>(ib));
    }
  }
}

extern const MatrixKernels SINEW_KERNELS_TABLE = {&blend_two, &local_to_model, &skinning_palette};

}  // namespace sinew::kernels::SINEW_KERNELS_NS
