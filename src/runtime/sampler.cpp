#include "sinew/runtime/sampler.hpp"

#include "pose_copy.hpp"
#include "simd4.hpp"
#include "slerp_series.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

namespace sinew {
namespace {

// Finds k with times[k] <= t < times[k + 1], starting from the cached k. Expects
// times[0] <= t < times[n - 1], n >= 2.
inline std::uint32_t find_interval(const float* times, std::uint32_t n, float t,
                                   std::uint32_t cached) {
  std::uint32_t k = cached < n - 1 ? cached : 0;
  if (t < times[k]) {
    // Moved backwards: binary search the keys before the cached one.
    k = static_cast<std::uint32_t>(std::upper_bound(times, times + k, t) - times) - 1;
    return k;
  }
  // Forward playback: usually zero or one step; jump by binary search when far ahead.
  if (t >= times[k + 1]) {
    ++k;
    if (t >= times[k + 1]) {
      k = static_cast<std::uint32_t>(std::upper_bound(times + k + 1, times + n, t) - times) - 1;
    }
  }
  return k;
}

struct Segment {
  std::uint32_t k;  // first key of the interval, or the clamped key when `alpha` is unused
  float alpha;      // 0..1 position inside the interval
  float dt;         // interval length in seconds (0 when clamped)
  bool clamped;     // before the first or after the last key: take key k as it is
};

inline Segment locate(const float* times, std::uint32_t n, float t, std::uint32_t& cursor) {
  if (n == 1 || t <= times[0]) return {0, 0.0f, 0.0f, true};
  if (t >= times[n - 1]) return {n - 1, 0.0f, 0.0f, true};
  const std::uint32_t k = cursor = find_interval(times, n, t, cursor);
  const float dt = times[k + 1] - times[k];
  return {k, dt > 0.0f ? (t - times[k]) / dt : 1.0f, dt, false};
}

template <typename V>
inline V hermite(const V* keys, std::uint32_t k, float s, float dt) {
  // keys are (in-tangent, value, out-tangent) per key.
  const V& p0 = keys[3 * k + 1];
  const V& m0 = keys[3 * k + 2];
  const V& m1 = keys[3 * (k + 1)];
  const V& p1 = keys[3 * (k + 1) + 1];
  const float s2 = s * s, s3 = s2 * s;
  return (2.0f * s3 - 3.0f * s2 + 1.0f) * p0 + (s3 - 2.0f * s2 + s) * dt * m0 +
         (-2.0f * s3 + 3.0f * s2) * p1 + (s3 - s2) * dt * m1;
}

// STEP and CUBICSPLINE values (LINEAR tracks go through the lanes).
template <typename V>
inline V sample_step_or_cubic(const JointTrack& track, const Segment& seg, const V* values) {
  if (track.interpolation == Interpolation::kStep) return values[seg.k];
  if (seg.clamped) return values[3 * seg.k + 1];
  return hermite(values, seg.k, seg.alpha, seg.dt);
}

constexpr float kMaxFloat = std::numeric_limits<float>::max();
// The bounds of a lane that holds every time: infinite, so that it holds t = kMaxFloat too (a
// clip may end at the float maximum; with kMaxFloat as the bound such a lane went stale there
// and refilled from a track past the group's last one).
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Slerp of unit quaternions with dot(a, b) >= 0.
inline glm::quat slerp_aligned(const glm::quat& a, const glm::quat& b, float t) {
  using simd::f4;
  const float cos_theta = std::min(a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w, 1.0f);
  float wa, wb;
  const bool renormalise = slerp_weights(t, cos_theta - 1.0f, wa, wb);
  f4 q = simd::load(&a.x) * wa + simd::load(&b.x) * wb;
  if (renormalise) q *= 1.0f / std::sqrt(simd::dot(q, q));
  glm::quat out;
  simd::store(&out.x, q);
  return out;
}

// The state of one lane: which interval of its track it is in, and what interpolating needs.
struct LaneFill {
  float lo_s, hi_s, base_s, dt_s, cos_minus_1;
  std::uint32_t value_index;
};

// Interval k of `track`: times[k] <= t < times[k + 1].
inline LaneFill interval_fill(const JointTrack& track, const float* kt, const glm::quat* quats, std::uint32_t k) {
  float cos_minus_1 = 0.0f;
  if (quats != nullptr) {
    const simd::f4 a = simd::load(&quats[track.values_offset + k].x);
    const simd::f4 b = simd::load(&quats[track.values_offset + k + 1].x);
    cos_minus_1 = std::min(simd::dot(a, b), 1.0f) - 1.0f;
  }
  return {kt[k], kt[k + 1], kt[k], kt[k + 1] - kt[k], cos_minus_1, track.values_offset + k};
}

// The lane state for `track` (LINEAR, two keys or more) at t, starting from interval `k`: the
// interval that holds t, or the first or last interval with alpha pinned to 0 or 1 when t is
// outside the keys. `quats` is null for translation and scale tracks.
inline LaneFill refill(const JointTrack& track, const float* times, const glm::quat* quats, std::uint32_t k, float t) {
  const float* kt = times + track.times_offset;
  const std::uint32_t n = track.key_count;
  // Forward playback: nearly always the next interval.
  if (k + 2 < n && kt[k + 1] <= t && t < kt[k + 2]) [[likely]] return interval_fill(track, kt, quats, k + 1);
  // Outside the keys, (t - base) / 1 is hugely negative or positive: alpha clamps to 0 (the first
  // key) or 1 (the last).
  if (t < kt[0]) return {-kInfinity, kt[0], kMaxFloat, 1.0f, 0.0f, track.values_offset};
  if (t >= kt[n - 1]) return {kt[n - 1], kInfinity, -kMaxFloat, 1.0f, 0.0f, track.values_offset + n - 2};
  return interval_fill(track, kt, quats, find_interval(kt, n, t, k));
}

struct LaneWeights {
  simd::f4 alpha;        // 0..1 inside each lane's interval
  simd::f4 x_minus_1;    // cos(angle between the keys) - 1, rotations only
};

// Brings every lane of `g` whose interval does not hold t up to date. The vectors the frame needs
// are loaded before any lane is rewritten and patched in registers: reading four floats as one
// 16-byte load right after storing one of them cannot be forwarded from the store buffer and
// stalls the load (over 10 cycles on x86), which cost more than the rest of the refill.
inline LaneWeights lane_weights(CursorGroup& g, const JointTrack* tracks, const float* times,
                                const glm::quat* quats, float t) {
  using simd::f4;
  using simd::i4;
  const f4 tv = simd::splat(t);
  f4 base = simd::load(g.base_s), dt = simd::load(g.dt_s), x_minus_1 = simd::load(g.cos_minus_1);
  // Lanes without a track always hold t, so only real tracks refill.
  unsigned stale = ~simd::mask_bits((tv >= simd::load(g.lo_s)) & (tv < simd::load(g.hi_s))) & 0xFu;
  while (stale != 0) {
    const int lane = __builtin_ctz(stale);
    stale &= stale - 1;
    const LaneFill f = refill(tracks[lane], times, quats, g.value_index[lane] - tracks[lane].values_offset, t);
    g.lo_s[lane] = f.lo_s;
    g.hi_s[lane] = f.hi_s;
    g.base_s[lane] = f.base_s;
    g.dt_s[lane] = f.dt_s;
    g.cos_minus_1[lane] = f.cos_minus_1;
    g.value_index[lane] = f.value_index;
    const i4 here = i4{0, 1, 2, 3} == lane;
    base = here ? simd::splat(f.base_s) : base;
    dt = here ? simd::splat(f.dt_s) : dt;
    x_minus_1 = here ? simd::splat(f.cos_minus_1) : x_minus_1;
  }
  // One division for four lanes; clamped to 0..1 (the interval's end rounds, the clamped lanes rely on it).
  f4 alpha = (tv - base) / dt;
  alpha = alpha < 1.0f ? alpha : simd::splat(1.0f);
  return {alpha > 0.0f ? alpha : simd::splat(0.0f), x_minus_1};
}

// Per lane, wa * (first key) + wb * (second key) into the lane's pose property: quaternions
// (Floats = 4) or vec3s (Floats = 3, read 16 bytes at a time: lane 3 holds the next value's x,
// which the clip's padding keeps in bounds, and is not stored).
template <int Floats>
inline void blend_lane_keys(const CursorGroup& g, std::size_t lanes, const float* values, simd::f4 wa,
                            simd::f4 wb, std::byte* out) {
  alignas(16) float wa_lanes[4], wb_lanes[4];
  simd::store(wa_lanes, wa);
  simd::store(wb_lanes, wb);
#pragma GCC unroll 4
  for (std::size_t lane = 0; lane < 4; ++lane) {
    if (lane >= lanes) break;
    const float* key = values + std::size_t{g.value_index[lane]} * Floats;
    const simd::f4 r = simd::load(key) * wa_lanes[lane] + simd::load(key + Floats) * wb_lanes[lane];
    float* property = reinterpret_cast<float*>(out + g.out_offset[lane]);
    if constexpr (Floats == 4) {
      simd::store(property, r);
    } else {
      simd::store3(property, r);
    }
  }
}

// LINEAR rotation tracks, four per group: weights 4-wide, then q = wa q0 + wb q1 per lane.
void sample_rotation_lanes(std::span<const JointTrack> tracks, CursorGroup* groups, const float* times,
                           const glm::quat* quats, float t, std::byte* out) {
  using simd::f4;
  for (std::size_t first = 0; first < tracks.size(); first += 4, ++groups) {
    CursorGroup& g = *groups;
    const std::size_t lanes = std::min<std::size_t>(4, tracks.size() - first);
    const JointTrack* lane_tracks = tracks.data() + first;
    const auto [alpha, x_minus_1] = lane_weights(g, lane_tracks, times, quats, t);
    f4 va, vb;
    if (simd::all(x_minus_1 >= kThreeTermsMinCos - 1.0f)) [[likely]] {
      series_weights<3>(alpha, x_minus_1, va, vb);  // keys up to 30 deg apart: nearly always
    } else if (simd::all(x_minus_1 >= kFiveTermsMinCos - 1.0f)) {
      series_weights<5>(alpha, x_minus_1, va, vb);
    } else {
      // Keys more than 60 deg apart in some lane: per lane, renormalised where needed.
      for (std::size_t lane = 0; lane < lanes; ++lane) {
        float wa, wb;
        const bool renormalise = slerp_weights(alpha[lane], x_minus_1[lane], wa, wb);
        const float* q = &quats[g.value_index[lane]].x;
        f4 r = simd::load(q) * wa + simd::load(q + 4) * wb;
        if (renormalise) r *= 1.0f / std::sqrt(simd::dot(r, r));
        simd::store(reinterpret_cast<float*>(out + g.out_offset[lane]), r);
      }
      continue;
    }
    // The 3- and 5-term weights are exact to 1e-8: the results are unit length to float rounding.
    blend_lane_keys<4>(g, lanes, &quats->x, va, vb, out);
  }
}

// LINEAR translation and scale tracks, four per group: v = (1 - alpha) v0 + alpha v1 per lane,
// exact at alpha 0 and 1.
void sample_vec3_lanes(std::span<const JointTrack> tracks, CursorGroup* groups, const float* times,
                       const glm::vec3* values, float t, std::byte* out) {
  using simd::f4;
  for (std::size_t first = 0; first < tracks.size(); first += 4, ++groups) {
    CursorGroup& g = *groups;
    const std::size_t lanes = std::min<std::size_t>(4, tracks.size() - first);
    const f4 alpha = lane_weights(g, tracks.data() + first, times, nullptr, t).alpha;
    blend_lane_keys<3>(g, lanes, &values->x, 1.0f - alpha, alpha, out);
  }
}

std::size_t groups_for(std::size_t tracks) { return (tracks + 3) / 4; }


}  // namespace

glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float t) {
  const float d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
  return slerp_aligned(a, d < 0.0f ? -b : b, t);
}

