// Transform: a translation, rotation and scale in a parent's space (a joint's "local" transform).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace sinew {

// Local (parent-space) TRS. The matrix it stands for is T * R * S: scale first, then rotate,
// then translate. `rotation` is a unit quaternion (glm stores x, y, z, w).
struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
};

// The 4x4 matrix T * R * S of `t`. Expects a unit quaternion.
glm::mat4 matrix_from_transform(const Transform& t);

// Decomposes an affine matrix without shear (as glTF requires of node matrices) into T * R * S.
// A negative determinant is carried by a negative x scale.
Transform transform_from_matrix(const glm::mat4& m);

}  // namespace sinew
