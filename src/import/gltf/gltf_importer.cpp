// glTF 2.0 (.gltf / .glb) import through tinygltf, to the letter of the spec: node hierarchy with
// non-joint ancestors, node matrices, skins, animations (STEP / LINEAR / CUBICSPLINE, quantised
// outputs), meshes with one submesh per primitive, materials and images (decoded with stb_image).
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "gltf_accessor.hpp"
#include "gltf_document.hpp"
#include "gltf_mesh_import.hpp"
#include "image_decode.hpp"
#include "sinew/import/asset.hpp"

namespace sinew {
namespace {

using gltf::index_name;
using gltf::NodeMap;
using gltf::read_floats;
using gltf::read_uints;


Result<tinygltf::Model> load_model(const std::filesystem::path& file, const ImportLimits& limits) {
  const std::string path = file.string();
  auto loaded = gltf::load_document(file, limits);
  if (!loaded) return loaded.error();
  tinygltf::Model model = std::move(loaded.value());
  // Compressed geometry cannot be read without its decoder: the import would be wrong, not just
  // plainer. Required extensions of appearance only (materials, textures, lights) are warnings,
  // given by required_extension_warnings.
  static const char* kGeometry[] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression"};
  for (const std::string& required : model.extensionsRequired) {
    if (std::find(std::begin(kGeometry), std::end(kGeometry), required) != std::end(kGeometry)) {
      return Error{path + ": requires extension " + required + ", which Sinew does not support (compressed geometry)"};
    }
  }
  return model;
}

// Required extensions that Sinew ignores without harm to skeletons, clips and meshes.
std::vector<std::string> required_extension_warnings(const tinygltf::Model& model, const std::string& path) {
  static const char* kUnderstood[] = {"KHR_mesh_quantization"};
  std::vector<std::string> warnings;
  for (const std::string& required : model.extensionsRequired) {
    if (std::find(std::begin(kUnderstood), std::end(kUnderstood), required) == std::end(kUnderstood)) {
      warnings.push_back(path + ": requires extension " + required + ", which Sinew ignores (appearance may differ)");
    }
  }
  return warnings;
}

// parents[n] = the node whose children list n, or -1. Rejects shared children and cycles, and
// hierarchies deeper than the limit, in time linear in the nodes and their children lists.
Result<std::vector<int>> node_parents(const tinygltf::Model& model, const std::string& path, const ImportLimits& limits) {
  const std::size_t n = model.nodes.size();
  if (n > limits.max_nodes) {
    return Error{path + ": has " + std::to_string(n) + " nodes, over the limit of " + std::to_string(limits.max_nodes) +
                 " (ImportLimits::max_nodes)"};
  }
  std::vector<int> parents(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c : model.nodes[i].children) {
      if (c < 0 || static_cast<std::size_t>(c) >= n) {
        return Error{path + ": nodes[" + std::to_string(i) + "].children names node " + std::to_string(c) +
                     ", which does not exist"};
      }
      if (parents[static_cast<std::size_t>(c)] != -1 || static_cast<std::size_t>(c) == i) {
        return Error{path + ": node " + std::to_string(c) + " has more than one parent (the node hierarchy must be a forest)"};
      }
      parents[static_cast<std::size_t>(c)] = static_cast<int>(i);
    }
  }
  // Every node has at most one parent, so the nodes a walk down from the roots does not reach are
  // exactly those on a cycle or below one.
  std::vector<std::size_t> depth(n, 0);
  std::vector<char> reached(n, 0);
  std::vector<int> stack;
  for (std::size_t r = 0; r < n; ++r) {
    if (parents[r] == -1) stack.push_back(static_cast<int>(r));
  }
  while (!stack.empty()) {
    const auto node = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    reached[node] = 1;
    if (depth[node] >= limits.max_hierarchy_depth) {
      return Error{path + ": nodes[" + std::to_string(node) + "] is nested " + std::to_string(depth[node] + 1) +
                   " levels deep, over the limit of " + std::to_string(limits.max_hierarchy_depth) +
                   " (ImportLimits::max_hierarchy_depth)"};
    }
    for (int c : model.nodes[node].children) {
      depth[static_cast<std::size_t>(c)] = depth[node] + 1;
      stack.push_back(c);
    }
  }
  const auto unreached = std::find(reached.begin(), reached.end(), 0);
  if (unreached != reached.end()) {
    // Walking up n steps from a node no root reaches ends on the cycle above it.
    auto node = static_cast<std::size_t>(unreached - reached.begin());
    for (std::size_t step = 0; step < n; ++step) node = static_cast<std::size_t>(parents[node]);
    std::size_t lowest = node;
    for (auto p = static_cast<std::size_t>(parents[node]); p != node; p = static_cast<std::size_t>(parents[p])) {
      lowest = std::min(lowest, p);
    }
    return Error{path + ": the node hierarchy has a cycle through node " + std::to_string(lowest)};
  }
  return parents;
}

Result<Transform> node_local(const tinygltf::Node& node, std::size_t index, const std::string& path) {
  const std::string where = path + ": " + index_name("nodes", index, node.name);
  auto all_finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  if (node.matrix.size() == 16) {
    if (!all_finite(node.matrix)) return Error{where + ".matrix has a non-finite element"};
    glm::dmat4 m = glm::make_mat4(node.matrix.data());
    return transform_from_matrix(glm::mat4(m));
  }
  Transform t;
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !all_finite(node.translation)) return Error{where + ".translation is not 3 finite numbers"};
    t.translation = glm::vec3(glm::make_vec3(node.translation.data()));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !all_finite(node.rotation)) return Error{where + ".rotation is not 4 finite numbers"};
    const auto& r = node.rotation;
    glm::dquat q(r[3], r[0], r[1], r[2]);
    const double len = glm::length(q);
    if (len < 1e-12) return Error{where + ".rotation is a zero quaternion"};
    t.rotation = glm::quat(q / len);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !all_finite(node.scale)) return Error{where + ".scale is not 3 finite numbers"};
    t.scale = glm::vec3(glm::make_vec3(node.scale.data()));
  }
  return t;
}


