// The aim kind: "aims" entries, a joint chain turned so an axis points at a target, over one
// input motion (docs/graph-format.md, "Aim"):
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

AimDesc& GraphBuilder::aim(std::string name, MotionDesc input) {
  AimDesc& aim = desc_.aims.emplace_back();
  aim.name = std::move(name);
  aim.input.push_back(std::move(input));
  return aim;
}

namespace load_detail {
namespace {

AimDesc read_aim(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "input", "chain", "shares", "axis", "target", "max_angle", "weight"});
  AimDesc aim;
  aim.name = o.string("name");
  aim.input = read_input(o);
  const json& chain = o.get("chain");
  if (!chain.is_array()) fail(o.at("chain"), std::string("expected an array of joint names, got ") + json_type(chain));
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (!chain[i].is_string()) fail(item(o.at("chain"), i), "expected a joint name");
    aim.chain.push_back(chain[i].get<std::string>());
  }
  const json& shares = o.array_or_empty("shares");
  for (std::size_t i = 0; i < shares.size(); ++i) {
    if (!shares[i].is_number()) fail(item(o.at("shares"), i), "expected a number");
    aim.shares.push_back(shares[i].get<double>());
  }
  aim.axis = vec3_or(o, "axis", {0.0, 0.0, 1.0});
  aim.target = read_vec3_input(o, "target");
  aim.max_angle_deg = o.number_or("max_angle", 180.0);
  aim.weight = read_number_input(o, "weight", 1.0);
  return aim;
}

}  // namespace

void read_aims(const Object& graph, GraphDesc& out) {
  read_items(graph, "aims", kMaxIkNodes, "entries", out.aims, read_aim);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kAimOps;

namespace {

void check_counts(const GraphDesc& desc) {
  if (desc.aims.size() > kMaxIkNodes) {
    fail("/aims", "the graph declares more than " + std::to_string(kMaxIkNodes) + " aims");
  }
}
std::size_t item_count(const GraphDesc& desc) { return desc.aims.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.aims[i].name; }

void check_aim(Compiler& c, std::uint32_t i) {
  const GraphDesc& desc = c.desc();
  const ParamNames& params = c.params();
  const AimDesc& aim = desc.aims[i];
  const std::string path = "/aims/" + std::to_string(i);
  check_entry_name(aim.name, c.find(NodeKind::kAim, aim.name), i, path, "aim");
  if (aim.input.size() != 1) fail(path + "/input", "needs exactly one input motion");
  if (aim.chain.empty() || aim.chain.size() > kMaxAimChainJoints) {
    fail(path + "/chain", "an aim chain has 1 to " + std::to_string(kMaxAimChainJoints) + " joints");
  }
  for (std::size_t j = 0; j < aim.chain.size(); ++j) check_joint_name(aim.chain[j], path + "/chain/" + std::to_string(j));
  if (!aim.shares.empty() && aim.shares.size() != aim.chain.size()) {
    fail(path + "/shares", "expected one share per chain joint (" + std::to_string(aim.chain.size()) + "), got " +
                               std::to_string(aim.shares.size()));
  }
  for (std::size_t j = 0; j < aim.shares.size(); ++j) {
    if (!std::isfinite(aim.shares[j]) || aim.shares[j] < 0.0) fail(path + "/shares/" + std::to_string(j), "a share is a number >= 0");
  }
  unit(aim.axis, path + "/axis");
  check_vec3_input(desc, params, aim.target, path + "/target");
  if (!std::isfinite(aim.max_angle_deg) || !(aim.max_angle_deg > 0.0)) {
    fail(path + "/max_angle", "max_angle must be a number > 0 (degrees; 180 or more = no limit)");
  }
  check_number_input(desc, params, aim.weight, path + "/weight", "weight");
}

void check_items(Compiler& c) {
  for (std::uint32_t i = 0; i < c.desc().aims.size(); ++i) check_aim(c, i);
}

void inputs(const Compiler& c, std::uint32_t i, const InputVisitor& visit) {
  visit(c.desc().aims[i].input.front(), "/aims/" + std::to_string(i) + "/input");
}

// The compiled entry (its input still unset), appended; returns its index.
std::uint32_t add(Compiler& c, std::uint32_t index) {
  const std::string path = "/aims/" + std::to_string(index);
  const AimDesc& d = c.desc().aims[index];
  AimNode n;
  n.name = d.name;
  n.json_path = path;
  n.chain = d.chain;
  for (const double s : d.shares) n.shares.push_back(static_cast<float>(s));
  n.axis = unit(d.axis, path + "/axis");
  n.target = vec3_input(c.definition(), d.target);
  n.max_angle_rad = d.max_angle_deg >= 180.0 ? 3.14159265358979323846 : d.max_angle_deg * kRadiansPerDegree;
  n.weight = number_input(c.definition(), d.weight);
  c.out().aims_.push_back(std::move(n));
  return static_cast<std::uint32_t>(c.out().aims_.size() - 1);
}

// Its compiled struct, then its one input below it.
NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t i = *c.find(NodeKind::kAim, m.name);
  const std::uint32_t index = add(c, i);
  const NodeIndex node = c.add_node(NodeKind::kAim, index, path);
  const NodeIndex input = c.expand(c.desc().aims[i].input.front(), "/aims/" + std::to_string(i) + "/input");
  c.out().aims_[index].input = input;
  c.leave();
  return node;
}

std::optional<Error> bind(Binding& b) {
  const Definition& def = b.definition();
  const Skeleton& skeleton = b.skeleton();
  auto& b_aims_ = BindSteps::aims(b);
  try {
  for (const AimNode& n : def.aims()) {
    BoundAim aim;
    for (std::size_t k = 0; k < n.chain.size(); ++k) {
      const std::string path = n.json_path + "/chain/" + std::to_string(k);
      aim.joints[k] = joint(skeleton, n.chain[k], path);
      if (k > 0) require_below(skeleton, aim.joints[k], aim.joints[k - 1], path, "aim chain");
    }
    aim.joint_count = n.chain.size();
    b_aims_.push_back(aim);
  }
  } catch (const BindError& e) {
    return Error{def.source() + ": " + e.path + ": " + e.message};
  }
  return std::nullopt;
}

NodeIndex pose_input(const Definition& def, std::uint32_t index) { return def.aims()[index].input; }

}  // namespace

extern const KindRow kAimKind = {
    NodeKind::kAim, "aim", "aim", "aim", "aims", 2, "'aim' needs \"version\": 2", false,
    &kAimOps,
    load_detail::read_aims,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, pose_input, nullptr, nullptr, nullptr, nullptr};

}  // namespace detail
}  // namespace sinew::graph
