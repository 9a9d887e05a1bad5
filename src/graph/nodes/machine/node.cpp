// State machine node: the current state, transitions checked after the clocks advance, crossfades
// from a frozen snapshot or a still-playing source, inertialized transitions (instance.hpp has the
// rules in short, docs/graph-format.md in full).
#include <algorithm>

#include "curves_eval.hpp"
#include "nodes/node_ops.hpp"
#include "sinew/runtime/inertialization.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {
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
  rt.inertializing = false;
  rt.weight = 1.0f;
  rt.status = MachineStatus::kFinished;
}

NodeIndex state_node(const InstanceState& s, std::uint32_t m, std::uint32_t state) {
  return s.def->state(s.def->machines()[m], state).node;
}

void enter(InstanceState& s, std::uint32_t m) {
  const MachineNode& machine = s.def->machines()[m];
  s.machines[m] = MachineRuntime{};
  s.machines[m].current = machine.initial;
  enter_node(s, s.def->state(machine, machine.initial).node);
}

// The machine's output pose as it is now: the current state's, faded from a snapshot or a playing
// source, or with an inertialization's offset added. Reads the snapshot (a fade from it): `out`
// must not be the snapshot then.
void evaluate_output(InstanceState& s, std::uint32_t m, std::span<Transform> out, std::span<float> curves) {
  const MachineRuntime& rt = s.machines[m];
  evaluate_node(s, state_node(s, m, rt.current), out, curves);
  if (rt.transition == kNoIndex) return;
  if (rt.inertializing) {
    const std::uint32_t slot = s.def->machines()[m].inertial_slot;
    const auto elapsed_s = static_cast<float>(rt.fade_elapsed_s);
    const std::span<const InertialChannel> decay = s.inertial_curve_state(slot);
    for (std::size_t k = 0; k < curves.size(); ++k) curves[k] += decay[k].direction.x * decay[k].value(elapsed_s);
    return apply_inertialization(s.inertial_state(slot), elapsed_s, out, out);
  }
  if (rt.from_snapshot) {
    blend_curves(s.snapshot_curves(m), curves, rt.weight, curves);
    return blend_two(s.snapshot(m), out, rt.weight, out);
  }
  const ScratchPose source(s);
  evaluate_node(s, state_node(s, m, rt.play_source), source.pose(), source.curves());
  blend_curves(source.curves(), curves, rt.weight, curves);
  blend_two(source.pose(), out, rt.weight, out);
}

// Curves of an inertialized switch: per curve the offset source - target and its velocity from
// the previous output, decaying by the joints' quintic; direction.x keeps the offset's sign.
void start_curve_inertialization(std::span<const float> previous, std::span<const float> source, std::span<const float> target,
                                 float dt_s, float duration_s, std::span<InertialChannel> out) {
  for (std::size_t k = 0; k < out.size(); ++k) {
    const float offset = source[k] - target[k];
    out[k] = InertialChannel{};
    if (!(offset != 0.0f)) continue;
    const float sign = offset > 0.0f ? 1.0f : -1.0f;
    const float x0 = sign * offset;
    const float x_prev = sign * (previous[k] - target[k]);
    out[k] = make_inertial_channel(x0, (x0 - x_prev) / dt_s, duration_s);
    out[k].direction.x = sign;
  }
}

// Stores the machine's output pose as it is now into its snapshot (before a switch).
void capture_snapshot(InstanceState& s, std::uint32_t m) {
  const MachineRuntime& rt = s.machines[m];
  const std::span<Transform> snapshot = s.snapshot(m);
  const std::span<float> snapshot_curves = s.snapshot_curves(m);
  if (rt.transition == kNoIndex || rt.inertializing) return evaluate_output(s, m, snapshot, snapshot_curves);
  // Mid-fade: snapshot = blend(source, current, weight), computed in place.
  const ScratchPose scratch(s);
  if (!rt.from_snapshot) evaluate_node(s, state_node(s, m, rt.play_source), snapshot, snapshot_curves);
  evaluate_node(s, state_node(s, m, rt.current), scratch.pose(), scratch.curves());
  blend_curves(snapshot_curves, scratch.curves(), rt.weight, snapshot_curves);
  blend_two(snapshot, scratch.pose(), rt.weight, snapshot);
}

