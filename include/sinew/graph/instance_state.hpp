// The per-character state of an Instance, as the node kinds (src/graph/nodes/) see it. Tools read
// it through Instance's accessors; embedders need nothing here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/player.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/transform.hpp"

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
};

// Runtime state of one clip node.
struct ClipRuntime {
  Player player;
  PlayerEvents events;  // what the last update crossed
};

// Runtime state of one blend space node; its sample weights are in Instance::blend_space_weights.
struct BlendSpaceRuntime {
  double input[2] = {0.0, 0.0};  // the inputs after smoothing
  double phase = 0.0;            // synced spaces: the shared phase in [0, marker intervals)
};

namespace detail {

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
  std::span<Transform> scratch;      // the pose pool: scratch_depth poses, used as a stack
  std::size_t scratch_used = 0;
  std::span<SamplingCursors> cursors;  // one per clip node
  std::size_t joint_count = 0;
  RootMotion root_motion;            // of the last update

  std::span<Transform> snapshot(std::size_t machine) { return snapshots.subspan(machine * joint_count, joint_count); }
};

}  // namespace detail
}  // namespace sinew::graph
