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

#include "assimp_precheck.hpp"
#include "assimp_sandbox.hpp"
#include "assimp_scene_check.hpp"
#include "image_decode.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace assimp_detail {
namespace {

constexpr double kDefaultTicksPerSecond = 25.0;
constexpr std::string_view kHelperTag = "_$AssimpFbx$_";
constexpr unsigned kPostProcess = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_FlipUVs |
                                  aiProcess_ValidateDataStructure;
constexpr std::size_t kMaxInfluences = 4;


// Assimp matrices are row-major with column vectors (a4 b4 c4 = translation); glm is column-major.
glm::mat4 to_glm(const aiMatrix4x4& m) {
  return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4,
                   m.c4, m.d4);
}

bool finite(const aiMatrix4x4& m) {
  const ai_real* p = &m.a1;
  return std::all_of(p, p + 16, [](ai_real x) { return std::isfinite(x); });
}

// The real node's name of an FBX helper (`Hips_$AssimpFbx$_PreRotation` -> `Hips`), or nullopt.
std::optional<std::string> helper_owner(std::string_view name) {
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

struct JointMap {
  std::vector<JointIndex> joint_of_node;  // per table node: its joint, kNoJoint for helpers / dropped
  std::vector<int> node_of_joint;
  // Per table node: the helpers directly above it, top first (folded into its rest transform).
  std::vector<std::vector<int>> helpers_above;
};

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

// ---- Clips -----------------------------------------------------------------------------------

struct ClipContext {
  const std::string& path;
  std::string where;  // "FILE: animation 'NAME'"
  double ticks_per_second;
};

std::string channel_where(const ClipContext& ctx, const aiNodeAnim& ch) {
  return ctx.where + " channel " + quoted(ch.mNodeName);
}

template <typename Key>
std::optional<Error> check_key_times(const ClipContext& ctx, const aiNodeAnim& ch, const Key* keys, unsigned count,
                                     const char* what) {
  for (unsigned k = 0; k < count; ++k) {
    if (!std::isfinite(keys[k].mTime)) {
      return Error{channel_where(ctx, ch) + ": " + what + " key " + std::to_string(k) + " has a non-finite time"};
    }
    if (!std::isfinite(static_cast<float>(keys[k].mTime / ctx.ticks_per_second))) {
      return Error{channel_where(ctx, ch) + ": " + what + " key " + std::to_string(k) + " is at " + std::to_string(keys[k].mTime) +
                   " ticks, beyond float seconds at " + std::to_string(ctx.ticks_per_second) + " ticks per second"};
    }
    if (k > 0 && keys[k].mTime < keys[k - 1].mTime) {
      return Error{channel_where(ctx, ch) + ": " + what + " key times decrease at key " + std::to_string(k)};
    }
  }
  return std::nullopt;
}

std::optional<Error> check_channel(const ClipContext& ctx, const aiNodeAnim& ch) {
  if (auto e = check_key_times(ctx, ch, ch.mPositionKeys, ch.mNumPositionKeys, "position")) return e;
  if (auto e = check_key_times(ctx, ch, ch.mRotationKeys, ch.mNumRotationKeys, "rotation")) return e;
  if (auto e = check_key_times(ctx, ch, ch.mScalingKeys, ch.mNumScalingKeys, "scaling")) return e;
  auto bad = [&](const char* what, unsigned k) {
    return Error{channel_where(ctx, ch) + ": " + what + " key " + std::to_string(k) + " is not finite"};
  };
  auto finite3 = [](const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  for (unsigned k = 0; k < ch.mNumPositionKeys; ++k) {
    if (!finite3(ch.mPositionKeys[k].mValue)) return bad("position", k);
  }
  for (unsigned k = 0; k < ch.mNumScalingKeys; ++k) {
    if (!finite3(ch.mScalingKeys[k].mValue)) return bad("scaling", k);
  }
  for (unsigned k = 0; k < ch.mNumRotationKeys; ++k) {
    const aiQuaternion& q = ch.mRotationKeys[k].mValue;
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return bad("rotation", k);
    if (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z < 1e-12f) {
      return Error{channel_where(ctx, ch) + ": rotation key " + std::to_string(k) + " is a zero quaternion"};
    }
  }
  return std::nullopt;
}

float seconds(const ClipContext& ctx, double ticks) { return static_cast<float>(ticks / ctx.ticks_per_second); }

glm::vec3 to_glm(const aiVector3D& v) { return {v.x, v.y, v.z}; }
glm::quat to_glm(const aiQuaternion& q) { return glm::quat(q.w, q.x, q.y, q.z); }

// Key times in seconds and values in glm of one Assimp key list (aiVectorKey or aiQuatKey).
template <typename Key>
auto keys_to_glm(const ClipContext& ctx, const Key* keys, unsigned count, std::vector<float>& times) {
  times.clear();
  std::vector<decltype(to_glm(keys[0].mValue))> values;
  for (unsigned k = 0; k < count; ++k) {
    times.push_back(seconds(ctx, keys[k].mTime));
    values.push_back(to_glm(keys[k].mValue));
  }
  return values;
}

// One channel's keys as LINEAR tracks of `joint`, unchanged.
void add_channel(const ClipContext& ctx, const aiNodeAnim& ch, JointIndex joint, ClipBuilder& builder) {
  std::vector<float> times;
  if (ch.mNumPositionKeys > 0) {
    const auto values = keys_to_glm(ctx, ch.mPositionKeys, ch.mNumPositionKeys, times);
    builder.add_translation(joint, Interpolation::kLinear, times, values);
  }
  if (ch.mNumRotationKeys > 0) {
    const auto values = keys_to_glm(ctx, ch.mRotationKeys, ch.mNumRotationKeys, times);
    builder.add_rotation(joint, Interpolation::kLinear, times, values);
  }
  if (ch.mNumScalingKeys > 0) {
    const auto values = keys_to_glm(ctx, ch.mScalingKeys, ch.mNumScalingKeys, times);
    builder.add_scale(joint, Interpolation::kLinear, times, values);
  }
}

// Linear interpolation of a key list at `ticks`, clamped at the ends (keys sorted).
template <typename Key, typename Mix>
auto sample_keys(const Key* keys, unsigned count, double ticks, Mix mix) {
  if (ticks <= keys[0].mTime || count == 1) return keys[0].mValue;
  if (ticks >= keys[count - 1].mTime) return keys[count - 1].mValue;
  const Key* hi = std::upper_bound(keys, keys + count, ticks, [](double t, const Key& k) { return t < k.mTime; });
  const Key* lo = hi - 1;
  const double span = hi->mTime - lo->mTime;
  const float u = span > 0.0 ? static_cast<float>((ticks - lo->mTime) / span) : 0.0f;
  return mix(lo->mValue, hi->mValue, u);
}

// A node's local matrix at `ticks`: its channel's value where it has keys, else its static value.
glm::mat4 channel_local(const aiNodeAnim* ch, const aiMatrix4x4& fallback, double ticks) {
  if (ch == nullptr) return to_glm(fallback);
  const Transform rest = transform_from_matrix(to_glm(fallback));
  auto lerp3 = [](const aiVector3D& a, const aiVector3D& b, float u) { return a + (b - a) * u; };
  Transform t = rest;
  if (ch->mNumPositionKeys > 0) t.translation = to_glm(sample_keys(ch->mPositionKeys, ch->mNumPositionKeys, ticks, lerp3));
  if (ch->mNumScalingKeys > 0) t.scale = to_glm(sample_keys(ch->mScalingKeys, ch->mNumScalingKeys, ticks, lerp3));
  if (ch->mNumRotationKeys > 0) {
    auto slerp = [](const aiQuaternion& a, const aiQuaternion& b, float u) {
      const glm::quat q = slerp_shortest(glm::normalize(to_glm(a)), glm::normalize(to_glm(b)), u);
      return aiQuaternion(q.w, q.x, q.y, q.z);
    };
    t.rotation = glm::normalize(to_glm(sample_keys(ch->mRotationKeys, ch->mNumRotationKeys, ticks, slerp)));
  }
  return matrix_from_transform(t);
}

// The joint of `node` when helpers above it are animated: the product of the chain (helpers, then
// the node itself), each link replaced by its channel, resampled at the union of all key times.
void add_folded_chain(const ClipContext& ctx, const NodeTable& table, const std::vector<int>& chain,
                      const std::vector<const aiNodeAnim*>& channels, JointIndex joint, ClipBuilder& builder) {
  std::vector<double> ticks;
  for (const aiNodeAnim* ch : channels) {
    if (ch == nullptr) continue;
    for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) ticks.push_back(ch->mPositionKeys[k].mTime);
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) ticks.push_back(ch->mRotationKeys[k].mTime);
    for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) ticks.push_back(ch->mScalingKeys[k].mTime);
  }
  std::sort(ticks.begin(), ticks.end());
  ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
  if (ticks.empty()) return;
  std::vector<float> times;
  std::vector<glm::vec3> translations, scales;
  std::vector<glm::quat> rotations;
  for (double t : ticks) {
    glm::mat4 m(1.0f);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      m = m * channel_local(channels[i], table.nodes[static_cast<std::size_t>(chain[i])].node->mTransformation, t);
    }
    const Transform tr = transform_from_matrix(m);
    times.push_back(seconds(ctx, t));
    translations.push_back(tr.translation);
    rotations.push_back(tr.rotation);
    scales.push_back(tr.scale);
  }
  builder.add_translation(joint, Interpolation::kLinear, times, translations);
  builder.add_rotation(joint, Interpolation::kLinear, times, rotations);
  builder.add_scale(joint, Interpolation::kLinear, times, scales);
}

