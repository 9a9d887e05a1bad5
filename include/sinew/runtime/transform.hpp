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

// Values closer to zero than this are stored as zero by ClipBuilder, Skeleton::create and the
// importers. Files carry components like 3e-25 (exporter noise); products of two such are subnormal
// floats, which cost x86 CPUs a microcode assist per operation (the Fox's Run blended four times
// slower because of them). 1e-15 is far below float precision of any unit-scale value.
inline constexpr float kFlushToZero = 1e-15f;

inline float flush_tiny(float x) { return (x < kFlushToZero && x > -kFlushToZero) ? 0.0f : x; }
inline glm::vec3 flush_tiny(const glm::vec3& v) { return {flush_tiny(v.x), flush_tiny(v.y), flush_tiny(v.z)}; }
inline glm::quat flush_tiny(const glm::quat& q) {
  return glm::quat(flush_tiny(q.w), flush_tiny(q.x), flush_tiny(q.y), flush_tiny(q.z));
}
inline glm::mat4 flush_tiny(const glm::mat4& m) {
  glm::mat4 out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c][r] = flush_tiny(m[c][r]);
  return out;
}
inline Transform flush_tiny(const Transform& t) {
  return {flush_tiny(t.translation), flush_tiny(t.rotation), flush_tiny(t.scale)};
}

}  // namespace sinew
