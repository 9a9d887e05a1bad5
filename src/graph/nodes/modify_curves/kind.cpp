// The modify_curves kind: "modify_curves" entries (docs/graph-format.md, "Modify curves"):
// reading, checks, expansion, the diagram, and the builder helpers of
// sinew/graph/nodes/modify_curves.hpp. Its evaluation is node.cpp.
#include <any>
#include <cmath>
#include <string>
#include <vector>

#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "number_text.hpp"
#include "sinew/graph/nodes/modify_curves.hpp"

namespace sinew::graph {

using ModifyCurvesDescs = std::vector<ModifyCurvesDesc>;
using ModifyCurvesNodes = std::vector<ModifyCurvesNode>;

std::span<const ModifyCurvesDesc> modify_curves(const GraphDesc& desc) {
  const auto* items = std::any_cast<ModifyCurvesDescs>(&desc.kind_items[static_cast<std::size_t>(NodeKind::kModifyCurves)]);
  return items != nullptr ? std::span<const ModifyCurvesDesc>(*items) : std::span<const ModifyCurvesDesc>();
}

ModifyCurvesDesc& add_modify_curves(GraphDesc& desc, std::string name, MotionDesc input) {
  std::any& slot = desc.kind_items[static_cast<std::size_t>(NodeKind::kModifyCurves)];
  if (!slot.has_value()) slot = ModifyCurvesDescs{};
  ModifyCurvesDesc& m = std::any_cast<ModifyCurvesDescs&>(slot).emplace_back();
  m.name = std::move(name);
  m.input.push_back(std::move(input));
  return m;
}

MotionDesc modify_curves_motion(std::string name) {
  MotionDesc m;
  m.kind = NodeKind::kModifyCurves;
  m.name = std::move(name);
  return m;
}

std::span<const ModifyCurvesNode> modify_curves_nodes(const Definition& definition) {
  const auto* nodes = definition.kind_entries<ModifyCurvesNodes>(NodeKind::kModifyCurves);
  return nodes != nullptr ? std::span<const ModifyCurvesNode>(*nodes) : std::span<const ModifyCurvesNode>();
}

namespace load_detail {
namespace {

std::array<double, 2> pair_or(const Object& o, const char* key, std::array<double, 2> fallback) {
  if (!o.has(key)) return fallback;
  const json& v = o.get(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) fail(o.at(key), "expected [a, b], two numbers");
  return {v[0].get<double>(), v[1].get<double>()};
}

ModifyCurvesDesc read_entry(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "input", "curves"});
  ModifyCurvesDesc m;
  m.name = o.string("name");
  m.input = read_input(o);
  const json& curves = o.array_or_empty("curves");
  if (curves.size() > kMaxCurveModifiers) fail(o.at("curves"), "more than " + std::to_string(kMaxCurveModifiers) + " curves");
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Object c(curves[i], item(o.at("curves"), i), {"curve", "op", "value", "weight", "from", "to"});
    CurveModifierDesc d;
    d.curve = c.string("curve");
    d.op = c.choice<CurveOp>("op", {{"set", CurveOp::kSet}, {"add", CurveOp::kAdd}, {"scale", CurveOp::kScale}, {"remap", CurveOp::kRemap}},
                             CurveOp::kSet);
    d.value = read_number_input(c, "value", 0.0);
    d.weight = read_number_input(c, "weight", 1.0);
    d.from = pair_or(c, "from", d.from);
    d.to = pair_or(c, "to", d.to);
    m.curves.push_back(std::move(d));
  }
  return m;
}

}  // namespace

void read_modify_curves(const Object& graph, GraphDesc& out) {
  if (!graph.has("modify_curves")) return;
  ModifyCurvesDescs items;
  read_items(graph, "modify_curves", kMaxModifyCurves, "modify_curves entries", items, read_entry);
  out.kind_items[static_cast<std::size_t>(NodeKind::kModifyCurves)] = std::move(items);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kModifyCurvesOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (modify_curves(desc).size() > kMaxModifyCurves) {
    fail("/modify_curves", "the graph declares more than " + std::to_string(kMaxModifyCurves) + " modify_curves entries");
  }
}
std::size_t item_count(const GraphDesc& desc) { return modify_curves(desc).size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return modify_curves(desc)[i].name; }

