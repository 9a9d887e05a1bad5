// What a node kind implements to run: each kind's folder (nodes/<kind>/node.cpp) defines one
// NodeOps, which its row in the kind table (kind_table.hpp) points to.
//
// Adding a node kind: a folder nodes/<kind>/ with kind.cpp (its `const KindRow k<Name>Kind`:
// load, check, expand, bind, trace, diagram) and node.cpp (its NodeOps), its public header
// sinew/graph/nodes/<kind>.hpp, and one line X(<Name>) in SINEW_GRAPH_NODE_KINDS
// (sinew/graph/node_kinds.hpp). Nothing else names it: the build takes the folder's sources, and
// docs/graph-format.md ("Node kinds, for implementers") says what each function does.
//
// A frame is two passes over the expanded node tree:
// - update(ctx): advance clocks and take transitions, top-down. ctx.weight is the node's weight in
//   the output pose after this update (the product of the weights above it), so leaves add their
//   root motion as weight * delta into ctx.root_motion.
// - evaluate(out, curves): write the node's local pose and its curves (one per
//   Binding::curve_names(); empty when the binding has none), bottom-up. Scratch poses come from the pool
//   (ScratchPose); scratch_need() says how many a node's evaluate (with its children) holds at once,
//   so that the Instance sizes the pool when it is created.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/expression.hpp"
#include "sinew/graph/instance_state.hpp"

namespace sinew::graph::detail {

struct UpdateContext {
  double dt_s = 0.0;
  float weight = 1.0f;
  RootMotion* root_motion = nullptr;
  // Reflections above the node (a pose operation that mirrors): bit 0, 1, 2 negate the x, y, z of
  // the root motion the node adds; its yaw is negated when exactly one of x and z is.
  std::uint8_t root_motion_flips = 0;
};

// Where a motion is in its cycle, for transitions with "sync": true.
struct SyncPhase {
  double cycle_fraction = 0.0;          // normalized time of the clip that sets the phase, [0, 1)
  const std::string* marker = nullptr;  // the last marker passed (nullptr: no markers)
  double marker_fraction = 0.0;         // [0, 1) of the way to the next marker
};

struct NodeOps {
  void (*enter)(InstanceState&, std::uint32_t index);
  void (*update)(InstanceState&, std::uint32_t index, const UpdateContext& ctx);
  void (*evaluate)(InstanceState&, std::uint32_t index, std::span<Transform> out, std::span<float> curves);
  StateFacts (*facts)(const InstanceState&, std::uint32_t index);
  void (*add_clip_weights)(const InstanceState&, std::uint32_t index, float weight, std::span<float> out, float& frozen);
  bool (*get_phase)(const InstanceState&, std::uint32_t index, SyncPhase& out);
  void (*set_phase)(InstanceState&, std::uint32_t index, const SyncPhase& phase);
  std::size_t (*scratch_need)(const Definition&, std::uint32_t index);
};

const NodeOps& ops_of(NodeKind kind);

// Tool views shared with Instance.
float blend_node_weight(const InstanceState& s, std::uint32_t blend_index);
void update_blend_space_weights(InstanceState& s, std::uint32_t space_index);
// The weight of a layer entry (index into Definition::layer_entries()) now: clamp(value, 0, 1).
float layer_entry_weight(const InstanceState& s, std::uint32_t entry_index);
// The weight of an additive now (any finite number).
float additive_node_weight(const InstanceState& s, std::uint32_t additive_index);

inline void enter_node(InstanceState& s, NodeIndex node) {
  const Node& n = s.def->nodes()[node];
  ops_of(n.kind).enter(s, n.index);
}
inline void update_node(InstanceState& s, NodeIndex node, const UpdateContext& ctx) {
  const Node& n = s.def->nodes()[node];
  ops_of(n.kind).update(s, n.index, ctx);
}
inline void evaluate_node(InstanceState& s, NodeIndex node, std::span<Transform> out, std::span<float> curves) {
  const Node& n = s.def->nodes()[node];
  ops_of(n.kind).evaluate(s, n.index, out, curves);
}
inline StateFacts facts_of(const InstanceState& s, NodeIndex node) {
  const Node& n = s.def->nodes()[node];
  return ops_of(n.kind).facts(s, n.index);
}
inline void add_clip_weights(const InstanceState& s, NodeIndex node, float weight, std::span<float> out, float& frozen) {
  const Node& n = s.def->nodes()[node];
  ops_of(n.kind).add_clip_weights(s, n.index, weight, out, frozen);
}
inline bool get_phase(const InstanceState& s, NodeIndex node, SyncPhase& out) {
  const Node& n = s.def->nodes()[node];
  return ops_of(n.kind).get_phase(s, n.index, out);
}
inline void set_phase(InstanceState& s, NodeIndex node, const SyncPhase& phase) {
  const Node& n = s.def->nodes()[node];
  ops_of(n.kind).set_phase(s, n.index, phase);
}
inline std::size_t scratch_need(const Definition& def, NodeIndex node) {
  const Node& n = def.nodes()[node];
  return ops_of(n.kind).scratch_need(def, n.index);
}

// A pose borrowed from the pool for the length of a scope.
class ScratchPose {
 public:
  explicit ScratchPose(InstanceState& s) : s_(s) {
    pose_ = s.scratch.subspan(s.scratch_used * s.joint_count, s.joint_count);
    curves_ = s.scratch_curves.subspan(s.scratch_used * s.curve_count, s.curve_count);
    ++s.scratch_used;
  }
  ~ScratchPose() { --s_.scratch_used; }
  ScratchPose(const ScratchPose&) = delete;
  ScratchPose& operator=(const ScratchPose&) = delete;
  std::span<Transform> pose() const { return pose_; }
  std::span<float> curves() const { return curves_; }

 private:
  InstanceState& s_;
  std::span<Transform> pose_;
  std::span<float> curves_;
};

inline void add_weighted(RootMotion* total, float weight, const RootMotion& delta, std::uint8_t flips) {
  if (total == nullptr || weight <= 0.0f) return;
  RootMotion d = delta;
  if (flips != 0) {
    if ((flips & 1u) != 0) d.translation.x = -d.translation.x;
    if ((flips & 2u) != 0) d.translation.y = -d.translation.y;
    if ((flips & 4u) != 0) d.translation.z = -d.translation.z;
    if (((flips & 1u) != 0) != ((flips & 4u) != 0)) d.yaw_rad = -d.yaw_rad;
  }
  total->translation += d.translation * weight;
  total->yaw_rad += d.yaw_rad * weight;
}

}  // namespace sinew::graph::detail
