// Shared by the IK node kinds (two_bone_ik_node.cpp, aim_node.cpp, foot_placement_node.cpp): their
// inputs' values, and the NodeOps entries of a node that passes its one input through (clocks,
// facts, phase and clip weights are the input's; only evaluate differs).
#pragma once

#include <algorithm>

#include <glm/vec3.hpp>

#include "nodes/node_ops.hpp"

namespace sinew::graph::detail {

inline glm::vec3 vec3_of(const InstanceState& s, const Vec3Input& in) {
  if (in.parameter == kNoParameter) {
    return glm::vec3(static_cast<float>(in.value[0]), static_cast<float>(in.value[1]), static_cast<float>(in.value[2]));
  }
  return glm::vec3(s.vec3s[s.def->vec3_slot(in.parameter)]);
}

// The input's value: its constant or its parameter's.
inline double number_of(const InstanceState& s, const NumberInput& in) {
  return in.parameter == kNoParameter ? in.value : s.params[in.parameter];
}

// The input's value clamped to [0, 1] (an IK node's weight).
inline float weight_of(const InstanceState& s, const NumberInput& in) {
  return static_cast<float>(std::clamp(number_of(s, in), 0.0, 1.0));
}

inline glm::vec3 vec3_of(const std::array<double, 3>& v) {
  return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

// `Input(def, index)` is the node's input node.
template <NodeIndex (*Input)(const Definition&, std::uint32_t)>
struct PassThrough {
  static void enter(InstanceState& s, std::uint32_t i) { enter_node(s, Input(*s.def, i)); }
  static void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) { update_node(s, Input(*s.def, i), ctx); }
  static StateFacts facts(const InstanceState& s, std::uint32_t i) { return facts_of(s, Input(*s.def, i)); }
  static void add_weights(const InstanceState& s, std::uint32_t i, float weight, std::span<float> out, float& frozen) {
    add_clip_weights(s, Input(*s.def, i), weight, out, frozen);
  }
  static bool get(const InstanceState& s, std::uint32_t i, SyncPhase& out) { return get_phase(s, Input(*s.def, i), out); }
  static void set(InstanceState& s, std::uint32_t i, const SyncPhase& phase) { set_phase(s, Input(*s.def, i), phase); }
  // The IK pass works in place on the input's pose (and the instance's model matrices).
  static std::size_t need(const Definition& def, std::uint32_t i) { return scratch_need(def, Input(def, i)); }
};

}  // namespace sinew::graph::detail
