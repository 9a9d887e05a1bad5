// The two-bone IK kind: "two_bone_iks" entries, a root -> mid -> end chain solved toward a
// target over one input motion (docs/graph-format.md, "Two-bone IK"):
// reading, checks, expansion and binding; its evaluation is node.cpp.
#include <cmath>
#include <string>
#include <utility>

#include "bind_steps.hpp"
#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph {

TwoBoneIkDesc& GraphBuilder::two_bone_ik(std::string name, MotionDesc input) {
  TwoBoneIkDesc& ik = desc_.two_bone_iks.emplace_back();
  ik.name = std::move(name);
  ik.input.push_back(std::move(input));
  return ik;
}

namespace load_detail {
namespace {

TwoBoneIkDesc read_two_bone_ik(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"name", "input", "root", "mid", "end", "target", "bend", "pole", "hinge_axis", "soft_start", "weight"});
  TwoBoneIkDesc ik;
  ik.name = o.string("name");
  ik.input = read_input(o);
  ik.root = o.string("root");
  ik.mid = o.string("mid");
  ik.end = o.string("end");
  ik.target = read_vec3_input(o, "target");
  ik.bend = o.choice<IkBend>("bend", {{"pole", IkBend::kPole}, {"hinge", IkBend::kHinge}, {"plane", IkBend::kPlane}},
                             IkBend::kPole);
  if (ik.bend == IkBend::kPole) {
    if (!o.has("pole")) fail(path, "missing key 'pole' (\"bend\": \"pole\", the default, bends the mid joint toward it)");
    ik.pole = read_vec3_input(o, "pole");
  } else if (o.has("pole")) {
    fail(o.at("pole"), "'pole' applies to \"bend\": \"pole\" only");
  }
  if (ik.bend != IkBend::kHinge && o.has("hinge_axis")) fail(o.at("hinge_axis"), "'hinge_axis' applies to \"bend\": \"hinge\" only");
  ik.hinge_axis = vec3_or(o, "hinge_axis", {1.0, 0.0, 0.0});
  ik.soft_start = o.number_or("soft_start", 1.0);
  ik.weight = read_number_input(o, "weight", 1.0);
  return ik;
}

}  // namespace

void read_two_bone_iks(const Object& graph, GraphDesc& out) {
  read_items(graph, "two_bone_iks", kMaxIkNodes, "entries", out.two_bone_iks, read_two_bone_ik);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kTwoBoneIkOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (desc.two_bone_iks.size() > kMaxIkNodes) {
    fail("/two_bone_iks", "the graph declares more than " + std::to_string(kMaxIkNodes) + " two_bone_iks");
  }
}
std::size_t item_count(const GraphDesc& desc) { return desc.two_bone_iks.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.two_bone_iks[i].name; }

void check_two_bone(Compiler& c, std::uint32_t i) {
  const GraphDesc& desc = c.desc();
  const ParamNames& params = c.params();
  const TwoBoneIkDesc& ik = desc.two_bone_iks[i];
  const std::string path = "/two_bone_iks/" + std::to_string(i);
  check_entry_name(ik.name, c.find(NodeKind::kTwoBoneIk, ik.name), i, path, "two-bone IK");
  if (ik.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
  check_joint_name(ik.root, path + "/root");
  check_joint_name(ik.mid, path + "/mid");
  check_joint_name(ik.end, path + "/end");
  check_vec3_input(desc, params, ik.target, path + "/target");
  if (ik.bend == IkBend::kPole) check_vec3_input(desc, params, ik.pole, path + "/pole");
  if (ik.bend == IkBend::kHinge) unit(ik.hinge_axis, path + "/hinge_axis");
  check_soft_start(ik.soft_start, path + "/soft_start");
  check_number_input(desc, params, ik.weight, path + "/weight", "weight");
}

void check_items(Compiler& c) {
  for (std::uint32_t i = 0; i < c.desc().two_bone_iks.size(); ++i) check_two_bone(c, i);
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(c.desc().two_bone_iks[i].input.front(), "/two_bone_iks/" + std::to_string(i) + "/input");
}

// The compiled entry (its input still unset), appended; returns its index.
std::uint32_t add(Compiler& c, std::uint32_t index) {
  const std::string path = "/two_bone_iks/" + std::to_string(index);
  const TwoBoneIkDesc& d = c.desc().two_bone_iks[index];
  TwoBoneIkNode n;
  n.name = d.name;
  n.json_path = path;
  n.root = d.root;
  n.mid = d.mid;
  n.end = d.end;
  n.target = vec3_input(c.definition(), d.target);
  n.bend = d.bend;
  n.pole = vec3_input(c.definition(), d.pole);
  if (d.bend == IkBend::kHinge) n.hinge_axis = unit(d.hinge_axis, path + "/hinge_axis");
  n.soft_start = d.soft_start;
  n.weight = number_input(c.definition(), d.weight);
  c.out().two_bone_iks_.push_back(std::move(n));
  return static_cast<std::uint32_t>(c.out().two_bone_iks_.size() - 1);
}

// Its compiled struct, then its one input below it.
NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kTwoBoneIk, m.name);
  const std::uint32_t index = add(c, i);
  const NodeIndex node = c.add_node(NodeKind::kTwoBoneIk, index, path);
  const NodeIndex input = c.expand(c.desc().two_bone_iks[i].input.front(), "/two_bone_iks/" + std::to_string(i) + "/input");
  c.out().two_bone_iks_[index].input = input;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) {
  const Definition& def = b.definition();
  const Skeleton& skeleton = b.skeleton();
  auto& b_two_bone_iks_ = BindSteps::two_bone_iks(b);
  try {
  for (const TwoBoneIkNode& n : def.two_bone_iks()) {
    b_two_bone_iks_.push_back({two_bone_chain(skeleton, n.root, n.mid, n.end, n.json_path, "root", "mid", "end", "two-bone IK")});
  }
  } catch (const BindError& e) {
    return Error{def.source() + ": " + e.path + ": " + e.message};
  }
  return std::nullopt;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return def.two_bone_iks()[index].input; }

}  // namespace

extern const KindRow kTwoBoneIkKind = {
    NodeKind::kTwoBoneIk, "two_bone_ik", "two-bone IK", "two_bone_ik", "two_bone_iks", 2, "'two_bone_ik' needs \"version\": 2", false,
    &kTwoBoneIkOps,
    load_detail::read_two_bone_iks,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, nullptr, nullptr, nullptr, nullptr};

}  // namespace detail
}  // namespace sinew::graph
