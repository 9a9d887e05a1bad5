// Four-float vectors for the per-frame kernels, through the GCC/Clang vector extension: SSE on
// x86-64, NEON on ARM, scalar code elsewhere, from one source. Internal to the runtime.
#pragma once

#include <cstring>

namespace sinew::simd {

using f4 = float __attribute__((vector_size(16)));

inline f4 load(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(float* p, f4 v) { std::memcpy(p, &v, sizeof v); }
inline f4 splat(float x) { return f4{x, x, x, x}; }
inline float dot(f4 a, f4 b) {
  const f4 m = a * b;
  return (m[0] + m[1]) + (m[2] + m[3]);
}

}  // namespace sinew::simd
