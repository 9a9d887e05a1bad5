#include "sinew/runtime/sampler.hpp"

#include "simd4.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace sinew {
namespace {

// Slerp weights without trigonometry: Eberly's series for sin(t theta) / sin(theta) in powers of
// (cos(theta) - 1) ("A Fast and Accurate Algorithm for Computing SLERP", 2011). How many terms
// keep the weights exact to 1e-8 depends on the angle between the keys:
constexpr float kThreeTermsMinCos = 0.9659258f;  // cos 15 deg: keys up to 30 deg apart
constexpr float kFiveTermsMinCos = 0.8660254f;   // cos 30 deg: up to 60 deg
constexpr float kEightTermsMinCos = 0.5f;        // cos 60 deg: up to 120 deg (end-corrected)
// Beyond 120 degrees the series loses precision and the trigonometric form takes over.

// The first N terms for both weights: wa for (1 - t), wb for t. With N = 8 the last term carries
// Eberly's end correction mu, which keeps the truncation error below float precision to 120 deg.
template <int N>
inline void series_weights(float t, float x_minus_1, float& wa, float& wb) {
  static_assert(N >= 1 && N <= 8);
  // u_i = 1 / (i (2i + 1)), v_i = i / (2i + 1), i = 1..8.
  static constexpr float u[8] = {1.0f / 3, 1.0f / 10, 1.0f / 21, 1.0f / 36, 1.0f / 55, 1.0f / 78, 1.0f / 105, 1.0f / 136};
  static constexpr float v[8] = {1.0f / 3, 2.0f / 5, 3.0f / 7, 4.0f / 9, 5.0f / 11, 6.0f / 13, 7.0f / 15, 8.0f / 17};
  constexpr float mu = N == 8 ? 1.85298109240830f : 1.0f;
  const float ta = 1.0f - t, ta2 = ta * ta, tb2 = t * t;
  float ca = (mu * u[N - 1] * ta2 - mu * v[N - 1]) * x_minus_1;
  float cb = (mu * u[N - 1] * tb2 - mu * v[N - 1]) * x_minus_1;
  for (int i = N - 2; i >= 0; --i) {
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

// True when t lies in the cached interval [k, k + 1) or in the next one, stepping k into it: all
// forward playback needs on most frames. Needs n >= 2 and k + 1 < n, which hold for every
// animated track (single-key tracks are constant) because cursors never rest on the last key.
inline bool step_cursor(const float* times, std::uint32_t n, float t, std::uint32_t& k) {
  assert(k + 1 < n);
  if (times[k] <= t && t < times[k + 1]) return true;
  if (k + 2 < n && times[k + 1] <= t && t < times[k + 2]) {
    ++k;
    return true;
  }
  return false;
}

inline Segment interior(const float* times, std::uint32_t k, float t) {
  const float dt = times[k + 1] - times[k];
  return {k, dt > 0.0f ? (t - times[k]) / dt : 1.0f, dt, false};
}

// The segment when step_cursor failed: clamped at either end, or found by search.
inline Segment locate_by_search(const float* times, std::uint32_t n, float t, std::uint32_t& cursor) {
  if (n == 1 || t <= times[0]) return {0, 0.0f, 0.0f, true};
  if (t >= times[n - 1]) return {n - 1, 0.0f, 0.0f, true};
  cursor = find_interval(times, n, t, cursor);
  return interior(times, cursor, t);
}

inline Segment locate(const float* times, std::uint32_t n, float t, std::uint32_t& cursor) {
  if (n > 1 && step_cursor(times, n, t, cursor)) return interior(times, cursor, t);
  return locate_by_search(times, n, t, cursor);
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
  const float x_minus_1 = cos_theta - 1.0f;
  float wa, wb;
  glm::quat out;
  if (cos_theta >= kThreeTermsMinCos) {
    // Nearly every pair of neighbouring keys. The weights are exact to 1e-8, so the result is
    // unit length to float rounding: no renormalising (the same for five terms below).
    series_weights<3>(t, x_minus_1, wa, wb);
    simd::store(&out.x, qa * wa + qb * wb);
    return out;
  }
  if (cos_theta >= kFiveTermsMinCos) {
    series_weights<5>(t, x_minus_1, wa, wb);
    simd::store(&out.x, qa * wa + qb * wb);
    return out;
  }
  if (cos_theta >= kEightTermsMinCos) {
    series_weights<8>(t, x_minus_1, wa, wb);
  } else {
    const float theta = std::acos(cos_theta);
    const float inv_sin = 1.0f / std::sin(theta);
    wa = std::sin((1.0f - t) * theta) * inv_sin;
    wb = std::sin(t * theta) * inv_sin;
  }
  // The end-corrected series and the trigonometric form round more: renormalise.
  const f4 q = qa * wa + qb * wb;
  simd::store(&out.x, q * (1.0f / std::sqrt(simd::dot(q, q))));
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
    const float* kt = times + track.times_offset;
    // Fast path, nearly every track of forward playback: a LINEAR track in its cached interval or
    // the next. Rotation keys are hemisphere-aligned by ClipBuilder, so slerp needs no sign test.
    if (track.interpolation == Interpolation::kLinear) {
      std::uint32_t& k = cursors[i];
      if (step_cursor(kt, track.key_count, t, k)) {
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
    const Segment seg = track.interpolation == Interpolation::kLinear
                            ? locate_by_search(kt, track.key_count, t, cursors[i])  // step_cursor failed
                            : locate(kt, track.key_count, t, cursors[i]);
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
