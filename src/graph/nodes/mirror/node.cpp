// Mirror node (version 2): the input's pose mirrored (runtime mirror.hpp), its root motion
// reflected through the update context; events, sync and clip weights are the input's
// (docs/graph-format.md, "Mirror").
#include <algorithm>

#include "curves_eval.hpp"
#include "ik_support.hpp"
#include "sinew/graph/nodes/mirror.hpp"

namespace sinew::graph::detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return mirror_nodes(def)[i].input; }
using Pass = PassThrough<input>;

std::uint8_t flip_bit(MirrorAxis axis) {
  switch (axis) {
    case MirrorAxis::kX: return 1u;
    case MirrorAxis::kY: return 2u;
    case MirrorAxis::kZ: return 4u;
  }
  return 1u;
}

// The input's root motion is reflected as it is added (the flips travel with the context, so
// clips of a sync group, whose motion is added when the group advances, are reflected too).
void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  UpdateContext inner = ctx;
  inner.root_motion_flips = static_cast<std::uint8_t>(ctx.root_motion_flips ^ flip_bit(mirror_nodes(*s.def)[i].axis));
  update_node(s, input(*s.def, i), inner);
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  evaluate_node(s, input(*s.def, i), out, curves);
  mirror_curves(curves, s.binding->mirrored_curves());
  const ScratchPose model_in(s);
  const ScratchPose model_out(s);
  mirror_pose(mirror_rigs(*s.binding)[i], s.binding->skeleton().parents(), out, model_in.pose(), model_out.pose(), out);
}

// The input's, then two poses of model-space scratch.
std::size_t need(const Definition& def, std::uint32_t i) { return std::max<std::size_t>(scratch_need(def, input(def, i)), 2); }

}  // namespace

extern const NodeOps kMirrorOps = {Pass::enter, update, evaluate, Pass::facts, Pass::add_weights, Pass::get, Pass::set, need};

}  // namespace sinew::graph::detail
