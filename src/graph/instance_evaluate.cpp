// Instance::evaluate: sampling clips and blending poses, bottom-up through the node tree.
#include "sinew/graph/instance.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph {

void Instance::evaluate(std::span<Transform> out_local) { evaluate_node(0, out_local); }

void Instance::evaluate_node(NodeIndex node, std::span<Transform> out) {
  const Definition& def = definition();
  const Node& n = def.nodes()[node];
  switch (n.kind) {
    case NodeKind::kClip: {
      const auto time_s = static_cast<float>(clips_[n.index].player.time_s());
      sample_clip(binding_->clip(n.index), binding_->skeleton().rest_local(), time_s, cursors_[n.index], out);
      return;
    }
    case NodeKind::kBlend: {
      const BlendNode& blend = def.blends()[n.index];
      const float w = blend_weight(n.index);
      if (w <= 0.0f) return evaluate_node(blend.from, out);
      if (w >= 1.0f) return evaluate_node(blend.to, out);
      const std::span<Transform> to_pose = pose(n.index);
      evaluate_node(blend.from, out);
      evaluate_node(blend.to, to_pose);
      blend_two(out, to_pose, w, out);
      return;
    }
    case NodeKind::kMachine: evaluate_machine(n.index, out); return;
  }
}

// Pose slots of machine m: snapshot and scratch, after one scratch slot per blend.
void Instance::evaluate_machine(std::uint32_t machine_index, std::span<Transform> out) {
  const Definition& def = definition();
  const MachineNode& machine = def.machines()[machine_index];
  const MachineRuntime& rt = machines_[machine_index];
  evaluate_node(def.state(machine, rt.current).node, out);
  if (rt.transition == kNoIndex) return;
  const std::size_t slot = def.blends().size() + 2 * machine_index;
  std::span<Transform> source = pose(slot);  // the snapshot
  if (!rt.from_snapshot) {
    source = pose(slot + 1);
    evaluate_node(def.state(machine, rt.play_source).node, source);
  }
  blend_two(source, out, rt.weight, out);
}

// Stores the machine's output pose as it is now into its snapshot slot (before a switch).
void Instance::capture_snapshot(std::uint32_t machine_index) {
  const Definition& def = definition();
  const MachineNode& machine = def.machines()[machine_index];
  const MachineRuntime& rt = machines_[machine_index];
  const std::size_t slot = def.blends().size() + 2 * machine_index;
  const std::span<Transform> snapshot = pose(slot);
  const std::span<Transform> scratch = pose(slot + 1);
  if (rt.transition == kNoIndex) return evaluate_node(def.state(machine, rt.current).node, snapshot);
  // Mid-fade: snapshot = blend(source, current, weight), computed in place.
  if (!rt.from_snapshot) evaluate_node(def.state(machine, rt.play_source).node, snapshot);
  evaluate_node(def.state(machine, rt.current).node, scratch);
  blend_two(snapshot, scratch, rt.weight, snapshot);
}

}  // namespace sinew::graph
