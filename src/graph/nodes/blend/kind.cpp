// The blend kind: "blends" entries, two motions mixed by a float/int parameter
// (docs/graph-format.md, "Blends"); reading, checks, expansion, the diagram's box.
#include <utility>
#include <cmath>
#include <cstdio>

#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "nodes/node_ops.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph {

// The C++ builder's functions for the kind (sinew/graph/desc.hpp).
MotionDesc blend_motion(std::string blend) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kBlend;
  m.name = std::move(blend);
  return m;
}

BlendDesc& GraphBuilder::blend(std::string name, std::string parameter, double min, double max,
                               MotionDesc from, MotionDesc to) {
  desc_.blends.push_back(
      {std::move(name), std::move(parameter), min, max, std::move(from), std::move(to)});
  return desc_.blends.back();
}

namespace load_detail {
namespace {

BlendDesc read_blend(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "parameter", "range", "from", "to"});
  BlendDesc b;
  b.name = o.string("name");
  b.parameter = o.string("parameter");
  const json& range = o.get("range");
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number()) {
    fail(o.at("range"), "expected [min, max], two numbers");
  }
  b.min = range[0].get<double>();
  b.max = range[1].get<double>();
  b.from = read_motion_object(o.get("from"), o.at("from"));
  b.to = read_motion_object(o.get("to"), o.at("to"));
  return b;
}

}  // namespace

void read_blends(const Object& graph, GraphDesc& out) {
  read_items(graph, "blends", static_cast<std::size_t>(-1), "blends", out.blends, read_blend);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kBlendOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (desc.blends.size() > kMaxBlends) fail("/blends", "the graph declares more than " + std::to_string(kMaxBlends) + " blends");
}
std::size_t item_count(const GraphDesc& desc) { return desc.blends.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.blends[i].name; }

void check_items(Compiler& c) {
  const GraphDesc& d = c.desc();
  for (std::size_t b = 0; b < d.blends.size(); ++b) {
    const BlendDesc& blend = d.blends[b];
    const std::string path = "/blends/" + std::to_string(b);
    if (blend.name.empty()) fail(path + "/name", "empty blend name");
    if (c.find(NodeKind::kBlend, blend.name) != b) fail(path + "/name", "duplicate blend " + quoted(blend.name));
    check_number_parameter(d, c.params(), blend.parameter, path + "/parameter", "blend");
    if (!std::isfinite(blend.min) || !std::isfinite(blend.max) || !(blend.min < blend.max)) {
      fail(path + "/range", "range needs finite min < max");
    }
    c.check_motion(blend.from, path + "/from");
    c.check_motion(blend.to, path + "/to");
  }
}

void inputs(const Compiler& c, std::uint32_t b, const InputVisitor& visit) {
  const std::string path = "/blends/" + std::to_string(b);
  visit(c.desc().blends[b].from, path + "/from");
  visit(c.desc().blends[b].to, path + "/to");
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t b = *c.find(NodeKind::kBlend, m.name);
  const BlendDesc& desc = c.desc().blends[b];
  auto& blends = c.out().blends_;
  const auto blend_index = static_cast<std::uint32_t>(blends.size());
  blends.push_back({desc.name, *c.definition().find_parameter(desc.parameter), desc.min, desc.max, 0, 0});
  const NodeIndex node = c.add_node(NodeKind::kBlend, blend_index, path);
  const std::string base = "/blends/" + std::to_string(b);
  const NodeIndex from = c.expand(desc.from, base + "/from");
  const NodeIndex to = c.expand(desc.to, base + "/to");
  c.out().blends_[blend_index].from = from;
  c.out().blends_[blend_index].to = to;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding&) { return std::nullopt; }

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  const BlendNode& blend = def.blends()[index];
  out.shape = NodeSketch::Shape::kWeightBar;
  out.label = "blend '" + blend.name + "' (" + def.parameters()[blend.parameter].name + ")";
}

void live(const Instance& instance, std::uint32_t index, float, NodeLive& out) {
  const float to = instance.blend_weight(index);
  char text[96];
  std::snprintf(text, sizeof(text), "to %.2f", static_cast<double>(to));
  out.text = text;
  out.bar = to;
}

}  // namespace

extern const KindRow kBlendKind = {
    NodeKind::kBlend, "blend", "blend", "blend", "blends", 1, "", false, &kBlendOps,
    load_detail::read_blends,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, nullptr, nullptr, sketch, live, nullptr};

}  // namespace detail
}  // namespace sinew::graph
