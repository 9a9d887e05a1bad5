// Turning a runtime Mesh into MeshBuffers: validation and repair, then one VAO/VBO/EBO.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "sinew/render/render_model.hpp"
#include "sinew/runtime/mesh.hpp"

namespace sinew::render::detail {

// `skin_joint_count` is the size of the mesh's skin (0 when the mesh is rigid or its skin is
// missing); `material_count` the number of model materials (others fall back to the default).
// Repairs are appended to `warnings`, each naming the mesh.
// `max_texture_buffer_texels` bounds the morph targets' buffer texture (GL_MAX_TEXTURE_BUFFER_SIZE).
MeshBuffers upload_mesh(const Mesh& mesh, std::size_t skin_joint_count, std::size_t material_count,
                        std::size_t max_texture_buffer_texels, std::vector<std::string>& warnings);

// The GL state a submesh draws with: its material (the model's last, the default, when it has
// none) as the base colour factor at uniform `base_color_factor_location` and the base colour
// texture on kBaseColorTextureUnit, and back faces culled unless the material is double-sided.
// Shared by the Renderer's draws and the crowd's.
void use_submesh_material(std::span<const MaterialState> materials, const Submesh& submesh,
                          int base_color_factor_location);

// Area-weighted vertex normals of a triangle list (for meshes that come without normals).
std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<std::uint32_t>& indices);

}  // namespace sinew::render::detail
