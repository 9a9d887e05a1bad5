// Sampling a Clip at a time: the local pose per glTF 2.0 §3.11 and Appendix C.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// Cursors of one clip in caller-owned storage: per joint track, the first key of the interval the
// track was last sampled in, so that forward playback costs O(1) per track. Random access stays
// correct (it searches when the time moves backwards or jumps). Trivially copyable: embed it in
// your own per-character block (the graph Instance does).
struct SamplingCursors {
  const Clip* clip = nullptr;
  std::span<std::uint32_t> cursors;  // cursor_count(*clip) elements

  // Elements of storage `bind` needs for `clip`.
  static std::size_t cursor_count(const Clip& clip) { return clip.joint_tracks().size(); }
  // Cursors for `clip` in `storage` (at least cursor_count(clip) elements), all at key 0.
  static SamplingCursors bind(const Clip& clip, std::span<std::uint32_t> storage);
};

// SamplingCursors that own their storage (one allocation at reset, none when sampling).
class SamplingCache {
 public:
  SamplingCache() = default;
  explicit SamplingCache(const Clip& clip) { reset(clip); }
  SamplingCache(const SamplingCache& other) : storage_(other.storage_) { rebind(other); }
  SamplingCache& operator=(const SamplingCache& other) {
    storage_ = other.storage_;
    rebind(other);
    return *this;
  }
  SamplingCache(SamplingCache&&) noexcept = default;  // the vector's buffer moves with it
  SamplingCache& operator=(SamplingCache&&) noexcept = default;

  void reset(const Clip& clip);
  // The clip this cache was sized for (nullptr before reset).
  const Clip* clip() const { return cursors_.clip; }
  SamplingCursors& cursors() { return cursors_; }

 private:
  void rebind(const SamplingCache& other) { cursors_ = {other.cursors_.clip, storage_}; }
  std::vector<std::uint32_t> storage_;
  SamplingCursors cursors_;
};

// Writes the local pose of `clip` at `time_s` (seconds since clip start, clamped to
// [0, duration]) into `out_local`: animated properties from the tracks, the rest from
// `rest_local`. Both spans have the skeleton's joint count. No allocation; `cursors` must be bound
// to `clip`.
void sample_clip(const Clip& clip, std::span<const Transform> rest_local, float time_s,
                 SamplingCursors& cursors, std::span<Transform> out_local);
// The same with an owning cache, which is (re)sized on first use or when the clip changes.
void sample_clip(const Clip& clip, std::span<const Transform> rest_local, float time_s,
                 SamplingCache& cache, std::span<Transform> out_local);

// Morph weights of every WeightsTrack at `time_s`, concatenated in track order
// (sum of weight_count floats). No cursor cache: weights are for tools and rendering.
void sample_weights(const Clip& clip, float time_s, std::span<float> out_weights);

// Shortest-path spherical interpolation of unit quaternions, accurate to float precision without
// trigonometric calls (Eberly, "A Fast and Accurate Algorithm for Computing SLERP", 2011).
glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float t);

}  // namespace sinew