std::size_t SamplingCursors::group_count(const Clip& clip) {
  const std::size_t animated = clip.joint_tracks().size() - clip.constant_track_count();
  const std::size_t rotations = clip.linear_rotation_track_count();
  const std::size_t vec3s = clip.linear_vec3_track_count();
  return groups_for(rotations) + groups_for(vec3s) + groups_for(animated - rotations - vec3s);
}

SamplingCursors SamplingCursors::bind(const Clip& clip, std::span<CursorGroup> storage) {
  assert(storage.size() >= group_count(clip));
  const std::span<CursorGroup> used = storage.first(group_count(clip));
  // Every lane empty (lo > hi), so the first sample positions it. Lanes past the last track of a
  // group never refill and sample at alpha 0.
  for (CursorGroup& g : used) {
    for (int lane = 0; lane < 4; ++lane) {
      g.lo_s[lane] = kInfinity;
      g.hi_s[lane] = -kInfinity;
      g.base_s[lane] = g.cos_minus_1[lane] = 0.0f;
      g.dt_s[lane] = 1.0f;
      g.value_index[lane] = g.out_offset[lane] = 0;
    }
  }
  const auto pad = [&](std::size_t first_group, std::size_t tracks) {
    for (std::size_t lane = tracks; lane < groups_for(tracks) * 4; ++lane) {
      CursorGroup& g = used[first_group + lane / 4];
      g.lo_s[lane % 4] = -kInfinity;
      g.hi_s[lane % 4] = kInfinity;
    }
  };
  const std::size_t rotations = clip.linear_rotation_track_count();
  const std::size_t vec3s = clip.linear_vec3_track_count();
  pad(0, rotations);
  pad(groups_for(rotations), vec3s);
  const std::span<const JointTrack> lane_tracks = clip.joint_tracks().subspan(clip.constant_track_count(), rotations + vec3s);
  for (std::size_t i = 0; i < lane_tracks.size(); ++i) {
    const std::size_t lane = i < rotations ? i : groups_for(rotations) * 4 + (i - rotations);
    const JointTrack& track = lane_tracks[i];
    const std::size_t property = track.target == TrackTarget::kRotation      ? offsetof(Transform, rotation)
                                 : track.target == TrackTarget::kTranslation ? offsetof(Transform, translation)
                                                                             : offsetof(Transform, scale);
    used[lane / 4].out_offset[lane % 4] =
        static_cast<std::uint32_t>(static_cast<std::size_t>(track.joint) * sizeof(Transform) + property);
    used[lane / 4].value_index[lane % 4] = track.values_offset;  // key 0
  }
  return {&clip, used};
}

