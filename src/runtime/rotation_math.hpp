// Quaternion and vector helpers shared by the pose operations (internal to sinew::runtime).
// Every formula here is written out in docs/pose-operations.md, section "Conventions".
#pragma once

#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace sinew::rotation {

inline constexpr glm::quat kIdentity{1.0f, 0.0f, 0.0f, 0.0f};

inline float dot4(const glm::quat& a, const glm::quat& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

// q / |q|; the identity for a zero quaternion.
inline glm::quat normalized(const glm::quat& q) {
  const float len2 = dot4(q, q);
  if (!(len2 > 0.0f)) return kIdentity;
  const float inv = 1.0f / std::sqrt(len2);
  return glm::quat(q.w * inv, q.x * inv, q.y * inv, q.z * inv);
}

// Unit conjugate = inverse of a unit quaternion.
inline glm::quat inverse(const glm::quat& q) { return glm::quat(q.w, -q.x, -q.y, -q.z); }

// The same rotation with w >= 0 (angle in [0, pi]).
inline glm::quat positive_w(const glm::quat& q) { return q.w < 0.0f ? glm::quat(-q.w, -q.x, -q.y, -q.z) : q; }

// normalize((1 - t) a + t b'), b' = b or -b, whichever is in a's hemisphere (dot >= 0).
inline glm::quat nlerp_short(const glm::quat& a, const glm::quat& b, float t) {
  const float tb = dot4(a, b) < 0.0f ? -t : t;
  const float ta = 1.0f - t;
  return normalized(glm::quat(ta * a.w + tb * b.w, ta * a.x + tb * b.x, ta * a.y + tb * b.y, ta * a.z + tb * b.z));
}

// Rotation of `angle_rad` about the unit `axis`.
inline glm::quat from_axis_angle(const glm::vec3& axis, float angle_rad) {
  const float s = std::sin(0.5f * angle_rad);
  return glm::quat(std::cos(0.5f * angle_rad), axis.x * s, axis.y * s, axis.z * s);
}

// q^t: the rotation about q's axis by t times q's angle (angle taken in [0, pi], so the short
// way); t may be any real (t = 0 identity, t = 1 q, t = 2 twice, t = -1 the inverse).
inline glm::quat power(const glm::quat& q_in, float t) {
  const glm::quat q = positive_w(q_in);
  const float v = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(v > 0.0f)) return kIdentity;
  const float half = std::atan2(v, q.w);
  const float s = std::sin(t * half) / v;
  return glm::quat(std::cos(t * half), q.x * s, q.y * s, q.z * s);
}

// Shortest-arc rotation taking unit `from` to unit `to`. Opposite vectors turn by pi about an
// axis perpendicular to `from` (the one from the smallest component of `from`).
inline glm::quat from_to(const glm::vec3& from, const glm::vec3& to) {
  const float d = glm::dot(from, to);
  if (d < -1.0f + 1e-6f) {
    const glm::vec3 a = std::abs(from.x) < std::abs(from.y)
                            ? (std::abs(from.x) < std::abs(from.z) ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1))
                            : (std::abs(from.y) < std::abs(from.z) ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1));
    const glm::vec3 axis = glm::normalize(glm::cross(from, a));
    return glm::quat(0.0f, axis.x, axis.y, axis.z);
  }
  const glm::vec3 c = glm::cross(from, to);
  return normalized(glm::quat(1.0f + d, c.x, c.y, c.z));
}

// Angle in radians between unit vectors, via atan2 (precise near 0 and pi).
inline float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Rotation part of an affine matrix: its columns normalised, then converted. Exact for matrices
// with uniform (or no) scale; with non-uniform scale of an ancestor it is the rotation of the
// normalised axes.
inline glm::quat from_matrix(const glm::mat4& m) {
  const glm::vec3 c0 = glm::normalize(glm::vec3(m[0])), c1 = glm::normalize(glm::vec3(m[1])),
                  c2 = glm::normalize(glm::vec3(m[2]));
  return normalized(glm::quat_cast(glm::mat3(c0, c1, c2)));
}

inline glm::vec3 position(const glm::mat4& m) { return glm::vec3(m[3]); }

// The local rotation that turns a joint by `delta_model` in model space (about its own pivot):
// with R its current model rotation and q its local rotation, R = P q for the parent's P, so the
// new local rotation is P^-1 delta R = q R^-1 delta R.
inline glm::quat local_after_model_delta(const glm::quat& local, const glm::quat& model, const glm::quat& delta_model) {
  return normalized(local * (inverse(model) * delta_model * model));
}

}  // namespace sinew::rotation