// Chooses the nodes that become joints and orders them parents-first (preorder over the forest).
std::vector<int> select_nodes(const tinygltf::Model& model, const std::vector<int>& parents, bool all_nodes) {
  const std::size_t n = model.nodes.size();
  std::vector<char> keep(n, all_nodes ? 1 : 0);
  auto keep_with_ancestors = [&](int node) {
    for (int p = node; p != -1 && !keep[static_cast<std::size_t>(p)]; p = parents[static_cast<std::size_t>(p)]) {
      keep[static_cast<std::size_t>(p)] = 1;
    }
  };
  for (const tinygltf::Skin& skin : model.skins) {
    for (int j : skin.joints) {
      if (j >= 0 && static_cast<std::size_t>(j) < n) keep_with_ancestors(j);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = model.nodes[i];
    if (node.mesh >= 0 && node.skin < 0) keep_with_ancestors(static_cast<int>(i));
  }
  std::vector<int> order;
  std::vector<int> stack;
  for (std::size_t r = n; r-- > 0;) {
    if (parents[r] == -1) stack.push_back(static_cast<int>(r));
  }
  while (!stack.empty()) {
    const int node = stack.back();
    stack.pop_back();
    if (!keep[static_cast<std::size_t>(node)]) continue;  // no kept descendants either
    order.push_back(node);
    const auto& children = model.nodes[static_cast<std::size_t>(node)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  return order;
}

Result<Interpolation> interpolation_of(const std::string& s, const std::string& where) {
  if (s.empty() || s == "LINEAR") return Interpolation::kLinear;
  if (s == "STEP") return Interpolation::kStep;
  if (s == "CUBICSPLINE") return Interpolation::kCubicSpline;
  return Error{where + ": unknown interpolation '" + s + "'"};
}

std::optional<Error> import_clips(const tinygltf::Model& model, const NodeMap& map, const std::string& path,
                                  gltf::ReadContext& reads, Asset& asset) {
  const ImportLimits& limits = reads.limits;
  for (std::size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& anim = model.animations[a];
    const std::string anim_where = path + ": " + index_name("animations", a, anim.name);
    ClipBuilder builder(anim.name);
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = anim.channels[c];
      const std::string where = anim_where + ".channels[" + std::to_string(c) + "]";
      if (ch.target_node < 0) continue;  // targets something other than a node (extension)
      if (static_cast<std::size_t>(ch.target_node) >= model.nodes.size()) {
        return Error{where + ": target node " + std::to_string(ch.target_node) + " does not exist"};
      }
      if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size()) {
        return Error{where + ": sampler " + std::to_string(ch.sampler) + " does not exist"};
      }
      const tinygltf::AnimationSampler& sampler = anim.samplers[static_cast<std::size_t>(ch.sampler)];
      auto interp = interpolation_of(sampler.interpolation, where);
      if (!interp) return interp.error();
      auto times = read_floats(model, sampler.input, 1, where + " input", reads);
      if (!times) return times.error();
      if (times->empty()) return Error{where + ": sampler input has no keys"};
      if (times->size() > limits.max_keys) {
        return Error{where + ": " + std::to_string(times->size()) + " keys, over the limit of " +
                     std::to_string(limits.max_keys) + " (ImportLimits::max_keys)"};
      }
      for (std::size_t k = 0; k < times->size(); ++k) {
        if (!std::isfinite((*times)[k])) return Error{where + ": key time " + std::to_string(k) + " is not finite"};
        if (k > 0 && (*times)[k] < (*times)[k - 1]) {
          return Error{where + ": key times decrease at key " + std::to_string(k)};
        }
      }
      builder.extend_duration(times->back());
      const std::size_t per_key = *interp == Interpolation::kCubicSpline ? 3 : 1;
      const JointIndex joint = map.joint_of_node[static_cast<std::size_t>(ch.target_node)];
      if (ch.target_path == "weights") {
        auto values = read_floats(model, sampler.output, 1, where + " output", reads);
        if (!values) return values.error();
        const std::size_t keys = times->size() * per_key;
        if (values->size() % keys != 0 || values->empty()) {
          return Error{where + ": weights output has " + std::to_string(values->size()) +
                       " values, not a multiple of " + std::to_string(keys)};
        }
        for (float v : *values) {
          if (!std::isfinite(v)) return Error{where + ": a weights value is not finite"};
        }
        builder.add_weights(static_cast<std::uint32_t>(ch.target_node), static_cast<std::uint32_t>(values->size() / keys),
                            *interp, *times, *values);
        continue;
      }
      if (joint == kNoJoint) continue;  // the node is not part of the skeleton
      const bool is_rotation = ch.target_path == "rotation";
      if (!is_rotation && ch.target_path != "translation" && ch.target_path != "scale") {
        return Error{where + ": unknown target path '" + ch.target_path + "'"};
      }
      auto values = read_floats(model, sampler.output, is_rotation ? 4 : 3, where + " output", reads);
      if (!values) return values.error();
      const std::size_t count = values->size() / (is_rotation ? 4 : 3);
      if (count != times->size() * per_key) {
        return Error{where + ": output has " + std::to_string(count) + " values for " +
                     std::to_string(times->size()) + " keys (" + sampler.interpolation + ")"};
      }
      for (std::size_t i = 0; i < values->size(); ++i) {
        if (!std::isfinite((*values)[i])) {
          return Error{where + ": " + ch.target_path + " value " + std::to_string(i / (is_rotation ? 4 : 3)) + " is not finite"};
        }
      }
      if (is_rotation) {
        std::vector<glm::quat> q(count);
        for (std::size_t i = 0; i < count; ++i) {
          const float* v = &(*values)[4 * i];
          q[i] = glm::quat(v[3], v[0], v[1], v[2]);
        }
        builder.add_rotation(joint, *interp, *times, q);
      } else {
        std::vector<glm::vec3> v(count);
        for (std::size_t i = 0; i < count; ++i) v[i] = glm::make_vec3(&(*values)[3 * i]);
        if (ch.target_path == "translation") {
          builder.add_translation(joint, *interp, *times, v);
        } else {
          builder.add_scale(joint, *interp, *times, v);
        }
      }
    }
    auto clip = std::move(builder).build(asset.skeleton.joint_count());
    if (!clip) return Error{anim_where + ": " + clip.error().message};
    asset.clips.push_back(std::move(clip.value()));
  }
  return std::nullopt;
}

std::optional<Error> import_skins(const tinygltf::Model& model, const NodeMap& map, const std::string& path,
                                  gltf::ReadContext& reads, Asset& asset) {
  const ImportLimits& limits = reads.limits;
  for (std::size_t s = 0; s < model.skins.size(); ++s) {
    const tinygltf::Skin& gskin = model.skins[s];
    const std::string where = path + ": " + index_name("skins", s, gskin.name);
    if (gskin.joints.size() > limits.max_joints) {
      return Error{where + ": " + std::to_string(gskin.joints.size()) + " joints, over the limit of " +
                   std::to_string(limits.max_joints) + " (ImportLimits::max_joints)"};
    }
    Skin skin;
    skin.name = gskin.name;
    for (int j : gskin.joints) {
      if (j < 0 || static_cast<std::size_t>(j) >= model.nodes.size()) {
        return Error{where + ": joint node " + std::to_string(j) + " does not exist"};
      }
      skin.joints.push_back(map.joint_of_node[static_cast<std::size_t>(j)]);
    }
    skin.inverse_bind.assign(skin.joints.size(), glm::mat4(1.0f));
    if (gskin.inverseBindMatrices >= 0) {
      auto m = read_floats(model, gskin.inverseBindMatrices, 16, where + " inverseBindMatrices", reads);
      if (!m) return m.error();
      if (m->size() < 16 * skin.joints.size()) {
        return Error{where + ": inverseBindMatrices has " + std::to_string(m->size() / 16) + " matrices for " +
                     std::to_string(skin.joints.size()) + " joints"};
      }
      for (std::size_t k = 0; k < skin.joints.size(); ++k) {
        for (std::size_t e = 0; e < 16; ++e) {
          if (!std::isfinite((*m)[16 * k + e])) return Error{where + ": inverse bind matrix " + std::to_string(k) + " is not finite"};
        }
        skin.inverse_bind[k] = flush_tiny(glm::mat4(glm::make_mat4(&(*m)[16 * k])));
      }
    }
    asset.skins.push_back(std::move(skin));
  }
  return std::nullopt;
}

}  // namespace

