// FBX, COLLADA, BVH and the other formats Assimp reads, into the same Asset as the glTF path:
// seconds, parents-first joints, unit quaternions, at most 4 influences summing to 1 per vertex.
//
// Untrusted files (docs/import-limits.md, "Assimp formats"): assimp_precheck* scan the bytes
// first (nesting, declared counts, the values Assimp 5.2.5 asserts on); then, unless
// ImportOptions::assimp_in_child_process is off, the whole import runs once in a child process
// (assimp_sandbox) and only a child's success lets this process run it; assimp_scene_check
// checks what Assimp returns before the conversion indexes into it.
//
// Choices, with their reasons:
// - Post-processing: Triangulate (Sinew draws triangles); JoinIdenticalVertices (FBX and COLLADA
//   arrive with one vertex per face corner); GenSmoothNormals (only meshes without normals);
//   FlipUVs (UV origin top-left, as in glTF, which Image rows and the renderer use);
//   ValidateDataStructure (a corrupt file becomes an error, not a crash). Not LimitBoneWeights:
//   it drops influences without telling; this file keeps the 4 largest itself and warns. Not
//   OptimizeGraph / PreTransformVertices: they remove the nodes the skeleton is made of.
// - AI_CONFIG_IMPORT_NO_SKELETON_MESHES: for BVH Assimp would otherwise invent a stick-figure mesh
//   whose bones are every node; it is not in the file.
// - AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES: COLLADA nodes keep their `name` ("mixamorig:Hips")
//   rather than their XML id ("mixamorig_Hips"); bones and channels follow.
// - FBX pivots: AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS = false, so Assimp bakes translation, pivots,
//   offsets and pre/post rotation into one node and one animation channel. With pivots preserved,
//   Assimp 5.2.5 puts pre-rotation into helper nodes but also bakes it into the real node's
//   channel (its NeedsComplexTransformationChain skips pre/post rotation, assimp issue #5759), so a
//   naive product of helpers and channels applies the rest translation and pre-rotation twice.
//   Where a file animates pivot components, Assimp names channels after helper nodes even when it
//   made none (assimp issue #1068); such a file is imported again with pivots preserved and the
//   helper chain is folded here (static helpers multiplied into the real node's rest transform,
//   animated helpers resampled at the union of their key times).
// - Ticks: key times are ticks / aiAnimation::mTicksPerSecond, 25 ticks per second when the file
//   gives 0 (Assimp's own fallback, aiAnimation docs). Key times stay relative to time 0.
// - Duration: the last key, at least mDuration ticks (an FBX take can outlast its keys); for BVH
//   one frame time longer than the last key, i.e. frames x frame time as the file counts it.
// - Skins: vertices stay in the aiMesh's space and inverse_bind = aiBone::mOffsetMatrix, so
//   palette * vertex is in model space (for COLLADA the bind shape matrix is in the offsets, and a
//   skinned mesh lands where its skin says, not where its node is). The rest pose is the nodes'
//   transforms, the pose the file was saved in, which can differ from the bind pose the offsets
//   hold (PabLocomotion skeleton.fbx has 30 finger joints curled). Vertices with no weight get the
//   mesh node as an extra skin joint with an identity inverse bind, so they stay rigid with it.
// - Units and axes are the file's, after Assimp's up-axis handling in the root node (FBX
//   PabLocomotion is in centimetres).
#include "assimp_importer.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "assimp_convert.hpp"
#include "assimp_precheck.hpp"
#include "assimp_sandbox.hpp"
#include "assimp_scene_check.hpp"
#include "image_decode.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace assimp_detail {
namespace {

constexpr unsigned kPostProcess = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_FlipUVs |
                                  aiProcess_ValidateDataStructure;

Result<NodeTable> flatten(const aiNode* root, const std::string& path, const ImportLimits& limits) {
  NodeTable table;
  std::vector<std::pair<const aiNode*, int>> stack{{root, -1}};
  while (!stack.empty()) {
    auto [node, parent] = stack.back();
    stack.pop_back();
    if (node == nullptr) return Error{path + ": the node tree has an empty child entry"};
    if (table.nodes.size() >= limits.max_nodes) {
      return Error{path + ": more than " + std::to_string(limits.max_nodes) + " nodes (limit max_nodes)"};
    }
    if (node->mNumMeshes > 0 && node->mMeshes == nullptr) {
      return Error{path + ": node " + quoted(node->mName) + " has " + std::to_string(node->mNumMeshes) + " meshes and no mesh list"};
    }
    if (node->mNumChildren > 0 && node->mChildren == nullptr) {
      return Error{path + ": node " + quoted(node->mName) + " has " + std::to_string(node->mNumChildren) + " children and no child list"};
    }
    const int index = static_cast<int>(table.nodes.size());
    const std::string name = node->mName.C_Str();
    table.nodes.push_back({node, parent, helper_owner(name).has_value()});
    table.by_name.emplace(name, index);
    for (unsigned c = node->mNumChildren; c-- > 0;) stack.emplace_back(node->mChildren[c], index);
  }
  return table;
}


// Which nodes become joints: bones, animated nodes and mesh nodes with their ancestors, and the
// nodes below bones or animated nodes (FBX Nub / _end nodes, BVH End Sites, attachments), so that
// the last bone of each chain has an end. With ImportOptions::all_nodes, every node (lights and
// cameras too). Helpers never become joints.
std::vector<char> select_nodes(const aiScene& scene, const NodeTable& table, bool all_nodes) {
  const std::size_t n = table.nodes.size();
  std::vector<char> keep(n, all_nodes ? 1 : 0);
  std::vector<char> seed(n, 0);  // bones and animated nodes
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const int node = table.real_node(mesh->mBones[b]->mName.C_Str());
      if (node >= 0) seed[static_cast<std::size_t>(node)] = 1;
    }
  }
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation* anim = scene.mAnimations[a];
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
      const int node = table.real_node(anim->mChannels[c]->mNodeName.C_Str());
      if (node >= 0) seed[static_cast<std::size_t>(node)] = 1;
    }
  }
  std::vector<char> below_seed(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int p = table.nodes[i].parent;
    below_seed[i] = seed[i] || (p >= 0 && below_seed[static_cast<std::size_t>(p)]);
    const bool wanted = below_seed[i] || table.nodes[i].node->mNumMeshes > 0;
    if (!wanted) continue;
    for (int a = static_cast<int>(i); a >= 0 && !keep[static_cast<std::size_t>(a)]; a = table.nodes[static_cast<std::size_t>(a)].parent) {
      keep[static_cast<std::size_t>(a)] = 1;
    }
  }
  return keep;
}

