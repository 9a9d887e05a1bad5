// Axis-aligned bounds and the bounds of a posed model, for framing the camera and debug draw.
#pragma once

#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/render/model_desc.hpp"

namespace sinew::render {

struct Bounds {
  glm::vec3 min{1.0f};
  glm::vec3 max{-1.0f};  // min > max: empty

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void extend(const glm::vec3& point);
  void extend(const Bounds& other);
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return max - min; }
  // Radius of the sphere around center() through the corners.
  float radius() const;
  // The bounds of this box's eight corners transformed by `m`.
  Bounds transformed(const glm::mat4& m) const;
};

// Bounds in model space of every mesh of `model` in the pose `model_from_joint` (one matrix per
// skeleton joint): skinned meshes skinned on the CPU, rigid meshes moved by their joint.
Bounds posed_bounds(const ModelDesc& model, std::span<const glm::mat4> model_from_joint);

}  // namespace sinew::render
