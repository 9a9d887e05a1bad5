#include "sinew/runtime/sampler.hpp"

#include "simd4.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace sinew {
namespace {

// Eberly's series for sin(t*theta)/sin(theta) in powers of (cos(theta) - 1), eight terms, the last
// one corrected (mu) so the truncation error stays below float epsilon on [0, 90] degrees.
constexpr int kSlerpTerms = 8;
constexpr float kSlerpMu = 1.85298109240830f;
struct SlerpCoefficients {
  float u[kSlerpTerms];
  float v[kSlerpTerms];
};
constexpr SlerpCoefficients make_slerp_coefficients() {
  SlerpCoefficients c{};
  for (int i = 1; i <= kSlerpTerms; ++i) {
    const float fi = static_cast<float>(i);
    c.u[i - 1] = 1.0f / (fi * (2.0f * fi + 1.0f));
    c.v[i - 1] = fi / (2.0f * fi + 1.0f);
  }
  c.u[kSlerpTerms - 1] *= kSlerpMu;
  c.v[kSlerpTerms - 1] *= kSlerpMu;
  return c;
}
constexpr SlerpCoefficients kSlerp = make_slerp_coefficients();
// Below this cosine of the half-angle (rotations more than 120 degrees apart) the series error
// grows past 1e-5 rad; the trigonometric form takes over.
constexpr float kSeriesMinCos = 0.5f;
// Above this cosine (cos 15 degrees: rotations up to 30 degrees apart) three terms suffice.
constexpr float kShortSeriesMinCos = 0.9659258f;
// Above this cosine (cos 30 degrees: rotations up to 60 degrees apart) five terms suffice.
constexpr float kMidSeriesMinCos = 0.8660254f;

// The first N terms of the series (no end correction) for both weights: wa for (1 - t), wb for t.
template <int N>
inline void series_weights(float t, float x_minus_1, float& wa, float& wb) {
  // u_i = 1 / (i (2i + 1)), v_i = i / (2i + 1), i = 1..8.
  static constexpr float u[8] = {1.0f / 3, 1.0f / 10, 1.0f / 21, 1.0f / 36, 1.0f / 55, 1.0f / 78, 1.0f / 105, 1.0f / 136};
  static constexpr float v[8] = {1.0f / 3, 2.0f / 5, 3.0f / 7, 4.0f / 9, 5.0f / 11, 6.0f / 13, 7.0f / 15, 8.0f / 17};
  static_assert(N >= 1 && N <= 8);
  const float ta = 1.0f - t, ta2 = ta * ta, tb2 = t * t;
  float ca = 0.0f, cb = 0.0f;
  for (int i = N - 1; i >= 0; --i) {
    ca = (u[i] * ta2 - v[i]) * x_minus_1 * (1.0f + ca);
    cb = (u[i] * tb2 - v[i]) * x_minus_1 * (1.0f + cb);
  }
  wa = ta * (1.0f + ca);
  wb = t * (1.0f + cb);
}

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
  // Fast path of forward playback: still inside the cached interval.
  std::uint32_t k = cursor;
  if (k + 1 < n && times[k] <= t && t < times[k + 1]) {
    const float dt = times[k + 1] - times[k];
    return {k, (t - times[k]) / dt, dt, false};
  }
  if (n == 1 || t <= times[0]) return {0, 0.0f, 0.0f, true};
  if (t >= times[n - 1]) return {n - 1, 0.0f, 0.0f, true};
  k = find_interval(times, n, t, cursor);
  cursor = k;
  const float dt = times[k + 1] - times[k];
  const float alpha = dt > 0.0f ? (t - times[k]) / dt : 1.0f;
  return {k, alpha, dt, false};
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

inline glm::vec3 sample_vec3(const JointTrack& track, const Segment& seg, const glm::vec3* values) {
  if (track.interpolation == Interpolation::kCubicSpline) {
    if (seg.clamped) return values[3 * seg.k + 1];
    return hermite(values, seg.k, seg.alpha, seg.dt);
  }
  if (seg.clamped || track.interpolation == Interpolation::kStep) return values[seg.k];
  const glm::vec3& a = values[seg.k];
  const glm::vec3& b = values[seg.k + 1];
  return a + (b - a) * seg.alpha;
}

inline glm::quat slerp_aligned(const glm::quat& a, const glm::quat& b, float t);

inline glm::quat sample_quat(const JointTrack& track, const Segment& seg, const glm::quat* values) {
  if (track.interpolation == Interpolation::kCubicSpline) {
    if (seg.clamped) return values[3 * seg.k + 1];
    return glm::normalize(hermite(values, seg.k, seg.alpha, seg.dt));
  }
  if (seg.clamped || track.interpolation == Interpolation::kStep) return values[seg.k];
  return slerp_aligned(values[seg.k], values[seg.k + 1], seg.alpha);  // keys aligned at build
}

}  // namespace