// The machine's current state becomes the transition's target, entered from its start or, for
// a synced transition, at the phase the source state had.
void switch_state(InstanceState& s, std::uint32_t m, const TransitionNode& tr) {
  MachineRuntime& rt = s.machines[m];
  SyncPhase phase;
  const bool synced = tr.sync && get_phase(s, state_node(s, m, rt.current), phase);
  rt.from = rt.current;
  rt.current = tr.to;
  rt.state_time_s = 0.0;
  enter_node(s, state_node(s, m, tr.to));
  if (synced) set_phase(s, state_node(s, m, tr.to), phase);
}

// An inertialized switch (docs/graph-format.md, "Inertialized transitions"): the source is the
// machine's output now, its velocity the difference from the last output over the clock between
// them (zero when there is none); the target is the new state at its entry, with no velocity.
void fire_inertialized(InstanceState& s, std::uint32_t m, std::uint32_t transition) {
  const MachineNode& machine = s.def->machines()[m];
  const TransitionNode& tr = s.def->transitions()[transition];
  MachineRuntime& rt = s.machines[m];
  const ScratchPose source(s);
  evaluate_output(s, m, source.pose(), source.curves());  // reads rt as it is now
  switch_state(s, m, tr);
  const ScratchPose target(s);
  evaluate_node(s, state_node(s, m, tr.to), target.pose(), target.curves());

  const std::uint32_t slot = machine.inertial_slot;
  const double since_output_s = rt.clock_s - rt.output_clock_s;
  const bool have_previous = rt.output_clock_s >= 0.0 && since_output_s > 0.0;
  const std::span<const Transform> previous = have_previous ? s.last_output(slot) : source.pose();
  start_inertialization(previous, source.pose(), target.pose(), target.pose(),
                        have_previous ? static_cast<float>(since_output_s) : 1.0f, static_cast<float>(tr.duration_s),
                        s.inertial_state(slot));
  start_curve_inertialization(have_previous ? std::span<const float>(s.last_output_curve(slot)) : std::span<const float>(source.curves()),
                              source.curves(), target.curves(), have_previous ? static_cast<float>(since_output_s) : 1.0f,
                              static_cast<float>(tr.duration_s), s.inertial_curve_state(slot));
  rt.transition = transition;
  rt.play_source = kNoIndex;
  rt.from_snapshot = false;
  rt.snapshot_is_from_state = false;
  rt.inertializing = true;
  rt.fade_elapsed_s = 0.0;
  rt.fade_duration_s = tr.duration_s;
  rt.weight = 1.0f;
  rt.status = MachineStatus::kTransitioning;
}

void fire_transition(InstanceState& s, std::uint32_t m, std::uint32_t transition) {
  const Definition& def = *s.def;
  MachineRuntime& rt = s.machines[m];
  const TransitionNode& tr = def.transitions()[transition];

  const bool cut = tr.duration_s <= 0.0;
  if (!cut && tr.blend == TransitionBlend::kInertialize) return fire_inertialized(s, m, transition);
  const bool mid_fade = rt.transition != kNoIndex;
  const bool play = !cut && !mid_fade && tr.source == FadeSource::kPlay && tr.to != rt.current;
  if (!cut && !play) capture_snapshot(s, m);  // reads rt as it is now
  switch_state(s, m, tr);
  if (cut) {
    end_fade(rt);
    return;
  }
  rt.transition = transition;
  rt.play_source = play ? rt.from : kNoIndex;
  rt.from_snapshot = !play;
  rt.snapshot_is_from_state = !play && !mid_fade && rt.from != rt.current;
  rt.inertializing = false;
  rt.fade_elapsed_s = 0.0;
  rt.fade_duration_s = tr.duration_s;
  rt.weight = 0.0f;
  rt.status = MachineStatus::kTransitioning;
}

bool try_transitions(InstanceState& s, std::uint32_t m) {
  const Definition& def = *s.def;
  const MachineRuntime& rt = s.machines[m];
  const StateNode& state = def.state(def.machines()[m], rt.current);
  StateFacts facts = facts_of(s, state.node);
  facts.state_time_s = rt.state_time_s;
  const auto candidates = def.candidates().subspan(state.first_candidate, state.candidate_count);
  for (const std::uint32_t t : candidates) {
    const TransitionNode& tr = def.transitions()[t];
    if (tr.exit_time >= 0.0 && facts.normalized_time < tr.exit_time) continue;
    if (!graph::evaluate(tr.condition, s.params, facts, s.curves)) continue;
    for (const std::uint16_t trigger : tr.condition.triggers) s.params[trigger] = 0.0;
    fire_transition(s, m, t);
    return true;
  }
  return false;
}

