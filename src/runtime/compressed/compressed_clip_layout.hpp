// The byte layout of a CompressedClip blob and the arithmetic its encoder and decoder share, so
// that the compressor measures exactly what the sampler will produce. Internal to the runtime's
// reader and sampler (src/runtime/compressed/) and the offline encoder (src/offline), which has
// this folder on its private include path.
//
// All integers and floats little-endian; every section starts at a multiple of 4 bytes.
//   header (64 bytes)                  see the kHeader* offsets below
//   name                               name_bytes of UTF-8, padded to 4
//   sample times  N x 4 when the sample rate is 0 and N > 1: float32 seconds, the first 0,
//                                      increasing, the last at or past the duration
//   tracks        (C + R + V) x 2      u16: joint (bits 0-13) | target << 14 (0 T, 1 R, 2 S, 3 a
//                                      constant rotation packed in 8 bytes), padded to 4
//   constants     per constant track   rotations x, y, z, w float32 (16 bytes); packed rotations
//                                      one u64 (pack_rotation below); translations and scales
//                                      x, y, z float32 (12 bytes)
//   clip ranges   R x 16 + V x 24      rotations: u16 min code x, y, z, w then u16 extent code x,
//                                      y, z, w (rotation_range_min / _extent below); vec3s: min x,
//                                      y, z then extent x, y, z, float32
//   stored masks  when the header's samples-per-segment field has kStoredMasksFlag: per segment
//                                      ceil(P / 8) bytes, bit i (byte i / 8, bit i % 8) set when
//                                      sample s0 + i is stored; padded to 4
//   segment heads per segment, a bit stream of one head per animated track (SegmentHead below),
//                                      starting on a byte; padded to 4 after the last
//   sample bits   ceil(bits / 8), padded to 4
//   weights       weights_bytes        per track: u32 mesh, u32 weight count, u32 interpolation,
//                                      u32 key count, key times float32, values float32
//   padding       8 zero bytes         the bit reader loads 8 bytes at a time
// C constant tracks, R animated rotations, V animated translations and scales, S segments.
// Sample i is at i / sample_rate seconds (header offset 60, float32; the last may lie past the
// duration), or, with a sample rate of 0, at the time the sample-times table gives (clips whose
// keys lie on no uniform grid: FBX curves, mixed rates). Segment s holds samples [s * P, min((s + 1) * P, N)) of P samples per segment; its stored
// samples (all, without masks) follow each other, each `sum of the segment's component rates` bits: per animated track in
// track order, three components, each of its own rate's bits, least significant bit first. Rotations store
// three of the four quaternion components a, b, c in x, y, z, w order, without the segment's
// dropped one, which is >= 0 (the sign of the quaternion chosen so) and is sqrt(1 - a^2 - b^2 -
// c^2). The compressor drops, per segment, the component farthest from 0 in it: rebuilding one
// near 0 from the others loses precision (a joint rotated near 180 degrees has w near 0). Each
// stored component's segment range is relative to that component's clip range.
// A component's value: clip_min + clip_extent * (range_min + range_extent * q / (2^rate - 1)) / 255
// with q the stored integer (0 when rate is 0).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "simd4.hpp"
#include "slerp_series.hpp"
#include "sinew/runtime/compressed_clip.hpp"