// Assimp makes at most a dozen pivot helpers per FBX node; a longer run of them is refused so
// that collecting the run above each node stays linear overall.
constexpr std::size_t kMaxHelpersInARow = 32;

Result<Skeleton> build_skeleton(const NodeTable& table, const std::vector<char>& keep, const std::string& path,
                                const ImportLimits& limits, JointMap& map) {
  const std::size_t max_joints = std::min(limits.max_joints, kMaxJoints);
  const std::size_t n = table.nodes.size();
  map.joint_of_node.assign(n, kNoJoint);
  map.helpers_above.assign(n, {});
  std::vector<JointIndex> parents;
  std::vector<std::string> names;
  std::vector<Transform> rest;
  for (std::size_t i = 0; i < n; ++i) {
    const SceneNode& sn = table.nodes[i];
    if (!keep[i] || sn.helper) continue;
    if (parents.size() >= max_joints) {
      return Error{path + ": node " + quoted(sn.node->mName) + " would be joint " + std::to_string(max_joints + 1) + ", more than " +
                   std::to_string(max_joints) + " (limit max_joints)"};
    }
    int p = sn.parent;
    std::vector<int>& helpers = map.helpers_above[i];
    while (p >= 0 && table.nodes[static_cast<std::size_t>(p)].helper) {
      if (helpers.size() == kMaxHelpersInARow) {
        return Error{path + ": node " + quoted(sn.node->mName) + " has more than " + std::to_string(kMaxHelpersInARow) +
                     " FBX pivot helper nodes in a row above it"};
      }
      helpers.push_back(p);
      p = table.nodes[static_cast<std::size_t>(p)].parent;
    }
    std::reverse(helpers.begin(), helpers.end());  // top first
    glm::mat4 local(1.0f);
    for (int h : helpers) {
      const aiMatrix4x4& m = table.nodes[static_cast<std::size_t>(h)].node->mTransformation;
      if (!finite(m)) return Error{path + ": node " + quoted(table.nodes[static_cast<std::size_t>(h)].node->mName) + " has a non-finite transform"};
      local = local * to_glm(m);
    }
    if (!finite(sn.node->mTransformation)) return Error{path + ": node " + quoted(sn.node->mName) + " has a non-finite transform"};
    local = local * to_glm(sn.node->mTransformation);
    map.joint_of_node[i] = static_cast<JointIndex>(parents.size());
    map.node_of_joint.push_back(static_cast<int>(i));
    parents.push_back(p < 0 ? kNoJoint : map.joint_of_node[static_cast<std::size_t>(p)]);
    names.emplace_back(sn.node->mName.C_Str());
    rest.push_back(transform_from_matrix(local));
  }
  if (parents.empty()) return Error{path + ": the scene has no nodes to make a skeleton of"};
  auto skeleton = Skeleton::create(std::move(parents), std::move(names), std::move(rest));
  if (!skeleton) return Error{path + ": " + skeleton.error().message};
  return skeleton;
}

