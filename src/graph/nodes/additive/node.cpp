// Additive node: an additive clip (a clip minus a reference pose, docs/graph-format.md, "Additive")
// applied over a base motion with a weight. The clip's clock is a clip node's (mode, speed).
#include <algorithm>

#include "curves_eval.hpp"
#include "nodes/node_ops.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/runtime/additive.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::graph::detail {
namespace {

// The weight in [-kMaxAdditiveWeight, kMaxAdditiveWeight]: a parameter's value is clamped there
// (a constant outside it is refused when the graph compiles), so q^w and w * t_d stay finite.
float weight_of(const InstanceState& s, const AdditiveNode& add) {
  const double w = add.weight.parameter == kNoParam ? add.weight.value : s.params[add.weight.parameter];
  return static_cast<float>(std::clamp(w, -kMaxAdditiveWeight, kMaxAdditiveWeight));
}

// The clip's weight in the output, for tools (clip_weights) and the child update: clamp(w, 0, 1).
float clip_share(float weight) { return std::clamp(weight, 0.0f, 1.0f); }

void enter(InstanceState& s, std::uint32_t i) {
  const AdditiveNode& add = s.def->additives()[i];
  enter_node(s, add.base);
  enter_node(s, add.clip_node);
}

void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const AdditiveNode& add = s.def->additives()[i];
  update_node(s, add.base, ctx);
  UpdateContext clip = ctx;
  clip.weight = ctx.weight * clip_share(weight_of(s, add));
  clip.root_motion = nullptr;  // deltas carry no root motion
  update_node(s, add.clip_node, clip);
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const AdditiveNode& add = s.def->additives()[i];
  evaluate_node(s, add.base, out, curves);
  const float w = weight_of(s, add);
  if (w == 0.0f) return;
  const std::uint32_t c = s.def->nodes()[add.clip_node].index;
  const double clip_time_s = s.clips[c].player.time_s();
  const auto time_s = static_cast<float>(clip_time_s);
  const auto parents = s.binding->skeleton().parents();
  const std::span<const float> mask = add.mask == kNoMask ? std::span<const float>{} : s.binding->mask_weights(add.mask);
  const ScratchPose delta(s);
  if (!curves.empty()) {
    // Curves: base + w m (clip - reference), the clip's curves in the delta's slot.
    write_clip_curves(s, c, clip_time_s, delta.curves());
    add_curves(curves, delta.curves(), s.binding->additive_reference_curves(i), w,
               add.mask == kNoMask ? std::span<const float>{} : s.binding->mask_curve_weights(add.mask));
  }
  if (add.mask != kNoMask && !s.binding->mask_moves_joints(add.mask)) return;  // curves only: joints untouched
  if (add.rotation_space == LayerSpace::kLocal) {
    // The baked clip of deltas (bind_layers.cpp), sampled with identity deltas as its rest.
    sample_clip(s.binding->clip(c), s.binding->identity_pose(), time_s, s.cursors[c], delta.pose());
    apply_additive(parents, out, delta.pose(), w, AdditiveSpace::kLocal, out, mask);
    return;
  }
  sample_clip(s.binding->clip(c), s.binding->skeleton().rest_local(), time_s, s.cursors[c], delta.pose());
  make_additive(parents, delta.pose(), s.binding->additive_reference(i), AdditiveSpace::kModel, delta.pose(),
                s.rotation_scratch);
  apply_additive(parents, out, delta.pose(), w, AdditiveSpace::kModel, out, mask, s.rotation_scratch);
}

StateFacts facts(const InstanceState& s, std::uint32_t i) { return facts_of(s, s.def->additives()[i].base); }

void add_weights(const InstanceState& s, std::uint32_t i, float weight, std::span<float> out, float& frozen) {
  const AdditiveNode& add = s.def->additives()[i];
  add_clip_weights(s, add.base, weight, out, frozen);
  add_clip_weights(s, add.clip_node, weight * clip_share(weight_of(s, add)), out, frozen);
}

bool get(const InstanceState& s, std::uint32_t i, SyncPhase& out) { return get_phase(s, s.def->additives()[i].base, out); }

void set(InstanceState& s, std::uint32_t i, const SyncPhase& phase) { set_phase(s, s.def->additives()[i].base, phase); }

std::size_t need(const Definition& def, std::uint32_t i) {
  return std::max<std::size_t>(scratch_need(def, def.additives()[i].base), 1);
}

}  // namespace

extern const NodeOps kAdditiveOps = {enter, update, evaluate, facts, add_weights, get, set, need};

float additive_node_weight(const InstanceState& s, std::uint32_t additive_index) {
  return weight_of(s, s.def->additives()[additive_index]);
}

}  // namespace sinew::graph::detail
