// Root motion: ground frames, the delta of a clip between two times, and its removal from a pose.
#include "root_motion_eval.hpp"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "sinew/runtime/sample_track.hpp"

namespace sinew::graph {

GroundFrame compose(const GroundFrame& a, const GroundFrame& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x + s * b.z, a.y + b.y, a.z - s * b.x + c * b.z, a.yaw + b.yaw};
}

GroundFrame inverse(const GroundFrame& f) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  // R(-yaw) (-t)
  return {-(c * f.x - s * f.z), -f.y, -(s * f.x + c * f.z), -f.yaw};
}

GroundFrame power(const GroundFrame& f, std::int64_t n) {
  GroundFrame base = n < 0 ? inverse(f) : f;
  std::uint64_t k = n < 0 ? static_cast<std::uint64_t>(-(n + 1)) + 1 : static_cast<std::uint64_t>(n);
  GroundFrame result;
  while (k != 0) {
    if (k & 1u) result = compose(result, base);
    base = compose(base, base);
    k >>= 1u;
  }
  return result;
}

double wrap_angle(double radians) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(radians, kTwoPi);
  if (a <= -std::numbers::pi) a += kTwoPi;
  if (a > std::numbers::pi) a -= kTwoPi;
  return a;
}

void ActorMotion::apply(const RootMotion& delta) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const glm::dvec3 t(delta.translation);
  position += glm::dvec3(c * t.x + s * t.z, t.y, -s * t.x + c * t.z);
  yaw_rad += static_cast<double>(delta.yaw_rad);
}

namespace detail {

double yaw_of(const glm::quat& q) {
  return 2.0 * std::atan2(static_cast<double>(q.y), static_cast<double>(q.w));
}

GroundFrame frame_of(const BoundRootMotion& rm, const glm::dvec3& position, double yaw) {
  const auto ground = [&](const glm::dvec3& p) { return glm::dvec3(p.x, rm.extract_vertical ? p.y : 0.0, p.z); };
  const glm::dvec3 now = ground(position);
  const glm::dvec3 start = ground(rm.start_position);
  const double turn = rm.extract_yaw ? wrap_angle(yaw - rm.start_yaw) : 0.0;
  const GroundFrame to_now{now.x, now.y, now.z, turn};
  const GroundFrame from_start{-start.x, -start.y, -start.z, 0.0};
  return compose(to_now, from_start);
}

void joint_model(const BoundRootMotion& rm, const Transform& local, glm::dvec3& position, double& yaw) {
  const glm::vec4 p = rm.ancestors * glm::vec4(local.translation, 1.0f);
  position = glm::dvec3(p.x, p.y, p.z);
  yaw = yaw_of(rm.ancestors_rotation * local.rotation);
}

GroundFrame frame_at(const Clip& clip, const BoundRootMotion& rm, std::span<const Transform> rest_local, double time_s) {
  Transform local = rest_local[rm.joint];
  const auto t = static_cast<float>(time_s);
  if (rm.translation != nullptr) local.translation = sample_vec3_track(clip, *rm.translation, t);
  if (rm.rotation != nullptr) local.rotation = sample_rotation_track(clip, *rm.rotation, t);
  glm::dvec3 position;
  double yaw = 0.0;
  joint_model(rm, local, position, yaw);
  return frame_of(rm, position, yaw);
}

RootMotion delta_between(const GroundFrame& from, const GroundFrame& to, const GroundFrame& cycle, std::int64_t wraps) {
  const GroundFrame d = compose(compose(inverse(from), power(cycle, wraps)), to);
  RootMotion out;
  out.translation = glm::vec3(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  out.yaw_rad = static_cast<float>(wrap_angle(d.yaw));
  return out;
}

RootMotion clip_delta(const Clip& clip, const BoundRootMotion& rm, std::span<const Transform> rest_local,
                      double from_s, double to_s, std::int64_t wraps) {
  if (rm.mode != RootMotionMode::kExtract || rm.joint == kNoJoint) return {};
  return delta_between(frame_at(clip, rm, rest_local, from_s), frame_at(clip, rm, rest_local, to_s), rm.cycle, wraps);
}

void remove_root_motion(const BoundRootMotion& rm, std::span<Transform> pose) {
  if (rm.mode == RootMotionMode::kNone || rm.joint == kNoJoint) return;
  Transform& local = pose[rm.joint];
  glm::dvec3 position;
  double yaw = 0.0;
  joint_model(rm, local, position, yaw);
  const GroundFrame f = inverse(frame_of(rm, position, yaw));
  // local' = P^-1 F^-1 P local, with P the ancestors (a rotation, translation and uniform scale).
  const auto turn = static_cast<float>(f.yaw);
  glm::mat4 g(1.0f);
  g = glm::translate(g, glm::vec3(static_cast<float>(f.x), static_cast<float>(f.y), static_cast<float>(f.z)));
  g = glm::rotate(g, turn, glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::mat4 in_parent = rm.inverse_ancestors * g * rm.ancestors;
  local.translation = glm::vec3(in_parent * glm::vec4(local.translation, 1.0f));
  const glm::quat yaw_q = glm::angleAxis(turn, glm::vec3(0.0f, 1.0f, 0.0f));
  local.rotation = glm::normalize(glm::inverse(rm.ancestors_rotation) * yaw_q * rm.ancestors_rotation * local.rotation);
}

}  // namespace detail
}  // namespace sinew::graph
