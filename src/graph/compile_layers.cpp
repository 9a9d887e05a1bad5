// Compiling, layer parts: bone masks, layer nodes and additives (docs/graph-format.md, "Layers",
// "Bone masks", "Additive"), then the Compiler's part (compiler.hpp): the motions layers and
// additives name, and their expansion into nodes.
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>

#include "compile_support.hpp"
#include "compiler.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph::detail {
namespace {

void check_mask(const MaskDesc& mask, const std::string& path) {
  if (mask.branch.empty() && mask.joints.empty()) {
    fail(path, "a mask needs a 'branch', 'joints' or both");
  }
  if (mask.blend_depth < 0) fail(path + "/blend_depth", "blend depth must be a whole number >= 0");
  if (mask.branch.empty() && mask.blend_depth != 0) fail(path + "/blend_depth", "blend depth applies to a branch");
  if (mask.joints.size() > kMaxMaskJoints) fail(path + "/joints", "more than " + std::to_string(kMaxMaskJoints) + " joints");
  std::unordered_map<std::string_view, std::size_t> seen;
  for (std::size_t j = 0; j < mask.joints.size(); ++j) {
    const std::string jpath = path + "/joints/" + std::to_string(j);
    const MaskJointDesc& joint = mask.joints[j];
    if (joint.joint.empty()) fail(jpath + "/joint", "empty joint name");
    if (!seen.emplace(joint.joint, j).second) fail(jpath + "/joint", "joint " + quoted(joint.joint) + " listed twice");
    if (!std::isfinite(joint.weight) || joint.weight < 0.0 || joint.weight > 1.0) {
      fail(jpath + "/weight", "mask weight must be a number in [0, 1]");
    }
  }
}

// A mask reference -> its index in plan.masks (inline masks are appended).
std::uint32_t resolve_mask(const MaskRefDesc& ref, const std::string& path, const NameIndex& mask_names,
                           LayerPlan& plan) {
  switch (ref.kind) {
    case MaskRefDesc::Kind::kNone: return kNoMask;
    case MaskRefDesc::Kind::kNamed: {
      const auto found = mask_names.find(ref.name);
      if (!found) fail(path, "unknown mask " + quoted(ref.name));
      return *found;
    }
    case MaskRefDesc::Kind::kInline:
      check_mask(ref.mask, path);
      plan.masks.push_back({path, ref.mask});
      return static_cast<std::uint32_t>(plan.masks.size() - 1);
  }
  return kNoMask;
}

}  // namespace

NodeWeight check_weight(const GraphDesc& desc, const ParamNames& names, const WeightDesc& weight,
                        const std::string& path, const char* what) {
  if (!weight.parameter.empty()) {
    check_number_parameter(desc, names, weight.parameter, path, what);
    return {*names.find(weight.parameter), 0.0};
  }
  if (!std::isfinite(weight.value)) fail(path, "weight must be finite");
  return {kNoParam, weight.value};
}

LayerPlan check_layers(const GraphDesc& desc, const ParamNames& names) {
  LayerPlan plan;
  const NameIndex mask_names(desc.masks);
  const NameIndex layer_names(desc.layers);
  const NameIndex additive_names(desc.additives);
  for (std::size_t m = 0; m < desc.masks.size(); ++m) {
    const MaskDesc& mask = desc.masks[m];
    const std::string path = "/masks/" + std::to_string(m);
    if (mask.name.empty()) fail(path + "/name", "empty mask name");
    if (mask_names.find(mask.name) != m) fail(path + "/name", "duplicate mask " + quoted(mask.name));
    check_mask(mask, path);
    plan.masks.push_back({path, mask});
  }
  for (std::size_t l = 0; l < desc.layers.size(); ++l) {
    const LayerDesc& layer = desc.layers[l];
    const std::string path = "/layers/" + std::to_string(l);
    if (layer.name.empty()) fail(path + "/name", "empty layer name");
    if (layer_names.find(layer.name) != l) fail(path + "/name", "duplicate layer " + quoted(layer.name));
    if (layer.layers.empty()) fail(path + "/layers", "a layer node needs at least one layer");
    if (layer.layers.size() > kMaxLayersPerNode) {
      fail(path + "/layers", "more than " + std::to_string(kMaxLayersPerNode) + " layers");
    }
    auto& masks = plan.entry_masks.emplace_back();
    auto& weights = plan.entry_weights.emplace_back();
    for (std::size_t e = 0; e < layer.layers.size(); ++e) {
      const LayerEntryDesc& entry = layer.layers[e];
      const std::string epath = path + "/layers/" + std::to_string(e);
      weights.push_back(check_weight(desc, names, entry.weight, epath + "/weight", "layer weight"));
      masks.push_back(resolve_mask(entry.mask, epath + "/mask", mask_names, plan));
    }
  }
  for (std::size_t a = 0; a < desc.additives.size(); ++a) {
    const AdditiveDesc& add = desc.additives[a];
    const std::string path = "/additives/" + std::to_string(a);
    if (add.name.empty()) fail(path + "/name", "empty additive name");
    if (additive_names.find(add.name) != a) fail(path + "/name", "duplicate additive " + quoted(add.name));
    if (add.clip.kind != MotionDesc::Kind::kClip) fail(path, "an additive plays a clip ('clip')");
    if (add.clip.name.empty()) fail(path + "/clip", "empty name");
    check_clip_playback(add.clip, path);
    if (add.reference.kind == AdditiveReferenceDesc::Kind::kClipFrame) {
      if (add.reference.clip.empty()) fail(path + "/reference/clip", "empty clip name");
      if (!std::isfinite(add.reference.time_s) || add.reference.time_s < 0.0) {
        fail(path + "/reference/time", "reference time must be a number >= 0 (seconds)");
      }
    }
    plan.additive_weights.push_back(check_weight(desc, names, add.weight, path + "/weight", "additive weight"));
    if (add.weight.parameter.empty() && !(std::fabs(add.weight.value) <= kMaxAdditiveWeight)) {
      fail(path + "/weight", "additive weight must be a number in [-10, 10]");
    }
    plan.additive_masks.push_back(resolve_mask(add.mask, path + "/mask", mask_names, plan));
  }
  return plan;
}

}  // namespace sinew::graph::detail

