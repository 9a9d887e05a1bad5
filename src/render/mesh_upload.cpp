#include "mesh_upload.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <numeric>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "morph_buffer.hpp"
#include "shader_sources.hpp"

namespace sinew::render::detail {
namespace {

std::string mesh_label(const Mesh& mesh) {
  return "mesh '" + (mesh.name.empty() ? std::string("(unnamed)") : mesh.name) + "'";
}

// Zeroes the weight of every influence naming a joint outside the skin; returns how many.
std::size_t drop_joints_outside_skin(InfluenceSet& set, std::size_t skin_joint_count) {
  std::size_t dropped = 0;
  for (std::size_t v = 0; v < set.joints.size(); ++v) {
    for (int k = 0; k < 4; ++k) {
      if (set.joints[v][k] >= skin_joint_count) {
        set.joints[v][k] = 0;
        if (v < set.weights.size() && set.weights[v][k] != 0.0f) ++dropped;
        if (v < set.weights.size()) set.weights[v][k] = 0.0f;
      }
    }
  }
  return dropped;
}

std::vector<std::uint32_t> checked_indices(const Mesh& mesh, std::vector<std::string>& warnings) {
  const auto vertex_count = static_cast<std::uint32_t>(mesh.positions.size());
  std::vector<std::uint32_t> indices = mesh.indices;
  if (indices.empty()) {
    indices.resize(vertex_count - vertex_count % 3);
    std::iota(indices.begin(), indices.end(), 0u);
  }
  std::size_t bad = 0;
  for (std::uint32_t& index : indices) {
    if (index >= vertex_count) {
      index = 0;
      ++bad;
    }
  }
  if (bad > 0) {
    warnings.push_back(mesh_label(mesh) + ": " + std::to_string(bad) +
                       " indices past its vertices were replaced by 0");
  }
  return indices;
}

std::vector<Submesh> checked_submeshes(const Mesh& mesh, std::size_t index_count,
                                       std::size_t material_count,
                                       std::vector<std::string>& warnings) {
  std::vector<Submesh> submeshes = mesh.submeshes;
  if (submeshes.empty()) submeshes.push_back({0, static_cast<std::uint32_t>(index_count), -1});
  for (Submesh& submesh : submeshes) {
    if (submesh.first_index > index_count ||
        submesh.index_count > index_count - submesh.first_index) {
      warnings.push_back(mesh_label(mesh) + ": submesh range [" +
                         std::to_string(submesh.first_index) + ", +" +
                         std::to_string(submesh.index_count) + ") is clipped to its " +
                         std::to_string(index_count) + " indices");
      submesh.first_index = std::min<std::uint32_t>(submesh.first_index,
                                                    static_cast<std::uint32_t>(index_count));
      submesh.index_count = static_cast<std::uint32_t>(index_count) - submesh.first_index;
    }
    if (submesh.material >= static_cast<int>(material_count)) {
      warnings.push_back(mesh_label(mesh) + ": material " + std::to_string(submesh.material) +
                         " does not exist; the default material is used");
      submesh.material = -1;
    }
  }
  return submeshes;
}

template <typename T>
std::size_t append_block(std::vector<std::uint8_t>& bytes, const std::vector<T>& values) {
  const std::size_t offset = bytes.size();
  const auto* first = reinterpret_cast<const std::uint8_t*>(values.data());
  bytes.insert(bytes.end(), first, first + values.size() * sizeof(T));
  return offset;
}

const void* byte_offset(std::size_t offset) {
  return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset));
}

}  // namespace

std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<std::uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::vec3& a = positions[indices[i]];
    const glm::vec3 face = glm::cross(positions[indices[i + 1]] - a, positions[indices[i + 2]] - a);
    for (std::size_t k = 0; k < 3; ++k) normals[indices[i + k]] += face;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return normals;
}

