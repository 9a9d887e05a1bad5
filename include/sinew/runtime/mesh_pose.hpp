// One mesh's vertices at a pose, computed on the CPU: the reference `sinew pose --vertices` and
// Python's Asset.skinned_vertices both report (morph targets, then skinning or rigid placement).
#pragma once

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/skin.hpp"
#include "sinew/runtime/skin_dqs.hpp"

namespace sinew {

class Clip;

// Buffers mesh_vertices_at grows as needed; reuse one across calls to allocate only on growth.
struct MeshPoseScratch {
  std::vector<glm::mat4> palette;
  std::vector<DualQuatJoint> dual_quat_palette;
  std::vector<glm::vec3> morphed;
  std::vector<float> morph_weights;
};

// `mesh`'s bind positions at a pose, in model space, into `out` (one per position): with
// `morph_clip`, first morphed by that clip's weights at `time_s` (morph_weights_at; a mesh without
// targets is left as it is); then, with `skin` (the mesh's), skinned over all its influence sets
// by `model_from_joint` (one model-space matrix per skeleton joint) with `method` (linear blend
// or dual-quaternion skinning, skin_dqs.hpp); without, placed by its rigid joint's matrix, or left
// in model space when it has none. For tools: allocates scratch.
void mesh_vertices_at(const Mesh& mesh, const Skin* skin, std::span<const glm::mat4> model_from_joint,
                      const Clip* morph_clip, float time_s, MeshPoseScratch& scratch, std::span<glm::vec3> out,
                      SkinningMethod method = SkinningMethod::kLinear);

}  // namespace sinew
