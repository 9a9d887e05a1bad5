#include "sinew/render/bounds.hpp"

#include <algorithm>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "sinew/runtime/skin.hpp"

namespace sinew::render {

void Bounds::extend(const glm::vec3& point) {
  if (empty()) {
    min = max = point;
    return;
  }
  min = glm::min(min, point);
  max = glm::max(max, point);
}

void Bounds::extend(const Bounds& other) {
  if (other.empty()) return;
  extend(other.min);
  extend(other.max);
}

float Bounds::radius() const { return empty() ? 0.0f : 0.5f * glm::length(max - min); }

Bounds Bounds::transformed(const glm::mat4& m) const {
  Bounds out;
  if (empty()) return out;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? max.x : min.x, (corner & 2) ? max.y : min.y,
                      (corner & 4) ? max.z : min.z);
    out.extend(glm::vec3(m * glm::vec4(p, 1.0f)));
  }
  return out;
}

Bounds posed_bounds(const ModelDesc& model, std::span<const glm::mat4> model_from_joint) {
  Bounds bounds;
  std::vector<glm::mat4> palette;
  std::vector<glm::vec3> skinned;
  for (const Mesh& mesh : model.meshes) {
    const bool skinned_mesh = mesh.skin >= 0 && static_cast<std::size_t>(mesh.skin) < model.skins.size();
    if (skinned_mesh) {
      const Skin& skin = model.skins[static_cast<std::size_t>(mesh.skin)];
      const bool covered = std::all_of(skin.joints.begin(), skin.joints.end(), [&](JointIndex j) {
        return j >= 0 && static_cast<std::size_t>(j) < model_from_joint.size();
      });
      if (covered && skin.inverse_bind.size() == skin.joints.size()) {
        palette.resize(skin.joints.size());
        compute_skinning_palette(skin, model_from_joint, palette);
        // The four strongest influences, with indices checked, as the GPU draws them.
        InfluenceSet four = strongest_four_influences(mesh.influences, mesh.positions.size());
        for (auto& joints : four.joints) {
          for (int k = 0; k < 4; ++k) {
            if (joints[k] >= palette.size()) joints[k] = 0;
          }
        }
        skinned.resize(mesh.positions.size());
        skin_vertices(mesh.positions, {}, std::span<const InfluenceSet>(&four, 1), palette, skinned, {});
        for (const glm::vec3& p : skinned) bounds.extend(p);
        continue;
      }
    }
    glm::mat4 model_from_mesh(1.0f);
    if (!skinned_mesh && mesh.rigid_joint != kNoJoint &&
        static_cast<std::size_t>(mesh.rigid_joint) < model_from_joint.size()) {
      model_from_mesh = model_from_joint[static_cast<std::size_t>(mesh.rigid_joint)];
    }
    for (const glm::vec3& p : mesh.positions) bounds.extend(glm::vec3(model_from_mesh * glm::vec4(p, 1.0f)));
  }
  return bounds;
}

}  // namespace sinew::render
