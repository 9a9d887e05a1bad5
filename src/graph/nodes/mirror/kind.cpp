// The mirror kind: "mirrors" entries (docs/graph-format.md, "Mirror"): reading, checks,
// expansion, binding (the left/right pairs and the rest corrections), and the builder helpers of
// sinew/graph/nodes/mirror.hpp. Its evaluation is node.cpp.
#include <any>
#include <string>
#include <vector>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/nodes/mirror.hpp"

namespace sinew::graph {

using MirrorDescs = std::vector<MirrorDesc>;
using MirrorNodes = std::vector<MirrorNode>;
using MirrorRigs = std::vector<MirrorRig>;

std::span<const MirrorDesc> mirrors(const GraphDesc& desc) {
  const auto* items = std::any_cast<MirrorDescs>(&desc.kind_items[static_cast<std::size_t>(NodeKind::kMirror)]);
  return items != nullptr ? std::span<const MirrorDesc>(*items) : std::span<const MirrorDesc>();
}

MirrorDesc& add_mirror(GraphDesc& desc, std::string name, MotionDesc input) {
  std::any& slot = desc.kind_items[static_cast<std::size_t>(NodeKind::kMirror)];
  if (!slot.has_value()) slot = MirrorDescs{};
  MirrorDesc& m = std::any_cast<MirrorDescs&>(slot).emplace_back();
  m.name = std::move(name);
  m.input.push_back(std::move(input));
  return m;
}

MotionDesc mirror_motion(std::string name) {
  MotionDesc m;
  m.kind = NodeKind::kMirror;
  m.name = std::move(name);
  return m;
}

std::span<const MirrorNode> mirror_nodes(const Definition& definition) {
  const auto* nodes = definition.kind_entries<MirrorNodes>(NodeKind::kMirror);
  return nodes != nullptr ? std::span<const MirrorNode>(*nodes) : std::span<const MirrorNode>();
}

std::span<const MirrorRig> mirror_rigs(const Binding& binding) {
  const auto* rigs = binding.kind_bound<MirrorRigs>(NodeKind::kMirror);
  return rigs != nullptr ? std::span<const MirrorRig>(*rigs) : std::span<const MirrorRig>();
}

namespace load_detail {
namespace {

MirrorDesc read_mirror(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "input", "axis", "pairs"});
  MirrorDesc m;
  m.name = o.string("name");
  m.input = read_input(o);
  m.axis = o.choice<MirrorAxis>("axis", {{"x", MirrorAxis::kX}, {"y", MirrorAxis::kY}, {"z", MirrorAxis::kZ}}, MirrorAxis::kX);
  const json& pairs = o.array_or_empty("pairs");
  if (pairs.size() > kMaxMirrorPairs) fail(o.at("pairs"), "more than " + std::to_string(kMaxMirrorPairs) + " pairs");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string at = item(o.at("pairs"), i);
    const json& pair = pairs[i];
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string()) {
      fail(at, "expected [\"left joint\", \"right joint\"], two joint names");
    }
    m.pairs.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
  }
  return m;
}

}  // namespace

void read_mirrors(const Object& graph, GraphDesc& out) {
  if (!graph.has("mirrors")) return;
  MirrorDescs items;
  read_items(graph, "mirrors", kMaxMirrors, "mirrors", items, read_mirror);
  out.kind_items[static_cast<std::size_t>(NodeKind::kMirror)] = std::move(items);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kMirrorOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (mirrors(desc).size() > kMaxMirrors) {
    fail("/mirrors", "the graph declares more than " + std::to_string(kMaxMirrors) + " mirrors");
  }
}
std::size_t item_count(const GraphDesc& desc) { return mirrors(desc).size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return mirrors(desc)[i].name; }

void check_items(Compiler& c) {
  const auto items = mirrors(c.desc());
  for (std::uint32_t i = 0; i < items.size(); ++i) {
    const MirrorDesc& m = items[i];
    const std::string path = "/mirrors/" + std::to_string(i);
    check_entry_name(m.name, c.find(NodeKind::kMirror, m.name), i, path, "mirror");
    if (m.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
    for (std::size_t p = 0; p < m.pairs.size(); ++p) {
      for (std::size_t side = 0; side < 2; ++side) {
        const std::string& joint = side == 0 ? m.pairs[p].first : m.pairs[p].second;
        check_joint_name(joint, path + "/pairs/" + std::to_string(p) + "/" + std::to_string(side));
      }
    }
    c.check_motion(m.input.front(), path + "/input");
  }
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(mirrors(c.desc())[i].input.front(), "/mirrors/" + std::to_string(i) + "/input");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kMirror, m.name);
  const MirrorDesc& desc = mirrors(c.desc())[i];
  std::any& slot = c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kMirror)];
  if (!slot.has_value()) slot = MirrorNodes{};
  auto& nodes = std::any_cast<MirrorNodes&>(slot);
  const auto index = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back({desc.name, "/mirrors/" + std::to_string(i), 0, desc.axis, desc.pairs});
  const NodeIndex node = c.add_node(NodeKind::kMirror, index, path);
  const NodeIndex input = c.expand(desc.input.front(), "/mirrors/" + std::to_string(i) + "/input");
  std::any_cast<MirrorNodes&>(c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kMirror)])[index].input = input;
  c.leave();
  return node;
}

// Per node: the counterparts (from the names, then the pairs) and the rig.
std::optional<Error> bind(Binding& b) {
  const auto nodes = mirror_nodes(b.definition());
  if (nodes.empty()) return std::nullopt;
  MirrorRigs rigs;
  for (const MirrorNode& n : nodes) {
    Result<std::vector<JointIndex>> counterpart = mirror_counterparts(b.skeleton(), n.pairs);
    if (!counterpart) return Error{b.definition().source() + ": " + n.json_path + "/" + counterpart.error().message};
    rigs.push_back(make_mirror_rig(b.skeleton(), *counterpart, n.axis));
  }
  BindSteps::kind_bound(b, NodeKind::kMirror) = std::move(rigs);
  return std::nullopt;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return mirror_nodes(def)[index].input; }

// The diagram: "mirror 'other_arm' (x)".
void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  const MirrorNode& n = mirror_nodes(def)[index];
  const char* axis = n.axis == MirrorAxis::kX ? "x" : n.axis == MirrorAxis::kY ? "y" : "z";
  out.shape = NodeSketch::Shape::kBox;
  out.label = "mirror " + quoted(n.name) + " (" + axis + ")";
}

}  // namespace

extern const KindRow kMirrorKind = {
    NodeKind::kMirror, "mirror", "mirror", "mirror", "mirrors", 2, "'mirror' needs \"version\": 2", false, &kMirrorOps,
    load_detail::read_mirrors,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, nullptr, sketch, nullptr, nullptr};

}  // namespace detail
}  // namespace sinew::graph
