// CompressedClip::from_bytes: its own blob accepted, the sections where the layout says, every
// field corrupted and every truncation rejected with a named error, a packed constant decoded
// from the layout alone.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "sinew/offline/clip_compressor.hpp"
#include "sinew/runtime/compressed_clip.hpp"
#include "sinew/runtime/sampler.hpp"
#include "compressed_clip_test_support.hpp"

namespace sinew {
namespace {

using namespace compressed_clip_test;

// --- from_bytes -----------------------------------------------------------------------------

std::vector<std::byte> valid_blob(const Skeleton& s) {
  CompressionSettings settings;
  settings.samples_per_segment = 8;  // several segments
  auto c = compress_clip(s, chain_clip(), settings);
  EXPECT_TRUE(c) << c.error().message;
  return {c->bytes().begin(), c->bytes().end()};
}

void put_u32(std::vector<std::byte>& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = std::byte{static_cast<unsigned char>(v >> (8 * i))};
}
std::uint32_t get_u32(const std::vector<std::byte>& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::to_integer<std::uint32_t>(b[at + static_cast<std::size_t>(i)]) << (8 * i);
  return v;
}
void put_f32(std::vector<std::byte>& b, std::size_t at, float f) {
  std::uint32_t v;
  std::memcpy(&v, &f, 4);
  put_u32(b, at, v);
}

std::string error_of(const std::vector<std::byte>& blob, std::size_t joints = 3) {
  auto r = CompressedClip::from_bytes(blob, joints);
  return r ? std::string("accepted") : r.error().message;
}

// The fields of one segment head, read from the layout of docs/clip-formats.md (version 3) alone:
// a bit stream, least significant bit first; `at` the bit of each field.
struct Head {
  std::size_t begin_bit = 0, end_bit = 0;
  unsigned rate = 0, dropped = 0, clip_range = 0, drops[3] = {0, 0, 0}, min[3] = {0, 0, 0}, width = 0, extent[3] = {0, 0, 0};
  std::size_t rate_bit = 0, flag_bit = 0, drops_bit = 0, min_bit = 0, width_bit = 0, extent_bit = 0;
};
unsigned bits_at(const std::vector<std::byte>& b, std::size_t bit, unsigned n) {
  unsigned v = 0;
  for (unsigned i = 0; i < n; ++i) v |= ((std::to_integer<unsigned>(b[(bit + i) / 8]) >> ((bit + i) % 8)) & 1u) << i;
  return v;
}
void set_bits(std::vector<std::byte>& b, std::size_t bit, unsigned n, unsigned v) {
  for (unsigned i = 0; i < n; ++i) {
    const auto mask = std::byte{static_cast<unsigned char>(1u << ((bit + i) % 8))};
    b[(bit + i) / 8] = ((v >> i) & 1u) != 0 ? (b[(bit + i) / 8] | mask) : (b[(bit + i) / 8] & ~mask);
  }
}
Head read_head_of(const std::vector<std::byte>& b, std::size_t bit, bool rotation) {
  Head h;
  h.begin_bit = h.rate_bit = bit;
  const auto take = [&](unsigned n) {
    const unsigned v = bits_at(b, bit, n);
    bit += n;
    return v;
  };
  h.rate = take(5);
  if (rotation) h.dropped = take(2);
  h.flag_bit = bit;
  h.clip_range = take(1);
  h.drops_bit = bit;
  const unsigned drop_width = h.rate == 0 ? 0 : h.rate == 1 ? 1 : h.rate <= 3 ? 2 : 3;
  for (unsigned& d : h.drops) d = take(drop_width);
  if (h.clip_range == 0) {
    h.min_bit = bit;
    for (unsigned& m : h.min) m = take(8);
    if (h.rate > 0) {
      h.width_bit = bit;
      h.width = take(3) + 1;
      h.extent_bit = bit;
      for (unsigned& e : h.extent) e = take(h.width);
    }
  }
  h.end_bit = bit;
  return h;
}

// Offsets of the sections of a blob and every segment's track heads.
struct Sections {
  std::size_t tracks, constants, ranges, masks, heads, heads_end, bits;
  bool has_masks = false;
  std::vector<Head> head;  // segment 0's heads, one per animated track
  std::vector<std::size_t> segment_end_bit;  // per segment, the bit after its last head
};
Sections sections_of(const std::vector<std::byte>& b) {
  const std::size_t name = (get_u32(b, 56) + 3) / 4 * 4;
  const std::size_t n = get_u32(b, 20), per_segment = get_u32(b, 24) & 0x1FFFF, segments = get_u32(b, 28);
  const std::size_t constants = get_u32(b, 32), rotations = get_u32(b, 36), vec3s = get_u32(b, 40);
  const std::size_t animated = rotations + vec3s;
  const bool times = get_u32(b, 60) == 0 && n > 1;
  Sections s{};
  s.has_masks = (get_u32(b, 24) >> 31) != 0;
  s.tracks = 64 + name + (times ? 4 * n : 0);
  s.constants = s.tracks + ((constants + animated) * 2 + 3) / 4 * 4;
  s.ranges = s.constants;
  for (std::size_t i = 0; i < constants; ++i) {
    const unsigned target = std::to_integer<unsigned>(b[s.tracks + 2 * i + 1]) >> 6;
    s.ranges += target == 3 ? 8 : target == 1 ? 16 : 12;  // 3: a packed rotation
  }
  s.masks = s.ranges + rotations * 16 + vec3s * 24;
  s.heads = s.masks + (s.has_masks ? (segments * ((per_segment + 7) / 8) + 3) / 4 * 4 : 0);
  std::size_t at = s.heads;
  for (std::size_t seg = 0; seg < segments; ++seg) {
    std::size_t bit = at * 8;
    for (std::size_t t = 0; t < animated; ++t) {
      const Head h = read_head_of(b, bit, t < rotations);
      if (seg == 0) s.head.push_back(h);
      bit = h.end_bit;
    }
    at = (bit + 7) / 8;
    s.segment_end_bit.push_back(bit);
  }
  s.heads_end = at;
  s.bits = (at + 3) / 4 * 4;
  return s;
}

TEST(CompressedClipFromBytes, AcceptsItsOwnBlob) {
  const Skeleton s = chain();
  const auto blob = valid_blob(s);
  auto c = CompressedClip::from_bytes(blob, 3);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_GT(c->segment_count(), 1u);
  EXPECT_EQ(c->name(), "wave");
}

// The sections of valid_blob, byte for byte: 64-byte header, "wave", 4 tracks of 2 bytes (joint 2
// translation constant, rotations of joints 0 and 1, translation of joint 0), the constant's
// 12 bytes, 2 x 16 bytes of rotation ranges and 24 of the translation's, then the heads.
TEST(CompressedClipFromBytes, SectionsLieWhereTheLayoutSays) {
  const Skeleton s = chain();
  const auto b = valid_blob(s);
  const Sections at = sections_of(b);
  EXPECT_EQ(at.tracks, 68u);
  EXPECT_EQ(std::to_integer<unsigned>(b[68]) | (std::to_integer<unsigned>(b[69]) << 8), 2u);              // joint 2, T
  EXPECT_EQ(std::to_integer<unsigned>(b[70]) | (std::to_integer<unsigned>(b[71]) << 8), 0u | (1u << 14));  // joint 0, R
  EXPECT_EQ(std::to_integer<unsigned>(b[72]) | (std::to_integer<unsigned>(b[73]) << 8), 1u | (1u << 14));  // joint 1, R
  EXPECT_EQ(std::to_integer<unsigned>(b[74]) | (std::to_integer<unsigned>(b[75]) << 8), 0u);              // joint 0, T
  EXPECT_EQ(at.constants, 76u);
  float x, y, z;
  std::memcpy(&x, &b[76], 4), std::memcpy(&y, &b[80], 4), std::memcpy(&z, &b[84], 4);
  EXPECT_EQ(glm::vec3(x, y, z), glm::vec3(0.5f, 0.25f, 0));
  EXPECT_EQ(at.ranges, 88u);
  EXPECT_EQ(at.heads, 88u + 2 * 16 + 24);
  // The translation's clip range: x from 0 to 0.2 over 2 s (0.1 per second), as float32.
  float min_x, extent_x;
  std::memcpy(&min_x, &b[at.ranges + 32], 4), std::memcpy(&extent_x, &b[at.ranges + 32 + 12], 4);
  EXPECT_EQ(min_x, 0.0f);
  EXPECT_NEAR(extent_x, 0.2f, 1e-6f);
  // Every head read from its bits gives the clip's rates, and the sections end where the header says.
  auto c = CompressedClip::from_bytes(b, 3);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_FALSE(at.has_masks);
  for (std::size_t t = 0; t < at.head.size(); ++t) {
    const Head& h = at.head[t];
    EXPECT_EQ(h.rate, c->bit_rate(0, t));
    unsigned largest = 0;
    for (unsigned k = 0; k < 3; ++k) {
      EXPECT_EQ(h.rate - h.drops[k], c->bit_rate(0, t, k));
      largest = std::max(largest, c->bit_rate(0, t, k));
      if (h.clip_range == 0 && h.rate > 0) {
        EXPECT_LT(h.extent[k], 1u << h.width);
      }
    }
    EXPECT_EQ(largest, h.rate);
  }
  std::size_t bits = 0;
  for (std::uint32_t seg = 0; seg < c->segment_count(); ++seg) {
    std::size_t per_sample = 0;
    for (std::size_t t = 0; t < c->animated_track_count(); ++t) {
      for (std::size_t k = 0; k < 3; ++k) per_sample += c->bit_rate(seg, t, k);
    }
    bits += per_sample * std::min<std::size_t>(8, c->sample_count() - seg * 8u);
  }
  EXPECT_EQ(at.bits + ((bits + 7) / 8 + 3) / 4 * 4 + get_u32(b, 44) + 8, b.size());
}

// The chain's two rotations and the root's translation in one segment: 3 tracks, so the track
// table has 2 bytes of padding, and 3 heads of 2 bytes each (the segment's ranges are the clip's).
std::vector<std::byte> odd_track_blob(const Skeleton& s) {
  const Clip full = chain_clip();
  ClipBuilder b("odd");
  for (const JointTrack& t : full.joint_tracks()) {
    if (!(t.joint == 0 || (t.joint == 1 && t.target == TrackTarget::kRotation))) continue;
    const auto times = full.times().subspan(t.times_offset, t.key_count);
    if (t.target == TrackTarget::kRotation) {
      std::vector<glm::quat> q(t.key_count);
      std::memcpy(q.data(), full.quat_values().data() + t.values_offset, q.size() * sizeof(glm::quat));
      b.add_rotation(t.joint, Interpolation::kLinear, times, q);
    } else {
      std::vector<glm::vec3> v(t.key_count);
      std::memcpy(v.data(), full.vec3_values().data() + t.values_offset, v.size() * sizeof(glm::vec3));
      b.add_translation(t.joint, Interpolation::kLinear, times, v);
    }
  }
  CompressionSettings settings;
  settings.samples_per_segment = 64;
  auto c = compress_clip(s, std::move(b).build(3).value(), settings);
  EXPECT_TRUE(c) << c.error().message;
  return {c->bytes().begin(), c->bytes().end()};
}

TEST(CompressedClipFromBytes, RejectsEveryCorruptedField) {
  const Skeleton s = chain();
  const auto good = valid_blob(s);
  const Sections at = sections_of(good);
  ASSERT_EQ(get_u32(good, 32), 1u);  // one constant (joint 2 translation), then rotations 0 and 1, translation 0
  ASSERT_EQ(at.head.size(), 3u);
  // A head with a segment range and a rate to corrupt.
  const Head* ranged = nullptr;
  for (const Head& h : at.head) {
    if (h.clip_range == 0 && h.rate > 0) ranged = &h;
  }
  ASSERT_NE(ranged, nullptr);
  // A segment whose heads end inside a byte, for the padding bits.
  std::size_t unaligned = 0;
  for (std::size_t seg = 0; seg < at.segment_end_bit.size(); ++seg) {
    if (at.segment_end_bit[seg] % 8 != 0) unaligned = at.segment_end_bit[seg];
  }
  ASSERT_NE(unaligned, 0u);
  struct Case {
    const char* what;
    std::function<void(std::vector<std::byte>&)> corrupt;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"magic", [](auto& b) { b[0] = std::byte{'X'}; }, "bad magic"},
      {"version", [](auto& b) { put_u32(b, 4, 1); }, "version 1"},
      {"total bytes", [](auto& b) { put_u32(b, 8, get_u32(b, 8) + 4); }, "total_bytes"},
      {"joint count", [](auto& b) { put_u32(b, 12, 4); }, "4-joint skeleton"},
      {"duration", [](auto& b) { put_f32(b, 16, std::nanf("")); }, "duration"},
      {"no samples", [](auto& b) { put_u32(b, 20, 0); }, "sample_count is 0"},
      {"sample count", [](auto& b) { put_u32(b, 20, get_u32(b, 20) + 1); }, "sections end"},
      {"samples per segment", [](auto& b) { put_u32(b, 24, 0); }, "samples_per_segment"},
      {"segment count", [](auto& b) { put_u32(b, 28, get_u32(b, 28) + 1); }, "segment_count"},
      {"track count", [](auto& b) { put_u32(b, 36, 9); }, "more tracks"},
      {"tolerance", [](auto& b) { put_f32(b, 48, INFINITY); }, "not finite"},
      {"sample rate", [](auto& b) { put_f32(b, 60, -1.0f); }, "sample rate"},
      {"sample rate span", [](auto& b) { put_f32(b, 60, 300.0f); }, "do not span"},
      {"name length", [](auto& b) { put_u32(b, 56, 1u << 30); }, "track table needs"},
      {"joint index", [&](auto& b) { b[at.tracks] = std::byte{7}; }, "targets joint 7"},
      {"joint high bits", [&](auto& b) { b[at.tracks + 1] = std::byte{0x3F}; }, "targets joint 16130"},
      {"packed animated", [&](auto& b) { b[at.tracks + 2 + 1] = std::byte{0xC0}; }, "packed rotation but not a constant"},
      {"rotation group", [&](auto& b) { b[at.tracks + 2 + 1] = std::byte{0}; }, "wrong group"},
      {"duplicate property", [&](auto& b) { b[at.tracks + 4] = std::byte{0}; }, "twice"},
      {"constant value", [&](auto& b) { put_f32(b, at.constants, std::nanf("")); }, "non-finite"},
      {"clip range", [&](auto& b) { put_f32(b, at.ranges + 32, std::nanf("")); }, "bad minimum"},
      {"clip extent", [&](auto& b) { put_f32(b, at.ranges + 32 + 12, -1.0f); }, "bad extent"},
      {"samples per segment high bits", [](auto& b) { put_u32(b, 24, get_u32(b, 24) | 0x20000u); }, "non-zero bits 17-30"},
      {"bit rate", [&](auto& b) { set_bits(b, at.head[0].rate_bit, 5, 25); }, "bit rate 25"},
      {"segment range", [&](auto& b) { set_bits(b, ranged->min_bit, 8, 255); set_bits(b, ranged->extent_bit, 1, 1); }, "range past 255"},
      {"component below 0", [&](auto& b) { set_bits(b, ranged->rate_bit, 5, 2); set_bits(b, ranged->drops_bit, 2, 3); },
       "component rate below 0"},
      {"head padding bits", [&](auto& b) { set_bits(b, unaligned, 1, 1); }, "heads padding bits are not zero"},
      {"end padding", [](auto& b) { b[b.size() - 1] = std::byte{1}; }, "padding"},
  };
  for (const Case& c : cases) {
    auto blob = good;
    c.corrupt(blob);
    const std::string e = error_of(blob);
    EXPECT_NE(e.find(c.message), std::string::npos) << c.what << ": " << e;
    EXPECT_EQ(e.rfind("compressed clip: ", 0), 0u) << c.what << ": " << e;
  }
  EXPECT_NE(error_of(good, 4).find("3-joint skeleton"), std::string::npos);
  // The track table's padding (3 tracks of 2 bytes).
  auto odd = odd_track_blob(s);
  ASSERT_EQ(get_u32(odd, 32) + get_u32(odd, 36) + get_u32(odd, 40), 3u);
  ASSERT_EQ(error_of(odd), "accepted");
  const Sections odd_at = sections_of(odd);
  auto bad = odd;
  bad[odd_at.tracks + 6] = std::byte{1};
  EXPECT_NE(error_of(bad).find("track table padding"), std::string::npos) << error_of(bad);
  // The segment heads' padding after 3 heads of the clip range (49 bits: rates and component rates).
  ASSERT_EQ(odd_at.heads_end, odd_at.heads + 7);
  ASSERT_EQ(odd_at.bits, odd_at.heads + 8);
  bad = odd;
  bad[odd_at.heads_end] = std::byte{1};
  EXPECT_NE(error_of(bad).find("segment heads padding"), std::string::npos) << error_of(bad);
}

// The stored-sample masks of a clip of constant velocities in one segment of 46 samples: bit 31 of
// the samples-per-segment field, then one mask of ceil(46 / 8) = 6 bytes after the clip ranges
// (the first and last samples stored), 2 bytes of padding; each field corrupted is rejected.
TEST(CompressedClipFromBytes, StoredSampleMasksAreWhereTheLayoutSaysAndChecked) {
  const Skeleton s = chain();
  CompressionSettings settings;
  settings.samples_per_segment = 32;  // 46 samples: also tried as one segment, which is smaller
  auto c = compress_clip(s, linear_clip(), settings);
  ASSERT_TRUE(c) << c.error().message;
  const std::vector<std::byte> good(c->bytes().begin(), c->bytes().end());
  const Sections at = sections_of(good);
  ASSERT_TRUE(at.has_masks);
  ASSERT_EQ(get_u32(good, 24), 46u | 0x80000000u);
  ASSERT_EQ(get_u32(good, 28), 1u);
  EXPECT_EQ(at.heads, at.masks + 8);
  // Bits 0 and 45: bytes 0x01, 0, 0, 0, 0, 0x20.
  const std::vector<unsigned> mask = {0x01, 0, 0, 0, 0, 0x20, 0, 0};
  for (std::size_t i = 0; i < mask.size(); ++i) EXPECT_EQ(std::to_integer<unsigned>(good[at.masks + i]), mask[i]) << i;
  EXPECT_EQ(c->stored_sample_count(), 2u);
  EXPECT_EQ(c->section_bytes().stored_masks, 8u);
  struct Case {
    const char* what;
    std::function<void(std::vector<std::byte>&)> corrupt;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"too many samples per segment", [](auto& b) { put_u32(b, 24, 65u | 0x80000000u); }, "stored-sample masks with 65 samples per segment"},
      {"first sample", [&](auto& b) { b[at.masks] = std::byte{0}; }, "leaves out the segment's first sample"},
      {"past the samples", [&](auto& b) { b[at.masks + 5] |= std::byte{0x40}; }, "bits past the segment's 46 samples"},
      {"last sample", [&](auto& b) { b[at.masks + 5] = std::byte{0}; }, "leaves out the clip's last sample"},
      {"padding", [&](auto& b) { b[at.masks + 7] = std::byte{1}; }, "stored-sample masks padding"},
  };
  for (const Case& k : cases) {
    auto blob = good;
    k.corrupt(blob);
    const std::string e = error_of(blob);
    EXPECT_NE(e.find(k.message), std::string::npos) << k.what << ": " << e;
    EXPECT_EQ(e.rfind("compressed clip: ", 0), 0u) << k.what << ": " << e;
  }
}

