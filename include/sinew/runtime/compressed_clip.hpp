// CompressedClip: a clip's joint tracks resampled uniformly and quantised with per-segment,
// per-component bit rates chosen against the virtual-vertex error of clip_error.hpp, sampled directly
// from the compressed bytes. This is the reader and the sampler; the encoder, compress_clip, is
// offline (sinew/offline/clip_compressor.hpp). The format, its bit layout and the figures are in
// docs/clip-formats.md, "Compressed clips".
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/clip_error.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// The largest bit rate of one quantised component (bits per value).
inline constexpr std::uint32_t kMaxCompressedBitRate = 24;

// An immutable compressed clip. It holds its blob (bytes()) and a few decoded tables, and is
// sampled by sample_clip(const CompressedClip&, ...) without decompressing the whole clip.
// Unanimated joint properties and tracks stripped as equal to the rest pose keep `rest_local`'s
// values when sampled, as with Clip.
class CompressedClip {
 public:
  CompressedClip() = default;

  // Validates every size, offset, count, joint index, bit rate and range of `blob` (the
  // format of docs/clip-formats.md) and copies it. `joint_count` is the skeleton's: a blob made
  // for another skeleton is an error. Errors start with "compressed clip:" and name the field.
  static Result<CompressedClip> from_bytes(std::span<const std::byte> blob, std::size_t joint_count);

  // The whole blob, little-endian, as written to a .sinew section.
  std::span<const std::byte> bytes() const { return blob_; }

  const std::string& name() const { return name_; }
  // Seconds; sampling clamps time to [0, duration].
  float duration_s() const { return duration_s_; }
  std::size_t joint_count() const { return joint_count_; }
  // Samples from 0 to the duration or past it: uniform, sample i at i / samples_per_second()
  // seconds, or (samples_per_second() 0) at sample_time(i), for keys on no uniform grid.
  std::uint32_t sample_count() const { return sample_count_; }
  float samples_per_second() const { return samples_per_second_; }
  float sample_time(std::uint32_t i) const {
    return sample_times_.empty() ? (i == 0 ? 0.0f : static_cast<float>(i) / samples_per_second_) : sample_times_[i];
  }
  std::uint32_t samples_per_segment() const { return samples_per_segment_; }
  // Whether sample i's values are stored: a segment may leave out samples that interpolation
  // between the stored ones around them reproduces within the tolerance (the sampler
  // interpolates across the gap); the first of each segment and the last are always stored.
  bool sample_stored(std::uint32_t i) const {
    return segment_masks_.empty() || ((segment_masks_[i / samples_per_segment_] >> (i % samples_per_segment_)) & 1u) != 0;
  }
  std::uint32_t stored_sample_count() const { return stored_sample_count_; }
  std::uint32_t segment_count() const { return segment_count_; }
  // Tracks by kind: constant (one float32 value), animated rotations, animated translations and
  // scales. Joint properties the source animated but that equal the rest pose are not stored.
  std::size_t constant_track_count() const { return constant_count_; }
  std::size_t rotation_track_count() const { return rotation_count_; }
  std::size_t vec3_track_count() const { return vec3_count_; }
  std::size_t animated_track_count() const { return rotation_count_ + vec3_count_; }
  // The (joint, target) of constant tracks then animated ones, in the blob's order.
  struct TrackId {
    JointIndex joint;
    TrackTarget target;
  };
  std::span<const TrackId> tracks() const { return tracks_; }
  // Bit rate of animated track `track` (0-based among animated ones) in `segment`: the largest of
  // its three stored components'; and that of one component (0..2, in stored order).
  std::uint32_t bit_rate(std::size_t segment, std::size_t track) const;
  std::uint32_t bit_rate(std::size_t segment, std::size_t track, std::size_t component) const;
  // The tolerance and virtual-vertex distance it was compressed for (skeleton length units).
  float tolerance() const { return tolerance_; }
  float virtual_vertex_distance() const { return virtual_vertex_distance_; }
  // Morph-weight tracks, kept uncompressed (float32 keys): sample them with sample_weights.
  const Clip& weights() const { return weights_; }
  // Bytes of each section of the blob, padding included (they add up to bytes().size()): for
  // reports of where the bytes go.
  struct SectionBytes {
    std::size_t header, name, sample_times, tracks, constants, clip_ranges, stored_masks, segment_heads, sample_bits, weights;
  };
  SectionBytes section_bytes() const;

