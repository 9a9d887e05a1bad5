// The rest pose copied into a pose before sampling fills in its tracks (both samplers). Internal
// to the runtime.
#pragma once

#include <cstddef>
#include <cstring>
#include <span>

#include "simd4.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::detail {

// The rest pose into out. A pose of a few joints is copied inline, 16 bytes at a time, not through
// a memcpy call: RiggedSimple's 4-joint frame (two copies) went from 1.07x to 0.87x ozz SSE2's
// time at SSE2 forced, in one alternating run beside ozz (bench/README.md, "Small rigs"). From 13
// joints on memcpy was level or faster (CesiumMan's 21 joints: 0.77x ozz inline-copied against
// 0.84x), and it runs fewer instructions.
constexpr std::size_t kInlineCopyMaxJoints = 8;

inline void copy_pose(std::span<const Transform> from, std::span<Transform> to) {
  if (from.size() > kInlineCopyMaxJoints) {
    std::memcpy(static_cast<void*>(to.data()), from.data(), from.size_bytes());
    return;
  }
  const float* in = &from.data()->translation.x;
  float* out = &to.data()->translation.x;
  const std::size_t floats = from.size() * 10;
  std::size_t f = 0;
  for (; f + 4 <= floats; f += 4) simd::store(out + f, simd::load(in + f));
  if (f < floats) std::memcpy(out + f, in + f, (floats - f) * sizeof(float));  // the last 8 bytes of an odd count
}

}  // namespace sinew::detail
