// The stride warp kind: "stride_warps" entries (docs/graph-format.md, "Stride warps"): reading,
// checks, expansion, binding, its per-character state and its trace. Its evaluation is node.cpp.
#include <any>
#include <cmath>
#include <string>
#include <vector>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "leg_reach.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_storage.hpp"
#include "nodes/kind_table.hpp"
#include "number_text.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/nodes/stride_warps.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph {

using StrideWarpsDescs = std::vector<StrideWarpsDesc>;
using StrideWarpsNodes = std::vector<StrideWarpsNode>;
using StrideWarpsBounds = std::vector<BoundStrideWarps>;

std::span<const StrideWarpsDesc> stride_warps(const GraphDesc& desc) { return detail::kind_items<StrideWarpsDesc>(desc, NodeKind::kStrideWarps); }
StrideWarpsDesc& add_stride_warps(GraphDesc& desc, std::string name, MotionDesc input) {
  return detail::add_kind_item<StrideWarpsDesc>(desc, NodeKind::kStrideWarps, std::move(name), std::move(input));
}
MotionDesc stride_warps_motion(std::string name) { return detail::kind_motion(NodeKind::kStrideWarps, std::move(name)); }
std::span<const StrideWarpsNode> stride_warps_nodes(const Definition& definition) {
  return detail::kind_nodes<StrideWarpsNode>(definition, NodeKind::kStrideWarps);
}
std::span<const BoundStrideWarps> stride_warps_bound(const Binding& binding) {
  return detail::kind_bounds<BoundStrideWarps>(binding, NodeKind::kStrideWarps);
}

namespace load_detail {
namespace {

std::array<double, 2> range_or(const Object& o, const char* key, std::array<double, 2> fallback) {
  if (!o.has(key)) return fallback;
  const json& v = o.get(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    fail(o.at(key), "expected [min, max], two numbers");
  }
  return {v[0].get<double>(), v[1].get<double>()};
}

StrideWarpsDesc read_entry(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "input", "speed", "pelvis", "legs", "play_rate", "stride_scale", "speed_smoothing",
                           "max_extension", "max_pelvis_drop", "weight"});
  StrideWarpsDesc d;
  d.name = o.string("name");
  d.input = read_input(o);
  if (!o.has("speed")) fail(path, "missing key 'speed'");
  d.speed = read_number_input(o, "speed", 0.0);
  d.pelvis = o.string("pelvis");
  const json& legs = o.get("legs");
  if (!legs.is_array()) fail(o.at("legs"), std::string("expected an array of legs, got ") + json_type(legs));
  if (legs.empty() || legs.size() > kMaxStrideWarpLegs) fail(o.at("legs"), "stride warps have 1 to 4 legs");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Object l(legs[i], item(o.at("legs"), i), {"hip", "knee", "ankle", "foot"});
    d.legs.push_back({l.string("hip"), l.string("knee"), l.string("ankle"), l.string_or("foot", "")});
  }
  d.play_rate = range_or(o, "play_rate", d.play_rate);
  d.stride_scale = range_or(o, "stride_scale", d.stride_scale);
  d.speed_smoothing = o.number_or("speed_smoothing", d.speed_smoothing);
  d.max_extension = o.number_or("max_extension", d.max_extension);
  d.max_pelvis_drop = o.number_or("max_pelvis_drop", d.max_pelvis_drop);
  d.weight = read_number_input(o, "weight", 1.0);
  return d;
}

}  // namespace

void read_stride_warps(const Object& graph, GraphDesc& out) {
  if (!graph.has("stride_warps")) return;
  StrideWarpsDescs items;
  read_items(graph, "stride_warps", kMaxStrideWarps, "stride warps", items, read_entry);
  out.kind_items[static_cast<std::size_t>(NodeKind::kStrideWarps)] = std::move(items);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kStrideWarpsOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (stride_warps(desc).size() > kMaxStrideWarps) {
    fail("/stride_warps", "the graph declares more than " + std::to_string(kMaxStrideWarps) + " stride_warps");
  }
}
std::size_t item_count(const GraphDesc& desc) { return stride_warps(desc).size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return stride_warps(desc)[i].name; }

