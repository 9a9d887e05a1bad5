// q^w for a unit quaternion, computed apart from the runtime (the tests' reference for additive
// rotations, docs/graph-format.md "Additive"): w times q's angle about its axis, q taken with w >= 0.
#pragma once

#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace sinew::graph::test {

inline glm::quat power(glm::quat q, float w) {
  if (q.w < 0.0f) q = -q;
  const float v = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (v == 0.0f) return {1, 0, 0, 0};
  const float h = std::atan2(v, q.w);
  const float k = std::sin(w * h) / v;
  return {std::cos(w * h), q.x * k, q.y * k, q.z * k};
}

}  // namespace sinew::graph::test
