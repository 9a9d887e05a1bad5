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

// A morph target (glTF 2.0 §3.7.2.2, "Morph Targets"): per-vertex displacements added to the
// bind-space positions and normals, scaled by the target's weight, before skinning.
struct MorphTarget {
  std::string name;                        // glTF mesh.extras.targetNames[i], when the file gives it
  std::vector<glm::vec3> position_deltas;  // empty (the target moves no position) or one per position
  std::vector<glm::vec3> normal_deltas;    // empty or one per position
};

// WeightsTrack::mesh value of a mesh whose morph weights no clip animates.
inline constexpr std::uint32_t kNoMorphTrack = 0xFFFFFFFFu;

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
  std::vector<MorphTarget> morph_targets;
  // One per morph target: the weights when no clip animates them (glTF: the node's `weights`,
  // else the mesh's, else 0).
  std::vector<float> morph_weights;
  // The WeightsTrack::mesh value of the clips' tracks that animate the weights (glTF: the index of
  // the node that instantiates the mesh), or kNoMorphTrack.
  std::uint32_t morph_track = kNoMorphTrack;
};

class Clip;

// The morph weights of `mesh` in `clip` at `time_s` (one per target, into `out`): the clip's
// weights track for mesh.morph_track when it has one with as many weights, else the defaults.
// For tools and rendering: allocates scratch when the clip animates weights.
void morph_weights_at(const Mesh& mesh, const Clip& clip, float time_s, std::span<float> out);

// `positions` (and `normals`, when `out_normals` is not empty and there is one normal per
// position) with morph `targets` applied: p = p0 + sum_t w_t * dp_t, n = n0 + sum_t w_t * dn_t
// (glTF 2.0 §3.7.2.2), `weights` one per target; targets of weight 0 cost nothing. Normals are
// not renormalised here: skin_vertices and the shaders do that after skinning.
void morph_vertices(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                    std::span<const MorphTarget> targets, std::span<const float> weights,
                    std::span<glm::vec3> out_positions, std::span<glm::vec3> out_normals);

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