namespace {

// Slerp of unit quaternions with dot(a, b) >= 0.
inline glm::quat slerp_aligned(const glm::quat& a, const glm::quat& b, float t) {
  using simd::f4;
  const f4 qa = simd::load(&a.x);
  const f4 qb = simd::load(&b.x);
  const float cos_theta = std::min(a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w, 1.0f);
  float wa, wb;
  if (cos_theta >= kShortSeriesMinCos) {
    // Keys up to 30 degrees apart (nearly every pair of neighbouring keys): three terms of the
    // series are exact to 1e-8. The result is unit length to float rounding: no renormalising.
    float wa3, wb3;
    series_weights<3>(t, cos_theta - 1.0f, wa3, wb3);
    glm::quat out;
    simd::store(&out.x, qa * wa3 + qb * wb3);
    return out;
  }
  if (cos_theta >= kMidSeriesMinCos) {
    // Up to 60 degrees apart: five terms, exact to 1e-8.
    float wa5, wb5;
    series_weights<5>(t, cos_theta - 1.0f, wa5, wb5);
    glm::quat out;
    simd::store(&out.x, qa * wa5 + qb * wb5);
    return out;
  }
  if (cos_theta >= kSeriesMinCos) {
    // Both weights at once: lane 0 for (1 - t), lane 1 for t.
    const f4 x_minus_1 = simd::splat(cos_theta - 1.0f);
    const f4 tt = f4{1.0f - t, t, 0.0f, 0.0f};
    const f4 t2 = tt * tt;
    f4 c = simd::splat(0.0f);
    for (int i = kSlerpTerms - 1; i >= 0; --i) {
      c = (simd::splat(kSlerp.u[i]) * t2 - simd::splat(kSlerp.v[i])) * x_minus_1 * (1.0f + c);
    }
    const f4 w = tt * (1.0f + c);
    wa = w[0];
    wb = w[1];
  } else {
    // Keys more than 120 degrees apart (rare between neighbouring keys): the series loses
    // precision there, so take the trigonometric form.
    const float theta = std::acos(cos_theta);
    const float inv_sin = 1.0f / std::sin(theta);
    wa = std::sin((1.0f - t) * theta) * inv_sin;
    wb = std::sin(t * theta) * inv_sin;
  }
  // The 8-term series and the trigonometric form round more: renormalise.
  glm::quat out;
  simd::store(&out.x, qa * wa + qb * wb);
  const float inv_len = 1.0f / std::sqrt(out.x * out.x + out.y * out.y + out.z * out.z + out.w * out.w);
  simd::store(&out.x, simd::load(&out.x) * inv_len);
  return out;
}

}  // namespace

glm::quat slerp_shortest(const glm::quat& a, const glm::quat& b, float t) {
  const float d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
  return slerp_aligned(a, d < 0.0f ? -b : b, t);
}

SamplingCursors SamplingCursors::bind(const Clip& clip, std::span<std::uint32_t> storage) {
  assert(storage.size() >= cursor_count(clip));
  const std::span<std::uint32_t> used = storage.first(cursor_count(clip));
  std::fill(used.begin(), used.end(), 0u);
  return {&clip, used};
}

void SamplingCache::reset(const Clip& clip) {
  storage_.assign(SamplingCursors::cursor_count(clip), 0);
  cursors_ = SamplingCursors::bind(clip, storage_);
}

