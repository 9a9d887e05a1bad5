// compress_clip: the encoder of the runtime's CompressedClip (sinew/runtime/compressed_clip.hpp),
// offline: it allocates and searches, and a game links only the reader and sampler. The format,
// its bit layout and the figures are in docs/clip-formats.md, "Compressed clips".
#pragma once

#include <cstddef>
#include <cstdint>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/clip_error.hpp"
#include "sinew/runtime/compressed_clip.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew {

// What the compressor aims at. Lengths are in the skeleton's unit (metres for glTF).
struct CompressionSettings {
  // Largest virtual-vertex error allowed: 0.01 cm (in metres; divide by the unit's length in
  // metres for a file in other units, as `sinew convert --unit` does).
  float tolerance = 1e-4f;
  // Distance of the virtual vertices from each joint: 3 cm, ACL's default shell distance, at
  // which its published ratios are measured (key reduction uses ozz's 10 cm).
  float virtual_vertex_distance = 0.03f;
  // Samples per segment: each segment has its own bit rates and value ranges.
  std::uint32_t samples_per_segment = 16;
};

// What compress_clip measured.
struct CompressionReport {
  std::size_t raw_bytes = 0;         // raw_key_bytes(clip)
  std::size_t raw_pose_bytes = 0;    // raw_pose_bytes(skeleton, source samples): ACL's raw size
  std::size_t source_samples = 0;    // samples of the clip at its own key rate (see raw_pose_bytes)
  std::size_t compressed_bytes = 0;  // bytes().size()
  float samples_per_second = 0.0f;
  ClipError error;                   // measure_clip_error at every 1/8 of each key interval
  std::size_t default_tracks = 0;    // tracks stripped as equal to the rest pose
  double ratio() const { return compressed_bytes == 0 ? 0.0 : static_cast<double>(raw_bytes) / static_cast<double>(compressed_bytes); }
  // Against ACL's raw size (10 float32 per joint and sample), the ratio ACL publishes.
  double pose_ratio() const {
    return compressed_bytes == 0 ? 0.0 : static_cast<double>(raw_pose_bytes) / static_cast<double>(compressed_bytes);
  }
};

// "Raw float keys": the bytes of every track of `clip` (joint and morph weights) stored as
// float32: per key one time (4 bytes) and its values (rotation 16, translation and scale 12,
// weights 4 per weight; three times that for CUBICSPLINE, whose keys carry two tangents).
std::size_t raw_key_bytes(const Clip& clip);

// ACL's "raw size" (its docs/cmu_performance.md: "10x float32 * num bones * num samples"): every
// joint of the skeleton with a rotation, translation and scale as float32 at every sample, 40
// bytes per joint and sample, whatever the clip animates. `samples` is the clip's sample count at
// its own key rate: duration x rate + 1 on a uniform grid, else its distinct key times.
std::size_t raw_pose_bytes(const Skeleton& skeleton, std::size_t samples);

// Compresses `clip` of `skeleton` (offline; allocates): uniform resampling at the clip's key rate
// (doubled up to 16x while resampling alone exceeds half the tolerance), rest-pose and constant
// tracks stripped, samples that interpolation between their neighbours reproduces left out, then
// per segment the lowest bit rates for which the virtual-vertex error
// (measure_clip_error) stays within the tolerance, checked on the finished blob at every key and
// every 1/8 of each key interval. Fails when the settings are unusable or the tolerance cannot be
// met.
Result<CompressedClip> compress_clip(const Skeleton& skeleton, const Clip& clip,
                                     const CompressionSettings& settings = {},
                                     CompressionReport* report = nullptr);

}  // namespace sinew
