// Layer node: a base motion with layers over it, each with a weight, a bone mask and a rotation
// space, applied in order by sinew::layered_blend (docs/graph-format.md, "Layers").
#include <algorithm>
#include <array>

#include "curves_eval.hpp"
#include "nodes/node_ops.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/runtime/layered_blend.hpp"

namespace sinew::graph::detail {
namespace {

float weight_of(const InstanceState& s, const LayerEntryNode& entry) {
  const double v = entry.weight.parameter == kNoParam ? entry.weight.value : s.params[entry.weight.parameter];
  return static_cast<float>(std::clamp(v, 0.0, 1.0));
}

std::span<const float> mask_of(const InstanceState& s, const LayerEntryNode& entry) {
  return entry.mask == kNoMask ? std::span<const float>{} : s.binding->mask_weights(entry.mask);
}

// The layer's weight at the layer root joint: how much of the root motion it takes.
float root_weight(const InstanceState& s, const LayerEntryNode& entry, float weight) {
  const std::span<const float> mask = mask_of(s, entry);
  return mask.empty() ? weight : weight * mask[s.binding->layer_root_joint()];
}

void enter(InstanceState& s, std::uint32_t i) {
  const LayerNode& layer = s.def->layers()[i];
  enter_node(s, layer.base);
  for (const LayerEntryNode& entry : s.def->entries(layer)) enter_node(s, entry.motion);
}

// Root motion: the base's, replaced in order by each "root_motion" layer by its root weight r:
// total = (...((base (1 - r_1) + L_1 r_1) (1 - r_2) + L_2 r_2)...). So the base is updated with
// weight ctx.weight * prod (1 - r_j) over those layers, such a layer k with ctx.weight * r_k *
// prod_{j > k} (1 - r_j), and every other layer with ctx.weight * W_k and no root motion. (The
// weights, not a scaled copy of the motion: sync group members add theirs after the tree's update.)
void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const LayerNode& layer = s.def->layers()[i];
  const auto entries = s.def->entries(layer);
  std::array<float, kMaxLayersPerNode + 1> kept{};  // kept[k]: product of (1 - r_j) over root-motion layers j >= k
  kept[entries.size()] = 1.0f;
  for (std::size_t k = entries.size(); k-- > 0;) {
    const LayerEntryNode& entry = entries[k];
    kept[k] = kept[k + 1] * (entry.root_motion ? 1.0f - root_weight(s, entry, weight_of(s, entry)) : 1.0f);
  }
  UpdateContext base = ctx;
  base.weight = ctx.weight * kept[0];
  update_node(s, layer.base, base);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const LayerEntryNode& entry = entries[k];
    const float w = weight_of(s, entry);
    UpdateContext child = ctx;
    if (entry.root_motion) {
      child.weight = ctx.weight * root_weight(s, entry, w) * kept[k + 1];
    } else {
      child.weight = ctx.weight * w;
      child.root_motion = nullptr;
    }
    update_node(s, entry.motion, child);
  }
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const LayerNode& layer = s.def->layers()[i];
  evaluate_node(s, layer.base, out, curves);
  for (const LayerEntryNode& entry : s.def->entries(layer)) {
    const float w = weight_of(s, entry);
    if (w <= 0.0f) continue;
    const ScratchPose pose(s);
    evaluate_node(s, entry.motion, pose.pose(), pose.curves());
    layer_curves(curves, pose.curves(), w, entry.mask == kNoMask ? std::span<const float>{} : s.binding->mask_curve_weights(entry.mask));
    if (entry.mask != kNoMask && !s.binding->mask_moves_joints(entry.mask)) continue;  // curves only: joints untouched
    // One layer at a time over the result so far: the same as layered_blend over the whole list.
    const PoseLayer one{pose.pose(), w, mask_of(s, entry),
                        entry.rotation_space == LayerSpace::kModel ? LayerRotationSpace::kModel
                                                                   : LayerRotationSpace::kLocal};
    layered_blend(s.binding->skeleton().parents(), out, std::span<const PoseLayer>(&one, 1), out, s.rotation_scratch);
  }
}

StateFacts facts(const InstanceState& s, std::uint32_t i) { return facts_of(s, s.def->layers()[i].base); }

// The base counts with the node's weight, each layer with the node's weight times its own.
void add_weights(const InstanceState& s, std::uint32_t i, float weight, std::span<float> out, float& frozen) {
  const LayerNode& layer = s.def->layers()[i];
  add_clip_weights(s, layer.base, weight, out, frozen);
  for (const LayerEntryNode& entry : s.def->entries(layer)) {
    add_clip_weights(s, entry.motion, weight * weight_of(s, entry), out, frozen);
  }
}

bool get(const InstanceState& s, std::uint32_t i, SyncPhase& out) { return get_phase(s, s.def->layers()[i].base, out); }

void set(InstanceState& s, std::uint32_t i, const SyncPhase& phase) { set_phase(s, s.def->layers()[i].base, phase); }

std::size_t need(const Definition& def, std::uint32_t i) {
  const LayerNode& layer = def.layers()[i];
  std::size_t most = scratch_need(def, layer.base);
  for (const LayerEntryNode& entry : def.entries(layer)) most = std::max(most, 1 + scratch_need(def, entry.motion));
  return most;
}

}  // namespace

extern const NodeOps kLayerOps = {enter, update, evaluate, facts, add_weights, get, set, need};

float layer_entry_weight(const InstanceState& s, std::uint32_t entry_index) {
  return weight_of(s, s.def->layer_entries()[entry_index]);
}

}  // namespace sinew::graph::detail