// ---- Top level -------------------------------------------------------------------------------

// True when a channel names an FBX helper node the scene does not have (assimp issue #1068).
bool animates_missing_helpers(const aiScene& scene, const NodeTable& table) {
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    for (unsigned c = 0; c < scene.mAnimations[a]->mNumChannels; ++c) {
      const std::string name = scene.mAnimations[a]->mChannels[c]->mNodeName.C_Str();
      if (helper_owner(name) && table.find(name) < 0) return true;
    }
  }
  return false;
}

Result<Asset> convert(const aiScene& scene, const std::filesystem::path& file, const ImportOptions& options,
                      const NodeTable& table) {
  const std::string path = file.string();
  Asset asset;
  asset.source = file;
  JointMap map;
  auto skeleton = build_skeleton(table, select_nodes(scene, table, options.all_nodes), path, options.limits, map);
  if (!skeleton) return skeleton.error();
  asset.skeleton = std::move(skeleton.value());
  asset.joint_node.assign(asset.skeleton.joint_count(), -1);
  asset.is_skin_joint.assign(asset.skeleton.joint_count(), false);
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    for (unsigned b = 0; b < scene.mMeshes[m]->mNumBones; ++b) {
      const int node = table.real_node(scene.mMeshes[m]->mBones[b]->mName.C_Str());
      if (node >= 0 && map.joint_of_node[static_cast<std::size_t>(node)] != kNoJoint) {
        asset.is_skin_joint[static_cast<std::size_t>(map.joint_of_node[static_cast<std::size_t>(node)])] = true;
      }
    }
  }
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (auto e = import_clips(scene, table, map, path, ext == ".bvh", asset)) return *e;
  for (std::size_t n = 0; n < table.nodes.size(); ++n) {
    const aiNode& node = *table.nodes[n].node;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      if (node.mMeshes[k] >= scene.mNumMeshes || scene.mMeshes[node.mMeshes[k]] == nullptr) {
        return Error{path + ": node " + quoted(node.mName) + " names mesh " + std::to_string(node.mMeshes[k]) + ", which does not exist"};
      }
      if (map.joint_of_node[n] == kNoJoint) {
        asset.warnings.push_back(path + ": node " + quoted(node.mName) + " is an FBX pivot helper holding a mesh; mesh skipped");
        continue;
      }
      if (auto e = import_mesh(scene, *scene.mMeshes[node.mMeshes[k]], static_cast<int>(n), table, map, path, asset)) return *e;
    }
  }
  import_materials(scene, file, asset);
  return asset;
}

