// Sampling a Clip at a time: the local pose per glTF 2.0 §3.11 and Appendix C.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// Per-instance cursor cache for one clip: the key interval each track was last found in, so that
// forward playback costs O(1) per track. Random access stays correct (it searches when the time
// moves backwards or jumps). Size it once with `reset(clip)`; sampling then never allocates.
class SamplingCache {
 public:
  SamplingCache() = default;
  explicit SamplingCache(const Clip& clip) { reset(clip); }
  void reset(const Clip& clip);
  // The clip this cache was sized for (nullptr before reset).
  const Clip* clip() const { return clip_; }

 private:
  friend void sample_clip(const Clip&, std::span<const Transform>, float, SamplingCache&,
                          std::span<Transform>);
  const Clip* clip_ = nullptr;
  std::vector<std::uint32_t> cursors_;  // one per joint track: index of the interval's first key
};

// Writes the local pose of `clip` at `time_s` (seconds since clip start, clamped to
// [0, duration]) into `out_local`: animated properties from the tracks, the rest from
// `rest_local`. Both spans have the skeleton's joint count. No allocation.
void sample_clip(const Clip& clip, std::span<const Transform> rest_local, float time_s,
                 SamplingCache& cache, std::span<Transform> out_local);

// Morph weights of every WeightsTrack at `time_s`, concatenated in track order
// (sum of weight_count floats). No cursor cache: weights are for tools and rendering.
void sample_weights(const Clip& clip, float time_s, std::span<float> out_weights);

// Shortest-path spherical interpolation of unit quaternions, accurate to float precision without
// trigonometric calls (Eberly, "A Fast and Accurate Algorithm for Computing SLERP", 2011).
glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float t);

}  // namespace sinew