// A constant rotation of a leaf joint (its vertices 3 cm away) is packed in 8 bytes: 20 bits
// per component move it by about 1e-7 m, within the 1% of the tolerance that stripping allows.
// Decoded here from the layout's words alone: the dropped component in bits 0-1, the others
// code / 2^19 - 1, the dropped one sqrt(1 - a^2 - b^2 - c^2).
TEST(CompressedClipFromBytes, AConstantRotationIsPackedInEightBytes) {
  const Skeleton s = chain();
  ClipBuilder b("held");
  const std::vector<float> t = {0.0f, 1.0f};
  const glm::quat held = glm::angleAxis(2.5f, glm::normalize(glm::vec3(1, 2, 3)));  // w = cos(1.25) = 0.32
  const std::vector<glm::quat> q = {held, held};
  const std::vector<glm::vec3> x = {glm::vec3(0), glm::vec3(0.1f, 0, 0)};
  b.add_rotation(2, Interpolation::kLinear, t, q);
  b.add_translation(0, Interpolation::kLinear, t, x);
  auto c = compress_clip(s, std::move(b).build(3).value());
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->constant_track_count(), 1u);
  EXPECT_EQ(c->tracks()[0].target, TrackTarget::kRotation);
  std::vector<std::byte> blob(c->bytes().begin(), c->bytes().end());
  const Sections at = sections_of(blob);
  EXPECT_EQ(std::to_integer<unsigned>(blob[at.tracks + 1]) >> 6, 3u);  // target 3: packed rotation
  EXPECT_EQ(at.ranges, at.constants + 8);
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= std::uint64_t{std::to_integer<unsigned>(blob[at.constants + static_cast<std::size_t>(i)])} << (8 * i);
  EXPECT_EQ(bits >> 62, 0u);
  const unsigned dropped = bits & 3u;
  EXPECT_EQ(dropped, 2u);  // z: the axis (1, 2, 3) sin(1.25) has the largest component
  float v[4];
  float sum = 0.0f;
  for (unsigned k = 0, c3 = 0; k < 4; ++k) {
    if (k == dropped) continue;
    v[k] = static_cast<float>((bits >> (2 + 20 * c3++)) & 0xFFFFF) / 524288.0f - 1.0f;
    sum += v[k] * v[k];
  }
  v[dropped] = std::sqrt(1.0f - sum);
  std::vector<Transform> out(3);
  CompressedSamplingCache cache(*c);
  sample_clip(*c, s.rest_local(), 0.5f, cache, out);
  const glm::quat r = out[2].rotation;
  EXPECT_NEAR(r.x, v[0], 1e-7f);
  EXPECT_NEAR(r.y, v[1], 1e-7f);
  EXPECT_NEAR(r.z, v[2], 1e-7f);
  EXPECT_NEAR(r.w, v[3], 1e-7f);
  // And within a code of the original (the sign of the packed quaternion made z >= 0).
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(std::abs(r[k]), std::abs(held[k]), 4e-6f) << k;
  // Its high bits must be zero.
  blob[at.constants + 7] |= std::byte{0x40};
  EXPECT_NE(error_of(blob).find("constant track 0 is a packed rotation with non-zero high bits"), std::string::npos) << error_of(blob);
}

TEST(CompressedClipFromBytes, RejectsEveryTruncation) {
  const Skeleton s = chain();
  const auto good = valid_blob(s);
  for (std::size_t n = 0; n < good.size(); ++n) {
    std::vector<std::byte> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_FALSE(CompressedClip::from_bytes(cut, 3)) << n;
  }
}

TEST(CompressedClipFromBytes, EverySingleByteChangeIsRejectedOrSamplesFinitely) {
  const Skeleton s = chain();
  const auto good = valid_blob(s);
  std::vector<Transform> out(3);
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (const unsigned x : {0x01u, 0x80u, 0xFFu}) {
      auto blob = good;
      blob[i] ^= std::byte{static_cast<unsigned char>(x)};
      auto c = CompressedClip::from_bytes(blob, 3);
      if (!c) continue;
      CompressedSamplingCache cache(*c);
      for (const float t : {0.0f, 0.7f, 1.3f, 2.0f}) {
        sample_clip(*c, s.rest_local(), t, cache, out);
        for (const Transform& x3 : out) {
          ASSERT_TRUE(std::isfinite(x3.translation.x) && std::isfinite(x3.rotation.w) && std::isfinite(x3.scale.z))
              << "byte " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace sinew