namespace sinew::graph {

// Layers and additives: their own fields (check_layers above), then the motions they name.
void Compiler::check_layer_motions() {
  layer_plan_ = detail::check_layers(desc_, def_.parameter_names_);
  for (std::size_t l = 0; l < desc_.layers.size(); ++l) {
    const std::string path = "/layers/" + std::to_string(l);
    check_motion(desc_.layers[l].base, path + "/base");
    for (std::size_t e = 0; e < desc_.layers[l].layers.size(); ++e) {
      check_motion(desc_.layers[l].layers[e].motion, path + "/layers/" + std::to_string(e) + "/motion");
    }
  }
  for (std::size_t a = 0; a < desc_.additives.size(); ++a) {
    check_motion(desc_.additives[a].base, "/additives/" + std::to_string(a) + "/base");
  }
}

NodeIndex Compiler::expand_layer(const MotionDesc& m, const std::string& path) {
  enter(m, path);
  const std::uint32_t l = *layer_names_.find(m.name);
  const LayerDesc& desc = desc_.layers[l];
  const std::string base = "/layers/" + std::to_string(l);
  LayerNode layer;
  layer.name = desc.name;
  layer.json_path = base;
  layer.first_entry = static_cast<std::uint32_t>(def_.layer_entries_.size());
  layer.entry_count = static_cast<std::uint32_t>(desc.layers.size());
  const auto index = static_cast<std::uint32_t>(def_.layers_.size());
  def_.layers_.push_back(std::move(layer));
  const NodeIndex node = add_node(NodeKind::kLayer, index, path);
  def_.layer_entries_.resize(def_.layer_entries_.size() + desc.layers.size());
  const NodeIndex base_node = expand(desc.base, base + "/base");
  def_.layers_[index].base = base_node;
  for (std::size_t e = 0; e < desc.layers.size(); ++e) {
    LayerEntryNode entry;
    entry.weight = layer_plan_.entry_weights[l][e];
    entry.mask = layer_plan_.entry_masks[l][e];
    entry.rotation_space = desc.layers[e].rotation_space;
    entry.root_motion = desc.layers[e].root_motion;
    entry.motion = expand(desc.layers[e].motion, base + "/layers/" + std::to_string(e) + "/motion");
    def_.layer_entries_[def_.layers_[index].first_entry + e] = entry;
  }
  open_.pop_back();
  return node;
}

NodeIndex Compiler::expand_additive(const MotionDesc& m, const std::string& path) {
  enter(m, path);
  const std::uint32_t a = *additive_names_.find(m.name);
  const AdditiveDesc& desc = desc_.additives[a];
  const std::string base = "/additives/" + std::to_string(a);
  AdditiveNode add;
  add.name = desc.name;
  add.json_path = base;
  add.reference = desc.reference;
  add.rotation_space = desc.rotation_space;
  add.weight = layer_plan_.additive_weights[a];
  add.mask = layer_plan_.additive_masks[a];
  const auto index = static_cast<std::uint32_t>(def_.additives_.size());
  def_.additives_.push_back(std::move(add));
  const NodeIndex node = add_node(NodeKind::kAdditive, index, path);
  const NodeIndex base_node = expand(desc.base, base + "/base");
  const NodeIndex clip_node = expand(desc.clip, base);
  def_.additives_[index].base = base_node;
  def_.additives_[index].clip_node = clip_node;
  open_.pop_back();
  return node;
}

}  // namespace sinew::graph