void SamplingCache::reset(const Clip& clip) {
  storage_.assign(SamplingCursors::group_count(clip), CursorGroup{});
  cursors_ = SamplingCursors::bind(clip, storage_);
}

void sample_clip(const Clip& clip, std::span<const Transform> rest_local, float time_s,
                 SamplingCache& cache, std::span<Transform> out_local) {
  if (cache.clip() != &clip) cache.reset(clip);  // first use or another clip: one-time sizing
  sample_clip(clip, rest_local, time_s, cache.cursors(), out_local);
}

void sample_clip(const Clip& clip, std::span<const Transform> rest_local, float time_s,
                 SamplingCursors& cursors, std::span<Transform> out_local) {
  assert(rest_local.size() == out_local.size());
  assert(cursors.clip == &clip && "cursors bound to another clip");
  if (rest_local.data() != out_local.data()) detail::copy_pose(rest_local, out_local);
  const float t = time_s > 0.0f ? std::min(time_s, clip.duration_s()) : 0.0f;  // NaN -> 0
  const float* times = clip.times().data();
  const glm::vec3* vec3_values = clip.vec3_values().data();
  const glm::quat* quat_values = clip.quat_values().data();
  const std::span<const JointTrack> tracks = clip.joint_tracks();
  Transform* out = out_local.data();
  const std::size_t constants = clip.constant_track_count();
  float* out_floats = reinterpret_cast<float*>(out);
  for (const ConstantTrackValue& c : clip.constant_rotation_values()) std::memcpy(out_floats + c.float_offset, c.value, 16);
  for (const ConstantTrackValue& c : clip.constant_vec3_values()) std::memcpy(out_floats + c.float_offset, c.value, 12);
  const std::size_t rotations = clip.linear_rotation_track_count();
  const std::size_t vec3s = clip.linear_vec3_track_count();
  CursorGroup* groups = cursors.groups.data();
  std::byte* out_bytes = reinterpret_cast<std::byte*>(out);
  sample_rotation_lanes(tracks.subspan(constants, rotations), groups, times, quat_values, t, out_bytes);
  groups += groups_for(rotations);
  sample_vec3_lanes(tracks.subspan(constants + rotations, vec3s), groups, times, vec3_values, t, out_bytes);
  groups += groups_for(vec3s);
  const std::span<const JointTrack> rest = tracks.subspan(constants + rotations + vec3s);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const JointTrack& track = rest[i];
    assert(static_cast<std::size_t>(track.joint) < out_local.size());
    // STEP and CUBICSPLINE lanes keep only a cursor: the track's key, in value_index.
    const Segment seg = locate(times + track.times_offset, track.key_count, t, groups[i / 4].value_index[i % 4]);
    Transform& o = out[static_cast<std::size_t>(track.joint)];
    switch (track.target) {
      case TrackTarget::kTranslation:
        o.translation = sample_step_or_cubic(track, seg, vec3_values + track.values_offset);
        break;
      case TrackTarget::kScale:
        o.scale = sample_step_or_cubic(track, seg, vec3_values + track.values_offset);
        break;
      case TrackTarget::kRotation: {
        const glm::quat q = sample_step_or_cubic(track, seg, quat_values + track.values_offset);
        o.rotation = track.interpolation == Interpolation::kCubicSpline && !seg.clamped ? glm::normalize(q) : q;
        break;
      }
    }
  }
}