Result<Asset> import_once(const std::filesystem::path& file, const ImportOptions& options, bool preserve_pivots,
                          bool allow_retry) {
  const std::string path = file.string();
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, preserve_pivots);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
  // Read, then post-process: a scene without meshes (BVH, animation-only FBX) must be flagged
  // incomplete first, or ValidateDataStructure rejects it.
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene != nullptr && scene->mNumMeshes == 0) {
    const_cast<aiScene*>(scene)->mFlags |= AI_SCENE_FLAGS_INCOMPLETE;  // the importer's own scene
  }
  if (scene != nullptr) scene = importer.ApplyPostProcessing(kPostProcess);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    // Assimp catches std::bad_alloc and keeps its text; in the sandbox that is the memory limit.
    if (why == "std::bad_alloc") throw std::bad_alloc();
    for (char& c : why) {  // Assimp quotes the bad bytes it met; keep the message printable ASCII
      const auto u = static_cast<unsigned char>(c);
      if (u == '\n' || u == '\r' || u == '\t') c = ' ';
      else if (u < 0x20 || u >= 0x7f) c = '?';
    }
    return Error{path + ": Assimp could not import it: " + (why.empty() ? std::string("unknown error") : why)};
  }
  if (scene->mRootNode == nullptr) return Error{path + ": Assimp found no nodes in it (empty scene)"};
  if (auto e = check_scene(*scene, path, options.limits)) return *e;
  auto table = flatten(scene->mRootNode, path, options.limits);
  if (!table) return table.error();
  if (allow_retry && !preserve_pivots && animates_missing_helpers(*scene, *table)) {
    // Assimp animates pivot helpers it did not make: read it again with them, and fold them here.
    return import_once(file, options, true, false);
  }
  return convert(*scene, file, options, *table);
}

}  // namespace

std::string quoted(const aiString& s) { return "'" + std::string(s.C_Str()) + "'"; }

Result<Asset> convert_scene(const aiScene& scene, const std::filesystem::path& file, const ImportOptions& options) {
  const std::string path = file.string();
  if (scene.mRootNode == nullptr) return Error{path + ": Assimp found no nodes in it (empty scene)"};
  if (auto e = check_scene(scene, path, options.limits)) return *e;
  auto table = flatten(scene.mRootNode, path, options.limits);
  if (!table) return table.error();
  return convert(scene, file, options, *table);
}

Result<Asset> import_with_assimp(const std::filesystem::path& file, const ImportOptions& options,
                                 const Settings& settings) {
  const std::string path = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return Error{path + ": no such file"};
  try {
    if (auto e = precheck_for_assimp(file, options.limits)) return *e;
    if (options.assimp_in_child_process) {
      // The same import, flags and properties in a child first: only if it succeeds does this
      // process run Assimp on the file. The child's own errors are returned as they are.
      const SandboxLimits limits{options.assimp_time_limit_seconds, options.assimp_memory_limit_bytes};
      auto failed = run_in_child(path, limits, [&]() -> std::optional<std::string> {
        auto asset = import_once(file, options, settings.preserve_fbx_pivots, true);
        if (asset.ok()) return std::nullopt;
        return asset.error().message;
      });
      if (failed) return *failed;
    }
    return import_once(file, options, settings.preserve_fbx_pivots, true);
  } catch (const std::bad_alloc&) {
    return Error{path + ": out of memory importing it"};
  } catch (const std::exception& e) {
    return Error{path + ": Assimp could not import it: " + e.what()};
  }
}

}  // namespace assimp_detail

Result<Asset> import_with_assimp(const std::filesystem::path& file, const ImportOptions& options) {
  return assimp_detail::import_with_assimp(file, options, assimp_detail::Settings{});
}

}  // namespace sinew