void sample_clip(const Clip& clip, std::span<const Transform> rest_local, float time_s,
                 SamplingCache& cache, std::span<Transform> out_local) {
  if (cache.clip() != &clip) cache.reset(clip);  // first use or another clip: one-time sizing
  sample_clip(clip, rest_local, time_s, cache.cursors(), out_local);
}

void sample_clip(const Clip& clip, std::span<const Transform> rest_local, float time_s,
                 SamplingCursors& cache, std::span<Transform> out_local) {
  assert(rest_local.size() == out_local.size());
  assert(cache.clip == &clip && "cursors bound to another clip");
  if (rest_local.data() != out_local.data()) {
    std::memcpy(static_cast<void*>(out_local.data()), rest_local.data(),
                rest_local.size_bytes());
  }
  const float t = std::clamp(time_s, 0.0f, clip.duration_s());
  const float* times = clip.times().data();
  const glm::vec3* vec3_values = clip.vec3_values().data();
  const glm::quat* quat_values = clip.quat_values().data();
  const std::span<const JointTrack> tracks = clip.joint_tracks();
  std::uint32_t* cursors = cache.cursors.data();
  const std::size_t constants = clip.constant_track_count();
  for (std::size_t i = 0; i < constants; ++i) {
    const JointTrack& track = tracks[i];
    const std::uint32_t value = track.values_offset + (track.interpolation == Interpolation::kCubicSpline ? 1 : 0);
    Transform& out = out_local[static_cast<std::size_t>(track.joint)];
    switch (track.target) {
      case TrackTarget::kTranslation: out.translation = vec3_values[value]; break;
      case TrackTarget::kScale: out.scale = vec3_values[value]; break;
      case TrackTarget::kRotation: out.rotation = quat_values[value]; break;
    }
  }
  for (std::size_t i = constants; i < tracks.size(); ++i) {
    const JointTrack& track = tracks[i];
    assert(static_cast<std::size_t>(track.joint) < out_local.size());
    // Fast path, nearly every track of forward playback: a LINEAR track still inside its cached
    // interval. Rotation keys are hemisphere-aligned by ClipBuilder, so slerp needs no sign test.
    if (track.interpolation == Interpolation::kLinear) {
      const float* kt = times + track.times_offset;
      std::uint32_t k = cursors[i];
      const std::uint32_t n = track.key_count;
      // Still in the cached interval, or (forward playback crosses into the next one every few
      // frames) in the one after it.
      // Animated tracks have two keys or more (single-key tracks are constant) and cursors never
      // rest on the last key, so k + 1 < n holds.
      assert(k + 1 < n);
      bool inside = kt[k] <= t && t < kt[k + 1];
      if (!inside && k + 2 < n && kt[k + 1] <= t && t < kt[k + 2]) {
        cursors[i] = ++k;
        inside = true;
      }
      if (inside) {
        const float alpha = (t - kt[k]) / (kt[k + 1] - kt[k]);
        Transform& out = out_local[static_cast<std::size_t>(track.joint)];
        if (track.target == TrackTarget::kRotation) {
          const glm::quat* q = quat_values + track.values_offset + k;
          out.rotation = slerp_aligned(q[0], q[1], alpha);
        } else {
          const glm::vec3* v = vec3_values + track.values_offset + k;
          (track.target == TrackTarget::kTranslation ? out.translation : out.scale) = v[0] + (v[1] - v[0]) * alpha;
        }
        continue;
      }
    }
    const Segment seg = locate(times + track.times_offset, track.key_count, t, cursors[i]);
    Transform& out = out_local[static_cast<std::size_t>(track.joint)];
    switch (track.target) {
      case TrackTarget::kTranslation:
        out.translation = sample_vec3(track, seg, vec3_values + track.values_offset);
        break;
      case TrackTarget::kScale:
        out.scale = sample_vec3(track, seg, vec3_values + track.values_offset);
        break;
      case TrackTarget::kRotation:
        out.rotation = sample_quat(track, seg, quat_values + track.values_offset);
        break;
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