Result<Asset> import_gltf(const std::filesystem::path& file, const ImportOptions& options) {
  const std::string path = file.string();
  auto model = load_model(file, options.limits);
  if (!model) return model.error();
  auto parents = node_parents(*model, path, options.limits);
  if (!parents) return parents.error();

  Asset asset;
  asset.source = file;
  asset.warnings = required_extension_warnings(*model, path);
  NodeMap map;
  map.parents = std::move(parents.value());
  map.joint_of_node.assign(model->nodes.size(), kNoJoint);
  const std::vector<int> order = select_nodes(*model, map.parents, options.all_nodes);
  if (order.size() > options.limits.max_joints) {
    return Error{path + ": the skeleton would have " + std::to_string(order.size()) + " joints, over the limit of " +
                 std::to_string(options.limits.max_joints) + " (ImportLimits::max_joints)"};
  }
  std::vector<JointIndex> joint_parents;
  std::vector<std::string> names;
  std::vector<Transform> rest;
  for (int node : order) {
    const auto n = static_cast<std::size_t>(node);
    map.joint_of_node[n] = static_cast<JointIndex>(joint_parents.size());
    const int p = map.parents[n];
    joint_parents.push_back(p == -1 ? kNoJoint : map.joint_of_node[static_cast<std::size_t>(p)]);
    names.push_back(model->nodes[n].name);
    auto local = node_local(model->nodes[n], n, path);
    if (!local) return local.error();
    rest.push_back(*local);
    asset.joint_node.push_back(node);
  }
  auto skeleton = Skeleton::create(std::move(joint_parents), std::move(names), std::move(rest));
  if (!skeleton) return Error{path + ": " + skeleton.error().message};
  asset.skeleton = std::move(skeleton.value());
  asset.is_skin_joint.assign(order.size(), false);
  for (const tinygltf::Skin& skin : model->skins) {
    for (int j : skin.joints) {
      if (j >= 0 && static_cast<std::size_t>(j) < model->nodes.size()) {
        asset.is_skin_joint[static_cast<std::size_t>(map.joint_of_node[static_cast<std::size_t>(j)])] = true;
      }
    }
  }
  gltf::ReadContext reads{options.limits};
  if (auto e = import_skins(*model, map, path, reads, asset)) return *e;
  if (auto e = import_clips(*model, map, path, reads, asset)) return *e;
  if (auto e = gltf::import_meshes(*model, map, path, reads, asset)) return *e;
  gltf::import_materials(*model, path, options.limits, asset);
  return asset;
}

}  // namespace sinew