 private:
  friend struct CompressedClipAccess;  // the sampler's view (src/runtime/compressed/compressed_clip_layout.hpp)
  std::vector<std::byte> blob_;
  std::string name_;
  float duration_s_ = 0.0f;
  std::size_t joint_count_ = 0;
  std::uint32_t sample_count_ = 0;
  std::uint32_t samples_per_segment_ = 1;
  std::uint32_t segment_count_ = 0;
  std::size_t constant_count_ = 0;
  std::size_t rotation_count_ = 0;
  std::size_t vec3_count_ = 0;
  float tolerance_ = 0.0f;
  float virtual_vertex_distance_ = 0.0f;
  float samples_per_second_ = 0.0f;  // 0 with one sample or a table of times
  std::vector<float> sample_times_;  // empty for uniform samples
  std::vector<TrackId> tracks_;
  std::vector<std::uint32_t> out_offset_;   // per track: byte offset of its property in a Transform array
  std::vector<glm::vec4> constant_values_;  // per constant track: xyz(w)
  std::vector<float> clip_ranges_;          // per animated track: min x, y, z, w, extent x, y, z, w
  std::vector<std::uint64_t> segment_data_bit_;  // per segment: first bit of its samples in blob_
  std::vector<std::uint32_t> sample_bits_;       // per segment: bits of one sample (all tracks)
  std::vector<std::uint32_t> segment_heads_offset_;  // per segment: byte offset of its track heads in blob_
  std::vector<std::uint64_t> segment_masks_;  // per segment: bit i, sample s0 + i stored; empty when all are
  std::uint32_t stored_sample_count_ = 0;
  Clip weights_;
};

// The sampling state of one compressed clip in caller-owned storage: the two samples around the
// last time sampled, decoded. Forward playback decodes one sample per stored interval crossed;
// random access decodes two. Trivially copyable; embed it in your per-character block.
struct CompressedCursors {
  const CompressedClip* clip = nullptr;
  std::span<glm::vec4> decoded;       // storage_size(*clip) elements
  std::uint32_t low_sample = ~0u;     // decoded holds the stored samples low_sample and high_sample,
  std::uint32_t high_sample = ~0u;    // the next stored one (low_sample + 1 when none is left out)
  std::uint32_t low_slot = 0;         // low_sample in decoded's first (0) or second (1) half
  std::uint32_t segment = ~0u;        // and after them the component codes of this segment

  // Elements of storage `bind` needs: two decoded samples of every animated track, and two
  // vec4s of one segment's component codes per track (offsets, scales).
  static std::size_t storage_size(const CompressedClip& clip) { return 4 * clip.animated_track_count(); }
  static CompressedCursors bind(const CompressedClip& clip, std::span<glm::vec4> storage);
};

// CompressedCursors owning their storage (one allocation at reset, none when sampling).
class CompressedSamplingCache {
 public:
  CompressedSamplingCache() = default;
  explicit CompressedSamplingCache(const CompressedClip& clip) { reset(clip); }
  CompressedSamplingCache(const CompressedSamplingCache& other) : storage_(other.storage_) { rebind(other); }
  CompressedSamplingCache& operator=(const CompressedSamplingCache& other) {
    storage_ = other.storage_;
    rebind(other);
    return *this;
  }
  CompressedSamplingCache(CompressedSamplingCache&&) noexcept = default;
  CompressedSamplingCache& operator=(CompressedSamplingCache&&) noexcept = default;

  void reset(const CompressedClip& clip);
  const CompressedClip* clip() const { return cursors_.clip; }
  CompressedCursors& cursors() { return cursors_; }

 private:
  void rebind(const CompressedSamplingCache& other) {
    cursors_ = other.cursors_;
    cursors_.decoded = storage_;
  }
  std::vector<glm::vec4> storage_;
  CompressedCursors cursors_;
};

// The local pose of `clip` at `time_s` (seconds since clip start, clamped to [0, duration]; NaN
// reads as 0) into `out_local`, unstored properties from `rest_local`; both spans have the
// skeleton's joint count. Between samples: lerp for translation and scale, slerp for
// rotations. No allocation; `cursors` must be bound to `clip`.
void sample_clip(const CompressedClip& clip, std::span<const Transform> rest_local, float time_s,
                 CompressedCursors& cursors, std::span<Transform> out_local);
void sample_clip(const CompressedClip& clip, std::span<const Transform> rest_local, float time_s,
                 CompressedSamplingCache& cache, std::span<Transform> out_local);

// A LocalPoseSampler (clip_error.hpp) sampling `clip` with its own cache. `clip` and
// `rest_local` must outlive it.
LocalPoseSampler compressed_pose_sampler(const CompressedClip& clip, std::span<const Transform> rest_local);

// The whole clip decompressed into a Clip of LINEAR tracks, one key per sample (for tools that
// take a Clip: inspect, pose, render). Sampling it equals sampling `clip` at the sample times and
// within float rounding between them (both slerp).
Result<Clip> decompress_clip(const CompressedClip& clip);

}  // namespace sinew
