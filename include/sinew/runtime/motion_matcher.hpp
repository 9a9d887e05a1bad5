// MotionMatcher: a motion-matching controller for one character (docs/motion-matching.md, "The
// controller"). It plays the database's clips, predicts the desired trajectory (trajectory_
// prediction.hpp), searches the database every search interval and at once when the desired input
// changes by more than a threshold or playback leaves the searchable frames, switches clips by
// inertialization (inertialization.hpp, the graph's rule), and moves the character's placement on
// the ground by the clips' root motion. The pose it outputs is local, with the root joint in place
// (its ground frame removed): the placement carries it. Independent of the animation graph; no
// allocation per update (everything is sized by create). The database, skeleton and clips must
// outlive it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/inertialization.hpp"
#include "sinew/runtime/motion_database.hpp"
#include "sinew/runtime/motion_search.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/trajectory_prediction.hpp"

namespace sinew {

struct MotionMatcherSettings {
  float search_interval_s = 0.1f;   // a search at least this often (> 0)
  // A search at once when the goal's velocity differs from the one of the last search by more than
  // this (model units per second; the default suits centimetre assets such as the O3DE clips) or
  // its facing by more than input_change_facing_rad.
  float input_change_speed = 50.0f;
  float input_change_facing_rad = 0.5f;
  // The continuing-pose bias (MotionSearchOptions), >= 0, in normalised squared distance: 0.5
  // halves the transitions on the O3DE paths at the same trajectory error (bench/README.md).
  float transition_cost = 0.5f;
  // A pick in the clip playing within this many seconds of the playing time is not a transition.
  float same_clip_window_s = 0.2f;
  float blend_time_s = 0.2f;        // inertialization duration (> 0)
  // The simulated position (the spring's) is kept within this distance of the character's
  // placement (model units, > 0): it is moved onto that circle when it strays further.
  float max_simulation_lead = 50.0f;
  TrajectorySprings springs;
  std::uint32_t history_capacity = 256;  // RootHistory samples, one per database key period
  std::uint32_t required_tags = 0, forbidden_tags = 0;
};

// Why a search ran.
enum class MotionSearchReason : std::uint32_t { kInterval = 1, kInputChange = 2, kNoContinuation = 3 };
const char* motion_search_reason_name(MotionSearchReason reason);

// One search, as the controller last ran it.
struct MotionSearchRecord {
  double time_s = 0.0;                   // the controller's clock at the search
  MotionSearchReason reason = MotionSearchReason::kInterval;
  std::uint32_t frame = kNoMotionFrame;  // the pick (kNoMotionFrame: no candidate)
  std::uint32_t clip = 0;                // the pick's clip and time
  float clip_time_s = 0.0f;
  float cost = 0.0f;                     // its cost (distance plus transition_cost unless continuing)
  std::span<const float> channel_costs;  // its distance per channel (db channel order)
  std::uint32_t continuing_frame = kNoMotionFrame;  // the playing frame the search could continue
  float continuing_cost = -1.0f;         // its cost, -1 when there was none
  bool switched = false;                 // the pick started a transition
  double search_us = 0.0;                // wall time of the query's normalisation and the search
};

// What a character's controller keeps besides its buffers, at the start of its state block.
// Trivially copyable (the block is copied bytewise); the record's channel_costs is empty here.
struct MotionMatcherStatus {
  std::uint32_t clip = 0;
  float clip_time_s = 0.0f;
  glm::vec2 ground_origin{0.0f};  // the ground frame of the pose playing, at clip_time_s
  float ground_facing_rad = 0.0f;
  std::uint32_t last_pose_frame = 0;
  GroundPlacement placement;
  TrajectoryState simulated;
  TrajectoryGoal goal, searched_goal;
  RootHistoryRing history;
  double now_s = 0.0;
  float since_search_s = 0.0f;
  float inertial_elapsed_s = 0.0f;
  bool inertializing = false;
  bool searched = false;
  std::uint32_t out_buffer = 0;  // which of the two output poses is the current one
  MotionSearchRecord record;
  std::uint64_t searches = 0, transitions = 0;
};

// The part of a controller that characters share: the database, skeleton and clips, the settings
// and where each buffer sits in a character's state block. A character's whole state is one block
// of state_bytes() bytes (aligned to alignof(std::max_align_t)), laid out by offsets, so it is
// trivially copyable: a graph node keeps it in its per-character slot. Every call takes the block;
// none allocates. The database, skeleton and clips must outlive the rig.
class MotionMatcherRig {
 public:
  // Checks that `clips` are the database's clips in order (names and durations within 1e-4 s),
  // that the skeleton is the database's (joint count and fingerprint) and holds its root joint,
  // and the settings (each field named).
  static Result<MotionMatcherRig> create(const MotionDatabase& db, const Skeleton& skeleton, std::span<const Clip* const> clips,
                                         const MotionMatcherSettings& settings);

