// Four- and eight-float vectors for the per-frame kernels, through the GCC/Clang vector extension:
// SSE or AVX on x86-64, NEON on ARM, scalar code elsewhere, from one source. Internal to the
// runtime.
//
// f8 is one AVX register where AVX exists and two f4 halves everywhere else. Leaving f8 a
// 32-byte vector type without AVX looks harmless (GCC splits its arithmetic into two SSE
// operations) but every 8-lane shuffle, concatenation, select and comparison of one is expanded
// element by element through general-purpose registers and the stack: at x86-64 v1 that made the
// Fox's frame 18,852 instructions instead of 6,169 (bench/README.md, "Every ISA level"). So the
// kernels only use the operations below, each of which is one or two instructions at every level:
// lane-wise arithmetic, comparisons and selects, and shuffles that stay inside each half
// (`shuffle_halves`) or build both halves from one f4 (`spread`, `concat`).
#pragma once

#include <cstring>

#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE__)
#include <xmmintrin.h>
#endif

// The inline namespace is named after the instruction set: matrix_kernels_v3.cpp includes this
// header with -march=x86-64-v3 into a runtime built for less, and the two copies of each inline
// function must not share a symbol (the linker could keep the AVX2 one for both).
#if defined(__AVX2__) && defined(__FMA__)
#define SINEW_SIMD_ISA avx2_fma
#elif defined(__AVX__)
#define SINEW_SIMD_ISA avx
#elif defined(__SSE2__)
#define SINEW_SIMD_ISA sse2
#else
#define SINEW_SIMD_ISA generic
#endif

