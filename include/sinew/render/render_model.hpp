// RenderModel: a character's meshes, materials and textures on the GPU, made by Renderer::upload.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "sinew/render/gl_object.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/skin.hpp"
#include "sinew/runtime/skin_dqs.hpp"

namespace sinew::render {

// One mesh: one vertex array, one vertex buffer holding the attributes in blocks (positions,
// normals, UVs, joints, weights) and one index buffer; one draw per submesh.
struct MeshBuffers {
  GlObject vertex_array;
  GlObject vertex_buffer;
  GlObject index_buffer;
  std::uint32_t vertex_count = 0;
  std::size_t normals_offset_bytes = 0;  // where the normal block starts in vertex_buffer
  std::vector<Submesh> submeshes;         // validated: every range lies inside the index buffer
  int skin = -1;                          // into RenderModel::skins(), -1 = rigid
  JointIndex rigid_joint = kNoJoint;
  // The CPU skinning path: bind-space data and the influence sets as stored, and the buffer's
  // current contents (bind pose for the GPU path, or the last CPU-skinned pose).
  std::vector<glm::vec3> bind_positions;
  std::vector<glm::vec3> bind_normals;
  std::vector<InfluenceSet> influences;
  std::vector<glm::vec3> skinned_positions;
  std::vector<glm::vec3> skinned_normals;
  bool buffer_holds_bind_pose = true;
  // Morph targets: the weights the next draws use (the mesh's defaults until
  // RenderModel::set_morph_weights), the displacements in a buffer texture for the GPU path
  // (0 when the context's texture buffers are too small for them) and on the CPU for the CPU
  // path, which also serves draws with more than 32 non-zero weights.
  std::vector<MorphTarget> morph_targets;
  std::vector<float> morph_weights;
  GlObject morph_buffer;
  GlObject morph_texture;
  std::vector<glm::vec3> morphed_positions;
  std::vector<glm::vec3> morphed_normals;
};

struct MaterialState {
  glm::vec4 base_color_factor{1.0f};  // linear RGBA
  unsigned int texture = 0;           // sRGB texture name: the model's, or a renderer fallback
  bool double_sided = false;
};

// Owns GL objects of the context it was uploaded on; destroy it before that context and before
// the Renderer that made it (materials borrow the renderer's fallback textures).
class RenderModel {
 public:
  std::span<const MeshBuffers> meshes() const { return meshes_; }
  std::span<const MaterialState> materials() const { return materials_; }
  std::span<const Skin> skins() const { return skins_; }
  // What upload skipped or repaired, each naming the mesh, material or image.
  std::span<const std::string> warnings() const { return warnings_; }
  std::size_t draw_count() const;
  // The morph weights of mesh `mesh` for the next draws (one per target; extra values are
  // ignored, missing ones are 0). No allocation.
  void set_morph_weights(std::size_t mesh, std::span<const float> weights);

 private:
  friend class Renderer;
  std::vector<MeshBuffers> meshes_;
  std::vector<MaterialState> materials_;  // one per model material, then the default material
  std::vector<GlObject> textures_;         // one per usable image (0 where it was not usable)
  std::vector<Skin> skins_;
  std::vector<std::vector<glm::mat4>> palettes_;             // per skin, scratch for draw_model
  std::vector<std::span<const glm::mat4>> palette_views_;  // per skin, the palette a draw uses
  // Per skin, for dual-quaternion draws: the palette's dual quaternions, and the same packed for
  // the vertex shader (shader_sources.cpp, one mat4 per joint); sized at upload.
  std::vector<std::vector<DualQuatJoint>> dual_quat_palettes_;
  std::vector<std::vector<glm::mat4>> packed_dual_quat_palettes_;
  std::vector<bool> palette_has_stretch_;  // per skin: some joint of the last DQS palette is not rigid
  std::vector<std::string> warnings_;
};

// Sets every mesh's morph weights to what `clip` gives at `time_s` (morph_weights_at), or to the
// meshes' defaults when `clip` is null. `model` was uploaded from `meshes`. For tools: allocates
// scratch when the clip animates weights.
void set_clip_morph_weights(RenderModel& model, std::span<const Mesh> meshes, const Clip* clip, float time_s);

}  // namespace sinew::render
