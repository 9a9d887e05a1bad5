#include "sinew/runtime/inertialization.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "rotation_math.hpp"

namespace sinew {
namespace {

using rotation::inverse;
using rotation::normalized;

// Offsets smaller than this (metres, radians, scale units) are no offset.
constexpr float kNoOffset = 1e-7f;

// axis_angle(axis, angle) without libm calls for |angle| <= pi (the usual case: offsets are at most
// pi, growing a little beyond only when the offset was growing at the switch): Taylor series of
// sin to degree 11 and cos to degree 12 in the half angle, within 6e-8 of sin/cos on [-pi/2, pi/2].
glm::quat rotation_about(const glm::vec3& axis, float angle_rad) {
  const float h = 0.5f * angle_rad;
  float s, c;
  if (h >= -1.5707964f && h <= 1.5707964f) {
    const float h2 = h * h;
    s = h * (1.0f + h2 * (-1.0f / 6 + h2 * (1.0f / 120 + h2 * (-1.0f / 5040 + h2 * (1.0f / 362880 + h2 * (-1.0f / 39916800))))));
    c = 1.0f + h2 * (-0.5f + h2 * (1.0f / 24 + h2 * (-1.0f / 720 + h2 * (1.0f / 40320 + h2 * (-1.0f / 3628800 + h2 / 479001600)))));
  } else {
    s = std::sin(h);
    c = std::cos(h);
  }
  return glm::quat(c, axis.x * s, axis.y * s, axis.z * s);
}

InertialChannel vector_channel(const glm::vec3& offset_prev, const glm::vec3& offset, float dt_s, float duration_s,
                               InertialOvershoot overshoot) {
  const float x0 = glm::length(offset);
  if (!(x0 > kNoOffset)) return {};
  const glm::vec3 dir = offset / x0;
  const float x_prev = glm::dot(offset_prev, dir);
  InertialChannel ch = make_inertial_channel(x0, (x0 - x_prev) / dt_s, duration_s, overshoot);
  ch.direction = dir;
  return ch;
}

InertialChannel rotation_channel(const glm::quat& offset_prev_in, const glm::quat& offset_in, float dt_s,
                                 float duration_s, InertialOvershoot overshoot) {
  const glm::quat q0 = rotation::positive_w(offset_in);
  const float v = std::sqrt(q0.x * q0.x + q0.y * q0.y + q0.z * q0.z);
  const float x0 = 2.0f * std::atan2(v, q0.w);
  if (!(x0 > kNoOffset) || !(v > 0.0f)) return {};
  const glm::vec3 axis(q0.x / v, q0.y / v, q0.z / v);
  // The previous offset in q0's hemisphere, its angle measured about q0's axis (the part of it
  // that is a turn about that axis).
  const glm::quat qp = rotation::dot4(offset_prev_in, q0) < 0.0f ? -offset_prev_in : offset_prev_in;
  const float x_prev = 2.0f * std::atan2(qp.x * axis.x + qp.y * axis.y + qp.z * axis.z, qp.w);
  InertialChannel ch = make_inertial_channel(x0, (x0 - x_prev) / dt_s, duration_s, overshoot);
  ch.direction = axis;
  return ch;
}

}  // namespace

InertialChannel make_inertial_channel(float x0, float v0, float duration_s, InertialOvershoot overshoot) {
  assert(x0 >= 0.0f && duration_s > 0.0f);
  InertialChannel ch;
  if (!(x0 > 0.0f)) return ch;
  float t1 = duration_s;
  if (v0 < 0.0f && v0 * t1 < -5.0f * x0) {
    if (overshoot == InertialOvershoot::kShortenDuration) {
      t1 = -5.0f * x0 / v0;
    } else {
      v0 = -5.0f * x0 / t1;
    }
  }
  const float a0 = std::max(0.0f, (-8.0f * v0 * t1 - 20.0f * x0) / (t1 * t1));
  const float t2 = t1 * t1, t3 = t2 * t1, t4 = t3 * t1, t5 = t4 * t1;
  ch.duration_s = t1;
  ch.a = -(a0 * t2 + 6.0f * v0 * t1 + 12.0f * x0) / (2.0f * t5);
  ch.b = (3.0f * a0 * t2 + 16.0f * v0 * t1 + 30.0f * x0) / (2.0f * t4);
  ch.c = -(3.0f * a0 * t2 + 12.0f * v0 * t1 + 20.0f * x0) / (2.0f * t3);
  ch.d = 0.5f * a0;
  ch.e = v0;
  ch.f = x0;
  return ch;
}

void start_inertialization(std::span<const Transform> source_prev, std::span<const Transform> source,
                           std::span<const Transform> target_prev, std::span<const Transform> target, float dt_s,
                           float duration_s, std::span<InertialJoint> out_state, InertialOvershoot overshoot) {
  const std::size_t n = out_state.size();
  assert(source_prev.size() == n && source.size() == n && target_prev.size() == n && target.size() == n);
  assert(dt_s > 0.0f && duration_s > 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const Transform& sp = source_prev[i];
    const Transform& s = source[i];
    const Transform& tp = target_prev[i];
    const Transform& t = target[i];
    InertialJoint& j = out_state[i];
    j.translation = vector_channel(sp.translation - tp.translation, s.translation - t.translation, dt_s, duration_s,
                                   overshoot);
    j.rotation = rotation_channel(normalized(sp.rotation * inverse(tp.rotation)),
                                  normalized(s.rotation * inverse(t.rotation)), dt_s, duration_s, overshoot);
    j.scale = vector_channel(sp.scale - tp.scale, s.scale - t.scale, dt_s, duration_s, overshoot);
  }
}

void apply_inertialization(std::span<const InertialJoint> state, float elapsed_s, std::span<const Transform> target,
                           std::span<Transform> out) {
  const std::size_t n = state.size();
  assert(target.size() == n && out.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    const InertialJoint& j = state[i];
    const Transform& t = target[i];
    Transform o = t;
    const float xt = j.translation.value(elapsed_s);
    if (xt != 0.0f) o.translation += j.translation.direction * xt;
    const float xr = j.rotation.value(elapsed_s);
    if (xr != 0.0f) o.rotation = rotation_about(j.rotation.direction, xr) * t.rotation;  // unit * unit
    const float xs = j.scale.value(elapsed_s);
    if (xs != 0.0f) o.scale += j.scale.direction * xs;
    out[i] = o;
  }
}

}  // namespace sinew
