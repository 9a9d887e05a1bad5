// Internal: root motion of bound clips (root_motion.cpp); the rules are in docs/graph-format.md.
#pragma once

#include <cstdint>
#include <span>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::graph::detail {

// Twist about +Y of a rotation, in radians.
double yaw_of(const glm::quat& q);
// The joint's model-space position and yaw for its local transform (ancestors at rest).
void joint_model(const BoundRootMotion& rm, const Transform& local, glm::dvec3& position, double& yaw);
// F(t): the ground frame of the root at a model-space position and yaw, relative to clip time 0.
GroundFrame frame_of(const BoundRootMotion& rm, const glm::dvec3& position, double yaw);
GroundFrame frame_at(const Clip& clip, const BoundRootMotion& rm, std::span<const Transform> rest_local, double time_s);
// F(from)^-1 * cycle^wraps * F(to), as a RootMotion (yaw wrapped to (-pi, pi]).
RootMotion delta_between(const GroundFrame& from, const GroundFrame& to, const GroundFrame& cycle, std::int64_t wraps);
// The extracted delta of a clip played from clip time `from_s` to `to_s` across `wraps` loop
// cycles (signed: negative when playing backwards). Zero unless the mode is kExtract.
RootMotion clip_delta(const Clip& clip, const BoundRootMotion& rm, std::span<const Transform> rest_local,
                      double from_s, double to_s, std::int64_t wraps);
// Takes F(t) out of the root joint of a sampled pose (modes kInPlace and kExtract).
void remove_root_motion(const BoundRootMotion& rm, std::span<Transform> pose);

}  // namespace sinew::graph::detail
