// Internal: what the Assimp conversion's files share (assimp_importer.cpp: nodes, skeleton, top
// level; assimp_clips.cpp: animations; assimp_meshes.cpp: meshes and skins). Not installed.
#pragma once

#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "assimp_importer.hpp"

namespace sinew::assimp_detail {

inline constexpr double kDefaultTicksPerSecond = 25.0;
inline constexpr std::string_view kHelperTag = "_$AssimpFbx$_";

inline constexpr std::size_t kMaxInfluences = 4;

// Assimp matrices are row-major with column vectors (a4 b4 c4 = translation); glm is column-major.
inline glm::mat4 to_glm(const aiMatrix4x4& m) {
  return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4,
                   m.c4, m.d4);
}

inline glm::vec3 to_glm(const aiVector3D& v) { return {v.x, v.y, v.z}; }
inline glm::quat to_glm(const aiQuaternion& q) { return glm::quat(q.w, q.x, q.y, q.z); }

inline bool finite(const aiMatrix4x4& m) {
  const ai_real* p = &m.a1;
  return std::all_of(p, p + 16, [](ai_real x) { return std::isfinite(x); });
}

// The real node's name of an FBX helper (`Hips_$AssimpFbx$_PreRotation` -> `Hips`), or nullopt.
inline std::optional<std::string> helper_owner(std::string_view name) {
  const std::size_t at = name.find(kHelperTag);
  if (at == std::string_view::npos) return std::nullopt;
  return std::string(name.substr(0, at));
}

struct SceneNode {
  const aiNode* node = nullptr;
  int parent = -1;  // index into NodeTable::nodes
  bool helper = false;
};

// The node tree flattened in preorder (so parents come first), with names looked up the way
// Assimp does (aiNode::FindNode: the first match in depth-first order).
struct NodeTable {
  std::vector<SceneNode> nodes;
  std::unordered_map<std::string, int> by_name;

  int find(const std::string& name) const {
    auto it = by_name.find(name);
    return it == by_name.end() ? -1 : it->second;
  }
  // The node a bone, channel or helper name stands for once helpers are folded: the helper's owner.
  int real_node(const std::string& name) const {
    if (auto owner = helper_owner(name)) return find(*owner);
    return find(name);
  }
};

struct JointMap {
  std::vector<JointIndex> joint_of_node;  // per table node: its joint, kNoJoint for helpers / dropped
  std::vector<int> node_of_joint;
  // Per table node: the helpers directly above it, top first (folded into its rest transform).
  std::vector<std::vector<int>> helpers_above;
};

// The scene's animations as clips of the skeleton (assimp_clips.cpp).
std::optional<Error> import_clips(const aiScene& scene, const NodeTable& table, const JointMap& map,
                                  const std::string& path, bool is_bvh, Asset& asset);

// One aiMesh under table node `node`, with its skin (assimp_meshes.cpp).
std::optional<Error> import_mesh(const aiScene& scene, const aiMesh& am, int node, const NodeTable& table,
                                 const JointMap& map, const std::string& path, Asset& asset);

}  // namespace sinew::assimp_detail
