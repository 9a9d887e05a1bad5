#include "sinew/runtime/transform.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace sinew {

glm::mat4 matrix_from_transform(const Transform& t) {
  const glm::quat& q = t.rotation;
  const float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  glm::mat4 m;
  m[0] = glm::vec4(1.0f - 2.0f * (yy + zz), 2.0f * (xy + wz), 2.0f * (xz - wy), 0.0f) * t.scale.x;
  m[1] = glm::vec4(2.0f * (xy - wz), 1.0f - 2.0f * (xx + zz), 2.0f * (yz + wx), 0.0f) * t.scale.y;
  m[2] = glm::vec4(2.0f * (xz + wy), 2.0f * (yz - wx), 1.0f - 2.0f * (xx + yy), 0.0f) * t.scale.z;
  m[3] = glm::vec4(t.translation, 1.0f);
  return m;
}

Transform transform_from_matrix(const glm::mat4& m) {
  Transform t;
  t.translation = glm::vec3(m[3]);
  glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  t.scale = {glm::length(c0), glm::length(c1), glm::length(c2)};
  if (glm::dot(glm::cross(c0, c1), c2) < 0.0f) t.scale.x = -t.scale.x;
  const glm::mat3 r(t.scale.x != 0.0f ? c0 / t.scale.x : glm::vec3(1, 0, 0),
                    t.scale.y != 0.0f ? c1 / t.scale.y : glm::vec3(0, 1, 0),
                    t.scale.z != 0.0f ? c2 / t.scale.z : glm::vec3(0, 0, 1));
  t.rotation = glm::normalize(glm::quat_cast(r));
  return t;
}

}  // namespace sinew