// Order: the fade's clock, then the states with the weights that result (the current state, then
// a playing source), then the transitions. A transition fired here enters its target at its start:
// it has not moved in this update.
void update(InstanceState& s, std::uint32_t m, const UpdateContext& ctx) {
  const Definition& def = *s.def;
  MachineRuntime& rt = s.machines[m];
  rt.state_time_s += ctx.dt_s;
  rt.clock_s += ctx.dt_s;
  const std::uint32_t source = rt.play_source;
  if (rt.transition != kNoIndex) {
    rt.fade_elapsed_s += ctx.dt_s;
    if (rt.fade_elapsed_s + kFadeEpsilon_s >= rt.fade_duration_s) {
      end_fade(rt);
    } else if (!rt.inertializing) {
      rt.weight = fade_weight(def.transitions()[rt.transition].curve, rt.fade_elapsed_s, rt.fade_duration_s);
    }
  } else if (rt.status == MachineStatus::kFinished) {
    rt.status = MachineStatus::kNormal;
  }
  UpdateContext current = ctx;
  current.weight = ctx.weight * rt.weight;
  update_node(s, state_node(s, m, rt.current), current);
  if (source != kNoIndex) {
    UpdateContext played = ctx;
    played.weight = rt.play_source == kNoIndex ? 0.0f : ctx.weight * (1.0f - rt.weight);
    update_node(s, state_node(s, m, source), played);
  }
  if (rt.transition == kNoIndex || def.transitions()[rt.transition].interruptible) try_transitions(s, m);
}

// Machines with an inertial slot also keep the output and the clock it was evaluated at: the
// velocity of the next inertialized switch.
void evaluate(InstanceState& s, std::uint32_t m, std::span<Transform> out, std::span<float> curves) {
  evaluate_output(s, m, out, curves);
  const std::uint32_t slot = s.def->machines()[m].inertial_slot;
  if (slot == kNoInertialSlot) return;
  std::copy(out.begin(), out.end(), s.last_output(slot).begin());
  std::copy(curves.begin(), curves.end(), s.last_output_curve(slot).begin());
  s.machines[m].output_clock_s = s.machines[m].clock_s;
}

StateFacts facts(const InstanceState& s, std::uint32_t m) {
  return facts_of(s, state_node(s, m, s.machines[m].current));
}

void add_weights(const InstanceState& s, std::uint32_t m, float weight, std::span<float> out, float& frozen) {
  const MachineRuntime& rt = s.machines[m];
  add_clip_weights(s, state_node(s, m, rt.current), weight * rt.weight, out, frozen);
  if (rt.transition == kNoIndex || rt.inertializing) return;
  if (rt.snapshot_is_from_state) {
    add_clip_weights(s, state_node(s, m, rt.from), weight * (1.0f - rt.weight), out, frozen);
  } else if (rt.from_snapshot) {
    frozen += weight * (1.0f - rt.weight);
  } else {
    add_clip_weights(s, state_node(s, m, rt.play_source), weight * (1.0f - rt.weight), out, frozen);
  }
}

bool get(const InstanceState& s, std::uint32_t m, SyncPhase& out) {
  return get_phase(s, state_node(s, m, s.machines[m].current), out);
}

void set(InstanceState& s, std::uint32_t m, const SyncPhase& phase) {
  set_phase(s, state_node(s, m, s.machines[m].current), phase);
}

std::size_t need(const Definition& def, std::uint32_t m) {
  const MachineNode& machine = def.machines()[m];
  std::size_t most = 0;
  for (std::uint32_t st = 0; st < machine.state_count; ++st) {
    most = std::max(most, scratch_need(def, def.state(machine, st).node));
  }
  // A fade from a playing source holds one pose while the states evaluate; an inertialized
  // switch holds two (the source, then the target) while each evaluates.
  return (machine.inertial_slot == kNoInertialSlot ? 1 : 2) + most;
}

}  // namespace

extern const NodeOps kMachineOps = {enter, update, evaluate, facts, add_weights, get, set, need};

}  // namespace sinew::graph::detail
