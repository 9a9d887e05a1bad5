// A Transform as a double-precision matrix, for the error metrics (clip_error.cpp and the
// compressor's descent) that must not add float rounding of their own. Internal to the runtime.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "sinew/runtime/transform.hpp"

namespace sinew::detail {

// T * R * S in double precision.
inline glm::dmat4 dmatrix_from_transform(const Transform& t) {
  const glm::dquat q(static_cast<double>(t.rotation.w), static_cast<double>(t.rotation.x),
                     static_cast<double>(t.rotation.y), static_cast<double>(t.rotation.z));
  glm::dmat4 m(glm::mat3_cast(q));
  m[0] *= static_cast<double>(t.scale.x);
  m[1] *= static_cast<double>(t.scale.y);
  m[2] *= static_cast<double>(t.scale.z);
  m[3] = glm::dvec4(glm::dvec3(t.translation), 1.0);
  return m;
}

}  // namespace sinew::detail