namespace sinew::compressed {

inline constexpr char kMagic[4] = {'S', 'N', 'C', 'C'};
inline constexpr std::uint32_t kVersion = 3;
inline constexpr std::size_t kHeaderBytes = 64;
// Header fields (byte offsets).
inline constexpr std::size_t kHeaderVersion = 4, kHeaderTotalBytes = 8, kHeaderJointCount = 12,
                             kHeaderDuration = 16, kHeaderSampleCount = 20, kHeaderSamplesPerSegment = 24,
                             kHeaderSegmentCount = 28, kHeaderConstantCount = 32, kHeaderRotationCount = 36,
                             kHeaderVec3Count = 40, kHeaderWeightsBytes = 44, kHeaderTolerance = 48,
                             kHeaderDistance = 52, kHeaderNameBytes = 56, kHeaderSampleRate = 60;
// The samples-per-segment field: P in bits 0-16, and in bit 31 "segments have stored-sample masks".
inline constexpr std::uint32_t kStoredMasksFlag = 0x80000000u, kSamplesPerSegmentMask = 0x1FFFFu;
inline constexpr std::size_t kTrackBytes = 2, kConstantRotationBytes = 16, kConstantVec3Bytes = 12,
                             kRotationRangeBytes = 16, kVec3RangeBytes = 24;
// The track table's u16: joint index in the low 14 bits, target above (0 T, 1 R, 2 S, and for
// constants 3: a rotation packed in 8 bytes).
inline constexpr std::uint32_t kTrackJointBits = 14, kMaxTrackJoints = 1u << kTrackJointBits;
inline constexpr unsigned kTargetPackedRotation = 3;
inline constexpr std::size_t kConstantPackedBytes = 8;
// A packed constant rotation, u64: bits 0-1 the dropped component (the largest in magnitude, made
// >= 0 by the quaternion's sign), bits 2-21, 22-41, 42-61 the other three in x, y, z, w order as
// 20-bit codes, value = code / 2^19 - 1 (exact in float32); bits 62-63 zero. The dropped one is
// rebuilt as rotation_w of the three. Out of line (the encoder's pack_rotation is in src/offline,
// unpack_rotation in compressed_clip_reading.cpp), so that the compressor and the reader agree.
glm::vec4 unpack_rotation(std::uint64_t bits);
// A rotation component's clip range from its u16 codes, exact in float32: min = (code - 32768) /
// 32768 in [-1, 1), extent = code / 32768 in [0, 2).
float rotation_range_min(std::uint16_t code);
float rotation_range_extent(std::uint16_t code);
inline constexpr std::size_t kPaddingBytes = 8;

inline constexpr std::size_t align4(std::size_t n) { return (n + 3) & ~std::size_t{3}; }

inline std::uint32_t load_u32(const std::byte* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}
inline float load_f32(const std::byte* p) { return std::bit_cast<float>(load_u32(p)); }
inline std::int16_t load_i16(const std::byte* p) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(std::to_integer<unsigned>(p[0]) |
                                                              (std::to_integer<unsigned>(p[1]) << 8)));
}
inline std::uint64_t load_u64(const std::byte* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap64(v);
  return v;
}

// `rate` bits (<= 24) at bit `bit` of `data` (which has 8 readable bytes past bit / 8).
inline std::uint32_t read_bits(const std::byte* data, std::uint64_t bit, std::uint32_t rate) {
  const std::uint64_t word = load_u64(data + (bit >> 3));
  return static_cast<std::uint32_t>(word >> (bit & 7)) & ((1u << rate) - 1u);
}

// A segment's track heads (version 3): one bit stream per segment, starting on a byte, track
// after track, least significant bit first, fields in this order:
//   5 bits  rate R, 0..24: the largest of the track's component rates
//   2 bits  rotations only: the dropped component (0 x, 1 y, 2 z, 3 w)
//   1 bit   kHeadClipRange: the segment range is the clip range (min 0, extent 255), no range fields
//   3 x D   when R > 0: how many bits below R components a, b, c are stored (0..min(R, 7)), each
//           in D = drop_bits(R) bits: 1 for R = 1, 2 for R = 2 or 3, 3 above
//   3 x 8   without the flag: range min a, b, c
//   3       without the flag and R > 0: W - 1, the width W (1..8) of each extent
//   3 x W   without the flag and R > 0: range extent a, b, c, with min + extent <= 255
// A rate of 0 without the flag: min only (the value is the range min). After the last head of a
// segment, zero bits to the next byte; after the last segment's, zero bytes to a multiple of 4.
inline constexpr unsigned kMaxRateDrop = 7;
inline constexpr std::uint32_t drop_bits(std::uint32_t rate) {
  return static_cast<std::uint32_t>(std::bit_width(std::min<std::uint32_t>(rate, kMaxRateDrop)));
}
struct SegmentHead {
  std::uint32_t rate = 0;        // the largest component rate
  std::uint32_t dropped = 0;     // rotations: the component rebuilt from the others
  bool clip_range = false;
  std::uint32_t component_rate[3] = {0, 0, 0};
  std::uint32_t range_min[3] = {0, 0, 0}, range_extent[3] = {255, 255, 255};
};
// Reads one head at bit `bit` of `data` (8 readable bytes past every field) and advances `bit`;
// `ok` false when a drop exceeds the rate or an extent runs past 255 (from_bytes rejects those).
inline SegmentHead read_head(const std::byte* data, std::uint64_t& bit, bool rotation, bool& ok) {
  const auto take = [&](std::uint32_t n) {
    const std::uint32_t v = read_bits(data, bit, n);
    bit += n;
    return v;
  };
  SegmentHead h;
  ok = true;
  h.rate = take(5);
  h.dropped = rotation ? take(2) : 0;
  h.clip_range = take(1) != 0;
  for (unsigned c = 0; c < 3; ++c) {
    const std::uint32_t drop = h.rate > 0 ? take(drop_bits(h.rate)) : 0;
    ok = ok && drop <= h.rate;
    h.component_rate[c] = drop <= h.rate ? h.rate - drop : 0;
  }
  if (!h.clip_range) {
    for (unsigned c = 0; c < 3; ++c) h.range_min[c] = take(8), h.range_extent[c] = 0;
    if (h.rate > 0) {
      const std::uint32_t width = take(3) + 1;
      for (unsigned c = 0; c < 3; ++c) {
        h.range_extent[c] = take(width);
        ok = ok && h.range_min[c] + h.range_extent[c] <= 255;
      }
    }
  }
  return h;
}

