// Aim node (version 2): the input's pose with a joint's axis turned toward a target within a cone,
// spread over a chain (runtime aim.hpp; docs/graph-format.md, "Aim").
#include "ik_support.hpp"
#include "sinew/runtime/aim.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return def.aims()[i].input; }
using Pass = PassThrough<input>;

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const AimNode& node = s.def->aims()[i];
  evaluate_node(s, node.input, out, curves);
  const float weight = weight_of(s, node.weight);
  if (weight <= 0.0f) return;
  const BoundAim& bound = s.binding->aim(i);
  AimChain chain;
  chain.joints = std::span<const JointIndex>(bound.joints.data(), bound.joint_count);
  chain.shares = node.shares;
  AimSettings settings;
  settings.aim_axis_local = vec3_of(node.axis);
  settings.max_angle_rad = static_cast<float>(node.max_angle_rad);
  settings.weight = weight;
  local_to_model(s.binding->skeleton().parents(), out, s.model);
  solve_aim(chain, vec3_of(s, node.target), settings, s.model, out);
}

}  // namespace

extern const NodeOps kAimOps = {Pass::enter, Pass::update, evaluate, Pass::facts, Pass::add_weights, Pass::get, Pass::set, Pass::need};

}  // namespace sinew::graph::detail