std::optional<Error> import_clips(const aiScene& scene, const NodeTable& table, const JointMap& map,
                                  const std::string& path, bool is_bvh, Asset& asset) {
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation& anim = *scene.mAnimations[a];
    const double tps = anim.mTicksPerSecond > 0.0 && std::isfinite(anim.mTicksPerSecond) ? anim.mTicksPerSecond
                                                                                          : kDefaultTicksPerSecond;
    ClipContext ctx{path, path + ": animation " + quoted(anim.mName), tps};
    ClipBuilder builder(anim.mName.C_Str());
    // Channels per real node: its own and those of the helpers above it.
    std::map<int, std::vector<const aiNodeAnim*>> by_node;
    float last_key_s = 0.0f;
    for (unsigned c = 0; c < anim.mNumChannels; ++c) {
      const aiNodeAnim* ch = anim.mChannels[c];
      if (auto e = check_channel(ctx, *ch)) return e;
      if (ch->mNumPositionKeys > 0) last_key_s = std::max(last_key_s, seconds(ctx, ch->mPositionKeys[ch->mNumPositionKeys - 1].mTime));
      if (ch->mNumRotationKeys > 0) last_key_s = std::max(last_key_s, seconds(ctx, ch->mRotationKeys[ch->mNumRotationKeys - 1].mTime));
      if (ch->mNumScalingKeys > 0) last_key_s = std::max(last_key_s, seconds(ctx, ch->mScalingKeys[ch->mNumScalingKeys - 1].mTime));
      const int node = table.real_node(ch->mNodeName.C_Str());
      if (node < 0 || map.joint_of_node[static_cast<std::size_t>(node)] == kNoJoint) {
        asset.warnings.push_back(channel_where(ctx, *ch) + ": targets no node of the scene; skipped");
        continue;
      }
      by_node[node].push_back(ch);
    }
    for (const auto& [node, channels] : by_node) {
      const JointIndex joint = map.joint_of_node[static_cast<std::size_t>(node)];
      const std::vector<int>& helpers = map.helpers_above[static_cast<std::size_t>(node)];
      const aiNodeAnim* own = nullptr;
      bool helper_animated = false;
      for (const aiNodeAnim* ch : channels) {
        if (table.find(ch->mNodeName.C_Str()) == node) {
          if (own != nullptr) {
            asset.warnings.push_back(channel_where(ctx, *ch) + ": a second channel for the node; skipped");
            continue;
          }
          own = ch;
        } else {
          helper_animated = true;
        }
      }
      if (!helper_animated) {
        // Assimp bakes the node's whole local transform (pre/post rotation included) into a
        // channel on the real node, so the channel replaces the folded rest transform.
        if (own != nullptr) add_channel(ctx, *own, joint, builder);
        continue;
      }
      std::vector<int> chain = helpers;
      chain.push_back(node);
      std::vector<const aiNodeAnim*> chain_channels(chain.size(), nullptr);
      for (const aiNodeAnim* ch : channels) {
        const int target = table.find(ch->mNodeName.C_Str());
        auto it = std::find(chain.begin(), chain.end(), target);
        if (it == chain.end()) {
          return Error{channel_where(ctx, *ch) + ": animates an FBX pivot helper that is not above node " +
                       quoted(table.nodes[static_cast<std::size_t>(node)].node->mName)};
        }
        chain_channels[static_cast<std::size_t>(it - chain.begin())] = ch;
      }
      add_folded_chain(ctx, table, chain, chain_channels, joint, builder);
    }
    if (std::isfinite(anim.mDuration) && anim.mDuration > 0.0) builder.extend_duration(seconds(ctx, anim.mDuration));
    if (is_bvh && anim.mNumChannels > 0) builder.extend_duration(last_key_s + static_cast<float>(1.0 / tps));
    if (anim.mNumMeshChannels > 0 || anim.mNumMorphMeshChannels > 0) {
      asset.warnings.push_back(ctx.where + ": mesh / morph channels are not imported");
    }
    auto clip = std::move(builder).build(asset.skeleton.joint_count());
    if (!clip) return Error{ctx.where + ": " + clip.error().message};
    asset.clips.push_back(std::move(clip.value()));
  }
  return std::nullopt;
}