// 1 / (2^rate - 1), 0 for rate 0.
inline float inverse_max_code(std::uint32_t rate) {
  return rate == 0 ? 0.0f : 1.0f / static_cast<float>((1u << rate) - 1u);
}

// The components a rotation track stores, by dropped component.
inline constexpr int kKeptComponents[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};

// Which of the four clip-range components the stored component `c` of a track is.
inline unsigned range_component(bool rotation, unsigned dropped, unsigned c) {
  return rotation ? static_cast<unsigned>(kKeptComponents[dropped][c]) : c;
}

// value = offset + scale * q for one component of one track in one segment.
struct ComponentCode {
  float offset;
  float scale;
};
inline ComponentCode component_code(float clip_min, float clip_extent, unsigned range_min,
                                    unsigned range_extent, std::uint32_t rate) {
  constexpr float kInv255 = 1.0f / 255.0f;
  return {clip_min + clip_extent * (static_cast<float>(range_min) * kInv255),
          clip_extent * (static_cast<float>(range_extent) * kInv255) * inverse_max_code(rate)};
}

// The w >= 0 of a unit quaternion from x, y, z.
inline float rotation_w(float x, float y, float z) {
  return std::sqrt(std::max(0.0f, 1.0f - (x * x + y * y + z * z)));
}


// The quaternion (x, y, z, w) from the three stored components `v` of a track dropping `dropped`.
inline void rebuild_rotation(const float v[3], unsigned dropped, float q[4]) {
  const int* kept = kKeptComponents[dropped];
  q[kept[0]] = v[0];
  q[kept[1]] = v[1];
  q[kept[2]] = v[2];
  q[dropped] = rotation_w(v[0], v[1], v[2]);
}

// Sample interval of `time_s` (already clamped to [0, duration]): samples k and k + 1 (k + 1
// clamped to the last), alpha in [0, 1] between them.
inline void locate_sample(float time_s, float samples_per_second, std::uint32_t sample_count,
                          std::uint32_t& k, float& alpha) {
  if (sample_count < 2) {
    k = 0;
    alpha = 0.0f;
    return;
  }
  // In double: a float u = t * rate keeps only 2^-13 of an interval past 2^11 samples (17 s at
  // 120 Hz), which mocap roots moving at 17 units per second turn into 3e-5 units of error.
  const double u = static_cast<double>(time_s) * static_cast<double>(samples_per_second);
  const std::uint32_t last_interval = sample_count - 2;
  const double fk = std::floor(u);
  k = fk >= static_cast<double>(last_interval) ? last_interval : static_cast<std::uint32_t>(fk);
  alpha = static_cast<float>(std::clamp(u - static_cast<double>(k), 0.0, 1.0));
}

// The same with a table of sample times (increasing, the first 0), starting the search at
// interval `hint` (forward playback: that one or the next).
inline void locate_sample(float time_s, const float* times, std::uint32_t sample_count, std::uint32_t hint,
                          std::uint32_t& k, float& alpha) {
  if (sample_count < 2) {
    k = 0;
    alpha = 0.0f;
    return;
  }
  const std::uint32_t last_interval = sample_count - 2;
  if (hint <= last_interval && times[hint] <= time_s && time_s < times[hint + 1]) {
    k = hint;
  } else if (hint + 1 <= last_interval && times[hint + 1] <= time_s && time_s < times[hint + 2]) {
    k = hint + 1;
  } else {
    const auto after = static_cast<std::uint32_t>(std::upper_bound(times, times + sample_count, time_s) - times);
    k = after == 0 ? 0 : std::min(after - 1, last_interval);
  }
  alpha = std::clamp((time_s - times[k]) / (times[k + 1] - times[k]), 0.0f, 1.0f);
}