void check_range(const std::array<double, 2>& r, double lowest, double highest, const std::string& path, const char* key) {
  if (!std::isfinite(r[0]) || !std::isfinite(r[1]) || r[0] < lowest || r[1] > highest || r[0] > r[1]) {
    fail(path + "/" + key, std::string(key) + " must be [min, max] with " + number_text(lowest) + " <= min <= max <= " +
                               number_text(highest));
  }
}

void check_items(Compiler& c) {
  const auto items = stride_warps(c.desc());
  for (std::uint32_t i = 0; i < items.size(); ++i) {
    const StrideWarpsDesc& d = items[i];
    const std::string path = "/stride_warps/" + std::to_string(i);
    check_entry_name(d.name, c.find(NodeKind::kStrideWarps, d.name), i, path, "stride warps");
    if (d.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
    check_number_input(c.desc(), c.params(), d.speed, path + "/speed", "speed");
    if (d.speed.parameter.empty() && d.speed.value < 0.0) fail(path + "/speed", "speed must be a number >= 0 (m/s)");
    check_joint_name(d.pelvis, path + "/pelvis");
    if (d.legs.empty() || d.legs.size() > kMaxStrideWarpLegs) fail(path + "/legs", "stride warps have 1 to 4 legs");
    for (std::size_t l = 0; l < d.legs.size(); ++l) {
      const std::string lpath = path + "/legs/" + std::to_string(l);
      check_joint_name(d.legs[l].hip, lpath + "/hip");
      check_joint_name(d.legs[l].knee, lpath + "/knee");
      check_joint_name(d.legs[l].ankle, lpath + "/ankle");
      if (!d.legs[l].foot.empty()) check_joint_name(d.legs[l].foot, lpath + "/foot");
    }
    check_range(d.play_rate, 0.01, 100.0, path, "play_rate");
    check_range(d.stride_scale, 0.01, 100.0, path, "stride_scale");
    if (!std::isfinite(d.speed_smoothing) || d.speed_smoothing < 0.0 || d.speed_smoothing > 60.0) {
      fail(path + "/speed_smoothing", "speed_smoothing must be in [0, 60] s");
    }
    if (!std::isfinite(d.max_extension) || d.max_extension <= 0.0 || d.max_extension > 1.0) {
      fail(path + "/max_extension", "max_extension must be in (0, 1] (of the leg's length)");
    }
    if (!std::isfinite(d.max_pelvis_drop) || d.max_pelvis_drop < 0.0) {
      fail(path + "/max_pelvis_drop", "max_pelvis_drop must be a number >= 0");
    }
    check_number_input(c.desc(), c.params(), d.weight, path + "/weight", "weight");
    c.check_motion(d.input.front(), path + "/input");
  }
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(stride_warps(c.desc())[i].input.front(), "/stride_warps/" + std::to_string(i) + "/input");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kStrideWarps, m.name);
  const StrideWarpsDesc& d = stride_warps(c.desc())[i];
  std::any& slot = c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kStrideWarps)];
  if (!slot.has_value()) slot = StrideWarpsNodes{};
  StrideWarpsNode n;
  n.name = d.name;
  n.json_path = "/stride_warps/" + std::to_string(i);
  n.speed = number_input(c.definition(), d.speed);
  n.pelvis = d.pelvis;
  n.legs = d.legs;
  n.play_rate = d.play_rate;
  n.stride_scale = d.stride_scale;
  n.speed_smoothing = d.speed_smoothing;
  n.max_extension = d.max_extension;
  n.max_pelvis_drop = d.max_pelvis_drop;
  n.weight = number_input(c.definition(), d.weight);
  auto& nodes = std::any_cast<StrideWarpsNodes&>(slot);
  const auto index = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back(std::move(n));
  c.out().needs_model_ = true;
  const NodeIndex node = c.add_node(NodeKind::kStrideWarps, index, path);
  const NodeIndex input = c.expand(d.input.front(), "/stride_warps/" + std::to_string(i) + "/input");
  auto& after = std::any_cast<StrideWarpsNodes&>(c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kStrideWarps)]);
  after[index].node = node;
  after[index].input = input;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) {
  const auto nodes = stride_warps_nodes(b.definition());
  if (nodes.empty()) return std::nullopt;
  const Skeleton& skeleton = b.skeleton();
  StrideWarpsBounds out;
  try {
    for (const StrideWarpsNode& n : nodes) {
      BoundStrideWarps bound;
      bound.pelvis = joint(skeleton, n.pelvis, n.json_path + "/pelvis");
      for (std::size_t l = 0; l < n.legs.size(); ++l) {
        const StrideWarpLegDesc& leg = n.legs[l];
        const std::string path = n.json_path + "/legs/" + std::to_string(l);
        bound.legs[l] = two_bone_chain(skeleton, leg.hip, leg.knee, leg.ankle, path, "hip", "knee", "ankle", "stride warp leg");
        require_below(skeleton, bound.legs[l].root, bound.pelvis, path + "/hip", "stride warp leg");
        bound.feet[l] = bound.legs[l].end;
        if (!leg.foot.empty()) {
          bound.feet[l] = joint(skeleton, leg.foot, path + "/foot");
          if (bound.feet[l] != bound.legs[l].end) {
            require_below(skeleton, bound.feet[l], bound.legs[l].end, path + "/foot", "stride warp leg's foot");
          }
        }
        for (std::size_t o = 0; o < l; ++o) {
          const TwoBoneChain& other = bound.legs[o];
          if (bound.legs[l].root == other.root || bound.legs[l].mid == other.mid || bound.legs[l].end == other.end) {
            throw BindError{path, "legs " + std::to_string(o) + " and " + std::to_string(l) + " share a joint"};
          }
        }
      }
      bound.leg_count = n.legs.size();
      list_leg_joints(skeleton.parents(), bound.pelvis, std::span(bound.legs).first(bound.leg_count),
                      std::span(bound.feet).first(bound.leg_count), bound.model_joints, bound.below_pelvis);
      out.push_back(std::move(bound));
    }
  } catch (const BindError& e) {
    return Error{b.definition().source() + ": " + e.path + ": " + e.message};
  }
  BindSteps::kind_bound(b, NodeKind::kStrideWarps) = std::move(out);
  return std::nullopt;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return stride_warps_nodes(def)[index].input; }

