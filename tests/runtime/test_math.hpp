// Small helpers shared by the runtime tests: named tolerances and quaternion construction.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace sinew::test {

inline constexpr float kFloatTol = 1e-6f;    // results of a few float operations
inline constexpr float kSlerpTol = 2e-6f;    // trig-free slerp against double reference
inline constexpr double kPi = 3.14159265358979323846;

// Unit quaternion for `angle_rad` about the unit axis (x, y, z).
inline glm::quat axis_angle(float angle_rad, float x, float y, float z) {
  const float s = std::sin(angle_rad / 2);
  return glm::quat(std::cos(angle_rad / 2), x * s, y * s, z * s);
}

// Angle in radians between two unit quaternions' rotations, computed in double from the relative
// rotation's vector part (acos of a dot product would lose precision near zero).
inline double rotation_between(const glm::quat& a, const glm::quat& b) {
  const glm::dquat r = glm::conjugate(glm::dquat(a)) * glm::dquat(b);
  const double v = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  return 2.0 * std::atan2(v, std::abs(r.w));
}

}  // namespace sinew::test