MeshBuffers upload_mesh(const Mesh& mesh, std::size_t skin_joint_count, std::size_t material_count,
                        std::size_t max_texture_buffer_texels, std::vector<std::string>& warnings) {
  MeshBuffers buffers;
  const std::size_t vertex_count = mesh.positions.size();
  buffers.vertex_count = static_cast<std::uint32_t>(vertex_count);
  buffers.skin = skin_joint_count > 0 ? mesh.skin : -1;
  buffers.rigid_joint = mesh.rigid_joint;
  const std::vector<std::uint32_t> indices = checked_indices(mesh, warnings);
  buffers.submeshes = checked_submeshes(mesh, indices.size(), material_count, warnings);

  buffers.bind_positions = mesh.positions;
  if (mesh.normals.size() == vertex_count) {
    buffers.bind_normals = mesh.normals;
  } else {
    if (!mesh.normals.empty()) {
      warnings.push_back(mesh_label(mesh) + ": normal count differs from its vertex count; "
                         "smooth normals are computed instead");
    }
    buffers.bind_normals = smooth_normals(mesh.positions, indices);
  }

  std::vector<std::uint8_t> bytes;
  const std::size_t positions_offset = append_block(bytes, buffers.bind_positions);
  buffers.normals_offset_bytes = append_block(bytes, buffers.bind_normals);
  const bool has_uv = mesh.uv0.size() == vertex_count;
  const std::size_t uv_offset = has_uv ? append_block(bytes, mesh.uv0) : 0;
  std::size_t joints_offset = 0;
  std::size_t weights_offset = 0;
  if (buffers.skin >= 0) {
    buffers.influences = mesh.influences;
    std::size_t dropped = 0;
    for (InfluenceSet& set : buffers.influences) {
      set.joints.resize(vertex_count, glm::u16vec4(0));
      set.weights.resize(vertex_count, glm::vec4(0.0f));
      dropped += drop_joints_outside_skin(set, skin_joint_count);
    }
    if (dropped > 0) {
      warnings.push_back(mesh_label(mesh) + ": " + std::to_string(dropped) +
                         " influences name joints outside its skin of " +
                         std::to_string(skin_joint_count) + " and were dropped");
    }
    const InfluenceSet four = strongest_four_influences(buffers.influences, vertex_count);
    joints_offset = append_block(bytes, four.joints);
    weights_offset = append_block(bytes, four.weights);
  }

  buffers.vertex_array = GlObject::generate(GlKind::kVertexArray);
  buffers.vertex_buffer = GlObject::generate(GlKind::kBuffer);
  buffers.index_buffer = GlObject::generate(GlKind::kBuffer);
  glBindVertexArray(buffers.vertex_array.get());
  glBindBuffer(GL_ARRAY_BUFFER, buffers.vertex_buffer.get());
  // Dynamic: the CPU skinning path rewrites the position and normal blocks.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(),
               GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers.index_buffer.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(kPositionAttribute);
  glVertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, 0, byte_offset(positions_offset));
  glEnableVertexAttribArray(kNormalAttribute);
  glVertexAttribPointer(kNormalAttribute, 3, GL_FLOAT, GL_FALSE, 0,
                        byte_offset(buffers.normals_offset_bytes));
  if (has_uv) {
    glEnableVertexAttribArray(kUvAttribute);
    glVertexAttribPointer(kUvAttribute, 2, GL_FLOAT, GL_FALSE, 0, byte_offset(uv_offset));
  } else {
    glVertexAttrib2f(kUvAttribute, 0.5f, 0.5f);
  }
  if (buffers.skin >= 0) {
    glEnableVertexAttribArray(kJointsAttribute);
    glVertexAttribIPointer(kJointsAttribute, 4, GL_UNSIGNED_SHORT, 0, byte_offset(joints_offset));
    glEnableVertexAttribArray(kWeightsAttribute);
    glVertexAttribPointer(kWeightsAttribute, 4, GL_FLOAT, GL_FALSE, 0, byte_offset(weights_offset));
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  buffers.morph_targets = mesh.morph_targets;
  std::size_t bad_targets = 0;
  for (MorphTarget& target : buffers.morph_targets) {
    for (std::vector<glm::vec3>* deltas : {&target.position_deltas, &target.normal_deltas}) {
      if (!deltas->empty() && deltas->size() != vertex_count) {
        deltas->clear();
        ++bad_targets;
      }
    }
  }
  if (bad_targets > 0) {
    warnings.push_back(mesh_label(mesh) + ": " + std::to_string(bad_targets) +
                       " morph displacement arrays differ from its vertex count and were dropped");
  }
  buffers.morph_weights.assign(buffers.morph_targets.size(), 0.0f);
  std::copy_n(mesh.morph_weights.begin(), std::min(mesh.morph_weights.size(), buffers.morph_weights.size()),
              buffers.morph_weights.begin());
  MorphTexture morph = upload_morph_targets(buffers.morph_targets, vertex_count, max_texture_buffer_texels);
  buffers.morph_buffer = std::move(morph.buffer);
  buffers.morph_texture = std::move(morph.texture);
  return buffers;
}

void use_submesh_material(std::span<const MaterialState> materials, const Submesh& submesh,
                          int base_color_factor_location) {
  const std::size_t index = submesh.material >= 0 ? static_cast<std::size_t>(submesh.material) : materials.size() - 1;
  const MaterialState& material = materials[index];
  glUniform4fv(base_color_factor_location, 1, glm::value_ptr(material.base_color_factor));
  glActiveTexture(GL_TEXTURE0 + kBaseColorTextureUnit);
  glBindTexture(GL_TEXTURE_2D, material.texture);
  if (material.double_sided) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  }
}

}  // namespace sinew::render::detail
