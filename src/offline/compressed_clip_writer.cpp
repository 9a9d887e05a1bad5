// The CompressedClip blob written (for the compressor), and the raw sizes its ratios are against
// (the runtime's compressed_clip_layout.hpp has the layout; compressed_clip_reading.cpp reads it
// back, and decodes the rotation codes both sides share).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "compressed_clip_compressor.hpp"

namespace sinew {
namespace {

using namespace compressed;

class Writer {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(std::byte{v}); }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFF));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
  }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void pad4() {
    while (bytes_.size() % 4 != 0) u8(0);
  }
  void put_u32(std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_[at + static_cast<std::size_t>(i)] = std::byte{static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF)};
  }
  std::size_t size() const { return bytes_.size(); }
  std::vector<std::byte>& bytes() { return bytes_; }

 private:
  std::vector<std::byte> bytes_;
};

std::uint8_t target_code(TrackTarget t) {
  switch (t) {
    case TrackTarget::kTranslation: return 0;
    case TrackTarget::kRotation: return 1;
    case TrackTarget::kScale: return 2;
  }
  return 0;
}

std::size_t values_per_key(Interpolation i) { return i == Interpolation::kCubicSpline ? 3 : 1; }

// The keys of a morph-weights track the blob keeps, losslessly: a LINEAR or STEP key whose
// weights equal, bit for bit, those of both neighbours lies inside a run that interpolates to the
// same values without it; a track whose keys are all equal keeps its first. CUBICSPLINE keeps
// every key.
void kept_weight_keys(const Clip& clip, const WeightsTrack& t, std::vector<std::uint32_t>& keys) {
  keys.clear();
  const std::size_t n = t.weight_count;
  const auto key = [&](std::uint32_t k) { return clip.weight_values().subspan(t.values_offset + std::size_t{k} * n, n); };
  const auto same = [&](std::uint32_t a, std::uint32_t b) {
    const auto x = key(a), y = key(b);
    return std::memcmp(x.data(), y.data(), n * sizeof(float)) == 0;
  };
  if (t.interpolation == Interpolation::kCubicSpline || t.key_count < 3) {
    for (std::uint32_t k = 0; k < t.key_count; ++k) keys.push_back(k);
  } else {
    for (std::uint32_t k = 0; k < t.key_count; ++k) {
      const bool interior = k > 0 && k + 1 < t.key_count && same(k - 1, k) && same(k, k + 1);
      if (!interior) keys.push_back(k);
    }
  }
  if (keys.size() == 2 && t.interpolation != Interpolation::kCubicSpline && same(keys[0], keys[1])) keys.pop_back();
}

}  // namespace

