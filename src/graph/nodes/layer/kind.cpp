// The layer kind: "layers" entries, a base motion with layers over it, each with a weight, a
// bone mask and a rotation space (docs/graph-format.md, "Layers"): reading, checks, expansion,
// binding (bind.cpp: the masks' weights and the additives' references), the trace's "layers" and
// the diagram's live weights.
#include <utility>
#include <any>
#include <cstdio>
#include <string>
#include <vector>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph {

// The C++ builder's functions for the kind (sinew/graph/desc.hpp).
MotionDesc layer_motion(std::string layer) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kLayer;
  m.name = std::move(layer);
  return m;
}

LayerDesc& GraphBuilder::layer(std::string name, MotionDesc base) {
  LayerDesc& l = desc_.layers.emplace_back();
  l.name = std::move(name);
  l.base = std::move(base);
  return l;
}

LayerEntryDesc& add_layer(LayerDesc& layer, MotionDesc motion, WeightDesc weight, LayerSpace rotation_space) {
  LayerEntryDesc& e = layer.layers.emplace_back();
  e.motion = std::move(motion);
  e.weight = std::move(weight);
  e.rotation_space = rotation_space;
  return e;
}

namespace load_detail {
namespace {

LayerEntryDesc read_layer_entry(const json& j, const std::string& path) {
  const Object o(j, path, {"motion", "weight", "mask", "rotation_space", "root_motion"});
  LayerEntryDesc e;
  e.motion = read_motion_object(o.get("motion"), o.at("motion"));
  e.weight = read_weight(o);
  e.mask = read_mask_ref(o);
  e.rotation_space = read_space(o, "rotation_space");
  e.root_motion = o.boolean_or("root_motion", false);
  return e;
}

LayerDesc read_layer(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "base", "layers"});
  LayerDesc layer;
  layer.name = o.string("name");
  layer.base = read_motion_object(o.get("base"), o.at("base"));
  const json& entries = o.array_or_empty("layers");
  if (entries.size() > kMaxLayersPerNode) {
    fail(o.at("layers"), "more than " + std::to_string(kMaxLayersPerNode) + " layers");
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    layer.layers.push_back(read_layer_entry(entries[i], o.at("layers") + "/" + std::to_string(i)));
  }
  return layer;
}

}  // namespace