// Checks, and the compiled modifiers (kept for expand in the kind's compile state).
void check_items(Compiler& c) {
  const auto items = modify_curves(c.desc());
  std::vector<std::vector<CurveModifier>> compiled(items.size());
  for (std::uint32_t i = 0; i < items.size(); ++i) {
    const ModifyCurvesDesc& m = items[i];
    const std::string path = "/modify_curves/" + std::to_string(i);
    check_entry_name(m.name, c.find(NodeKind::kModifyCurves, m.name), i, path, "modify_curves entry");
    if (m.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
    if (m.curves.size() > kMaxCurveModifiers) fail(path + "/curves", "more than " + std::to_string(kMaxCurveModifiers) + " curves");
    for (std::size_t k = 0; k < m.curves.size(); ++k) {
      const CurveModifierDesc& d = m.curves[k];
      const std::string at = path + "/curves/" + std::to_string(k);
      if (d.curve.empty()) fail(at + "/curve", "empty curve name");
      check_number_input(c.desc(), c.params(), d.value, at + "/value", "a curve operand");
      check_number_input(c.desc(), c.params(), d.weight, at + "/weight", "a curve weight");
      if (d.op == CurveOp::kRemap) {
        if (!std::isfinite(d.from[0]) || !std::isfinite(d.from[1]) || d.from[0] == d.from[1]) {
          fail(at + "/from", "remap needs [a, b], two different finite numbers");
        }
        if (!std::isfinite(d.to[0]) || !std::isfinite(d.to[1])) fail(at + "/to", "remap needs [c, d], two finite numbers");
      }
      CurveModifier out;
      out.curve = c.curve(d.curve, at + "/curve", true);
      out.op = d.op;
      out.value = d.value.parameter.empty() ? NumberInput{kNoParameter, d.value.value} : NumberInput{*c.params().find(d.value.parameter), 0.0};
      out.weight = d.weight.parameter.empty() ? NumberInput{kNoParameter, d.weight.value}
                                              : NumberInput{*c.params().find(d.weight.parameter), 0.0};
      out.from = d.from;
      out.to = d.to;
      compiled[i].push_back(out);
    }
    c.check_motion(m.input.front(), path + "/input");
  }
  c.kind_state(NodeKind::kModifyCurves) = std::move(compiled);
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(modify_curves(c.desc())[i].input.front(), "/modify_curves/" + std::to_string(i) + "/input");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kModifyCurves, m.name);
  const ModifyCurvesDesc& desc = modify_curves(c.desc())[i];
  const auto& compiled = std::any_cast<const std::vector<std::vector<CurveModifier>>&>(c.kind_state(NodeKind::kModifyCurves));
  std::any& slot = c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kModifyCurves)];
  if (!slot.has_value()) slot = ModifyCurvesNodes{};
  auto& nodes = std::any_cast<ModifyCurvesNodes&>(slot);
  const auto index = static_cast<std::uint32_t>(nodes.size());
  nodes.push_back({desc.name, "/modify_curves/" + std::to_string(i), 0, compiled[i]});
  const NodeIndex node = c.add_node(NodeKind::kModifyCurves, index, path);
  const NodeIndex input = c.expand(desc.input.front(), "/modify_curves/" + std::to_string(i) + "/input");
  std::any_cast<ModifyCurvesNodes&>(c.out().kind_entries_[static_cast<std::size_t>(NodeKind::kModifyCurves)])[index].input = input;
  c.leave();
  return node;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return modify_curves_nodes(def)[index].input; }

// The diagram: "modify curves 'face' (3)".
void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  const ModifyCurvesNode& n = modify_curves_nodes(def)[index];
  out.shape = NodeSketch::Shape::kBox;
  out.label = "modify curves " + quoted(n.name) + " (" + std::to_string(n.curves.size()) + ")";
}

}  // namespace

extern const KindRow kModifyCurvesKind = {
    NodeKind::kModifyCurves, "modify_curves", "modify curves", "modify_curves entry", "modify_curves", 2,
    "'modify_curves' needs \"version\": 2", false, &kModifyCurvesOps,
    load_detail::read_modify_curves,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    nullptr, pose_input, nullptr, sketch, nullptr, nullptr};

}  // namespace detail
}  // namespace sinew::graph
