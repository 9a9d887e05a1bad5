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

#include "sinew/graph/binding.hpp"
#include "sinew/graph/player.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::graph {

inline constexpr std::uint32_t kNoIndex = 0xFFFFFFFFu;

enum class MachineStatus : std::uint8_t { kNormal, kTransitioning, kFinished };
const char* status_name(MachineStatus status);  // "normal", "transitioning", "finished"

// Runtime state of one state machine node (readable by tools through Instance::machine()).
struct MachineRuntime {
  std::uint32_t current = 0;           // state index; the target while fading
  std::uint32_t from = kNoIndex;       // the state the last transition left
  std::uint32_t play_source = kNoIndex;  // kPlay fades: the source state still playing
  std::uint32_t transition = kNoIndex;   // active transition (index into Definition::transitions())
  MachineStatus status = MachineStatus::kNormal;
  bool from_snapshot = false;          // the fade's source is the snapshot pose
  // The snapshot is the `from` state's own pose at the switch (not a mid-fade blend, not a
  // self-transition): its clocks stopped then, so tools can read its clips' frozen times.
  bool snapshot_is_from_state = false;
  double state_time_s = 0.0;           // graph seconds since `current` was entered
  double fade_elapsed_s = 0.0;         // graph seconds since the active transition fired
  double fade_duration_s = 0.0;
  float weight = 1.0f;                 // weight of `current` in the machine's output (1 when not fading)
};

// Runtime state of one clip node.
struct ClipRuntime {
  Player player;
  PlayerEvents events;  // what the last update crossed
};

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
  const Definition& definition() const { return binding_->definition(); }

  // Parameters, by index (Definition::find_parameter). Values are stored as double: float/int
  // as numbers (int rounded to the nearest integer and clamped to [-2^31, 2^31 - 1]),
  // bool/trigger as 0/1. `value` must be finite.
  void set_number(ParamIndex param, double value);
  void set_bool(ParamIndex param, bool value);
  void fire(ParamIndex trigger) { set_bool(trigger, true); }
  double param(ParamIndex param) const { return params_[param]; }
  std::span<const double> params() const { return params_; }

  // Advances graph time by dt_s >= 0 seconds and takes transitions.
  void update(double dt_s);
  // Writes the graph's local pose (joint_count transforms, parent space) into `out_local`.
  void evaluate(std::span<Transform> out_local);
  // Back to the initial state of every machine, clips at their start times, default parameters.
  void reset();
  // Copies the whole playback state of `other`, an instance of the same Binding (for tools that
  // look ahead, e.g. the pose between two frames). No allocation.
  void copy_state_from(const Instance& other);

  // For tools: runtime state per machine / clip node (indices into Definition::machines()/clips()).
  const MachineRuntime& machine(std::size_t machine_index) const { return machines_[machine_index]; }
  const ClipRuntime& clip(std::size_t clip_index) const { return clips_[clip_index]; }
  // Weight of each clip node in the current output pose, `out` having Definition::clips().size()
  // entries. A snapshot of a plain state counts for that state's clips (at their frozen times);
  // the returned weight is the rest: snapshots of blended poses (after interruptions).
  float clip_weights(std::span<float> out) const;
  // Weight of `to` in blend node `blend_index` for the current parameters.
  float blend_weight(std::size_t blend_index) const;

 private:
  void enter(NodeIndex node);
  void update_node(NodeIndex node, double dt_s);
  void update_machine(std::uint32_t machine_index, double dt_s);
  bool try_transitions(std::uint32_t machine_index);
  void fire_transition(std::uint32_t machine_index, std::uint32_t transition);
  StateFacts facts_of(NodeIndex node) const;
  void evaluate_node(NodeIndex node, std::span<Transform> out);
  void evaluate_machine(std::uint32_t machine_index, std::span<Transform> out);
  void capture_snapshot(std::uint32_t machine_index);
  void add_clip_weights(NodeIndex node, float weight, std::span<float> out, float& frozen) const;
  std::span<Transform> pose(std::size_t slot);

  std::shared_ptr<const Binding> binding_;
  std::unique_ptr<std::byte[]> block_;  // the one allocation: every span below points into it
  std::span<double> params_;
  std::span<ClipRuntime> clips_;
  std::span<MachineRuntime> machines_;
  std::span<Transform> poses_;  // joint_count transforms per slot (see pose())
  std::span<SamplingCursors> cursors_;  // one per clip node, storage in the block
  std::size_t joint_count_ = 0;
};

}  // namespace sinew::graph
