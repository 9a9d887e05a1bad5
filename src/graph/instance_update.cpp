// Instance::update: advancing clocks and taking state machine transitions.
#include <algorithm>

#include "sinew/graph/instance.hpp"

namespace sinew::graph {
namespace {

// A fade counts as complete within this much of its duration, so that summing frame steps
// (1/30 + ... six times) does not add a frame through rounding.
constexpr double kFadeEpsilon_s = 1e-9;

float fade_weight(Curve curve, double elapsed_s, double duration_s) {
  const double x = std::clamp(elapsed_s / duration_s, 0.0, 1.0);
  switch (curve) {
    case Curve::kLinear: return static_cast<float>(x);
    case Curve::kSmoothstep: return static_cast<float>(x * x * (3.0 - 2.0 * x));
  }
  return static_cast<float>(x);
}

// No fade any more: the current state has the whole weight. Status kFinished for this update.
void end_fade(MachineRuntime& rt) {
  rt.transition = kNoIndex;
  rt.play_source = kNoIndex;
  rt.from_snapshot = false;
  rt.snapshot_is_from_state = false;
  rt.weight = 1.0f;
  rt.status = MachineStatus::kFinished;
}

}  // namespace

void Instance::enter(NodeIndex node) {
  const Definition& def = definition();
  const Node& n = def.nodes()[node];
  switch (n.kind) {
    case NodeKind::kClip: {
      const ClipNode& clip = def.clips()[n.index];
      ClipRuntime& rt = clips_[n.index];
      rt.player.reset(static_cast<double>(binding_->clip(n.index).duration_s()), clip.mode, clip.speed,
                      clip.start_time_s);
      rt.events = {};
      return;
    }
    case NodeKind::kBlend:
      enter(def.blends()[n.index].from);
      enter(def.blends()[n.index].to);
      return;
    case NodeKind::kMachine: {
      const MachineNode& machine = def.machines()[n.index];
      machines_[n.index] = MachineRuntime{};
      machines_[n.index].current = machine.initial;
      enter(def.state(machine, machine.initial).node);
      return;
    }
  }
}

void Instance::update(double dt_s) { update_node(0, std::max(0.0, dt_s)); }

void Instance::update_node(NodeIndex node, double dt_s) {
  const Definition& def = definition();
  const Node& n = def.nodes()[node];
  switch (n.kind) {
    case NodeKind::kClip: clips_[n.index].events = clips_[n.index].player.advance(dt_s); return;
    case NodeKind::kBlend:
      update_node(def.blends()[n.index].from, dt_s);
      update_node(def.blends()[n.index].to, dt_s);
      return;
    case NodeKind::kMachine: update_machine(n.index, dt_s); return;
  }
}

void Instance::update_machine(std::uint32_t machine_index, double dt_s) {
  const Definition& def = definition();
  const MachineNode& machine = def.machines()[machine_index];
  MachineRuntime& rt = machines_[machine_index];

  rt.state_time_s += dt_s;
  update_node(def.state(machine, rt.current).node, dt_s);
  if (rt.transition != kNoIndex) {
    if (rt.play_source != kNoIndex) update_node(def.state(machine, rt.play_source).node, dt_s);
    rt.fade_elapsed_s += dt_s;
    if (rt.fade_elapsed_s + kFadeEpsilon_s >= rt.fade_duration_s) {
      end_fade(rt);
    } else {
      rt.weight = fade_weight(def.transitions()[rt.transition].curve, rt.fade_elapsed_s, rt.fade_duration_s);
    }
  } else if (rt.status == MachineStatus::kFinished) {
    rt.status = MachineStatus::kNormal;
  }

  if (rt.transition == kNoIndex || def.transitions()[rt.transition].interruptible) {
    try_transitions(machine_index);
  }
}

StateFacts Instance::facts_of(NodeIndex node) const {
  const Definition& def = definition();
  const Node& n = def.nodes()[node];
  switch (n.kind) {
    case NodeKind::kClip: {
      const Player& player = clips_[n.index].player;
      return {0.0, player.normalized_time(), player.finished()};
    }
    case NodeKind::kBlend: {
      // The input that dominates the blend speaks for it.
      const BlendNode& blend = def.blends()[n.index];
      return facts_of(blend_weight(n.index) >= 0.5f ? blend.to : blend.from);
    }
    case NodeKind::kMachine: {
      const MachineNode& machine = def.machines()[n.index];
      return facts_of(def.state(machine, machines_[n.index].current).node);
    }
  }
  return {};
}

bool Instance::try_transitions(std::uint32_t machine_index) {
  const Definition& def = definition();
  const MachineNode& machine = def.machines()[machine_index];
  const MachineRuntime& rt = machines_[machine_index];
  const StateNode& state = def.state(machine, rt.current);
  StateFacts facts = facts_of(state.node);
  facts.state_time_s = rt.state_time_s;
  const auto candidates = def.candidates().subspan(state.first_candidate, state.candidate_count);
  for (const std::uint32_t t : candidates) {
    const TransitionNode& tr = def.transitions()[t];
    if (tr.exit_time >= 0.0 && facts.normalized_time < tr.exit_time) continue;
    if (!graph::evaluate(tr.condition, params_, facts)) continue;
    for (const std::uint16_t trigger : tr.condition.triggers) params_[trigger] = 0.0;
    fire_transition(machine_index, t);
    return true;
  }
  return false;
}

void Instance::fire_transition(std::uint32_t machine_index, std::uint32_t transition) {
  const Definition& def = definition();
  const MachineNode& machine = def.machines()[machine_index];
  MachineRuntime& rt = machines_[machine_index];
  const TransitionNode& tr = def.transitions()[transition];

  const bool cut = tr.duration_s <= 0.0;
  const bool mid_fade = rt.transition != kNoIndex;
  const bool play = !cut && !mid_fade && tr.source == FadeSource::kPlay && tr.to != rt.current;
  if (!cut && !play) capture_snapshot(machine_index);  // reads rt as it is now

  rt.from = rt.current;
  rt.current = tr.to;
  rt.state_time_s = 0.0;
  enter(def.state(machine, tr.to).node);
  if (cut) {
    end_fade(rt);
    return;
  }
  rt.transition = transition;
  rt.play_source = play ? rt.from : kNoIndex;
  rt.from_snapshot = !play;
  rt.snapshot_is_from_state = !play && !mid_fade && rt.from != rt.current;
  rt.fade_elapsed_s = 0.0;
  rt.fade_duration_s = tr.duration_s;
  rt.weight = 0.0f;
  rt.status = MachineStatus::kTransitioning;
}

}  // namespace sinew::graph