// ---- Meshes and skins ------------------------------------------------------------------------

struct Influence {
  std::uint16_t joint;  // index into the skin's joints
  float weight;
};

std::optional<Error> import_mesh(const aiScene& scene, const aiMesh& am, int node, const NodeTable& table,
                                 const JointMap& map, const std::string& path, Asset& asset) {
  const std::string where = path + ": mesh " + quoted(am.mName);
  const JointIndex node_joint = map.joint_of_node[static_cast<std::size_t>(node)];
  Mesh mesh;
  mesh.name = am.mName.length > 0 ? am.mName.C_Str() : table.nodes[static_cast<std::size_t>(node)].node->mName.C_Str();
  const std::size_t count = am.mNumVertices;
  if (am.mVertices == nullptr || count == 0) {
    asset.warnings.push_back(where + ": has no vertices; skipped");
    return std::nullopt;
  }
  mesh.positions.resize(count);
  for (std::size_t v = 0; v < count; ++v) mesh.positions[v] = to_glm(am.mVertices[v]);
  if (am.mNormals != nullptr) {
    mesh.normals.resize(count);
    for (std::size_t v = 0; v < count; ++v) mesh.normals[v] = to_glm(am.mNormals[v]);
  }
  if (am.mTextureCoords[0] != nullptr) {
    mesh.uv0.resize(count);
    for (std::size_t v = 0; v < count; ++v) mesh.uv0[v] = {am.mTextureCoords[0][v].x, am.mTextureCoords[0][v].y};
  }
  std::size_t skipped_faces = 0;
  for (unsigned f = 0; f < am.mNumFaces; ++f) {
    const aiFace& face = am.mFaces[f];
    if (face.mNumIndices != 3) {
      ++skipped_faces;
      continue;
    }
    for (unsigned i = 0; i < 3; ++i) {
      if (face.mIndices[i] >= count) return Error{where + ": face " + std::to_string(f) + " has an index out of range"};
      mesh.indices.push_back(face.mIndices[i]);
    }
  }
  if (skipped_faces > 0) asset.warnings.push_back(where + ": " + std::to_string(skipped_faces) + " point / line faces skipped");
  if (mesh.indices.empty()) {
    asset.warnings.push_back(where + ": has no triangles; skipped");
    return std::nullopt;
  }
  const int material = am.mMaterialIndex < scene.mNumMaterials ? static_cast<int>(am.mMaterialIndex) : -1;
  mesh.submeshes.push_back({0, static_cast<std::uint32_t>(mesh.indices.size()), material});

  if (am.mNumBones == 0) {
    mesh.rigid_joint = node_joint;
    asset.meshes.push_back(std::move(mesh));
    return std::nullopt;
  }
  // Vertices are in the mesh node's space and aiBone::mOffsetMatrix takes them into the bone's
  // space at bind time, so model[bone] * offset lands them in model space, as Skin expects.
  Skin skin;
  skin.name = mesh.name;
  std::vector<std::vector<Influence>> per_vertex(count);
  for (unsigned b = 0; b < am.mNumBones; ++b) {
    const aiBone& bone = *am.mBones[b];
    const int bone_node = table.real_node(bone.mName.C_Str());
    if (bone_node < 0 || map.joint_of_node[static_cast<std::size_t>(bone_node)] == kNoJoint) {
      return Error{where + ": bone " + quoted(bone.mName) + " names no node of the scene"};
    }
    if (!finite(bone.mOffsetMatrix)) return Error{where + ": bone " + quoted(bone.mName) + " has a non-finite offset matrix"};
    const auto k = static_cast<std::uint16_t>(skin.joints.size());
    skin.joints.push_back(map.joint_of_node[static_cast<std::size_t>(bone_node)]);
    skin.inverse_bind.push_back(flush_tiny(to_glm(bone.mOffsetMatrix)));
    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
      const aiVertexWeight& vw = bone.mWeights[w];
      if (vw.mVertexId >= count) {
        return Error{where + ": bone " + quoted(bone.mName) + " weights vertex " + std::to_string(vw.mVertexId) +
                     " of " + std::to_string(count)};
      }
      if (!std::isfinite(vw.mWeight) || vw.mWeight < 0.0f) {
        return Error{where + ": bone " + quoted(bone.mName) + " has a weight that is negative or not finite"};
      }
      if (vw.mWeight > 0.0f) per_vertex[vw.mVertexId].push_back({k, vw.mWeight});
    }
  }
  InfluenceSet set;
  set.joints.assign(count, glm::u16vec4(0));
  set.weights.assign(count, glm::vec4(0.0f));
  std::size_t over_limit = 0, unweighted = 0;
  std::uint16_t rigid_slot = 0;
  for (std::size_t v = 0; v < count; ++v) {
    std::vector<Influence>& inf = per_vertex[v];
    if (inf.empty()) {
      // Keep it rigid with the mesh node: that joint, whose model matrix is the mesh's, with an
      // identity inverse bind (vertices are already in the mesh node's space).
      if (unweighted++ == 0) {
        rigid_slot = static_cast<std::uint16_t>(skin.joints.size());
        skin.joints.push_back(node_joint);
        skin.inverse_bind.emplace_back(1.0f);
      }
      set.joints[v][0] = rigid_slot;
      set.weights[v][0] = 1.0f;
      continue;
    }
    if (inf.size() > kMaxInfluences) ++over_limit;
    std::stable_sort(inf.begin(), inf.end(), [](const Influence& x, const Influence& y) { return x.weight > y.weight; });
    const std::size_t n = std::min(kMaxInfluences, inf.size());
    float sum = 0.0f;
    for (std::size_t c = 0; c < n; ++c) sum += inf[c].weight;
    for (std::size_t c = 0; c < n; ++c) {
      set.joints[v][static_cast<glm::length_t>(c)] = inf[c].joint;
      set.weights[v][static_cast<glm::length_t>(c)] = inf[c].weight / sum;
    }
  }
  if (over_limit > 0) {
    asset.warnings.push_back(where + ": " + std::to_string(over_limit) + " vertices had more than 4 influences; kept the 4 largest, renormalised");
  }
  if (unweighted > 0) {
    asset.warnings.push_back(where + ": " + std::to_string(unweighted) + " vertices have no bone weight; kept rigid with node " +
                             quoted(table.nodes[static_cast<std::size_t>(node)].node->mName));
  }
  mesh.influences.push_back(std::move(set));
  mesh.skin = static_cast<int>(asset.skins.size());
  asset.skins.push_back(std::move(skin));
  asset.meshes.push_back(std::move(mesh));
  return std::nullopt;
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
