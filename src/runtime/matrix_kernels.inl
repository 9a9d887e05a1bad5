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

#include <algorithm>
#include <cstddef>

namespace sinew::kernels::SINEW_KERNELS_NS {
namespace {

// Four joints' rotation-and-scale matrices R * diag(s), structure of arrays: lane j of
// column[c][r] is row r of column c for joint j. The quaternion-to-matrix arithmetic is then
// plain lane-wise products, four joints per instruction; the single-joint form it replaced built
// each joint's columns by permuting one quaternion's lanes (two columns per 8-wide vector), 114
// instructions per joint at SSE2 and more than this at AVX2 too. `group` points at four
// transforms (the last repeated where fewer remain).
struct RotationScaleFour {
  simd::f4 column[3][3];
};

inline RotationScaleFour rotation_scale_four(const float* const group[4]) {
  using simd::f4;
  f4 x = simd::load(group[0] + 3), y = simd::load(group[1] + 3), z = simd::load(group[2] + 3),
     w = simd::load(group[3] + 3);
  simd::transpose(x, y, z, w);
  f4 w_again = simd::load(group[0] + 6), sx = simd::load(group[1] + 6), sy = simd::load(group[2] + 6),
     sz = simd::load(group[3] + 6);  // w, s.x, s.y, s.z: inside the Transform
  simd::transpose(w_again, sx, sy, sz);
  const f4 x2 = x + x, y2 = y + y, z2 = z + z;
  const f4 xx = x * x2, yy = y * y2, zz = z * z2, xy = x * y2, xz = x * z2, yz = y * z2;
  const f4 wx = w * x2, wy = w * y2, wz = w * z2;
  const f4 one = simd::splat(1.0f);
  return {{{(one - (yy + zz)) * sx, (xy + wz) * sx, (xz - wy) * sx},
           {(xy - wz) * sy, (one - (xx + zz)) * sy, (yz + wx) * sy},
           {(xz + wy) * sz, (yz - wx) * sz, (one - (xx + yy)) * sz}}};
}

// out = parent * [lane J of m | t], for an affine parent: column c = sum_k parent_k * m[c][k]
// lane J (a broadcast each), column 3 = parent_3 + sum_k parent_k * t[k].
template <int J>
inline void compose_from_four(const float* parent, const RotationScaleFour& m, const float* translation, float* out) {
  using simd::f4;
  const f4 p0 = simd::load(parent), p1 = simd::load(parent + 4), p2 = simd::load(parent + 8),
           p3 = simd::load(parent + 12);
  for (int c = 0; c < 3; ++c) {
    simd::store(out + 4 * c, p0 * simd::shuffle<J, J, J, J>(m.column[c][0]) + p1 * simd::shuffle<J, J, J, J>(m.column[c][1]) +
                                 p2 * simd::shuffle<J, J, J, J>(m.column[c][2]));
  }
  const f4 t = simd::load(translation);  // x, y, z, (rotation.x)
  simd::store(out + 12, p3 + p0 * simd::shuffle<0, 0, 0, 0>(t) + p1 * simd::shuffle<1, 1, 1, 1>(t) +
                            p2 * simd::shuffle<2, 2, 2, 2>(t));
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

// Four joints at once, the rotations structure of arrays (lane j = joint j, after a transpose):
// the hemisphere test, the weighted sum and the normalisation are then lane-wise, four joints per
// instruction, where blend_pair needs in-register sums across lanes; translation and scale are
// plain per-joint vectors. Sums in the order of blend_pair's (x + y) + (z + w), so both give the
// same bits.
inline void blend_four(const float* pa, const float* pb, float wa, float wb, float* po) {
  using simd::f4;
  constexpr std::size_t n = kFloatsPerTransform;
  f4 xa = simd::load(pa + 3), ya = simd::load(pa + n + 3), za = simd::load(pa + 2 * n + 3), qwa = simd::load(pa + 3 * n + 3);
  f4 xb = simd::load(pb + 3), yb = simd::load(pb + n + 3), zb = simd::load(pb + 2 * n + 3), qwb = simd::load(pb + 3 * n + 3);
  simd::transpose(xa, ya, za, qwa);
  simd::transpose(xb, yb, zb, qwb);
  for (std::size_t j = 0; j < 4; ++j) {
    simd::store(po + j * n, simd::load(pa + j * n) * wa + simd::load(pb + j * n) * wb);
    simd::store(po + j * n + 6, simd::load(pa + j * n + 6) * wa + simd::load(pb + j * n + 6) * wb);
  }
  const f4 dots = (xa * xb + ya * yb) + (za * zb + qwa * qwb);
  const f4 signed_wb = simd::select(dots < 0.0f, simd::splat(-wb), simd::splat(wb));  // hemisphere of a
  f4 x = xa * wa + xb * signed_wb, y = ya * wa + yb * signed_wb, z = za * wa + zb * signed_wb,
     w = qwa * wa + qwb * signed_wb;
  const f4 len2 = (x * x + y * y) + (z * z + w * w);
  const auto nonzero = len2 > 0.0f;
  const f4 inverse_length = 1.0f / simd::sqrt(len2);
  x = simd::select(nonzero, x * inverse_length, simd::splat(0.0f));
  y = simd::select(nonzero, y * inverse_length, simd::splat(0.0f));
  z = simd::select(nonzero, z * inverse_length, simd::splat(0.0f));
  w = simd::select(nonzero, w * inverse_length, simd::splat(1.0f));
  simd::transpose(x, y, z, w);
  simd::store(po + 3, x);
  simd::store(po + n + 3, y);
  simd::store(po + 2 * n + 3, z);
  simd::store(po + 3 * n + 3, w);
}

}  // namespace

void blend_two(const Transform* a, const Transform* b, float weight_b, Transform* out, std::size_t count) {
  using simd::f4;
  const float wa = 1.0f - weight_b;
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    blend_four(&a[i].translation.x, &b[i].translation.x, wa, weight_b, &out[i].translation.x);
  }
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
  const auto parent_of = [&](std::size_t i) {
    const JointIndex p = parents[i];
    return p == kNoJoint ? root : out + 16 * static_cast<std::size_t>(p);
  };
  // Four joints' rotations at a time, then each joint's product with its parent in order (a
  // parent may be in the same group: it is stored before its child reads it).
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    const float* first = &local[i].translation.x;
    const float* const group[4] = {first, first + kFloatsPerTransform, first + 2 * kFloatsPerTransform,
                                   first + 3 * kFloatsPerTransform};
    const RotationScaleFour m = rotation_scale_four(group);
    compose_from_four<0>(parent_of(i), m, group[0], out + 16 * i);
    compose_from_four<1>(parent_of(i + 1), m, group[1], out + 16 * (i + 1));
    compose_from_four<2>(parent_of(i + 2), m, group[2], out + 16 * (i + 2));
    compose_from_four<3>(parent_of(i + 3), m, group[3], out + 16 * (i + 3));
  }
  if (i < count) {  // one to three left: the last one repeated to fill the group
    const float* const group[4] = {&local[i].translation.x, &local[std::min(i + 1, count - 1)].translation.x,
                                   &local[std::min(i + 2, count - 1)].translation.x, &local[count - 1].translation.x};
    const RotationScaleFour m = rotation_scale_four(group);
    compose_from_four<0>(parent_of(i), m, group[0], out + 16 * i);
    if (i + 1 < count) compose_from_four<1>(parent_of(i + 1), m, group[1], out + 16 * (i + 1));
    if (i + 2 < count) compose_from_four<2>(parent_of(i + 2), m, group[2], out + 16 * (i + 2));
  }
}

