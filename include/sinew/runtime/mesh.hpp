// Mesh, material and image data as plain arrays: what a skinned character is drawn from.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/gtc/type_precision.hpp>

#include "sinew/runtime/skeleton.hpp"

namespace sinew {

// Four influences per vertex: indices into a Skin's joints and their weights.
struct InfluenceSet {
  std::vector<glm::u16vec4> joints;
  std::vector<glm::vec4> weights;
};

// A run of the index buffer drawn with one material (one draw call).
struct Submesh {
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;
  int material = -1;  // index into the asset's materials, -1 = default material
};

// Triangle mesh in bind space. When `skin` >= 0, the vertices are skinned with that skin and the
// influence sets; otherwise the mesh is rigidly attached to skeleton joint `rigid_joint` (or to
// nothing, model space, when that is kNoJoint).
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // empty or one per position
  std::vector<glm::vec2> uv0;      // empty or one per position
  std::vector<InfluenceSet> influences;  // glTF JOINTS_n/WEIGHTS_n as stored
  std::vector<std::uint32_t> indices;    // triangles
  std::vector<Submesh> submeshes;
  int skin = -1;
  JointIndex rigid_joint = kNoJoint;
};

// 8-bit RGBA pixels, rows top to bottom.
struct Image {
  std::string name;  // the file's name or URI, for messages
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;
};

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};  // linear RGBA
  int base_color_texture = -1;        // index into the asset's images, -1 = none
  bool double_sided = false;
};

// The first set's influences limited to the four largest weights over all sets and renormalised to
// sum 1 (what GPU skinning takes). Vertices with no weight get joint 0 with weight 1.
InfluenceSet strongest_four_influences(std::span<const InfluenceSet> sets, std::size_t vertex_count);

// Linear blend skinning on the CPU over any number of influence sets:
// out[v] = sum over sets and components of w * (palette[j] * (v, 1)), weights as stored.
// `out_normals` may be empty; normals use the palette's upper 3x3 and are renormalised.
void skin_vertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                   std::span<const InfluenceSet> sets, std::span<const glm::mat4> palette,
                   std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals);

}  // namespace sinew
