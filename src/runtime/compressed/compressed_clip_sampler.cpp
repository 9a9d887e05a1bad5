// Sampling a CompressedClip from its bytes: the two samples around the time are decoded into the
// caller's cursors (one per interval crossed in forward playback), then every animated track is
// interpolated from them. No allocation.
#include <cassert>
#include <cstring>
#include <memory>

#include "compressed_clip_layout.hpp"
#include "pose_copy.hpp"

namespace sinew {
namespace {

using namespace compressed;
using A = CompressedClipAccess;

constexpr unsigned kPackedRateBits = 5;  // per component rate (0..24) in the packed rates below

// The component codes of every animated track in segment `seg`, two vec4s per track: offsets a,
// b, c and the three rates packed as r_a + 32 r_b + 1024 r_c (exact in float), then scales a, b,
// c and the dropped component. Computed once per segment a cursor enters, so that decoding a
// sample is three reads and multiply-adds per track.
void load_codes(const CompressedClip& clip, std::uint32_t seg, glm::vec4* codes) {
  const std::byte* head = A::blob(clip) + A::segment_heads(clip)[seg];
  const float* ranges = A::clip_ranges(clip);
  const std::size_t animated = clip.animated_track_count();
  const std::size_t rotations = clip.rotation_track_count();
  std::uint64_t bit = 0;
  bool ok = true;
  for (std::size_t t = 0; t < animated; ++t, ranges += 8) {
    const bool rotation = t < rotations;
    const SegmentHead h = read_head(head, bit, rotation, ok);  // from_bytes checked every head
    const std::uint32_t dropped = h.dropped;
    float offset[3], scale[3];
    std::uint32_t packed = 0;
    for (unsigned c = 0; c < 3; ++c) {
      const unsigned rc = range_component(rotation, dropped, c);
      const std::uint32_t component_bits = h.component_rate[c];
      const ComponentCode code = component_code(ranges[rc], ranges[4 + rc], h.range_min[c], h.range_extent[c], component_bits);
      offset[c] = code.offset;
      scale[c] = code.scale;
      packed |= component_bits << (kPackedRateBits * c);
    }
    codes[2 * t] = glm::vec4(offset[0], offset[1], offset[2], static_cast<float>(packed));
    codes[2 * t + 1] = glm::vec4(scale[0], scale[1], scale[2], static_cast<float>(dropped));
  }
}

// Decodes sample `s` (in the segment whose codes `codes` holds) of every animated track into
// `slot` (x, y, z, w per track); rotations are put on the hemisphere of `align` (the other decoded
// sample) when it is not null.
void decode_sample(const CompressedClip& clip, std::uint32_t s, const glm::vec4* codes, glm::vec4* slot,
                   const glm::vec4* align) {
  const std::byte* blob = A::blob(clip);
  const std::uint32_t per_segment = clip.samples_per_segment();
  const std::uint32_t seg = s / per_segment;
  const std::size_t animated = clip.animated_track_count();
  const std::size_t rotations = clip.rotation_track_count();
  const std::uint64_t* masks = A::segment_masks(clip);
  const std::uint32_t before = masks == nullptr ? s - seg * per_segment : stored_before(masks[seg], s - seg * per_segment);
  std::uint64_t bit = A::segment_data_bits(clip)[seg] + std::uint64_t{before} * A::sample_bits(clip)[seg];
  for (std::size_t t = 0; t < animated; ++t) {
    const glm::vec4& offset = codes[2 * t];
    const glm::vec4& scale = codes[2 * t + 1];
    const auto packed = static_cast<std::uint32_t>(offset.w);
    float v[4];
    for (unsigned c = 0; c < 3; ++c) {
      const std::uint32_t rate = (packed >> (kPackedRateBits * c)) & ((1u << kPackedRateBits) - 1u);
      v[c] = offset[static_cast<int>(c)] + scale[static_cast<int>(c)] * static_cast<float>(read_bits(blob, bit, rate));
      bit += rate;
    }
    if (t < rotations) {
      float r[4];
      rebuild_rotation(v, static_cast<unsigned>(scale.w), r);
      simd::f4 q = simd::load(r);
      if (align != nullptr) q = align_to(q, simd::load(&align[t].x));
      simd::store(&slot[t].x, q);
    } else {
      v[3] = 0.0f;
      std::memcpy(&slot[t].x, v, sizeof v);
    }
  }
}

// Sample `s` into `slot` through the cursors' codes, loading them when `s` is in another segment.
void decode_sample(const CompressedClip& clip, std::uint32_t s, CompressedCursors& cursors, glm::vec4* slot,
                   const glm::vec4* align) {
  const std::uint32_t seg = s / clip.samples_per_segment();
  glm::vec4* codes = cursors.decoded.data() + 2 * clip.animated_track_count();
  if (cursors.segment != seg) {
    load_codes(clip, seg, codes);
    cursors.segment = seg;
  }
  decode_sample(clip, s, codes, slot, align);
}

}  // namespace

void sample_clip(const CompressedClip& clip, std::span<const Transform> rest_local, float time_s,
                 CompressedCursors& cursors, std::span<Transform> out_local) {
  assert(rest_local.size() == out_local.size());
  assert(cursors.clip == &clip && "cursors bound to another clip");
  if (rest_local.data() != out_local.data()) detail::copy_pose(rest_local, out_local);
  std::byte* out = reinterpret_cast<std::byte*>(out_local.data());
  const std::uint32_t* offsets = A::out_offsets(clip);
  const glm::vec4* constants = A::constant_values(clip);
  const std::size_t constant_count = clip.constant_track_count();
  const std::span<const CompressedClip::TrackId> ids = clip.tracks();
  for (std::size_t i = 0; i < constant_count; ++i) {
    std::memcpy(out + offsets[i], &constants[i].x, ids[i].target == TrackTarget::kRotation ? 16 : 12);
  }
  const std::size_t animated = clip.animated_track_count();
  if (animated == 0) return;

  const float t = time_s > 0.0f ? std::min(time_s, clip.duration_s()) : 0.0f;  // NaN -> 0
  std::uint32_t k;
  float alpha;
  const bool uniform = clip.samples_per_second() > 0.0f || clip.sample_count() < 2;
  if (uniform) {
    locate_sample(t, clip.samples_per_second(), clip.sample_count(), k, alpha);
  } else {
    locate_sample(t, A::sample_times(clip), clip.sample_count(), cursors.low_sample, k, alpha);
  }
  // The stored samples around the time: k and k + 1, or those around a gap of samples left out.
  std::uint32_t low = k, high = std::min(k + 1, clip.sample_count() - 1);
  if (const std::uint64_t* masks = A::segment_masks(clip); masks != nullptr && clip.sample_count() > 1) {
    if (cursors.low_sample <= k && k < cursors.high_sample) {
      low = cursors.low_sample, high = cursors.high_sample;
    } else {
      bracket_stored(k, masks, clip.samples_per_segment(), low, high);
    }
    if (high != low + 1) {
      alpha = uniform ? gap_alpha(static_cast<double>(t) * static_cast<double>(clip.samples_per_second()), low, high)
                      : gap_alpha(t, A::sample_times(clip), low, high);
    }
  }
  if (cursors.low_sample != low) {
    // Forward by one stored interval: the old high sample is the new low one, already decoded.
    if (cursors.low_sample != ~0u && cursors.high_sample == low) {
      cursors.low_slot ^= 1u;
    } else {
      decode_sample(clip, low, cursors, cursors.decoded.data() + cursors.low_slot * animated, nullptr);
    }
    decode_sample(clip, high, cursors, cursors.decoded.data() + (cursors.low_slot ^ 1u) * animated,
                  cursors.decoded.data() + cursors.low_slot * animated);
    cursors.low_sample = low;
    cursors.high_sample = high;
  }
  const glm::vec4* lo = cursors.decoded.data() + cursors.low_slot * animated;
  const glm::vec4* hi = cursors.decoded.data() + (cursors.low_slot ^ 1u) * animated;
  const std::size_t rotations = clip.rotation_track_count();
  offsets += constant_count;
  slerp_rotations(
      rotations, alpha,
      [&](std::size_t i, simd::f4& a, simd::f4& b) {
        a = simd::load(&lo[i].x);
        b = simd::load(&hi[i].x);  // decoded onto lo's hemisphere
      },
      [&](std::size_t i, simd::f4 q) { simd::store(reinterpret_cast<float*>(out + offsets[i]), q); });
  for (std::size_t i = rotations; i < animated; ++i) {
    simd::store3(reinterpret_cast<float*>(out + offsets[i]), lerp(simd::load(&lo[i].x), simd::load(&hi[i].x), alpha));
  }
}

void sample_clip(const CompressedClip& clip, std::span<const Transform> rest_local, float time_s,
                 CompressedSamplingCache& cache, std::span<Transform> out_local) {
  if (cache.clip() != &clip) cache.reset(clip);
  sample_clip(clip, rest_local, time_s, cache.cursors(), out_local);
}

LocalPoseSampler compressed_pose_sampler(const CompressedClip& clip, std::span<const Transform> rest_local) {
  auto cache = std::make_shared<CompressedSamplingCache>(clip);
  return [&clip, rest_local, cache](float time_s, std::span<Transform> out_local) {
    sample_clip(clip, rest_local, time_s, *cache, out_local);
  };
}

Result<Clip> decompress_clip(const CompressedClip& clip) {
  const std::size_t animated = clip.animated_track_count();
  // One key per stored sample: interpolating keys across a gap is what the sampler does.
  std::vector<std::uint32_t> stored;
  for (std::uint32_t s = 0; s < clip.sample_count(); ++s) {
    if (clip.sample_stored(s)) stored.push_back(s);
  }
  const auto n = static_cast<std::uint32_t>(stored.size());
  std::vector<float> times(n);
  for (std::uint32_t i = 0; i < n; ++i) times[i] = clip.sample_time(stored[i]);
  std::vector<glm::vec4> decoded(std::size_t{n} * animated), codes(2 * animated);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t s = stored[i];
    if (s % clip.samples_per_segment() == 0) load_codes(clip, s / clip.samples_per_segment(), codes.data());
    decode_sample(clip, s, codes.data(), decoded.data() + std::size_t{i} * animated,
                  i > 0 ? decoded.data() + std::size_t{i - 1} * animated : nullptr);
  }
  // A last sample past the duration becomes a key at the duration with the value sampled there.
  std::vector<Transform> at_end(clip.joint_count());
  const bool last_past_end = n > 1 && times[n - 1] > clip.duration_s();
  if (last_past_end) {
    times[n - 1] = clip.duration_s();
    CompressedSamplingCache cache(clip);
    sample_clip(clip, std::vector<Transform>(clip.joint_count()), clip.duration_s(), cache, at_end);
  }
  ClipBuilder builder(clip.name());
  const std::span<const CompressedClip::TrackId> ids = clip.tracks();
  const glm::vec4* constants = A::constant_values(clip);
  const float zero_time = 0.0f;
  for (std::size_t i = 0; i < clip.constant_track_count(); ++i) {
    const glm::vec4 v = constants[i];
    if (ids[i].target == TrackTarget::kRotation) {
      const glm::quat q(v.w, v.x, v.y, v.z);
      builder.add_rotation(ids[i].joint, Interpolation::kLinear, {&zero_time, 1}, {&q, 1});
    } else {
      const glm::vec3 x(v);
      if (ids[i].target == TrackTarget::kTranslation) {
        builder.add_translation(ids[i].joint, Interpolation::kLinear, {&zero_time, 1}, {&x, 1});
      } else {
        builder.add_scale(ids[i].joint, Interpolation::kLinear, {&zero_time, 1}, {&x, 1});
      }
    }
  }
  std::vector<glm::quat> quats(n);
  std::vector<glm::vec3> vec3s(n);
  for (std::size_t t = 0; t < animated; ++t) {
    const CompressedClip::TrackId id = ids[clip.constant_track_count() + t];
    for (std::uint32_t s = 0; s < n; ++s) {
      const glm::vec4 v = decoded[std::size_t{s} * animated + t];
      quats[s] = glm::quat(v.w, v.x, v.y, v.z);
      vec3s[s] = glm::vec3(v);
    }
    if (last_past_end) {
      const Transform& e = at_end[static_cast<std::size_t>(id.joint)];
      quats[n - 1] = e.rotation;
      vec3s[n - 1] = id.target == TrackTarget::kTranslation ? e.translation : e.scale;
    }
    if (id.target == TrackTarget::kRotation) {
      builder.add_rotation(id.joint, Interpolation::kLinear, times, quats);
    } else if (id.target == TrackTarget::kTranslation) {
      builder.add_translation(id.joint, Interpolation::kLinear, times, vec3s);
    } else {
      builder.add_scale(id.joint, Interpolation::kLinear, times, vec3s);
    }
  }
  const Clip& w = clip.weights();
  for (const WeightsTrack& track : w.weights_tracks()) {
    const std::size_t floats = std::size_t{track.key_count} * track.weight_count *
                               (track.interpolation == Interpolation::kCubicSpline ? 3 : 1);
    builder.add_weights(track.mesh, track.weight_count, track.interpolation,
                        w.times().subspan(track.times_offset, track.key_count),
                        w.weight_values().subspan(track.values_offset, floats));
  }
  builder.extend_duration(clip.duration_s());
  return std::move(builder).build(clip.joint_count());
}

}  // namespace sinew