// local_to_model for the listed joints only, in the list's order, four at a time as above (lane
// for lane the same arithmetic, so the same bits); a listed joint's parent is listed before it or
// already holds its model matrix. Entries not listed are not written.
void local_to_model_listed(const JointIndex* __restrict parents, const JointIndex* __restrict joints, std::size_t count,
                           const Transform* __restrict local, glm::mat4* __restrict model, const glm::mat4& model_from_root) {
  float* out = reinterpret_cast<float*>(model);
  const float* root = reinterpret_cast<const float*>(&model_from_root);
  const auto parent_of = [&](std::size_t j) {
    const JointIndex p = parents[j];
    return p == kNoJoint ? root : out + 16 * static_cast<std::size_t>(p);
  };
  for (std::size_t k = 0; k < count; k += 4) {
    const std::size_t left = std::min<std::size_t>(4, count - k);  // the last one repeated to fill the group
    std::size_t j[4];
    for (std::size_t q = 0; q < 4; ++q) j[q] = static_cast<std::size_t>(joints[k + std::min(q, left - 1)]);
    const float* const group[4] = {&local[j[0]].translation.x, &local[j[1]].translation.x, &local[j[2]].translation.x,
                                   &local[j[3]].translation.x};
    const RotationScaleFour m = rotation_scale_four(group);
    compose_from_four<0>(parent_of(j[0]), m, group[0], out + 16 * j[0]);
    if (left > 1) compose_from_four<1>(parent_of(j[1]), m, group[1], out + 16 * j[1]);
    if (left > 2) compose_from_four<2>(parent_of(j[2]), m, group[2], out + 16 * j[2]);
    if (left > 3) compose_from_four<3>(parent_of(j[3]), m, group[3], out + 16 * j[3]);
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

extern const MatrixKernels SINEW_KERNELS_TABLE = {&blend_two, &local_to_model, &local_to_model_listed, &skinning_palette};

}  // namespace sinew::kernels::SINEW_KERNELS_NS