// "stride_warps": {"<name>": {"play_rate", "natural_speed" (m/s), "root_scale", "stride_scale", "applied_scale",
// "direction": [x, z], "pelvis_drop", "max_extension"}}.
void trace(const Instance& instance, nlohmann::ordered_json& line) {
  const auto nodes = stride_warps_nodes(instance.definition());
  if (nodes.empty()) return;
  const double to_m = instance.definition().meters_per_unit();
  nlohmann::ordered_json all = nlohmann::ordered_json::object();
  for (const StrideWarpsNode& n : nodes) {
    const auto bytes = instance.node_state(n.node);
    if (bytes.size() < sizeof(StrideWarpsState)) continue;
    const auto& st = *reinterpret_cast<const StrideWarpsState*>(bytes.data());
    nlohmann::ordered_json entry;
    entry["play_rate"] = shortest_double(st.play_rate);
    entry["natural_speed"] = shortest_double(static_cast<float>(st.natural_speed * to_m));
    entry["root_scale"] = shortest_double(st.root_scale);
    entry["stride_scale"] = shortest_double(st.stride_scale);
    entry["applied_scale"] = shortest_double(st.applied_scale);
    entry["direction"] = {shortest_double(st.direction.x), shortest_double(st.direction.z)};
    entry["pelvis_drop"] = shortest_double(st.pelvis_drop);
    entry["max_extension"] = shortest_double(st.max_extension);
    all[n.name] = std::move(entry);
  }
  line["stride_warps"] = std::move(all);
}

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kBox;
  out.label = "stride warp " + quoted(stride_warps_nodes(def)[index].name);
}

std::size_t state_bytes(const Binding&, std::uint32_t) { return sizeof(StrideWarpsState); }

}  // namespace

extern const KindRow kStrideWarpsKind = {
    NodeKind::kStrideWarps, "stride_warps", "stride warps", "stride_warps", "stride_warps", 2,
    "'stride_warps' needs \"version\": 2", false, &kStrideWarpsOps,
    load_detail::read_stride_warps,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, trace, sketch, nullptr, state_bytes};

}  // namespace detail
}  // namespace sinew::graph