namespace sinew::simd {
inline namespace SINEW_SIMD_ISA {

using f4 = float __attribute__((vector_size(16)));
using i4 = int __attribute__((vector_size(16)));  // lane masks: comparisons give -1 (true) or 0

inline f4 load(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, f4 v) { std::memcpy(p, &v, sizeof v); }
// Lanes 0-2 to three floats (a glm::vec3), leaving p[3] alone.
inline void store3(float* p, f4 v) { std::memcpy(p, &v, 3 * sizeof(float)); }
inline f4 splat(float x) { return f4{x, x, x, x}; }
inline f4 select(i4 mask, f4 if_true, f4 if_false) { return mask ? if_true : if_false; }
// (v[A], v[B], v[C], v[D]): one pshufd (SSE2) or vpermilps (AVX). Without AVX, shufps would
// overwrite its source, so every shuffle of a value still needed would cost a register copy too
// (12 of the palette's 76 instructions per joint); pshufd writes a separate register.
template <int A, int B, int C, int D>
inline f4 shuffle(f4 v) {
#if defined(__SSE2__) && !defined(__AVX__)
  static_assert(A >= 0 && A < 4 && B >= 0 && B < 4 && C >= 0 && C < 4 && D >= 0 && D < 4);
  return reinterpret_cast<f4>(__builtin_ia32_pshufd(reinterpret_cast<i4>(v), A | (B << 2) | (C << 4) | (D << 6)));
#else
  return __builtin_shufflevector(v, v, A, B, C, D);
#endif
}
// Lanes of a (0-3) and b (4-7): (a | b)[A], [B], [C], [D]; unpcklps, unpckhps, movlhps, movhlps or
// shufps for the patterns used here.
template <int A, int B, int C, int D>
inline f4 shuffle2(f4 a, f4 b) {
  return __builtin_shufflevector(a, b, A, B, C, D);
}
// Rows to columns: afterwards lane j of a is the old lane 0 of the j-th vector, and so on. Eight
// two-input shuffles.
inline void transpose(f4& a, f4& b, f4& c, f4& d) {
  const f4 ab_low = shuffle2<0, 4, 1, 5>(a, b), ab_high = shuffle2<2, 6, 3, 7>(a, b);
  const f4 cd_low = shuffle2<0, 4, 1, 5>(c, d), cd_high = shuffle2<2, 6, 3, 7>(c, d);
  a = shuffle2<0, 1, 4, 5>(ab_low, cd_low);
  b = shuffle2<2, 3, 6, 7>(ab_low, cd_low);
  c = shuffle2<0, 1, 4, 5>(ab_high, cd_high);
  d = shuffle2<2, 3, 6, 7>(ab_high, cd_high);
}
// Lane-wise square root (sqrtps; per lane where no vector square root exists).
inline f4 sqrt(f4 v) {
#if defined(__SSE__)
  return reinterpret_cast<f4>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
#else
  for (int i = 0; i < 4; ++i) v[i] = __builtin_sqrtf(v[i]);
  return v;
#endif
}
// Bit i set when lane i of a comparison result is true.
inline unsigned mask_bits(i4 mask) {
#if defined(__SSE__)
  return static_cast<unsigned>(__builtin_ia32_movmskps(reinterpret_cast<f4>(mask)));
#else
  return (mask[0] ? 1u : 0u) | (mask[1] ? 2u : 0u) | (mask[2] ? 4u : 0u) | (mask[3] ? 8u : 0u);
#endif
}
// True when every lane of a comparison result is true.
inline bool all(i4 mask) { return mask_bits(mask) == 0xFu; }
inline float dot(f4 a, f4 b) {
  const f4 m = a * b;
  return (m[0] + m[1]) + (m[2] + m[3]);
}

#if defined(__AVX__)

using f8 = float __attribute__((vector_size(32)));
using i8 = int __attribute__((vector_size(32)));

inline f8 concat(f4 low, f4 high) { return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7); }
inline f4 low(f8 v) { return __builtin_shufflevector(v, v, 0, 1, 2, 3); }
inline f4 high(f8 v) { return __builtin_shufflevector(v, v, 4, 5, 6, 7); }
inline f8 select(i8 mask, f8 if_true, f8 if_false) { return mask ? if_true : if_false; }
inline f8 sqrt(f8 v) { return reinterpret_cast<f8>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v))); }
inline f8 load8(const float* p) {
  f8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store8(float* p, f8 v) { std::memcpy(p, &v, sizeof v); }
inline f8 splat8(float x) { return f8{x, x, x, x, x, x, x, x}; }
// The four floats at p in both halves: one vbroadcastf128.
inline f8 load_dup(const float* p) {
  return reinterpret_cast<f8>(_mm256_broadcast_ps(reinterpret_cast<const __m128*>(p)));
}
// The same four-lane shuffle in both halves: one vpermilps.
template <int A, int B, int C, int D>
inline f8 shuffle_halves(f8 v) {
  return __builtin_shufflevector(v, v, A, B, C, D, A + 4, B + 4, C + 4, D + 4);
}
// (v[A], v[B], v[C], v[D] | v[E], v[F], v[G], v[H]): vpermps, or a broadcast and a blend.
template <int A, int B, int C, int D, int E, int F, int G, int H>
inline f8 spread(f4 v) {
  return __builtin_shufflevector(v, v, A, B, C, D, E, F, G, H);
}

#else

// Two SSE (or NEON) registers; every operation is one per half.
struct f8 {
  f4 lo, hi;
};
struct i8 {
  i4 lo, hi;
};

inline f8 concat(f4 low, f4 high) { return {low, high}; }
inline f4 low(f8 v) { return v.lo; }
inline f4 high(f8 v) { return v.hi; }
inline f8 select(i8 mask, f8 if_true, f8 if_false) {
  return {mask.lo ? if_true.lo : if_false.lo, mask.hi ? if_true.hi : if_false.hi};
}
inline f8 sqrt(f8 v) { return {sqrt(v.lo), sqrt(v.hi)}; }
inline f8 load8(const float* p) { return {load(p), load(p + 4)}; }
inline void store8(float* p, f8 v) {
  store(p, v.lo);
  store(p + 4, v.hi);
}
inline f8 splat8(float x) { return {splat(x), splat(x)}; }
inline f8 load_dup(const float* p) {
  const f4 v = load(p);
  return {v, v};
}
template <int A, int B, int C, int D>
inline f8 shuffle_halves(f8 v) {
  return {shuffle<A, B, C, D>(v.lo), shuffle<A, B, C, D>(v.hi)};
}
template <int A, int B, int C, int D, int E, int F, int G, int H>
inline f8 spread(f4 v) {
  static_assert(A < 4 && B < 4 && C < 4 && D < 4 && E < 4 && F < 4 && G < 4 && H < 4);
  return {shuffle<A, B, C, D>(v), shuffle<E, F, G, H>(v)};
}

// Lane-wise arithmetic with another f8 or with a float (broadcast), as for the vector types.
#define SINEW_SIMD_F8_OPERATOR(op)                                                                   \
  inline f8 operator op(f8 a, f8 b) { return {a.lo op b.lo, a.hi op b.hi}; }                     \
  inline f8 operator op(f8 a, float b) { return {a.lo op b, a.hi op b}; }                        \
  inline f8 operator op(float a, f8 b) { return {a op b.lo, a op b.hi}; }                        \
  inline f8& operator op##=(f8 & a, f8 b) { return a = a op b; }
SINEW_SIMD_F8_OPERATOR(+)
SINEW_SIMD_F8_OPERATOR(-)
SINEW_SIMD_F8_OPERATOR(*)
SINEW_SIMD_F8_OPERATOR(/)
#undef SINEW_SIMD_F8_OPERATOR
#define SINEW_SIMD_F8_COMPARISON(op)                                                                 \
  inline i8 operator op(f8 a, f8 b) { return {a.lo op b.lo, a.hi op b.hi}; }                     \
  inline i8 operator op(f8 a, float b) { return {a.lo op b, a.hi op b}; }
SINEW_SIMD_F8_COMPARISON(<)
SINEW_SIMD_F8_COMPARISON(>)
#undef SINEW_SIMD_F8_COMPARISON

#endif


}  // namespace SINEW_SIMD_ISA
}  // namespace sinew::simd
