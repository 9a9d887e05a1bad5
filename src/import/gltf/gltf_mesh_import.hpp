// glTF import, the mesh half: primitives (attributes, influence sets, indices in any triangle
// mode, morph targets) merged into one Mesh per node, default morph weights, materials and
// images. The node, skin and clip half is gltf_importer.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "gltf_accessor.hpp"
#include "sinew/import/asset.hpp"

namespace sinew::gltf {

// "nodes[3] 'Hips'" (the name when there is one), for messages.
inline std::string index_name(const char* array, std::size_t i, const std::string& name) {
  std::string s = std::string(array) + "[" + std::to_string(i) + "]";
  if (!name.empty()) s += " '" + name + "'";
  return s;
}

struct NodeMap {
  std::vector<int> parents;                // per glTF node
  std::vector<JointIndex> joint_of_node;   // per glTF node: skeleton joint or kNoJoint
};

std::optional<Error> import_meshes(const tinygltf::Model& model, const NodeMap& map, const std::string& path,
                                   ReadContext& reads, Asset& asset);
void import_materials(const tinygltf::Model& model, const std::string& path, const ImportLimits& limits, Asset& asset);

}  // namespace sinew::gltf