// Stored samples (version 3): a segment may leave out samples that interpolation between the
// stored ones around them reproduces within the tolerance; a mask per segment (bit i: sample
// s0 + i stored, the segment's first always, and the clip's last) says which. The stored samples
// around interval k (k <= sample_count - 2): lo <= k < hi, lo in k's segment, hi the next stored
// one (in the next segment, its first, when none is left in k's).
inline void bracket_stored(std::uint32_t k, const std::uint64_t* masks, std::uint32_t per_segment, std::uint32_t& lo,
                           std::uint32_t& hi) {
  const std::uint32_t seg = k / per_segment, s0 = seg * per_segment, i = k - s0;
  const std::uint64_t m = masks[seg];
  lo = s0 + 63u - static_cast<std::uint32_t>(std::countl_zero(m & (~std::uint64_t{0} >> (63u - i))));
  const std::uint64_t above = i >= 63 ? 0 : m >> (i + 1);
  hi = above != 0 ? k + 1 + static_cast<std::uint32_t>(std::countr_zero(above)) : s0 + per_segment;
}
// Alpha across stored samples lo < hi at `u` = time x sample rate (uniform samples), or at
// `time_s` in a table of times; with hi = lo + 1 the same as locate_sample's.
inline float gap_alpha(double u, std::uint32_t lo, std::uint32_t hi) {
  return static_cast<float>(std::clamp((u - static_cast<double>(lo)) / static_cast<double>(hi - lo), 0.0, 1.0));
}
inline float gap_alpha(float time_s, const float* times, std::uint32_t lo, std::uint32_t hi) {
  return std::clamp((time_s - times[lo]) / (times[hi] - times[lo]), 0.0f, 1.0f);
}
// Bits of stored samples before sample i of a segment with mask m.
inline std::uint32_t stored_before(std::uint64_t m, std::uint32_t i) {
  return static_cast<std::uint32_t>(std::popcount(i >= 64 ? m : m & ((std::uint64_t{1} << i) - 1u)));
}
inline constexpr std::uint32_t kMaxMaskedSamplesPerSegment = 64;

// Between two samples, as the sampler evaluates them: slerp for rotations (the trig-free series of
// slerp_series.hpp, four tracks at a time; `pair(i, a, b)` gives track i's two samples, b on a's
// hemisphere, `store(i, q)` takes the result), lerp for vec3s. Slerp, like the clips compressed
// (glTF LINEAR rotations are slerped), so the error between samples is that of the samples
// themselves: normalised lerp would turn 44 degrees of the Fox's Walk by 0.1 degree less at a
// quarter of an interval and exact at its middle, where the error is measured.
template <typename Pair, typename Store>
inline void slerp_rotations(std::size_t count, float alpha, Pair pair, Store store) {
  for (std::size_t first = 0; first < count; first += 4) {
    const std::size_t lanes = std::min<std::size_t>(4, count - first);
    simd::f4 a[4], b[4], r[4];
    for (std::size_t k = 0; k < 4; ++k) pair(first + std::min(k, lanes - 1), a[k], b[k]);
    slerp_four(a, b, alpha, r);
    for (std::size_t k = 0; k < lanes; ++k) store(first + k, r[k]);
  }
}
inline simd::f4 lerp(simd::f4 a, simd::f4 b, float alpha) { return a + (b - a) * alpha; }

// b, or -b when it is on the other hemisphere from a.
inline simd::f4 align_to(simd::f4 b, simd::f4 a) { return simd::dot(a, b) < 0.0f ? -b : b; }


}  // namespace sinew::compressed

namespace sinew {

// The sampler's and decompressor's view of a CompressedClip's private tables.
struct CompressedClipAccess {
  static const std::byte* blob(const CompressedClip& c) { return c.blob_.data(); }
  static float samples_per_second(const CompressedClip& c) { return c.samples_per_second_; }
  static const float* sample_times(const CompressedClip& c) { return c.sample_times_.data(); }
  static const std::uint32_t* out_offsets(const CompressedClip& c) { return c.out_offset_.data(); }
  static const glm::vec4* constant_values(const CompressedClip& c) { return c.constant_values_.data(); }
  static const float* clip_ranges(const CompressedClip& c) { return c.clip_ranges_.data(); }
  static const std::uint64_t* segment_data_bits(const CompressedClip& c) { return c.segment_data_bit_.data(); }
  static const std::uint32_t* sample_bits(const CompressedClip& c) { return c.sample_bits_.data(); }
  static const std::uint32_t* segment_heads(const CompressedClip& c) { return c.segment_heads_offset_.data(); }
  // Per segment, the stored-sample mask; null when every sample is stored.
  static const std::uint64_t* segment_masks(const CompressedClip& c) {
    return c.segment_masks_.empty() ? nullptr : c.segment_masks_.data();
  }
};

}  // namespace sinew
