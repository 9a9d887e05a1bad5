// The additive kind: "additives" entries, a clip minus a reference pose applied over a base
// motion with a weight and a mask (docs/graph-format.md, "Additive"): reading, checks, expansion
// (its reference pose is bound with the layers' masks, nodes/layer/bind.cpp), the trace's
// "additives" and the diagram's live weight.
#include <utility>
#include <any>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph {

// The C++ builder's functions for the kind (sinew/graph/desc.hpp).
MotionDesc additive_motion(std::string additive) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kAdditive;
  m.name = std::move(additive);
  return m;
}

AdditiveDesc& GraphBuilder::additive(std::string name, MotionDesc base, MotionDesc clip, WeightDesc weight) {
  AdditiveDesc& a = desc_.additives.emplace_back();
  a.name = std::move(name);
  a.base = std::move(base);
  a.clip = std::move(clip);
  a.weight = std::move(weight);
  return a;
}

namespace load_detail {
namespace {

AdditiveReferenceDesc read_reference(const Object& o) {
  AdditiveReferenceDesc r;
  if (!o.has("reference")) return r;
  const json& v = o.get("reference");
  if (v.is_object()) {
    const Object ref(v, o.at("reference"), {"clip", "time"});
    r.kind = AdditiveReferenceDesc::Kind::kClipFrame;
    r.clip = ref.string("clip");
    r.time_s = ref.number_or("time", 0.0);
    return r;
  }
  r.kind = o.choice<AdditiveReferenceDesc::Kind>(
      "reference", {{"first_frame", AdditiveReferenceDesc::Kind::kFirstFrame}, {"rest", AdditiveReferenceDesc::Kind::kRest}},
      AdditiveReferenceDesc::Kind::kFirstFrame);
  return r;
}

AdditiveDesc read_additive(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "base", "clip", "mode", "speed", "start_time", "reference", "rotation_space", "weight", "mask"});
  AdditiveDesc add;
  add.name = o.string("name");
  add.base = read_motion_object(o.get("base"), o.at("base"));
  if (!o.has("clip")) fail(path, "missing key 'clip' (an additive plays a clip)");
  add.clip = read_motion(o);
  add.reference = read_reference(o);
  add.rotation_space = read_space(o, "rotation_space");
  add.weight = read_weight(o);
  add.mask = read_mask_ref(o);
  return add;
}

}  // namespace

void read_additives(const Object& graph, GraphDesc& out) {
  read_items(graph, "additives", kMaxAdditives, "additives", out.additives, read_additive);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kAdditiveOps;

namespace {

// Per declared additive: its mask and weight, checked once for every use.
struct AdditivePlan {
  std::vector<std::uint32_t> masks;
  std::vector<NodeWeight> weights;
};

void check_counts(const GraphDesc& desc) {
  if (desc.additives.size() > kMaxAdditives) {
    fail("/additives", "the graph declares more than " + std::to_string(kMaxAdditives) + " additives");
  }
}
std::size_t item_count(const GraphDesc& desc) { return desc.additives.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.additives[i].name; }

void check_items(Compiler& c) {
  const GraphDesc& desc = c.desc();
  AdditivePlan plan;
  for (std::size_t a = 0; a < desc.additives.size(); ++a) {
    const AdditiveDesc& add = desc.additives[a];
    const std::string path = "/additives/" + std::to_string(a);
    if (add.name.empty()) fail(path + "/name", "empty additive name");
    if (c.find(NodeKind::kAdditive, add.name) != a) fail(path + "/name", "duplicate additive " + quoted(add.name));
    if (add.clip.kind != MotionDesc::Kind::kClip) fail(path, "an additive plays a clip ('clip')");
    if (add.clip.name.empty()) fail(path + "/clip", "empty name");
    check_clip_playback(add.clip, path);
    if (add.reference.kind == AdditiveReferenceDesc::Kind::kClipFrame) {
      if (add.reference.clip.empty()) fail(path + "/reference/clip", "empty clip name");
      if (!std::isfinite(add.reference.time_s) || add.reference.time_s < 0.0) {
        fail(path + "/reference/time", "reference time must be a number >= 0 (seconds)");
      }
    }
    plan.weights.push_back(check_weight(desc, c.params(), add.weight, path + "/weight", "additive weight"));
    if (add.weight.parameter.empty() && !(std::fabs(add.weight.value) <= kMaxAdditiveWeight)) {
      fail(path + "/weight", "additive weight must be a number in [-10, 10]");
    }
    plan.masks.push_back(resolve_mask(c, add.mask, path + "/mask"));
  }
  for (std::size_t a = 0; a < desc.additives.size(); ++a) {
    c.check_motion(desc.additives[a].base, "/additives/" + std::to_string(a) + "/base");
  }
  c.kind_state(NodeKind::kAdditive) = std::move(plan);
}

void inputs(const Compiler& c, std::uint32_t a, const InputVisitor& visit) {
  visit(c.desc().additives[a].base, "/additives/" + std::to_string(a) + "/base");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t a = *c.find(NodeKind::kAdditive, m.name);
  const AdditiveDesc& desc = c.desc().additives[a];
  const auto& plan = std::any_cast<AdditivePlan&>(c.kind_state(NodeKind::kAdditive));
  const std::string base = "/additives/" + std::to_string(a);
  AdditiveNode add;
  add.name = desc.name;
  add.json_path = base;
  add.reference = desc.reference;
  add.rotation_space = desc.rotation_space;
  add.weight = plan.weights[a];
  add.mask = plan.masks[a];
  const auto index = static_cast<std::uint32_t>(c.out().additives_.size());
  c.out().additives_.push_back(std::move(add));
  const NodeIndex node = c.add_node(NodeKind::kAdditive, index, path);
  const NodeIndex base_node = c.expand(desc.base, base + "/base");
  const NodeIndex clip_node = c.expand(desc.clip, base);
  c.out().additives_[index].base = base_node;
  c.out().additives_[index].clip_node = clip_node;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding&) { return std::nullopt; }  // with the layers' (nodes/layer/bind.cpp)

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return def.additives()[index].base; }

void trace(const Instance& instance, nlohmann::ordered_json& line) {
  const Definition& def = instance.definition();
  if (!def.additives().empty()) {
    nlohmann::ordered_json additives = nlohmann::ordered_json::array();
    for (std::size_t a = 0; a < def.additives().size(); ++a) {
      additives.push_back({{"name", def.additives()[a].name}, {"weight", shortest_double(instance.additive_weight(a))}});
    }
    line["additives"] = std::move(additives);
  }
}

void sketch(const Definition&, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kBox;
  out.label = "additive #" + std::to_string(index);
}

void live(const Instance& instance, std::uint32_t index, float, NodeLive& out) {
  char text[96];
  std::snprintf(text, sizeof(text), "additive %.2f", static_cast<double>(instance.additive_weight(index)));
  out.text = text;
}

}  // namespace

extern const KindRow kAdditiveKind = {
    NodeKind::kAdditive, "additive", "additive", "additive", "additives", 2, "additives need \"version\": 2", false,
    &kAdditiveOps,
    load_detail::read_additives,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, trace, sketch, live, nullptr};

}  // namespace detail
}  // namespace sinew::graph
