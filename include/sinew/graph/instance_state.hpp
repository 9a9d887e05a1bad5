// The per-character state of an Instance, as the node kinds (src/graph/nodes/) see it. Tools read
// it through Instance's accessors; embedders need nothing here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/events.hpp"
#include "sinew/graph/player.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/inertialization.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/transform.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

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
  // Inertialized transitions: the active one decays the source's offset over fade_duration_s
  // (fade_elapsed_s counts it); `current` has the whole weight and nothing else is evaluated.
  bool inertializing = false;
  // Machines with an inertial slot: graph seconds since the machine was entered, and that clock
  // when its output was last evaluated (its last output pose is in the slot), < 0 if never.
  double clock_s = 0.0;
  double output_clock_s = -1.0;
};

// Runtime state of one clip node.
struct ClipRuntime {
  Player player;
  PlayerEvents events;  // what the last update crossed
  // Entered and not updated since: its first update fires an event exactly at its start position
  // (docs/graph-format.md, "Events").
  bool entered = true;
};

// Runtime state of one named sync group (Instance::sync_group), as of the last update.
struct SyncGroupRuntime {
  double phase = 0.0;               // the shared normalized phase in [0, 1)
  double phase_before = 0.0;        // the phase the last update started from
  std::int64_t cycles = 0;          // whole cycles the last update crossed (signed)
  double cycle_s = 0.0;             // the blended cycle length: sum w_i T_i / sum w_i (graph seconds)
  float weight = 0.0f;              // the members' summed weight in the output
  float leader_weight = 0.0f;
  std::uint32_t leader = kNoIndex;  // clip node index of the heaviest member
  std::uint32_t members = 0;        // clip nodes that played in it
  std::uint64_t active_update = 0;  // Instance update number it last had members in (0: never)
  bool advanced = false;            // this update's phase is computed (during the pass)
};

// Runtime state of one blend space node; its sample weights are in Instance::blend_space_weights.
struct BlendSpaceRuntime {
  double input[2] = {0.0, 0.0};  // the inputs after smoothing
  double phase = 0.0;            // synced spaces: the shared phase in [0, marker intervals)
};

namespace detail {

// A clip node of a sync group that played in this update, recorded in tree order.
struct SyncMember {
  std::uint32_t clip = 0;
  float weight = 0.0f;
  RootMotion* root_motion = nullptr;
  std::uint8_t root_motion_flips = 0;  // UpdateContext::root_motion_flips
};

// Every span points into the Instance's one block.
struct InstanceState {
  const Binding* binding = nullptr;
  const Definition* def = nullptr;
  std::span<double> params;
  std::span<glm::dvec3> vec3s;       // one per vec3 parameter, at Definition::vec3_slot
  std::span<glm::mat4> model;        // joint_count matrices when the graph has IK nodes (their scratch)
  std::span<ClipRuntime> clips;
  std::span<MachineRuntime> machines;
  std::span<BlendSpaceRuntime> blend_spaces;
  std::span<float> sample_weights;   // one per blend space sample, Definition::blend_space_samples() order
  std::span<Transform> snapshots;    // one pose per machine: the frozen source of its fades
  std::span<Transform> last_outputs;   // one pose per inertial slot: the machine's last output
  std::span<InertialJoint> inertial;   // one decay state per joint per inertial slot
  std::span<Transform> scratch;      // the pose pool: scratch_depth poses, used as a stack
  std::size_t scratch_used = 0;
  std::span<SamplingCursors> cursors;  // one per clip node
  // Quaternions for model-space layers and additives: 2 per joint when the graph has either.
  std::span<glm::quat> rotation_scratch;
  std::span<SyncGroupRuntime> sync_groups;  // one per Definition::sync_groups()
  std::span<SyncMember> sync_members;       // capacity: the clip nodes that name a group
  std::size_t sync_member_count = 0;        // recorded in this update
  std::uint64_t update_count = 0;           // updates since creation or reset
  std::size_t joint_count = 0;
  RootMotion root_motion;            // of the last update
  std::span<FiredEvent> fired;       // the event buffer: capacity events, the first fired_count of the last update
  std::size_t fired_count = 0;
  std::uint64_t dropped_events = 0;  // crossings of the last update past the buffer's capacity
  // Per-node state of the kinds that declare one (KindRow::state_bytes): node_state_offsets has
  // one entry per Definition::nodes() (kNoIndex: none), each an offset into node_states.
  std::span<std::byte> node_states;
  std::span<std::uint32_t> node_state_offsets;
  // Curves (docs/graph-format.md, "Curves"): curve_count values per pose, one per
  // Binding::curve_names(). `curves` is the graph output's as of the last evaluate; the pool,
  // the snapshots and the inertial slots keep theirs beside their poses.
  std::size_t curve_count = 0;
  std::span<float> curves;
  std::span<float> scratch_curves;       // scratch_depth x curve_count
  std::span<float> snapshot_curves_all;  // machines x curve_count
  std::span<float> last_output_curves;   // inertial slots x curve_count
  std::span<InertialChannel> inertial_curves;  // inertial slots x curve_count (direction.x: the offset's sign)

  std::span<Transform> snapshot(std::size_t machine) { return snapshots.subspan(machine * joint_count, joint_count); }
  std::span<Transform> last_output(std::uint32_t slot) { return last_outputs.subspan(slot * joint_count, joint_count); }
  std::span<InertialJoint> inertial_state(std::uint32_t slot) { return inertial.subspan(slot * joint_count, joint_count); }
  std::span<float> snapshot_curves(std::size_t machine) { return snapshot_curves_all.subspan(machine * curve_count, curve_count); }
  std::span<float> last_output_curve(std::uint32_t slot) { return last_output_curves.subspan(slot * curve_count, curve_count); }
  std::span<InertialChannel> inertial_curve_state(std::uint32_t slot) {
    return inertial_curves.subspan(slot * curve_count, curve_count);
  }
  // The state of node `node` (an index into Definition::nodes()) of a kind that declares one.
  template <typename T>
  T& node_state(NodeIndex node) {
    return *reinterpret_cast<T*>(node_states.data() + node_state_offsets[node]);
  }
  template <typename T>
  const T& node_state(NodeIndex node) const {
    return *reinterpret_cast<const T*>(node_states.data() + node_state_offsets[node]);
  }
};

}  // namespace detail
}  // namespace sinew::graph
