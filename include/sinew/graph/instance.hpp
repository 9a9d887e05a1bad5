// Instance: one character's playback of a bound graph. All its state lives in one block
// allocated by create(); update() and evaluate() never allocate.
//
// Per frame: set parameters, update(dt_s), evaluate(local pose), then local_to_model and the
// skinning palette (runtime).
//
// State machine semantics (docs/graph-format.md has the long form):
// - update() first advances the current state's motion (and a fading source that plays), then
//   checks the current state's transitions and the any-state ones in priority order; the first
//   whose exit time has passed and whose condition holds fires. A fired transition consumes the
//   triggers its condition reads.
// - When a transition fires the machine switches at once: the target becomes the current state
//   (its state_time restarts at 0) and fades in over duration_s seconds, weight = curve(elapsed /
//   duration). The outgoing pose is, by default, the pose at the moment of the switch, held
//   still (FadeSource::kFreeze); with kPlay the source state keeps playing.
// - Interruption: while fading, the current (target) state's transitions and the any-state ones
//   may fire if the active transition is interruptible. The new fade starts from a snapshot of the
//   blended pose at that moment (the snapshot is taken, the old source stops being evaluated).
// - Status: kTransitioning while fading; kFinished for the one update in which a fade completed
//   (or a cut happened); kNormal otherwise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/events.hpp"
#include "sinew/graph/instance_state.hpp"
#include "sinew/graph/player.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::graph {

class Instance {
 public:
  // Sizes everything from the binding: one allocation, the instance's block, which also holds the
  // sampling cursors of every clip node. Nothing allocates after that.
  explicit Instance(std::shared_ptr<const Binding> binding);

  Instance(Instance&&) noexcept = default;
  Instance& operator=(Instance&&) noexcept = default;
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  const Binding& binding() const { return *binding_; }
  // The binding shared, for tools that make more instances of it (the viewer's rewind ring).
  const std::shared_ptr<const Binding>& shared_binding() const { return binding_; }
  const Definition& definition() const { return binding_->definition(); }

  // Parameters, by index (Definition::find_parameter). Values are stored as double: float/int
  // as numbers (int rounded to the nearest integer and clamped to [-2^31, 2^31 - 1]),
  // bool/trigger as 0/1. `value` must be finite.
  void set_number(ParamIndex param, double value);
  void set_bool(ParamIndex param, bool value);
  void fire(ParamIndex trigger) { set_bool(trigger, true); }
  double param(ParamIndex param) const { return state_.params[param]; }
  // vec3 parameters (docs/graph-format.md, "Vector parameters"): model space of the graph's output
  // pose, asset units. `value` must be finite. param() of a vec3 parameter reads 0.
  void set_vec3(ParamIndex param, const glm::dvec3& value);
  const glm::dvec3& vec3(ParamIndex param) const;
  std::span<const double> params() const { return state_.params; }

  // Advances graph time by dt_s >= 0 seconds and takes transitions.
  void update(double dt_s);
  // The root motion of the last update (zero unless a clip extracts it): the weighted sum over the
  // clips that played (docs/graph-format.md, "Root motion").
  const RootMotion& root_motion() const { return state_.root_motion; }
  // The events the last update fired (docs/graph-format.md, "Events"), in firing order: the
  // update's walk over the node tree, and per clip node the order its playhead crossed them.
  // Names: definition().event_names()[e.event]. Valid until the next update, reset or copy.
  std::span<const FiredEvent> events() const { return {state_.fired.data(), state_.fired_count}; }
  // Crossings of the last update that did not fit in the buffer (the first event_capacity() are kept).
  std::uint64_t dropped_events() const { return state_.dropped_events; }
  std::size_t event_capacity() const { return state_.fired.size(); }
  // The buffer an Instance of `binding` gets: 0 without events, else 4 x the events over all clip
  // nodes, at least 16 and at most kMaxFiredEvents.
  static std::size_t event_capacity(const Binding& binding);
  // Writes the graph's local pose (joint_count transforms, parent space) into `out_local`.
  void evaluate(std::span<Transform> out_local);
  // The graph's curves (Binding::curve_names(), docs/graph-format.md, "Curves") as of the last
  // evaluate(); their defaults before it.
  std::span<const float> curves() const { return state_.curves; }
  // The curves evaluate() would give now, without changing this instance (a tool view: it
  // evaluates a copy, and allocates).
  void curves_now(std::span<float> out) const;
  // For tools (a kind's trace): the per-character state of node `node` (Definition::nodes()) of a
  // kind that keeps one (KindRow::state_bytes), empty otherwise.
  std::span<const std::byte> node_state(NodeIndex node) const;
  // Back to the initial state of every machine, clips at their start times, default parameters.
  void reset();
  // Copies the whole playback state of `other`, an instance of the same Binding (for tools that
  // look ahead, e.g. the pose between two frames). No allocation.
  void copy_state_from(const Instance& other);
  // For tools (the editor's rebuild keeps the state a machine was in): machine `machine_index`
  // goes to state `state` (an index within the machine) at once, no fade, its motion entered from
  // its start (as a cut to it would). No allocation.
  void enter_state(std::size_t machine_index, std::uint32_t state);

  // For tools: runtime state per machine / clip node (indices into Definition::machines()/clips()).
  const MachineRuntime& machine(std::size_t machine_index) const { return state_.machines[machine_index]; }
  const ClipRuntime& clip(std::size_t clip_index) const { return state_.clips[clip_index]; }
  const BlendSpaceRuntime& blend_space(std::size_t space_index) const { return state_.blend_spaces[space_index]; }
  // Updates since creation or reset (SyncGroupRuntime::active_update counts in them).
  std::uint64_t update_count() const { return state_.update_count; }
  // Named sync group `group_index` (Definition::sync_groups()) as of the last update.
  const SyncGroupRuntime& sync_group(std::size_t group_index) const { return state_.sync_groups[group_index]; }
  // Weights of a blend space's samples as of the last update (or entry).
  std::span<const float> blend_space_weights(std::size_t space_index) const;
  // Bytes of the instance's one block (its per-character state).
  std::size_t state_bytes() const { return block_bytes_; }
  // Weight of each clip node in the current output pose, `out` having Definition::clips().size()
  // entries. A snapshot of a plain state counts for that state's clips (at their frozen times);
  // the returned weight is the rest: snapshots of blended poses (after interruptions).
  float clip_weights(std::span<float> out) const;
  // Weight of `to` in blend node `blend_index` for the current parameters.
  float blend_weight(std::size_t blend_index) const;
  // Weight of layer entry `entry_index` (Definition::layer_entries()) for the current parameters,
  // clamped to [0, 1]; of additive `additive_index` (any finite number).
  float layer_weight(std::size_t entry_index) const;
  float additive_weight(std::size_t additive_index) const;

 private:
  std::shared_ptr<const Binding> binding_;
  std::unique_ptr<std::byte[]> block_;  // the one allocation: every span of state_ points into it
  std::size_t block_bytes_ = 0;
  detail::InstanceState state_;
};

}  // namespace sinew::graph
