// Sampling a Clip at a time: the local pose per glTF 2.0 §3.11 and Appendix C.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// The sampling state of four joint tracks ("lanes"), laid out for 4-wide evaluation. Per lane:
// the key interval the track was last sampled in, valid while lo_s <= t < hi_s, with what
// interpolating inside it needs precomputed, so that forward playback touches the keys only when
// a track crosses into its next interval. Opaque to callers; only its size matters to them.
struct alignas(16) CursorGroup {
  float lo_s[4];                 // the interval holds lo_s <= t < hi_s
  float hi_s[4];
  float base_s[4];               // alpha = clamp((t - base_s) / dt_s, 0, 1)
  float dt_s[4];                 // interval length; 1 with a +-max base (alpha 0 or 1) when clamped
  float cos_minus_1[4];          // rotations: cos(angle between the two keys) - 1; 0 when clamped
  std::uint32_t value_index[4];  // the interval's first key in Clip::quat_values() / vec3_values()
                                 // (STEP and CUBICSPLINE tracks: the cursor key within the track)
  std::uint32_t out_offset[4];   // where the lane writes: byte offset of the property in the pose
};

// Cursors of one clip in caller-owned storage, so that forward playback costs O(1) per track.
// Random access stays correct (a track whose interval does not hold the time searches for it).
// Trivially copyable: embed it in your own per-character block (the graph Instance does).
struct SamplingCursors {
  const Clip* clip = nullptr;
  std::span<CursorGroup> groups;  // group_count(*clip) elements

  // Elements of storage `bind` needs for `clip`: one group per four tracks of each kind
  // (LINEAR rotation, LINEAR translation/scale, the rest).
  static std::size_t group_count(const Clip& clip);
  // Cursors for `clip` in `storage` (at least group_count(clip) elements), none positioned yet.
  static SamplingCursors bind(const Clip& clip, std::span<CursorGroup> storage);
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
  std::vector<CursorGroup> storage_;
  SamplingCursors cursors_;
};

// Writes the local pose of `clip` at `time_s` (seconds since clip start, clamped to
// [0, duration]; NaN reads as 0) into `out_local`: animated properties from the tracks, the rest from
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
