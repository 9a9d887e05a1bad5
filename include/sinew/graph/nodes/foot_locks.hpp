// The foot lock node kind (docs/graph-format.md, "Foot locks"): while a leg's contact curve is on,
// its ankle stays where it planted in the world (the actor's placement applied), reached with
// two-bone IK in the knee's plane; it lets go over a smooth release, and the pelvis lowers within
// a limit when a locked leg would over-extend. Authored as top-level "foot_locks" entries of a
// version 2 file, referenced as {"foot_locks": "name"}.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/graph/ik_desc.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew::graph {

inline constexpr std::size_t kMaxFootLocks = 1024;    // "foot_locks" entries
inline constexpr std::size_t kMaxFootLockLegs = 4;    // legs of one entry

struct FootLockLegDesc {
  std::string contact;  // a contact foot's name (/contacts/feet)
  std::string hip, knee, ankle;
};

struct FootLocksDesc {
  std::string name;
  std::vector<MotionDesc> input;  // exactly one
  std::string pelvis;
  std::vector<FootLockLegDesc> legs;  // 1..4
  double release_time_s = 0.2;   // the release blend's length
  double release_radius = 1e30;  // asset units: a locked point farther than this from the animated ankle releases
  double max_extension = 0.99;   // of the leg's length (hip-knee + knee-ankle)
  double max_pelvis_drop = 0.0;  // asset units
  NumberInputDesc weight;
};

struct FootLockLegNode {
  std::uint32_t contact = 0;  // into Definition::curve_names()
  std::string hip, knee, ankle;
};

// One use in the expanded tree.
struct FootLocksNode {
  std::string name;
  std::string json_path;  // "/foot_locks/N"
  NodeIndex node = 0;     // its own node (its per-character state)
  NodeIndex input = 0;
  std::string pelvis;
  std::vector<FootLockLegNode> legs;
  double release_time_s = 0.2;
  double release_radius = 1e30;
  double max_extension = 0.99;
  double max_pelvis_drop = 0.0;
  NumberInput weight;
};

struct BoundFootLocks {
  JointIndex pelvis = kNoJoint;
  std::array<TwoBoneChain, kMaxFootLockLegs> legs{};
  std::array<JointIndex, kMaxFootLockLegs> feet{};  // each leg's contact joint: the ankle or below it
  std::size_t leg_count = 0;
  // The joints whose model matrices evaluate reads (the pelvis's parent, each leg's hip, knee,
  // ankle and foot) with their ancestors, sorted: computed alone, not the whole skeleton.
  std::vector<JointIndex> model_joints;
  std::vector<JointIndex> below_pelvis;  // those at or below the pelvis: what lowering it moves
};

enum class FootLockPhase : std::uint8_t { kFree, kLocked, kReleasing };
const char* foot_lock_phase_name(FootLockPhase phase);  // "free", "locked", "releasing"

// Per character (the node's state slot, KindRow::state_bytes): trivially copyable.
struct FootLockLegState {
  glm::dvec3 planted_world{0.0};  // the contact joint where it planted, world
  float alpha = 0.0f;          // lock weight in [0, 1]
  float release_from = 0.0f;   // alpha when the release began
  float release_elapsed_s = 0.0f;
  float contact = 0.0f;        // the input's contact curve, last step
  float extension = 0.0f;      // |ankle target - hip| / leg length in the output, last step
  FootLockPhase phase = FootLockPhase::kFree;
  std::uint8_t release_cause = 0;  // 0 none, 1 contact ended, 2 extension, 3 radius
};
struct FootLocksState {
  glm::dvec3 actor_position{0.0};  // the actor's placement integrated from the graph's root motion
  double actor_yaw_rad = 0.0;
  double pending_dt_s = 0.0;       // graph seconds updated since the last step
  std::uint64_t stepped_update = 0;  // InstanceState::update_count of the last step (0: none yet)
  float pelvis_drop = 0.0f;        // asset units, last step
  std::array<FootLockLegState, kMaxFootLockLegs> legs{};
};

std::span<const FootLocksDesc> foot_locks(const GraphDesc& desc);
FootLocksDesc& add_foot_locks(GraphDesc& desc, std::string name, MotionDesc input);
MotionDesc foot_locks_motion(std::string name);
std::span<const FootLocksNode> foot_locks_nodes(const Definition& definition);
std::span<const BoundFootLocks> foot_locks_bound(const Binding& binding);

}  // namespace sinew::graph