namespace compressed {

std::uint64_t pack_rotation(const glm::vec4& q) {
  unsigned dropped = 0;
  for (unsigned c = 1; c < 4; ++c) {
    if (std::abs(q[static_cast<int>(c)]) > std::abs(q[static_cast<int>(dropped)])) dropped = c;
  }
  const glm::vec4 p = q[static_cast<int>(dropped)] < 0.0f ? -q : q;
  std::uint64_t bits = dropped;
  for (unsigned c = 0; c < 3; ++c) {
    const double x = (static_cast<double>(p[kKeptComponents[dropped][c]]) + 1.0) * 524288.0;
    bits |= static_cast<std::uint64_t>(std::clamp(std::round(x), 0.0, 1048575.0)) << (2 + 20 * c);
  }
  return bits;
}

std::vector<std::byte> write_blob(const EncodedClip& c) {
  Writer w;
  const std::size_t animated = c.animated_tracks.size();
  const std::uint32_t segments = (c.sample_count + c.samples_per_segment - 1) / c.samples_per_segment;
  w.u8('S'), w.u8('N'), w.u8('C'), w.u8('C');
  w.u32(kVersion);
  w.u32(0);  // total bytes, patched below
  w.u32(c.joint_count);
  w.f32(c.duration_s);
  w.u32(c.sample_count);
  w.u32(c.samples_per_segment | (c.stored.empty() ? 0u : kStoredMasksFlag));
  w.u32(segments);
  w.u32(static_cast<std::uint32_t>(c.constant_tracks.size()));
  w.u32(c.rotation_count);
  w.u32(static_cast<std::uint32_t>(animated - c.rotation_count));
  w.u32(0);  // weights bytes, patched below
  w.f32(c.tolerance);
  w.f32(c.virtual_vertex_distance);
  w.u32(static_cast<std::uint32_t>(c.name.size()));
  w.f32(c.samples_per_second);
  for (char ch : c.name) w.u8(static_cast<std::uint8_t>(ch));
  w.pad4();
  for (float t : c.sample_times) w.f32(t);
  const auto track = [&](const CompressedClip::TrackId& id, bool packed) {
    const std::uint32_t target = packed ? kTargetPackedRotation : target_code(id.target);
    w.u16(static_cast<std::uint16_t>(static_cast<std::uint32_t>(id.joint) | (target << kTrackJointBits)));
  };
  for (std::size_t i = 0; i < c.constant_tracks.size(); ++i) track(c.constant_tracks[i], c.packed_constants[i] != 0);
  for (const auto& id : c.animated_tracks) track(id, false);
  w.pad4();
  for (std::size_t i = 0; i < c.constant_tracks.size(); ++i) {
    const glm::vec4& v = c.constant_values[i];
    if (c.packed_constants[i] != 0) {
      const std::uint64_t bits = pack_rotation(v);
      w.u32(static_cast<std::uint32_t>(bits)), w.u32(static_cast<std::uint32_t>(bits >> 32));
      continue;
    }
    w.f32(v.x), w.f32(v.y), w.f32(v.z);
    if (c.constant_tracks[i].target == TrackTarget::kRotation) w.f32(v.w);
  }
  for (std::uint16_t code : c.rotation_range_codes) w.u16(code);
  for (std::size_t t = c.rotation_count; t < animated; ++t) {
    for (std::size_t f : {0, 1, 2, 4, 5, 6}) w.f32(c.clip_ranges[t * 8 + f]);
  }
  if (!c.stored.empty()) {
    // Stored-sample masks: per segment ceil(P / 8) bytes, bit i (byte i / 8, bit i % 8) sample s0 + i.
    const std::size_t mask_bytes = (c.samples_per_segment + 7) / 8;
    for (std::uint32_t seg = 0; seg < segments; ++seg) {
      for (std::size_t byte = 0; byte < mask_bytes; ++byte) {
        unsigned v = 0;
        for (unsigned b = 0; b < 8; ++b) {
          const std::size_t s = std::size_t{seg} * c.samples_per_segment + byte * 8 + b;
          if (byte * 8 + b < c.samples_per_segment && s < c.sample_count && c.stored[s] != 0) v |= 1u << b;
        }
        w.u8(static_cast<std::uint8_t>(v));
      }
    }
    w.pad4();
  }
  // Segment heads: a bit stream per segment (SegmentHead in the layout header), each from a byte.
  std::vector<std::uint8_t> head_bits;
  std::uint64_t head_bit = 0;
  const auto put_head = [&](std::uint32_t value, std::uint32_t n) {
    for (std::uint32_t b = 0; b < n; ++b, ++head_bit) {
      if (head_bit / 8 >= head_bits.size()) head_bits.push_back(0);
      if ((value >> b) & 1u) head_bits[head_bit / 8] = static_cast<std::uint8_t>(head_bits[head_bit / 8] | (1u << (head_bit % 8)));
    }
  };
  for (std::uint32_t seg = 0; seg < segments; ++seg) {
    for (std::size_t t = 0; t < animated; ++t) {
      const std::uint8_t* h = &c.segment_heads[(std::size_t{seg} * animated + t) * kHeadFields];
      const unsigned rate = h[0];
      const bool clip_range = h[1] == 0 && h[2] == 0 && h[3] == 0 && (rate == 0 || (h[4] == 255 && h[5] == 255 && h[6] == 255));
      put_head(rate, 5);
      if (t < c.rotation_count) put_head(h[7], 2);
      put_head(clip_range ? 1u : 0u, 1);
      if (rate > 0) {
        for (unsigned k = 0; k < 3; ++k) put_head(rate - h[8 + k], drop_bits(rate));
      }
      if (clip_range) continue;
      for (unsigned k = 0; k < 3; ++k) put_head(h[1 + k], 8);
      if (rate > 0) {
        const unsigned widest = std::max({h[4], h[5], h[6]});
        const auto width = std::max(1u, static_cast<unsigned>(std::bit_width(widest)));
        put_head(width - 1, 3);
        for (unsigned k = 0; k < 3; ++k) put_head(h[4 + k], width);
      }
    }
    head_bit = head_bits.size() * 8;  // the next segment from a byte
  }
  for (std::uint8_t b : head_bits) w.u8(b);
  w.pad4();
  // Sample bits, LSB first.
  std::vector<std::uint8_t> bits;
  std::uint64_t bit = 0;
  auto put = [&](std::uint32_t value, std::uint32_t rate) {
    for (std::uint32_t b = 0; b < rate; ++b, ++bit) {
      if (bit / 8 >= bits.size()) bits.push_back(0);
      if ((value >> b) & 1u) bits[bit / 8] = static_cast<std::uint8_t>(bits[bit / 8] | (1u << (bit % 8)));
    }
  };
  for (std::uint32_t s = 0; s < c.sample_count; ++s) {
    if (!c.stored.empty() && c.stored[s] == 0) continue;
    const std::size_t seg = s / c.samples_per_segment;
    for (std::size_t t = 0; t < animated; ++t) {
      const std::uint8_t* h = &c.segment_heads[(seg * animated + t) * kHeadFields];
      for (std::size_t comp = 0; comp < 3; ++comp) put(c.codes[(s * animated + t) * 3 + comp], h[8 + comp]);
    }
  }
  for (std::uint8_t b : bits) w.u8(b);
  w.pad4();
  const std::size_t weights_begin = w.size();
  if (c.weights != nullptr) {
    const Clip& clip = *c.weights;
    std::vector<std::uint32_t> keys;
    for (const WeightsTrack& t : clip.weights_tracks()) {
      kept_weight_keys(clip, t, keys);
      w.u32(t.mesh);
      w.u32(t.weight_count);
      w.u32(static_cast<std::uint32_t>(t.interpolation));
      w.u32(static_cast<std::uint32_t>(keys.size()));
      for (std::uint32_t k : keys) w.f32(clip.times()[t.times_offset + k]);
      const std::size_t per_key = std::size_t{t.weight_count} * values_per_key(t.interpolation);
      for (std::uint32_t k : keys) {
        for (std::size_t v = 0; v < per_key; ++v) w.f32(clip.weight_values()[t.values_offset + k * per_key + v]);
      }
    }
  }
  w.put_u32(kHeaderWeightsBytes, static_cast<std::uint32_t>(w.size() - weights_begin));
  for (std::size_t i = 0; i < kPaddingBytes; ++i) w.u8(0);
  w.put_u32(kHeaderTotalBytes, static_cast<std::uint32_t>(w.size()));
  return std::move(w.bytes());
}

}  // namespace compressed

std::size_t raw_pose_bytes(const Skeleton& skeleton, std::size_t samples) {
  return skeleton.joint_count() * samples * 10 * sizeof(float);
}

std::size_t raw_key_bytes(const Clip& clip) {
  std::size_t bytes = 0;
  for (const JointTrack& t : clip.joint_tracks()) {
    const std::size_t floats = t.target == TrackTarget::kRotation ? 4 : 3;
    bytes += std::size_t{t.key_count} * (4 + 4 * floats * values_per_key(t.interpolation));
  }
  for (const WeightsTrack& t : clip.weights_tracks()) {
    bytes += std::size_t{t.key_count} * (4 + 4 * std::size_t{t.weight_count} * values_per_key(t.interpolation));
  }
  return bytes;
}

}  // namespace sinew