void sample_weights(const Clip& clip, float time_s, std::span<float> out_weights) {
  const float t = std::clamp(time_s, 0.0f, clip.duration_s());
  std::size_t out = 0;
  for (const WeightsTrack& track : clip.weights_tracks()) {
    const float* times = clip.times().data() + track.times_offset;
    const float* values = clip.weight_values().data() + track.values_offset;
    std::uint32_t cursor = 0;
    const Segment seg = locate(times, track.key_count, t, cursor);
    const std::uint32_t w = track.weight_count;
    for (std::uint32_t c = 0; c < w && out < out_weights.size(); ++c, ++out) {
      if (track.interpolation == Interpolation::kCubicSpline) {
        // Per weight: keys laid out as [in * w, value * w, out * w] per key.
        auto at = [&](std::uint32_t key, std::uint32_t part) { return values[(3 * key + part) * w + c]; };
        if (seg.clamped) {
          out_weights[out] = at(seg.k, 1);
        } else {
          const float s = seg.alpha, s2 = s * s, s3 = s2 * s;
          out_weights[out] = (2 * s3 - 3 * s2 + 1) * at(seg.k, 1) +
                             (s3 - 2 * s2 + s) * seg.dt * at(seg.k, 2) +
                             (-2 * s3 + 3 * s2) * at(seg.k + 1, 1) +
                             (s3 - s2) * seg.dt * at(seg.k + 1, 0);
        }
      } else if (seg.clamped || track.interpolation == Interpolation::kStep) {
        out_weights[out] = values[seg.k * w + c];
      } else {
        const float a = values[seg.k * w + c], b = values[(seg.k + 1) * w + c];
        out_weights[out] = a + (b - a) * seg.alpha;
      }
    }
  }
}

}  // namespace sinew
