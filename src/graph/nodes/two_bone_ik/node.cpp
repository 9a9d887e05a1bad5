// Two-bone IK node (version 2): the input's pose with a root -> mid -> end chain solved toward a
// target (runtime two_bone_ik.hpp; docs/graph-format.md, "Two-bone IK").
#include "ik_support.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew::graph::detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return def.two_bone_iks()[i].input; }
using Pass = PassThrough<input>;

TwoBoneBend bend_of(IkBend bend) {
  switch (bend) {
    case IkBend::kPole: return TwoBoneBend::kPole;
    case IkBend::kHinge: return TwoBoneBend::kHinge;
    case IkBend::kPlane: return TwoBoneBend::kPlane;
  }
  return TwoBoneBend::kPole;
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const TwoBoneIkNode& node = s.def->two_bone_iks()[i];
  evaluate_node(s, node.input, out, curves);
  const float weight = weight_of(s, node.weight);
  if (weight <= 0.0f) return;
  TwoBoneIkSettings settings;
  settings.bend = bend_of(node.bend);
  if (node.bend == IkBend::kPole) settings.pole_model = vec3_of(s, node.pole);
  settings.hinge_axis_mid = vec3_of(node.hinge_axis);
  settings.soft_start = static_cast<float>(node.soft_start);
  settings.weight = weight;
  local_to_model(s.binding->skeleton().parents(), out, s.model);
  solve_two_bone_ik(s.binding->two_bone_ik(i).chain, vec3_of(s, node.target), settings, s.model, out);
}

}  // namespace

extern const NodeOps kTwoBoneIkOps = {Pass::enter, Pass::update, evaluate, Pass::facts, Pass::add_weights,
                               Pass::get, Pass::set, Pass::need};

}  // namespace sinew::graph::detail
