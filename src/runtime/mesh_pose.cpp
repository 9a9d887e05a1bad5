#include "sinew/runtime/mesh_pose.hpp"

#include <cstddef>

namespace sinew {

void mesh_vertices_at(const Mesh& mesh, const Skin* skin, std::span<const glm::mat4> model_from_joint,
                      const Clip* morph_clip, float time_s, MeshPoseScratch& scratch, std::span<glm::vec3> out,
                      SkinningMethod method) {
  std::span<const glm::vec3> positions = mesh.positions;
  if (morph_clip != nullptr && !mesh.morph_targets.empty()) {
    scratch.morph_weights.resize(mesh.morph_targets.size());
    morph_weights_at(mesh, *morph_clip, time_s, scratch.morph_weights);
    scratch.morphed.resize(mesh.positions.size());
    morph_vertices(mesh.positions, {}, mesh.morph_targets, scratch.morph_weights, scratch.morphed, {});
    positions = scratch.morphed;
  }
  if (skin != nullptr) {
    scratch.palette.resize(skin->joints.size());
    compute_skinning_palette(*skin, model_from_joint, scratch.palette);
    if (method == SkinningMethod::kDualQuaternion) {
      scratch.dual_quat_palette.resize(skin->joints.size());
      compute_dual_quat_palette(scratch.palette, scratch.dual_quat_palette);
      skin_vertices_dqs(positions, {}, mesh.influences, scratch.dual_quat_palette, out, {});
    } else {
      skin_vertices(positions, {}, mesh.influences, scratch.palette, out, {});
    }
    return;
  }
  const glm::mat4 place =
      mesh.rigid_joint == kNoJoint ? glm::mat4(1.0f) : model_from_joint[static_cast<std::size_t>(mesh.rigid_joint)];
  for (std::size_t v = 0; v < positions.size(); ++v) out[v] = glm::vec3(place * glm::vec4(positions[v], 1.0f));
}

}  // namespace sinew
