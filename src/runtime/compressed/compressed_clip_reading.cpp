// The CompressedClip blob read back: from_bytes checks every size, offset, count, joint index,
// bit rate, range and sample time before the sampler may trust it (compressed_clip_layout.hpp
// has the layout; compressed_clip_format.cpp writes it), and the cursors' storage.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "compressed_clip_layout.hpp"

namespace sinew {
namespace {

using namespace compressed;

std::uint32_t out_offset(const CompressedClip::TrackId& id) {
  const std::size_t base = static_cast<std::size_t>(id.joint) * sizeof(Transform);
  switch (id.target) {
    case TrackTarget::kTranslation: return static_cast<std::uint32_t>(base + offsetof(Transform, translation));
    case TrackTarget::kRotation: return static_cast<std::uint32_t>(base + offsetof(Transform, rotation));
    case TrackTarget::kScale: return static_cast<std::uint32_t>(base + offsetof(Transform, scale));
  }
  return 0;
}

Error fail(const std::string& what) { return Error{"compressed clip: " + what}; }

std::size_t values_per_key(Interpolation i) { return i == Interpolation::kCubicSpline ? 3 : 1; }

}  // namespace

std::uint32_t CompressedClip::bit_rate(std::size_t segment, std::size_t track) const {
  const std::byte* head = blob_.data() + segment_heads_offset_[segment];
  std::uint64_t bit = 0;
  bool ok;
  for (std::size_t t = 0; t < track; ++t) read_head(head, bit, t < rotation_count_, ok);
  return read_head(head, bit, track < rotation_count_, ok).rate;
}

std::uint32_t CompressedClip::bit_rate(std::size_t segment, std::size_t track, std::size_t component) const {
  const std::byte* head = blob_.data() + segment_heads_offset_[segment];
  std::uint64_t bit = 0;
  bool ok;
  for (std::size_t t = 0; t < track; ++t) read_head(head, bit, t < rotation_count_, ok);
  return read_head(head, bit, track < rotation_count_, ok).component_rate[component];
}

CompressedClip::SectionBytes CompressedClip::section_bytes() const {
  SectionBytes b{};
  const std::byte* p = blob_.data();
  b.header = kHeaderBytes;
  b.name = align4(load_u32(p + kHeaderNameBytes));
  b.sample_times = sample_times_.size() * 4;
  const std::size_t tracks = constant_count_ + rotation_count_ + vec3_count_;
  b.tracks = align4(tracks * kTrackBytes);
  const std::size_t heads_at = segment_heads_offset_.front();
  b.clip_ranges = rotation_count_ * kRotationRangeBytes + vec3_count_ * kVec3RangeBytes;
  b.stored_masks = segment_masks_.empty() ? 0 : align4(std::size_t{segment_count_} * ((samples_per_segment_ + 7) / 8));
  b.constants = heads_at - b.stored_masks - b.clip_ranges - b.tracks - b.sample_times - b.name - b.header;
  const std::size_t bits_at = static_cast<std::size_t>(segment_data_bit_.front() / 8);
  b.segment_heads = bits_at - heads_at;
  b.weights = load_u32(p + kHeaderWeightsBytes) + kPaddingBytes;
  b.sample_bits = blob_.size() - bits_at - b.weights;
  return b;
}

Result<CompressedClip> CompressedClip::from_bytes(std::span<const std::byte> blob, std::size_t joint_count) {
  const std::size_t size = blob.size();
  if (size < kHeaderBytes + kPaddingBytes) {
    return fail("blob of " + std::to_string(size) + " bytes is shorter than the " +
                std::to_string(kHeaderBytes + kPaddingBytes) + "-byte header and padding");
  }
  const std::byte* p = blob.data();
  if (std::memcmp(p, kMagic, 4) != 0) return fail("bad magic (expected 'SNCC')");
  const auto u32 = [&](std::size_t at) { return load_u32(p + at); };
  if (u32(kHeaderVersion) != kVersion) {
    return fail("version " + std::to_string(u32(kHeaderVersion)) + " is not supported (expected " +
                std::to_string(kVersion) + ")");
  }
  if (u32(kHeaderTotalBytes) != size) {
    return fail("header total_bytes " + std::to_string(u32(kHeaderTotalBytes)) + " but the blob has " +
                std::to_string(size) + " bytes");
  }
  CompressedClip c;
  c.joint_count_ = u32(kHeaderJointCount);
  if (c.joint_count_ != joint_count) {
    return fail("made for a " + std::to_string(c.joint_count_) + "-joint skeleton, not this " +
                std::to_string(joint_count) + "-joint one");
  }
  c.duration_s_ = load_f32(p + kHeaderDuration);
  if (!std::isfinite(c.duration_s_) || c.duration_s_ < 0.0f) return fail("duration is not a finite number >= 0");
  c.sample_count_ = u32(kHeaderSampleCount);
  const std::uint32_t per_segment_field = u32(kHeaderSamplesPerSegment);
  c.samples_per_segment_ = per_segment_field & kSamplesPerSegmentMask;
  const bool has_masks = (per_segment_field & kStoredMasksFlag) != 0;
  if ((per_segment_field & ~(kStoredMasksFlag | kSamplesPerSegmentMask)) != 0) {
    return fail("samples_per_segment field has non-zero bits 17-30");
  }
  if (has_masks && c.samples_per_segment_ > kMaxMaskedSamplesPerSegment) {
    return fail("stored-sample masks with " + std::to_string(c.samples_per_segment_) + " samples per segment (at most " +
                std::to_string(kMaxMaskedSamplesPerSegment) + ")");
  }
  c.segment_count_ = u32(kHeaderSegmentCount);
  if (c.sample_count_ == 0) return fail("sample_count is 0");
  if (c.sample_count_ > 1 && !(c.duration_s_ > 0.0f)) return fail("several samples over a zero duration");
  if (c.samples_per_segment_ == 0 || c.samples_per_segment_ > 65536) {
    return fail("samples_per_segment " + std::to_string(c.samples_per_segment_) + " is not in 1..65536");
  }
  const std::uint64_t expect_segments = (std::uint64_t{c.sample_count_} + c.samples_per_segment_ - 1) / c.samples_per_segment_;
  if (c.segment_count_ != expect_segments) {
    return fail("segment_count " + std::to_string(c.segment_count_) + " but " + std::to_string(c.sample_count_) +
                " samples of " + std::to_string(c.samples_per_segment_) + " per segment make " +
                std::to_string(expect_segments));
  }
  c.constant_count_ = u32(kHeaderConstantCount);
  c.rotation_count_ = u32(kHeaderRotationCount);
  c.vec3_count_ = u32(kHeaderVec3Count);
  const std::uint64_t max_tracks = 3 * std::uint64_t{joint_count};
  if (std::uint64_t{c.constant_count_} + c.rotation_count_ + c.vec3_count_ > max_tracks) {
    return fail("more tracks (" + std::to_string(std::uint64_t{c.constant_count_} + c.rotation_count_ + c.vec3_count_) +
                ") than the skeleton's " + std::to_string(max_tracks) + " joint properties");
  }
  c.tolerance_ = load_f32(p + kHeaderTolerance);
  c.virtual_vertex_distance_ = load_f32(p + kHeaderDistance);
  if (!std::isfinite(c.tolerance_) || !std::isfinite(c.virtual_vertex_distance_)) {
    return fail("tolerance or virtual vertex distance is not finite");
  }
  c.samples_per_second_ = load_f32(p + kHeaderSampleRate);
  if (!std::isfinite(c.samples_per_second_) || c.samples_per_second_ < 0.0f || (c.sample_count_ == 1 && c.samples_per_second_ != 0.0f)) {
    return fail("sample rate " + std::to_string(c.samples_per_second_) + " is not a finite number >= 0 (0 with one sample)");
  }
  const bool has_times = c.sample_count_ > 1 && c.samples_per_second_ == 0.0f;
  // The samples span the duration: the last interval reaches it, the one before does not.
  if (c.sample_count_ > 1 && !has_times && (static_cast<double>(c.sample_count_ - 1) < static_cast<double>(c.duration_s_) * static_cast<double>(c.samples_per_second_) - 0.01 ||
                              static_cast<double>(c.sample_count_ - 2) > static_cast<double>(c.duration_s_) * static_cast<double>(c.samples_per_second_) + 0.01)) {
    return fail(std::to_string(c.sample_count_) + " samples at " + std::to_string(c.samples_per_second_) +
                " per second do not span the duration " + std::to_string(c.duration_s_) + " s");
  }
  const std::uint64_t name_bytes = u32(kHeaderNameBytes);
  const std::uint64_t weights_bytes = u32(kHeaderWeightsBytes);
  const std::uint64_t tracks = std::uint64_t{c.constant_count_} + c.rotation_count_ + c.vec3_count_;
  const std::uint64_t animated = std::uint64_t{c.rotation_count_} + c.vec3_count_;

  // Section offsets in 64 bits (no overflow from any 32-bit field); each is checked against the
  // blob's size before it is read.
  const std::uint64_t name_at = kHeaderBytes;
  const std::uint64_t times_at = name_at + align4(name_bytes);
  const std::uint64_t tracks_at = times_at + (has_times ? std::uint64_t{c.sample_count_} * 4 : 0);
  const std::uint64_t constants_at = tracks_at + align4(tracks * kTrackBytes);
  if (constants_at > size) {
    return fail("track table needs " + std::to_string(constants_at) + " bytes but the blob has " + std::to_string(size));
  }
  c.name_.assign(reinterpret_cast<const char*>(p + name_at), name_bytes);
  if (has_times) {
    c.sample_times_.resize(c.sample_count_);
    for (std::uint32_t i = 0; i < c.sample_count_; ++i) {
      const float t = load_f32(p + times_at + 4 * std::uint64_t{i});
      if (!std::isfinite(t) || (i == 0 ? t != 0.0f : !(t > c.sample_times_[i - 1]))) {
        return fail("sample time " + std::to_string(i) + " is not " + (i == 0 ? "0" : "after the one before"));
      }
      c.sample_times_[i] = t;
    }
    if (c.sample_times_.back() < c.duration_s_ || c.sample_times_[c.sample_count_ - 2] >= c.duration_s_) {
      return fail("sample times do not end at the duration " + std::to_string(c.duration_s_) + " s");
    }
  }

  // Tracks: joints in range, targets known, rotations and vec3s in their groups, no property twice.
  std::vector<std::uint8_t> seen(joint_count * 3, 0);
  c.tracks_.resize(tracks);
  c.out_offset_.resize(tracks);
  std::uint64_t constant_bytes = 0;
  std::vector<bool> packed_constant(c.constant_count_, false);
  for (std::uint64_t i = 0; i < tracks; ++i) {
    const unsigned code = static_cast<std::uint16_t>(load_i16(p + tracks_at + i * kTrackBytes));
    const unsigned joint = code & (kMaxTrackJoints - 1u);
    const unsigned target = code >> kTrackJointBits;
    const std::string which = "track " + std::to_string(i);
    if (joint >= joint_count) {
      return fail(which + " targets joint " + std::to_string(joint) + " of a " + std::to_string(joint_count) + "-joint skeleton");
    }
    const bool packed = target == kTargetPackedRotation;
    if (packed && i >= c.constant_count_) return fail(which + " is a packed rotation but not a constant");
    const TrackTarget tt = target == 0 ? TrackTarget::kTranslation : target == 2 ? TrackTarget::kScale : TrackTarget::kRotation;
    const bool is_rotation_group = i >= c.constant_count_ && i < c.constant_count_ + c.rotation_count_;
    const bool is_vec3_group = i >= c.constant_count_ + c.rotation_count_;
    if ((is_rotation_group && tt != TrackTarget::kRotation) || (is_vec3_group && tt == TrackTarget::kRotation)) {
      return fail(which + " is in the wrong group for its target");
    }
    std::uint8_t& s = seen[std::size_t{joint} * 3 + (packed ? 1 : target)];
    if (s != 0) return fail(which + ": joint " + std::to_string(joint) + " has this property twice");
    s = 1;
    c.tracks_[i] = {static_cast<JointIndex>(joint), tt};
    c.out_offset_[i] = out_offset(c.tracks_[i]);
    if (i < c.constant_count_) {
      constant_bytes += packed ? kConstantPackedBytes : tt == TrackTarget::kRotation ? kConstantRotationBytes : kConstantVec3Bytes;
      packed_constant[i] = packed;
    }
  }
  if (tracks % 2 != 0 && load_i16(p + tracks_at + tracks * kTrackBytes) != 0) return fail("track table padding is not zero");
  const std::uint64_t ranges_at = constants_at + constant_bytes;
  std::uint64_t heads_at = ranges_at + std::uint64_t{c.rotation_count_} * kRotationRangeBytes +
                                 std::uint64_t{c.vec3_count_} * kVec3RangeBytes;
  const std::uint64_t mask_bytes = (std::uint64_t{c.samples_per_segment_} + 7) / 8;
  const std::uint64_t masks_at = heads_at;
  if (has_masks) heads_at += align4(std::uint64_t{c.segment_count_} * mask_bytes);
  if (heads_at > size) {
    return fail(std::string(has_masks ? "constants, clip ranges and stored-sample masks" : "constants and clip ranges") +
                " need " + std::to_string(heads_at) + " bytes but the blob has " + std::to_string(size));
  }
  // Stored-sample masks: each segment's first sample and the clip's last stored, no bit past the
  // segment's samples, zero padding.
  c.stored_sample_count_ = c.sample_count_;
  if (has_masks) {
    c.segment_masks_.resize(c.segment_count_);
    c.stored_sample_count_ = 0;
    for (std::uint32_t s = 0; s < c.segment_count_; ++s) {
      std::uint64_t m = 0;
      for (std::uint64_t b = 0; b < mask_bytes; ++b) m |= std::uint64_t{std::to_integer<std::uint8_t>(p[masks_at + s * mask_bytes + b])} << (8 * b);
      const std::uint64_t samples = std::min<std::uint64_t>(c.samples_per_segment_, c.sample_count_ - std::uint64_t{s} * c.samples_per_segment_);
      const std::string which = "segment " + std::to_string(s) + " stored-sample mask";
      if ((m & 1u) == 0) return fail(which + " leaves out the segment's first sample");
      if (samples < 64 && (m >> samples) != 0) return fail(which + " has bits past the segment's " + std::to_string(samples) + " samples");
      if (s + 1 == c.segment_count_ && ((m >> (samples - 1)) & 1u) == 0) return fail(which + " leaves out the clip's last sample");
      c.segment_masks_[s] = m;
      c.stored_sample_count_ += static_cast<std::uint32_t>(std::popcount(m));
    }
    for (std::uint64_t i = masks_at + std::uint64_t{c.segment_count_} * mask_bytes; i < heads_at; ++i) {
      if (p[i] != std::byte{0}) return fail("stored-sample masks padding is not zero");
    }
  }
  c.constant_values_.resize(c.constant_count_);
  std::uint64_t at_constant = constants_at;
  for (std::size_t i = 0; i < c.constant_count_; ++i) {
    const std::byte* v = p + at_constant;
    const bool rotation = c.tracks_[i].target == TrackTarget::kRotation;
    if (packed_constant[i]) {
      const std::uint64_t bits = load_u64(v);
      if ((bits >> 62) != 0) return fail("constant track " + std::to_string(i) + " is a packed rotation with non-zero high bits");
      c.constant_values_[i] = unpack_rotation(bits);
      at_constant += kConstantPackedBytes;
      continue;
    }
    glm::vec4 value(load_f32(v), load_f32(v + 4), load_f32(v + 8), rotation ? load_f32(v + 12) : 0.0f);
    at_constant += rotation ? kConstantRotationBytes : kConstantVec3Bytes;
    if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z) || !std::isfinite(value.w)) {
      return fail("constant track " + std::to_string(i) + " has a non-finite value");
    }
    if (rotation) {
      const float len = std::sqrt(value.x * value.x + value.y * value.y + value.z * value.z + value.w * value.w);
      if (std::abs(len - 1.0f) > 1e-3f) return fail("constant track " + std::to_string(i) + " is not a unit quaternion");
    }
    c.constant_values_[i] = value;
  }
  // Clip ranges: rotations from u16 codes (any code is a range inside [-1, 1] and [0, 2]), vec3s
  // as float32.
  c.clip_ranges_.assign(animated * 8, 0.0f);
  for (std::size_t t = 0; t < c.rotation_count_; ++t) {
    const std::byte* r = p + ranges_at + t * kRotationRangeBytes;
    for (std::size_t f = 0; f < 4; ++f) {
      c.clip_ranges_[t * 8 + f] = rotation_range_min(static_cast<std::uint16_t>(load_i16(r + 2 * f)));
      c.clip_ranges_[t * 8 + 4 + f] = rotation_range_extent(static_cast<std::uint16_t>(load_i16(r + 8 + 2 * f)));
    }
  }
  for (std::size_t t = c.rotation_count_; t < animated; ++t) {
    const std::byte* r = p + ranges_at + std::uint64_t{c.rotation_count_} * kRotationRangeBytes + (t - c.rotation_count_) * kVec3RangeBytes;
    for (std::size_t f = 0; f < 6; ++f) {
      const float v = load_f32(r + 4 * f);
      const bool extent = f >= 3;
      if (!std::isfinite(v) || (extent && v < 0.0f) || std::abs(v) > 1e30f) {
        return fail("clip range " + std::to_string(t) + " has a bad " + (extent ? "extent" : "minimum"));
      }
      c.clip_ranges_[t * 8 + (extent ? 4 + f - 3 : f)] = v;
    }
  }
  // Segments: heads (bit rates, dropped components, ranges), and where each segment's heads and
  // samples start.
  c.segment_heads_offset_.resize(c.segment_count_);
  c.segment_data_bit_.resize(c.segment_count_);
  c.sample_bits_.resize(c.segment_count_);
  std::uint64_t head_at = heads_at;
  for (std::uint32_t s = 0; s < c.segment_count_; ++s) {
    c.segment_heads_offset_[s] = static_cast<std::uint32_t>(head_at);
    std::uint64_t bits = 0, bit = 0;
    for (std::uint64_t t = 0; t < animated; ++t) {
      const std::string which = "segment " + std::to_string(s) + " track " + std::to_string(t);
      // A head is at most 67 bits: read from a zero-padded copy of the bytes before the end
      // padding, then checked to lie within them.
      const std::uint64_t at = head_at + bit / 8;
      const std::uint64_t avail = at < size - kPaddingBytes ? size - kPaddingBytes - at : 0;
      std::byte copy[24] = {};
      std::memcpy(copy, p + at, static_cast<std::size_t>(std::min<std::uint64_t>(avail, 16)));
      std::uint64_t local = bit % 8;
      bool ok;
      const SegmentHead h = read_head(copy, local, t < c.rotation_count_, ok);
      if ((local + 7) / 8 > avail) return fail(which + " head runs past the blob's " + std::to_string(size) + " bytes");
      bit += local - bit % 8;
      if (h.rate > kMaxCompressedBitRate) {
        return fail(which + " has bit rate " + std::to_string(h.rate) + " (at most " + std::to_string(kMaxCompressedBitRate) + ")");
      }
      if (!ok) return fail(which + " has a component rate below 0 or a range past 255");
      for (unsigned comp = 0; comp < 3; ++comp) bits += h.component_rate[comp];
    }
    const std::uint64_t end = head_at + (bit + 7) / 8;
    if (bit % 8 != 0 && (std::to_integer<unsigned>(p[end - 1]) >> (bit % 8)) != 0) {
      return fail("segment " + std::to_string(s) + " heads padding bits are not zero");
    }
    head_at = end;
    c.sample_bits_[s] = static_cast<std::uint32_t>(bits);
  }
  const std::uint64_t bits_at = align4(head_at);
  if (bits_at > size) return fail("segment heads need " + std::to_string(bits_at) + " bytes but the blob has " + std::to_string(size));
  for (std::uint64_t i = head_at; i < bits_at; ++i) {
    if (p[i] != std::byte{0}) return fail("segment heads padding is not zero");
  }
  std::uint64_t bit = 0;
  for (std::uint32_t s = 0; s < c.segment_count_; ++s) {
    const std::uint64_t samples = has_masks ? static_cast<std::uint64_t>(std::popcount(c.segment_masks_[s]))
                                            : std::min<std::uint64_t>(c.samples_per_segment_, c.sample_count_ - std::uint64_t{s} * c.samples_per_segment_);
    c.segment_data_bit_[s] = bits_at * 8 + bit;
    bit += samples * c.sample_bits_[s];
  }
  const std::uint64_t weights_at = bits_at + align4((bit + 7) / 8);
  if (weights_at + weights_bytes + kPaddingBytes != size) {
    return fail("sections end at byte " + std::to_string(weights_at + weights_bytes + kPaddingBytes) +
                " but the blob has " + std::to_string(size));
  }
  // Morph weights, uncompressed: bounded reads, then ClipBuilder checks times and values.
  ClipBuilder weights(c.name_);
  std::uint64_t at = weights_at;
  const std::uint64_t end = weights_at + weights_bytes;
  std::vector<float> times, values;
  for (int track = 0; at < end; ++track) {
    const std::string which = "weights track " + std::to_string(track);
    if (end - at < 16) return fail(which + " header runs past the weights section");
    const std::uint32_t mesh = u32(at), count = u32(at + 4), interp = u32(at + 8), keys = u32(at + 12);
    at += 16;
    if (interp > 2) return fail(which + " has interpolation " + std::to_string(interp));
    const auto interpolation = static_cast<Interpolation>(interp);
    const std::uint64_t floats = std::uint64_t{keys} + std::uint64_t{keys} * count * values_per_key(interpolation);
    if (floats > (end - at) / 4) return fail(which + " has more keys than the weights section holds");
    times.resize(keys);
    values.resize(floats - keys);
    for (std::uint32_t k = 0; k < keys; ++k) times[k] = load_f32(p + at + 4 * k);
    at += 4 * std::uint64_t{keys};
    for (std::size_t v = 0; v < values.size(); ++v) values[v] = load_f32(p + at + 4 * v);
    at += 4 * values.size();
    weights.add_weights(mesh, count, interpolation, times, values);
  }
  auto built = std::move(weights).build(joint_count);
  if (!built) return fail(built.error().message);
  if (built->duration_s() > c.duration_s_) return fail("weights keys run past the clip's duration");
  c.weights_ = std::move(built.value());
  for (std::size_t i = 0; i < kPaddingBytes; ++i) {
    if (blob[size - kPaddingBytes + i] != std::byte{0}) return fail("end padding is not zero");
  }
  c.blob_.assign(blob.begin(), blob.end());
  return c;
}