  std::size_t state_bytes() const { return bytes_; }
  // Starts a character in `state` (state_bytes() bytes): at `placement`, playing `start_frame`.
  std::optional<Error> start(std::span<std::byte> state, const GroundPlacement& placement, std::uint32_t start_frame) const;
  std::optional<Error> set_goal(std::span<std::byte> state, const TrajectoryGoal& goal) const;
  std::optional<Error> update(std::span<std::byte> state, float dt_s) const;

  const MotionMatcherStatus& status(std::span<const std::byte> state) const;
  std::span<const Transform> pose(std::span<const std::byte> state) const;
  GroundPlacement trajectory_at(std::span<const std::byte> state, float offset_s) const;
  std::uint32_t playing_frame(std::span<const std::byte> state) const;
  MotionSearchRecord last_search(std::span<const std::byte> state) const;
  std::span<const float> last_query(std::span<const std::byte> state) const;  // raw, db.dims()

  const MotionDatabase& database() const { return *db_; }
  const Skeleton& skeleton() const { return *skeleton_; }
  const Clip& clip(std::uint32_t c) const { return *clips_[c]; }
  const MotionMatcherSettings& settings() const { return settings_; }

 private:
  struct Block;
  MotionMatcherRig() = default;
  Block block(std::span<std::byte> state) const;
  void sample_in_place(const Block& b, std::uint32_t clip, float time_s, std::span<Transform> out, glm::vec2& origin,
                       float& facing_rad) const;
  void build_query(const Block& b, std::uint32_t pose_frame) const;
  bool search(const Block& b, MotionSearchReason reason) const;

  const MotionDatabase* db_ = nullptr;
  const Skeleton* skeleton_ = nullptr;
  std::vector<const Clip*> clips_;
  MotionMatcherSettings settings_;
  JointIndex root_ = kNoJoint;
  std::vector<JointIndex> root_ancestors_;  // from the top down
  // Offsets in the block (bytes): the cursor groups of each clip, the poses, the rest.
  std::vector<std::size_t> cursor_offsets_;
  std::size_t poses_ = 0, inertial_ = 0, history_ = 0, raw_query_ = 0, query_ = 0, channel_costs_ = 0, bytes_ = 0;
};

// One character's controller that owns its block: a rig and its state.
class MotionMatcher {
 public:
  // Checks that `clips` are the database's clips in order (names and key counts), that the
  // skeleton is the database's (joint count and fingerprint) and holds its root joint, and the
  // settings (each field named). The character starts at `placement`, playing `start_frame`.
  static Result<MotionMatcher> create(const MotionDatabase& db, const Skeleton& skeleton, std::span<const Clip> clips,
                                      const MotionMatcherSettings& settings, const GroundPlacement& placement = {},
                                      std::uint32_t start_frame = 0);

  // The desired velocity and facing. A non-finite value is an error naming the field; the goal
  // then stays as it was.
  std::optional<Error> set_goal(const TrajectoryGoal& goal) { return rig_.set_goal(block(), goal); }
  // Advances by dt_s seconds (finite, in (0, 1]): playback, root motion, the springs, the history,
  // a search when due, the transition. Otherwise an error and nothing changes.
  std::optional<Error> update(float dt_s) { return rig_.update(block(), dt_s); }

  std::span<const Transform> pose() const { return rig_.pose(block()); }  // local, root in place
  const GroundPlacement& placement() const { return status().placement; }
  // The model-space matrix of the placement: T(x, 0, z) R_y(facing).
  glm::mat4 placement_matrix() const;
  const TrajectoryState& simulated() const { return status().simulated; }
  const TrajectoryGoal& goal() const { return status().goal; }
  // The trajectory the springs predict from now at `offset_s` >= 0 (the simulated position and
  // facing then); <= 0 reads the root history.
  GroundPlacement trajectory_at(float offset_s) const { return rig_.trajectory_at(block(), offset_s); }
  double time_s() const { return status().now_s; }

  std::uint32_t clip() const { return status().clip; }
  float clip_time_s() const { return status().clip_time_s; }
  // The database frame of the key playing (lround(clip time x rate)), or kNoMotionFrame when that
  // key is not searchable.
  std::uint32_t playing_frame() const { return rig_.playing_frame(block()); }
  bool searched() const { return status().searched; }  // during the last update
  MotionSearchRecord last_search() const { return rig_.last_search(block()); }
  std::uint64_t search_count() const { return status().searches; }
  std::uint64_t transition_count() const { return status().transitions; }

  // The query of the last search: raw features (db.dims()).
  std::span<const float> last_query() const { return rig_.last_query(block()); }

  const MotionMatcherRig& rig() const { return rig_; }

 private:
  explicit MotionMatcher(MotionMatcherRig rig);
  const MotionMatcherStatus& status() const { return rig_.status(block()); }
  std::span<std::byte> block() { return std::as_writable_bytes(std::span<std::max_align_t>(storage_)); }
  std::span<const std::byte> block() const { return std::as_bytes(std::span<const std::max_align_t>(storage_)); }
  MotionMatcherRig rig_;
  std::vector<std::max_align_t> storage_;
};

// The ground frame matrix T(x, 0, z) R_y(facing) of a placement.
glm::mat4 ground_placement_matrix(const GroundPlacement& placement);

}  // namespace sinew