void read_layers(const Object& graph, GraphDesc& out) {
  read_items(graph, "layers", kMaxLayerNodes, "layer nodes", out.layers, read_layer);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kLayerOps;

namespace {

// Per declared layer node, per entry: its mask and weight, checked once for every use.
struct LayerPlan {
  std::vector<std::vector<std::uint32_t>> entry_masks;  // [layer][entry] -> mask index or kNoMask
  std::vector<std::vector<NodeWeight>> entry_weights;   // [layer][entry]
};

void check_counts(const GraphDesc& desc) {
  if (desc.layers.size() > kMaxLayerNodes) {
    fail("/layers", "the graph declares more than " + std::to_string(kMaxLayerNodes) + " layer nodes");
  }
}
std::size_t item_count(const GraphDesc& desc) { return desc.layers.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.layers[i].name; }

void check_items(Compiler& c) {
  const GraphDesc& desc = c.desc();
  LayerPlan plan;
  for (std::size_t l = 0; l < desc.layers.size(); ++l) {
    const LayerDesc& layer = desc.layers[l];
    const std::string path = "/layers/" + std::to_string(l);
    if (layer.name.empty()) fail(path + "/name", "empty layer name");
    if (c.find(NodeKind::kLayer, layer.name) != l) fail(path + "/name", "duplicate layer " + quoted(layer.name));
    if (layer.layers.empty()) fail(path + "/layers", "a layer node needs at least one layer");
    if (layer.layers.size() > kMaxLayersPerNode) {
      fail(path + "/layers", "more than " + std::to_string(kMaxLayersPerNode) + " layers");
    }
    auto& masks = plan.entry_masks.emplace_back();
    auto& weights = plan.entry_weights.emplace_back();
    for (std::size_t e = 0; e < layer.layers.size(); ++e) {
      const LayerEntryDesc& entry = layer.layers[e];
      const std::string epath = path + "/layers/" + std::to_string(e);
      weights.push_back(check_weight(desc, c.params(), entry.weight, epath + "/weight", "layer weight"));
      masks.push_back(resolve_mask(c, entry.mask, epath + "/mask"));
    }
  }
  for (std::size_t l = 0; l < desc.layers.size(); ++l) {
    const std::string path = "/layers/" + std::to_string(l);
    c.check_motion(desc.layers[l].base, path + "/base");
    for (std::size_t e = 0; e < desc.layers[l].layers.size(); ++e) {
      c.check_motion(desc.layers[l].layers[e].motion, path + "/layers/" + std::to_string(e) + "/motion");
    }
  }
  c.kind_state(NodeKind::kLayer) = std::move(plan);
}

void inputs(const Compiler& c, std::uint32_t l, const InputVisitor& visit) {
  const LayerDesc& layer = c.desc().layers[l];
  const std::string path = "/layers/" + std::to_string(l);
  visit(layer.base, path + "/base");
  for (std::size_t e = 0; e < layer.layers.size(); ++e) visit(layer.layers[e].motion, path + "/layers/" + std::to_string(e) + "/motion");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t l = *c.find(NodeKind::kLayer, m.name);
  const LayerDesc& desc = c.desc().layers[l];
  const auto& plan = std::any_cast<LayerPlan&>(c.kind_state(NodeKind::kLayer));
  const std::string base = "/layers/" + std::to_string(l);
  LayerNode layer;
  layer.name = desc.name;
  layer.json_path = base;
  layer.first_entry = static_cast<std::uint32_t>(c.out().layer_entries_.size());
  layer.entry_count = static_cast<std::uint32_t>(desc.layers.size());
  const auto index = static_cast<std::uint32_t>(c.out().layers_.size());
  c.out().layers_.push_back(std::move(layer));
  const NodeIndex node = c.add_node(NodeKind::kLayer, index, path);
  c.out().layer_entries_.resize(c.out().layer_entries_.size() + desc.layers.size());
  const NodeIndex base_node = c.expand(desc.base, base + "/base");
  c.out().layers_[index].base = base_node;
  for (std::size_t e = 0; e < desc.layers.size(); ++e) {
    LayerEntryNode entry;
    entry.weight = plan.entry_weights[l][e];
    entry.mask = plan.entry_masks[l][e];
    entry.rotation_space = desc.layers[e].rotation_space;
    entry.root_motion = desc.layers[e].root_motion;
    entry.motion = c.expand(desc.layers[e].motion, base + "/layers/" + std::to_string(e) + "/motion");
    c.out().layer_entries_[c.out().layers_[index].first_entry + e] = entry;
  }
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) { return BindSteps::layers(b); }

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return def.layers()[index].base; }

void trace(const Instance& instance, nlohmann::ordered_json& line) {
  const Definition& def = instance.definition();
  if (!def.layers().empty()) {
    // Each layer node's layer weights (clamped), in file order of its layers.
    nlohmann::ordered_json layers = nlohmann::ordered_json::array();
    for (const LayerNode& layer : def.layers()) {
      nlohmann::ordered_json weights = nlohmann::ordered_json::array();
      for (std::uint32_t e = 0; e < layer.entry_count; ++e) {
        weights.push_back(shortest_double(instance.layer_weight(layer.first_entry + e)));
      }
      layers.push_back({{"name", layer.name}, {"weights", std::move(weights)}});
    }
    line["layers"] = std::move(layers);
  }
}

void sketch(const Definition&, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kBox;
  out.label = "layer #" + std::to_string(index);
}

// The layers' live weights over the base, in order.
void live(const Instance& instance, std::uint32_t index, float, NodeLive& out) {
  const LayerNode& layer = instance.definition().layers()[index];
  char text[96];
  int used = std::snprintf(text, sizeof(text), "layers");
  for (std::uint32_t e = 0; e < layer.entry_count && used > 0 && used < static_cast<int>(sizeof(text)); ++e) {
    used += std::snprintf(text + used, sizeof(text) - static_cast<std::size_t>(used), " %.2f",
                          static_cast<double>(instance.layer_weight(layer.first_entry + e)));
  }
  out.text = text;
}

}  // namespace

extern const KindRow kLayerKind = {
    NodeKind::kLayer, "layer", "layer", "layer", "layers", 2, "layers need \"version\": 2", false, &kLayerOps,
    load_detail::read_layers,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, trace, sketch, live, nullptr};

}  // namespace detail
}  // namespace sinew::graph