CompressedCursors CompressedCursors::bind(const CompressedClip& clip, std::span<glm::vec4> storage) {
  CompressedCursors c;
  c.clip = &clip;
  c.decoded = storage.first(storage_size(clip));
  c.low_sample = ~0u;
  c.high_sample = ~0u;
  c.low_slot = 0;
  c.segment = ~0u;
  return c;
}

void CompressedSamplingCache::reset(const CompressedClip& clip) {
  storage_.assign(CompressedCursors::storage_size(clip), glm::vec4(0.0f));
  cursors_ = CompressedCursors::bind(clip, storage_);
}

}  // namespace sinew

// The codes the encoder (src/offline) and this reader share, compiled once, here.
namespace sinew::compressed {

float rotation_range_min(std::uint16_t code) { return static_cast<float>(static_cast<int>(code) - 32768) * (1.0f / 32768.0f); }
float rotation_range_extent(std::uint16_t code) { return static_cast<float>(code) * (1.0f / 32768.0f); }

glm::vec4 unpack_rotation(std::uint64_t bits) {
  const auto dropped = static_cast<unsigned>(bits & 3u);
  float v[3], q[4];
  for (unsigned c = 0; c < 3; ++c) {
    v[c] = static_cast<float>((bits >> (2 + 20 * c)) & 0xFFFFFu) * (1.0f / 524288.0f) - 1.0f;
  }
  rebuild_rotation(v, dropped, q);
  return {q[0], q[1], q[2], q[3]};
}

}  // namespace sinew::compressed
