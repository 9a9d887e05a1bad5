// Slerp weights without trigonometry, shared by the clip sampler (sampler.cpp) and the
// compressed-clip sampler and compressor (internal to sinew::runtime). Inline functions in an
// unnamed namespace: each translation unit keeps its own copy, at its own ISA level.
#pragma once

#include <cmath>

#include "simd4.hpp"

namespace sinew {
namespace {

// Slerp weights without trigonometry: Eberly's series for sin(t theta) / sin(theta) in powers of
// (cos(theta) - 1) ("A Fast and Accurate Algorithm for Computing SLERP", 2011). How many terms
// keep the weights exact to 1e-8 depends on the angle between the keys:
constexpr float kThreeTermsMinCos = 0.9659258f;  // cos 15 deg: keys up to 30 deg apart
constexpr float kFiveTermsMinCos = 0.8660254f;   // cos 30 deg: up to 60 deg
constexpr float kEightTermsMinCos = 0.5f;        // cos 60 deg: up to 120 deg (end-corrected)
// Beyond 120 degrees the series loses precision and the trigonometric form takes over.

// One slerp weight, sin(s theta) / sin(theta) = s (1 + c), from the first N terms of c in powers of
// x - 1 = cos(theta) - 1: the weight of the first key is the weight at s = 1 - t, of the second
// at s = t. With N = 8 the last term carries Eberly's end correction mu, which keeps the
// truncation error below float precision to 120 deg. F is float, or a vector of floats (8 lanes
// take both weights of four pairs at once).
template <int N, typename F>
inline F series_weight(F s, F x_minus_1) {
  static_assert(N >= 1 && N <= 8);
  // u_i = 1 / (i (2i + 1)), v_i = i / (2i + 1), i = 1..8.
  static constexpr float u[8] = {1.0f / 3, 1.0f / 10, 1.0f / 21, 1.0f / 36, 1.0f / 55, 1.0f / 78, 1.0f / 105, 1.0f / 136};
  static constexpr float v[8] = {1.0f / 3, 2.0f / 5, 3.0f / 7, 4.0f / 9, 5.0f / 11, 6.0f / 13, 7.0f / 15, 8.0f / 17};
  constexpr float mu = N == 8 ? 1.85298109240830f : 1.0f;
  const F s2 = s * s;
  F c = (mu * u[N - 1] * s2 - mu * v[N - 1]) * x_minus_1;
  for (int i = N - 2; i >= 0; --i) {
    const F term = (u[i] * s2 - v[i]) * x_minus_1;
    c = term * c + term;  // term (1 + c), one fused multiply-add
  }
  return s * c + s;
}

template <int N>
inline void series_weights(float t, float x_minus_1, float& wa, float& wb) {
  wa = series_weight<N>(1.0f - t, x_minus_1);
  wb = series_weight<N>(t, x_minus_1);
}

// Both weights of four pairs: the lanes of wa and of wb evaluated as one 8-wide vector.
template <int N>
inline void series_weights(simd::f4 t, simd::f4 x_minus_1, simd::f4& wa, simd::f4& wb) {
  const simd::f8 w = series_weight<N>(simd::concat(1.0f - t, t), simd::concat(x_minus_1, x_minus_1));
  wa = simd::low(w);
  wb = simd::high(w);
}

// Slerp weights for one pair at any angle: the series up to 120 degrees, trigonometry beyond.
// Returns true when the result needs renormalising (the end-corrected series and the
// trigonometric form round more than the 3- and 5-term series).
inline bool slerp_weights(float t, float x_minus_1, float& wa, float& wb) {
  const float cos_theta = x_minus_1 + 1.0f;
  if (cos_theta >= kThreeTermsMinCos) {
    series_weights<3>(t, x_minus_1, wa, wb);
    return false;
  }
  if (cos_theta >= kFiveTermsMinCos) {
    series_weights<5>(t, x_minus_1, wa, wb);
    return false;
  }
  if (cos_theta >= kEightTermsMinCos) {
    series_weights<8>(t, x_minus_1, wa, wb);
    return true;
  }
  const float theta = std::acos(cos_theta);
  const float inv_sin = 1.0f / std::sin(theta);
  wa = std::sin((1.0f - t) * theta) * inv_sin;
  wb = std::sin(t * theta) * inv_sin;
  return true;
}

// Slerp between two unit quaternions already on one hemisphere (dot(a, b) >= 0), four pairs at a
// time: lane k of out is slerp(a[k], b[k], t). The cosines come from the pairs themselves; past 60
// degrees in some lane, that lane goes through the trigonometric form and is renormalised.
inline void slerp_four(const simd::f4 a[4], const simd::f4 b[4], float t, simd::f4 out[4]) {
  using simd::f4;
  // The four dot products as one vector: lane sums by two interleaving steps (no lane leaves
  // the vector registers).
  const f4 m0 = a[0] * b[0], m1 = a[1] * b[1], m2 = a[2] * b[2], m3 = a[3] * b[3];
  const f4 s01 = __builtin_shufflevector(m0, m1, 0, 4, 1, 5) + __builtin_shufflevector(m0, m1, 2, 6, 3, 7);
  const f4 s23 = __builtin_shufflevector(m2, m3, 0, 4, 1, 5) + __builtin_shufflevector(m2, m3, 2, 6, 3, 7);
  f4 cos_theta = __builtin_shufflevector(s01, s23, 0, 1, 4, 5) + __builtin_shufflevector(s01, s23, 2, 3, 6, 7);
  cos_theta = cos_theta < 1.0f ? cos_theta : simd::splat(1.0f);
  const f4 x_minus_1 = cos_theta - 1.0f;
  const f4 alpha = simd::splat(t);
  f4 wa, wb;
  if (simd::all(x_minus_1 >= kThreeTermsMinCos - 1.0f)) [[likely]] {
    series_weights<3>(alpha, x_minus_1, wa, wb);
  } else if (simd::all(x_minus_1 >= kFiveTermsMinCos - 1.0f)) {
    series_weights<5>(alpha, x_minus_1, wa, wb);
  } else {
    for (int k = 0; k < 4; ++k) {
      float ka, kb;
      const bool renormalise = slerp_weights(t, x_minus_1[k], ka, kb);
      f4 r = a[k] * ka + b[k] * kb;
      if (renormalise) r *= 1.0f / std::sqrt(simd::dot(r, r));
      out[k] = r;
    }
    return;
  }
  for (int k = 0; k < 4; ++k) out[k] = a[k] * wa[k] + b[k] * wb[k];
}

}  // namespace
}  // namespace sinew
