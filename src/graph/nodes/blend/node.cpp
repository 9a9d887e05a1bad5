// Blend node (version 1): two motions by a parameter, weight of `to` =
// clamp((param - min) / (max - min), 0, 1).
#include <algorithm>

#include "curves_eval.hpp"
#include "nodes/node_ops.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {
namespace {

float weight_of(const InstanceState& s, std::uint32_t i) {
  const BlendNode& blend = s.def->blends()[i];
  const double x = (s.params[blend.parameter] - blend.min) / (blend.max - blend.min);
  return static_cast<float>(std::clamp(x, 0.0, 1.0));
}

void enter(InstanceState& s, std::uint32_t i) {
  enter_node(s, s.def->blends()[i].from);
  enter_node(s, s.def->blends()[i].to);
}

void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const BlendNode& blend = s.def->blends()[i];
  const float w = weight_of(s, i);
  UpdateContext from = ctx, to = ctx;
  from.weight = ctx.weight * (1.0f - w);
  to.weight = ctx.weight * w;
  update_node(s, blend.from, from);
  update_node(s, blend.to, to);
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const BlendNode& blend = s.def->blends()[i];
  const float w = weight_of(s, i);
  if (w <= 0.0f) return evaluate_node(s, blend.from, out, curves);
  if (w >= 1.0f) return evaluate_node(s, blend.to, out, curves);
  const ScratchPose to_pose(s);
  evaluate_node(s, blend.from, out, curves);
  evaluate_node(s, blend.to, to_pose.pose(), to_pose.curves());
  blend_curves(curves, to_pose.curves(), w, curves);
  blend_two(out, to_pose.pose(), w, out);
}

// The input that dominates the blend speaks for it.
NodeIndex dominant(const InstanceState& s, std::uint32_t i) {
  const BlendNode& blend = s.def->blends()[i];
  return weight_of(s, i) >= 0.5f ? blend.to : blend.from;
}

StateFacts facts(const InstanceState& s, std::uint32_t i) { return facts_of(s, dominant(s, i)); }

void add_weights(const InstanceState& s, std::uint32_t i, float weight, std::span<float> out, float& frozen) {
  const BlendNode& blend = s.def->blends()[i];
  const float b = weight_of(s, i);
  add_clip_weights(s, blend.from, weight * (1.0f - b), out, frozen);
  add_clip_weights(s, blend.to, weight * b, out, frozen);
}

bool get(const InstanceState& s, std::uint32_t i, SyncPhase& out) { return get_phase(s, dominant(s, i), out); }

void set(InstanceState& s, std::uint32_t i, const SyncPhase& phase) {
  set_phase(s, s.def->blends()[i].from, phase);
  set_phase(s, s.def->blends()[i].to, phase);
}

std::size_t need(const Definition& def, std::uint32_t i) {
  const BlendNode& blend = def.blends()[i];
  return std::max(scratch_need(def, blend.from), 1 + scratch_need(def, blend.to));
}

}  // namespace

extern const NodeOps kBlendOps = {enter, update, evaluate, facts, add_weights, get, set, need};

float blend_node_weight(const InstanceState& s, std::uint32_t blend_index) { return weight_of(s, blend_index); }

}  // namespace sinew::graph::detail
