// Skins and the skinning palette: the bridge from a model-space pose to skinned vertices.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/runtime/skeleton.hpp"

namespace sinew {

// A set of skeleton joints that deforms a mesh. Vertex joint indices index `joints` (not the
// skeleton). `inverse_bind[k]` takes model-space bind positions into joint k's space.
struct Skin {
  std::string name;
  std::vector<JointIndex> joints;
  std::vector<glm::mat4> inverse_bind;
};

// palette[k] = model[skin.joints[k]] * skin.inverse_bind[k]: the matrix that takes a bind-pose
// vertex to its posed model-space position when fully weighted to joint k.
void compute_skinning_palette(const Skin& skin, std::span<const glm::mat4> model,
                              std::span<glm::mat4> out_palette);

}  // namespace sinew
