#include "sinew/runtime/sample_track.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

struct Where {
  std::uint32_t k;  // first key of the interval, or the clamped key
  float alpha;
  float dt;
  bool clamped;
};

Where locate(const float* times, std::uint32_t n, float t) {
  if (n == 1 || !(t > times[0])) return {0, 0.0f, 0.0f, true};
  if (t >= times[n - 1]) return {n - 1, 0.0f, 0.0f, true};
  const auto k = static_cast<std::uint32_t>(std::upper_bound(times, times + n, t) - times) - 1;
  const float dt = times[k + 1] - times[k];
  return {k, dt > 0.0f ? (t - times[k]) / dt : 1.0f, dt, false};
}

template <typename V>
V hermite(const V* keys, std::uint32_t k, float s, float dt) {
  const V& p0 = keys[3 * k + 1];
  const V& m0 = keys[3 * k + 2];
  const V& m1 = keys[3 * (k + 1)];
  const V& p1 = keys[3 * (k + 1) + 1];
  const float s2 = s * s, s3 = s2 * s;
  return (2.0f * s3 - 3.0f * s2 + 1.0f) * p0 + (s3 - 2.0f * s2 + s) * dt * m0 + (-2.0f * s3 + 3.0f * s2) * p1 +
         (s3 - s2) * dt * m1;
}

}  // namespace

glm::vec3 sample_vec3_track(const Clip& clip, const JointTrack& track, float time_s) {
  const float* times = clip.times().data() + track.times_offset;
  const glm::vec3* values = clip.vec3_values().data() + track.values_offset;
  const Where w = locate(times, track.key_count, time_s);
  switch (track.interpolation) {
    case Interpolation::kStep: return values[w.k];
    case Interpolation::kLinear:
      return w.clamped ? values[w.k] : values[w.k] + (values[w.k + 1] - values[w.k]) * w.alpha;
    case Interpolation::kCubicSpline: return w.clamped ? values[3 * w.k + 1] : hermite(values, w.k, w.alpha, w.dt);
  }
  return values[0];
}

glm::quat sample_rotation_track(const Clip& clip, const JointTrack& track, float time_s) {
  const float* times = clip.times().data() + track.times_offset;
  const glm::quat* values = clip.quat_values().data() + track.values_offset;
  const Where w = locate(times, track.key_count, time_s);
  switch (track.interpolation) {
    case Interpolation::kStep: return values[w.k];
    case Interpolation::kLinear: return w.clamped ? values[w.k] : slerp_shortest(values[w.k], values[w.k + 1], w.alpha);
    case Interpolation::kCubicSpline: {
      if (w.clamped) return glm::normalize(values[3 * w.k + 1]);
      return glm::normalize(hermite(values, w.k, w.alpha, w.dt));
    }
  }
  return values[0];
}

const JointTrack* find_track(const Clip& clip, JointIndex joint, TrackTarget target) {
  for (const JointTrack& track : clip.joint_tracks()) {
    if (track.joint == joint && track.target == target) return &track;
  }
  return nullptr;
}

}  // namespace sinew
