// The compressor behind compress_clip (internal to sinew::offline, allocates): one
// object per clip. compressed_clip_compressor.cpp resamples, strips and drives the search;
// compressed_clip_ranges.cpp range-reduces and quantises; compressed_clip_bit_rates.cpp models
// the sampler, leaves samples out and chooses each segment's bit rates against the
// virtual-vertex error (the descent in compressed_clip_descent.cpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "compressed_clip_layout.hpp"
#include "sinew/offline/clip_compressor.hpp"
#include "sinew/runtime/clip_error.hpp"

namespace sinew::compressed {

using TrackId = CompressedClip::TrackId;

// A packed constant rotation (compressed_clip_layout.hpp's format; unpack_rotation reads it).
std::uint64_t pack_rotation(const glm::vec4& q);

// Everything a blob holds, before it is written (the compressor's output).
struct EncodedClip {
  std::string name;
  float duration_s = 0.0f;
  std::uint32_t joint_count = 0, sample_count = 0, samples_per_segment = 1;
  float samples_per_second = 0.0f;
  std::vector<float> sample_times;  // when samples_per_second is 0 and sample_count > 1
  float tolerance = 0.0f, virtual_vertex_distance = 0.0f;
  std::vector<CompressedClip::TrackId> constant_tracks;
  std::vector<glm::vec4> constant_values;
  std::vector<std::uint8_t> packed_constants;  // per constant: 1 for a rotation packed in 8 bytes
  std::vector<CompressedClip::TrackId> animated_tracks;  // rotations first
  std::uint32_t rotation_count = 0;
  std::vector<float> clip_ranges;             // 8 per animated track (rotations: decoded from the codes)
  std::vector<std::uint16_t> rotation_range_codes;  // 8 per rotation track: min codes x, y, z, w, extent codes
  std::vector<std::uint8_t> segment_heads;    // per segment per animated track: the 8 bytes of its head
  std::vector<std::uint32_t> codes;           // [sample][animated track][component]
  std::vector<std::uint8_t> stored;           // per sample: 1 when stored; empty when all are
  const Clip* weights = nullptr;              // its WeightsTracks are stored as they are
};
// EncodedClip::segment_heads per segment and track: [0] the track's rate (the largest of its
// components'), [1..3] range min, [4..6] range extent, [7] dropped component, [8..10] the rates
// of components a, b, c (each at most kMaxRateDrop below [0]).
inline constexpr std::size_t kHeadFields = 11;

std::vector<std::byte> write_blob(const EncodedClip& clip);

// Tracks whose samples all lie within this fraction of the tolerance (by the per-track estimate
// below) of the rest pose are stripped, and of their first sample stored as constants.
constexpr double kStripFraction = 0.01;
// Resampling alone (every track at the highest bit rate) may use this fraction of the tolerance;
// beyond it the sample rate doubles.
constexpr double kResampleFraction = 0.5;
constexpr std::uint32_t kMaxRateMultiplier = 16;
// Densely keyed clips are tried at every 2nd .. kMaxCoarsening-th sample.
constexpr std::uint32_t kMaxCoarsening = 4;
constexpr std::uint32_t kMaxSamples = 1u << 22;
// Clips of at most this many segments whose last holds under a quarter of a segment are also
// tried with one segment fewer (longer ones: a head set is a small share of their bytes).
constexpr std::uint32_t kMaxEvenedSegments = 16;
// A sample is left out when interpolating across it, every track at the highest bit rate, keeps
// the error within this fraction of the tolerance (the bit rates spend the rest there). The 32
// asset clips of docs/clip-formats.md total 336,848, 335,400, 334,388 and 334,312 bytes at 0.3,
// 0.5, 0.7 and 0.85 (no clip larger at 0.85 than at 0.5).
constexpr double kStripSampleFraction = 0.85;

class Compressor {
 public:
  Compressor(const Skeleton& skeleton, const Clip& clip, const CompressionSettings& settings)
      : skeleton_(skeleton), clip_(clip), settings_(settings), rest_(skeleton.rest_local()) {}

  Result<CompressedClip> run(CompressionReport* report);

