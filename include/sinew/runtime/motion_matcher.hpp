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
  std::optional<Error> set_goal(const TrajectoryGoal& goal);
  // Advances by dt_s seconds (finite, in (0, 1]): playback, root motion, the springs, the history,
  // a search when due, the transition. Otherwise an error and nothing changes.
  std::optional<Error> update(float dt_s);

  std::span<const Transform> pose() const { return out_; }  // local, root in place
  const GroundPlacement& placement() const { return placement_; }
  // The model-space matrix of the placement: T(x, 0, z) R_y(facing).
  glm::mat4 placement_matrix() const;
  const TrajectoryState& simulated() const { return sim_; }
  const TrajectoryGoal& goal() const { return goal_; }
  // The trajectory the springs predict from now at `offset_s` >= 0 (the simulated position and
  // facing then); <= 0 reads the root history.
  GroundPlacement trajectory_at(float offset_s) const;
  double time_s() const { return now_s_; }

  std::uint32_t clip() const { return clip_; }
  float clip_time_s() const { return clip_time_s_; }
  // The database frame of the key playing (lround(clip time x rate)), or kNoMotionFrame when that
  // key is not searchable.
  std::uint32_t playing_frame() const;
  bool searched() const { return searched_; }  // during the last update
  MotionSearchRecord last_search() const {
    MotionSearchRecord r = record_;
    r.channel_costs = channel_costs_;
    return r;
  }
  std::uint64_t search_count() const { return searches_; }
  std::uint64_t transition_count() const { return transitions_; }

  // The query of the last search: raw features (db.dims()).
  std::span<const float> last_query() const { return raw_query_; }

 private:
  struct Ground {
    glm::vec2 origin{0.0f};
    float facing_rad = 0.0f;
  };
  MotionMatcher() = default;
  void sample_in_place(std::uint32_t clip, float time_s, std::span<Transform> out, Ground& ground);
  void build_query(std::uint32_t pose_frame);
  bool search(MotionSearchReason reason);

  const MotionDatabase* db_ = nullptr;
  const Skeleton* skeleton_ = nullptr;
  std::span<const Clip> clips_;
  MotionMatcherSettings settings_;
  JointIndex root_ = kNoJoint;
  std::vector<JointIndex> root_ancestors_;  // from the top down
  std::vector<SamplingCache> caches_;       // one per clip
  std::vector<Transform> target_, out_, prev_out_, new_prev_;
  std::vector<InertialJoint> inertial_;
  float inertial_elapsed_s_ = 0.0f;
  bool inertializing_ = false;
  std::vector<float> raw_query_, query_, channel_costs_;
  std::vector<std::uint32_t> trajectory_dims_;  // per trajectory channel: 0 position, 1 direction

  std::uint32_t clip_ = 0;
  float clip_time_s_ = 0.0f;
  Ground ground_;  // of the pose playing, at clip_time_s_
  std::uint32_t last_pose_frame_ = 0;
  GroundPlacement placement_;
  TrajectoryState sim_;
  TrajectoryGoal goal_, searched_goal_;
  RootHistory history_;
  double now_s_ = 0.0;
  float since_search_s_ = 0.0f;
  bool searched_ = false;
  MotionSearchRecord record_;
  std::uint64_t searches_ = 0, transitions_ = 0;
};

}  // namespace sinew
