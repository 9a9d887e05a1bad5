// Four-float vectors for the per-frame kernels, through the GCC/Clang vector extension: SSE on
// x86-64, NEON on ARM, scalar code elsewhere, from one source. Internal to the runtime.
#pragma once

#include <cstring>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace sinew::simd {

using f4 = float __attribute__((vector_size(16)));
using i4 = int __attribute__((vector_size(16)));  // lane masks: comparisons give -1 (true) or 0
using f8 = float __attribute__((vector_size(32)));  // one AVX register, or two SSE registers

inline f8 concat(f4 low, f4 high) { return __builtin_shufflevector(low, high, 0, 1, 2, 3, 4, 5, 6, 7); }
inline f4 low(f8 v) { return __builtin_shufflevector(v, v, 0, 1, 2, 3); }
inline f4 high(f8 v) { return __builtin_shufflevector(v, v, 4, 5, 6, 7); }

inline f4 load(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, f4 v) { std::memcpy(p, &v, sizeof v); }
// Lanes 0-2 to three floats (a glm::vec3), leaving p[3] alone.
inline void store3(float* p, f4 v) { std::memcpy(p, &v, 3 * sizeof(float)); }
inline f8 load8(const float* p) {
  f8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store8(float* p, f8 v) { std::memcpy(p, &v, sizeof v); }
// The four floats at p in both halves (one vbroadcastf128 with AVX).
inline f8 load_dup(const float* p) {
#if defined(__AVX__)
  return reinterpret_cast<f8>(_mm256_broadcast_ps(reinterpret_cast<const __m128*>(p)));
#else
  const f4 v = load(p);
  return concat(v, v);
#endif
}
inline f4 splat(float x) { return f4{x, x, x, x}; }
inline f8 splat8(float x) { return f8{x, x, x, x, x, x, x, x}; }
// Lane-wise square root.
inline f8 sqrt(f8 v) {
#if defined(__AVX__)
  return reinterpret_cast<f8>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v)));
#else
  for (int i = 0; i < 8; ++i) v[i] = __builtin_sqrtf(v[i]);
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

}  // namespace sinew::simd