 private:
  void compute_radii();
  void choose_grid();
  void resample(std::uint32_t m, std::uint32_t coarsening);
  Result<CompressedClip> finish(ClipError& error);
  double estimate_error(const TrackId& id, const glm::vec4& exact, const glm::vec4& approx) const;
  void classify();
  void set_ranges();
  void set_segment_ranges();
  void quantize(std::uint32_t seg, std::size_t track);
  // Every component of `track` in `seg` at `rate`.
  void set_rate(std::uint32_t seg, std::size_t track, std::uint32_t rate) {
    std::uint8_t* head = &heads_[(std::size_t{seg} * animated_.size() + track) * kHeadFields];
    head[0] = head[8] = head[9] = head[10] = static_cast<std::uint8_t>(rate);
    quantize(seg, track);
  }
  // Component c of `track` in `seg` at `rate` (the track's rate the largest of its components').
  void set_component_rate(std::uint32_t seg, std::size_t track, unsigned c, std::uint32_t rate) {
    std::uint8_t* head = &heads_[(std::size_t{seg} * animated_.size() + track) * kHeadFields];
    head[8 + c] = static_cast<std::uint8_t>(rate);
    head[0] = std::max({head[8], head[9], head[10]});
    quantize(seg, track);
  }
  std::uint32_t rate(std::uint32_t seg, std::size_t track) const {
    return heads_[(std::size_t{seg} * animated_.size() + track) * kHeadFields];
  }
  std::uint32_t component_rate(std::uint32_t seg, std::size_t track, unsigned c) const {
    return heads_[(std::size_t{seg} * animated_.size() + track) * kHeadFields + 8 + c];
  }
  // Seconds of sample s (the last may lie past the duration; sampling clamps to it).
  float sample_time(std::uint32_t s) const {
    return !times_.empty() ? times_[s] : s == 0 ? 0.0f : static_cast<float>(s) / samples_per_second_;
  }
  void locate(float t, std::uint32_t& k, float& alpha) const {
    if (times_.empty()) {
      locate_sample(t, samples_per_second_, n_, k, alpha);
    } else {
      locate_sample(t, times_.data(), n_, 0, k, alpha);
    }
  }
  // The stored samples around `t` (already clamped to [0, duration]) and alpha between them, as
  // the sampler finds them (bracket_stored, gap_alpha).
  void bracket(float t, std::uint32_t& lo, std::uint32_t& hi, float& alpha) const {
    std::uint32_t k;
    locate(t, k, alpha);
    lo = k, hi = std::min(k + 1, n_ - 1);
    if (n_ < 2) return;
    while (stored_[lo] == 0) --lo;
    while (stored_[hi] == 0) ++hi;
    if (lo == k && hi == k + 1) return;
    alpha = times_.empty() ? gap_alpha(static_cast<double>(t) * static_cast<double>(samples_per_second_), lo, hi)
                           : gap_alpha(t, times_.data(), lo, hi);
  }
  void strip_samples();
  void sample_candidate(float t, std::span<Transform> out) const;
  ClipError measure(std::span<const float> times) const;
  void choose_rates(std::uint32_t seg);
  void descend(std::uint32_t seg, std::span<const float> times);  // compressed_clip_descent.cpp
  std::vector<float> window_times(std::uint32_t seg) const;
  EncodedClip encoded() const;

  const Skeleton& skeleton_;
  const Clip& clip_;
  CompressionSettings settings_;
  std::span<const Transform> rest_;
  std::vector<float> error_times_;
  std::vector<double> radius_;  // per joint: the virtual-vertex distance plus the farthest descendant (rest pose)

  std::uint32_t n_ = 1, per_segment_ = 16, segments_ = 1;
  float samples_per_second_ = 0.0f;
  std::vector<float> times_;  // non-uniform sample times (samples_per_second_ 0), or empty
  std::vector<float> keys_;   // the clip's distinct joint key times, 0 and the duration
  double step_ = 0.0;         // the uniform grid's step, or 0 for a table of times
  std::size_t source_samples_ = 1;  // samples at the key rate (before any doubling)
  std::vector<std::vector<Transform>> reference_;  // [sample][joint]
  std::vector<TrackId> constant_ids_, animated_;
  std::vector<glm::vec4> constant_values_;
  std::vector<std::uint8_t> constant_packed_;  // per constant: 1 when packed (a rotation in 8 bytes)
  std::size_t rotations_ = 0, defaults_ = 0;
  std::vector<glm::vec4> exact_;    // [sample][animated track]; rotations with their segment's dropped component >= 0
  std::vector<glm::vec4> decoded_;  // [sample][animated track], as the sampler decodes them
  std::vector<float> ranges_;       // [animated track][8]
  std::vector<std::uint16_t> rotation_range_codes_;  // [rotation track][8]: the u16 codes of ranges_
  std::vector<std::uint8_t> heads_; // [segment][animated track][kHeadFields]
  std::vector<std::uint32_t> codes_;  // [sample][animated track][3]
  std::vector<std::uint8_t> stored_;  // per sample: 1 when stored (strip_samples leaves some out)
};

}  // namespace sinew::compressed
