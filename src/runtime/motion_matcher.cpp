// The motion-matching controller (docs/motion-matching.md, "The controller"): playback with root
// motion, the springs and the history, the query, the search and the inertialized switch.
#include "sinew/runtime/motion_matcher.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sinew/runtime/pose_ops.hpp"

namespace sinew {
namespace {

// R_y(a) applied to a ground vector (x, z): x' = x cos a + z sin a, z' = -x sin a + z cos a.
glm::vec2 rotate_ground(glm::vec2 v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  const auto x = static_cast<double>(v.x), z = static_cast<double>(v.y);
  return {static_cast<float>(x * c + z * s), static_cast<float>(-x * s + z * c)};
}

glm::mat4 ground_matrix(glm::vec2 origin, float facing_rad) {
  const float c = std::cos(facing_rad), s = std::sin(facing_rad);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(c, 0.0f, -s, 0.0f);
  m[2] = glm::vec4(s, 0.0f, c, 0.0f);
  m[3] = glm::vec4(origin.x, 0.0f, origin.y, 1.0f);
  return m;
}

bool is_trajectory(MotionChannelKind k) {
  return k == MotionChannelKind::kTrajectoryPosition || k == MotionChannelKind::kTrajectoryDirection;
}

std::optional<Error> check_range(float v, float lo, float hi, bool lo_open, const char* field) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (ok) return std::nullopt;
  return Error{std::string("motion matcher settings: ") + field + ": " + std::to_string(v) + " is not in " + (lo_open ? "(" : "[") +
               std::to_string(lo) + ", " + std::to_string(hi) + "]"};
}

}  // namespace

const char* motion_search_reason_name(MotionSearchReason reason) {
  switch (reason) {
    case MotionSearchReason::kInterval: return "interval";
    case MotionSearchReason::kInputChange: return "input_change";
    case MotionSearchReason::kNoContinuation: return "no_continuation";
  }
  return "unknown";
}

Result<MotionMatcher> MotionMatcher::create(const MotionDatabase& db, const Skeleton& skeleton, std::span<const Clip> clips,
                                            const MotionMatcherSettings& s, const GroundPlacement& placement,
                                            std::uint32_t start_frame) {
  const MotionDatabaseDesc& d = db.desc();
  if (db.frame_count() == 0) return Error{"motion matcher: the database has no frames"};
  if (skeleton.joint_count() != d.skeleton_joint_count || skeleton_fingerprint(skeleton) != d.skeleton_fingerprint) {
    return Error{"motion matcher: the database was made for another skeleton (" + std::to_string(d.skeleton_joint_count) +
                 " joints; this one has " + std::to_string(skeleton.joint_count()) + ")"};
  }
  if (clips.size() != d.clips.size()) {
    return Error{"motion matcher: " + std::to_string(clips.size()) + " clips given, the database has " + std::to_string(d.clips.size())};
  }
  for (std::size_t c = 0; c < clips.size(); ++c) {
    if (clips[c].name() != d.clips[c].name || !(std::abs(clips[c].duration_s() - d.clips[c].duration_s) <= 1e-4f)) {
      return Error{"motion matcher: clip " + std::to_string(c) + " is '" + clips[c].name() + "' (" + std::to_string(clips[c].duration_s()) +
                   " s); the database's is '" + d.clips[c].name + "' (" + std::to_string(d.clips[c].duration_s) + " s)"};
    }
  }
  for (auto e : {check_range(s.search_interval_s, 0.0f, 60.0f, true, "search_interval_s"),
                 check_range(s.input_change_speed, 0.0f, 1e9f, false, "input_change_speed"),
                 check_range(s.input_change_facing_rad, 0.0f, 10.0f, false, "input_change_facing_rad"),
                 check_range(s.transition_cost, 0.0f, 1e30f, false, "transition_cost"),
                 check_range(s.same_clip_window_s, 0.0f, 60.0f, false, "same_clip_window_s"),
                 check_range(s.blend_time_s, 0.0f, 10.0f, true, "blend_time_s"),
                 check_range(s.max_simulation_lead, 0.0f, 1e9f, true, "max_simulation_lead")}) {
    if (e) return *e;
  }
  if (auto e = check_trajectory_springs(s.springs, "motion matcher settings: springs.")) return *e;
  if (s.history_capacity < 1 || s.history_capacity > 1000000) return Error{"motion matcher settings: history_capacity: not in [1, 1000000]"};
  if (!std::isfinite(placement.position.x) || !std::isfinite(placement.position.y) || !std::isfinite(placement.facing_rad)) {
    return Error{"motion matcher: the start placement is not finite"};
  }
  if (start_frame >= db.frame_count()) {
    return Error{"motion matcher: start frame " + std::to_string(start_frame) + " is not below the frame count " + std::to_string(db.frame_count())};
  }
  MotionMatcher m;
  m.db_ = &db;
  m.skeleton_ = &skeleton;
  m.clips_ = clips;
  m.settings_ = s;
  m.root_ = skeleton.find(d.root_joint);
  if (m.root_ == kNoJoint) return Error{"motion matcher: the skeleton has no joint '" + d.root_joint + "' (the database's root)"};
  for (JointIndex j = skeleton.parents()[static_cast<std::size_t>(m.root_)]; j != kNoJoint; j = skeleton.parents()[static_cast<std::size_t>(j)]) {
    m.root_ancestors_.insert(m.root_ancestors_.begin(), j);
  }
  m.caches_.resize(clips.size());
  for (std::size_t c = 0; c < clips.size(); ++c) m.caches_[c].reset(clips[c]);
  const std::size_t joints = skeleton.joint_count();
  for (auto* v : {&m.target_, &m.out_, &m.prev_out_, &m.new_prev_}) v->assign(joints, Transform{});
  m.inertial_.assign(joints, InertialJoint{});
  m.raw_query_.assign(db.dims(), 0.0f);
  m.query_.assign(db.dims(), 0.0f);
  m.channel_costs_.assign(db.channels().size(), 0.0f);
  m.history_ = RootHistory(s.history_capacity, 1.0 / static_cast<double>(d.sample_rate_hz));

  const MotionFrame& f = db.frames()[start_frame];
  m.clip_ = f.clip;
  m.clip_time_s_ = static_cast<float>(f.key / static_cast<double>(d.sample_rate_hz));
  m.last_pose_frame_ = start_frame;
  m.sample_in_place(m.clip_, m.clip_time_s_, m.target_, m.ground_);
  m.out_ = m.target_;
  m.prev_out_ = m.target_;
  m.placement_ = placement;
  m.sim_.position = placement.position;
  m.sim_.facing_rad = placement.facing_rad;
  m.goal_.facing_rad = placement.facing_rad;
  m.searched_goal_ = m.goal_;
  m.history_.reset(0.0, placement);
  m.since_search_s_ = s.search_interval_s;  // the first update searches
  return m;
}

void MotionMatcher::sample_in_place(std::uint32_t clip, float time_s, std::span<Transform> out, Ground& ground) {
  sample_clip(clips_[clip], skeleton_->rest_local(), time_s, caches_[clip], out);
  glm::mat4 above(1.0f);
  for (const JointIndex j : root_ancestors_) above = above * matrix_from_transform(out[static_cast<std::size_t>(j)]);
  Transform& root = out[static_cast<std::size_t>(root_)];
  const glm::mat4 model = above * matrix_from_transform(root);
  const glm::vec3& fwd = db_->desc().root_forward;
  const glm::vec3 f = glm::vec3(model[0]) * fwd.x + glm::vec3(model[1]) * fwd.y + glm::vec3(model[2]) * fwd.z;
  ground.origin = glm::vec2(model[3].x, model[3].z);
  // A root pointing straight up or down between keys keeps the facing it had.
  if (f.x * f.x + f.z * f.z > 1e-12f) ground.facing_rad = std::atan2(f.x, f.z);
  // The root with its ground frame removed: above^-1 G^-1 above root.
  const glm::mat4 g = ground_matrix(ground.origin, ground.facing_rad);
  root = transform_from_matrix(root_ancestors_.empty() ? glm::inverse(g) * model : glm::inverse(above) * glm::inverse(g) * model);
}

std::uint32_t MotionMatcher::playing_frame() const {
  const double key = std::round(static_cast<double>(clip_time_s_) * static_cast<double>(db_->desc().sample_rate_hz));
  return db_->frame_of(clip_, static_cast<std::uint32_t>(key));
}

GroundPlacement MotionMatcher::trajectory_at(float offset_s) const {
  if (offset_s > 0.0f) {
    const TrajectoryState s = predict_trajectory(sim_, goal_, settings_.springs, static_cast<double>(offset_s));
    return {s.position, s.facing_rad};
  }
  return history_.at(now_s_ + static_cast<double>(offset_s));
}

glm::mat4 MotionMatcher::placement_matrix() const { return ground_matrix(placement_.position, placement_.facing_rad); }

void MotionMatcher::build_query(std::uint32_t pose_frame) {
  const std::span<const float> raw = db_->raw_features(pose_frame);
  std::copy(raw.begin(), raw.end(), raw_query_.begin());
  const glm::vec2 forward(std::sin(placement_.facing_rad), std::cos(placement_.facing_rad));
  const glm::vec2 side(forward.y, -forward.x);
  for (const MotionChannel& ch : db_->channels()) {
    if (!is_trajectory(ch.kind)) continue;
    for (std::size_t i = 0; i < ch.offsets_s.size(); ++i) {
      const GroundPlacement p = trajectory_at(ch.offsets_s[i]);
      const glm::vec2 v = ch.kind == MotionChannelKind::kTrajectoryPosition
                              ? p.position - placement_.position
                              : glm::vec2(std::sin(p.facing_rad), std::cos(p.facing_rad));
      raw_query_[ch.first_dim + 2 * i] = v.x * side.x + v.y * side.y;
      raw_query_[ch.first_dim + 2 * i + 1] = v.x * forward.x + v.y * forward.y;
    }
  }
}

bool MotionMatcher::search(MotionSearchReason reason) {
  const std::uint32_t continuing = playing_frame();
  build_query(continuing != kNoMotionFrame ? continuing : last_pose_frame_);
  const auto start = std::chrono::steady_clock::now();
  MotionMatch m;
  MotionSearchOptions o;
  o.continuing_frame = continuing;
  o.transition_cost = settings_.transition_cost;
  o.required_tags = settings_.required_tags;
  o.forbidden_tags = settings_.forbidden_tags;
  if (!db_->normalise(raw_query_, query_)) m = search_boxes(*db_, query_, o);
  const auto end = std::chrono::steady_clock::now();
  ++searches_;
  record_.time_s = now_s_;
  record_.reason = reason;
  record_.frame = m.frame;
  record_.cost = m.cost;
  record_.search_us = std::chrono::duration<double, std::micro>(end - start).count();
  record_.continuing_frame = continuing;
  record_.continuing_cost = continuing != kNoMotionFrame ? motion_distance(*db_, query_, continuing) : -1.0f;
  record_.switched = false;
  if (m.frame == kNoMotionFrame) {
    std::fill(channel_costs_.begin(), channel_costs_.end(), 0.0f);
    return false;
  }
  const MotionFrame& pick = db_->frames()[m.frame];
  const double rate = static_cast<double>(db_->desc().sample_rate_hz);
  record_.clip = pick.clip;
  record_.clip_time_s = static_cast<float>(pick.key / rate);
  motion_channel_costs(*db_, query_, m.frame, channel_costs_);
  if (m.frame == continuing) return false;
  if (continuing != kNoMotionFrame && pick.clip == clip_) {
    const double gap = std::abs(static_cast<double>(pick.key) - static_cast<double>(db_->frames()[continuing].key)) / rate;
    if (gap <= static_cast<double>(settings_.same_clip_window_s)) return false;
  }
  record_.switched = true;
  return true;
}

std::optional<Error> MotionMatcher::set_goal(const TrajectoryGoal& goal) {
  if (auto e = check_trajectory_goal(goal, "motion matcher goal: ")) return e;
  goal_ = goal;
  goal_.facing_rad = static_cast<float>(wrap_angle_rad(static_cast<double>(goal.facing_rad)));
  return std::nullopt;
}

std::optional<Error> MotionMatcher::update(float dt_s) {
  if (!(dt_s > 0.0f && dt_s <= 1.0f)) return Error{"motion matcher update: dt " + std::to_string(dt_s) + " s is not in (0, 1]"};
  now_s_ += static_cast<double>(dt_s);
  searched_ = false;
  // Playback of the clip playing, and its root motion: the ground frame's change, in the
  // character's frame, applied to the placement.
  const Ground before = ground_;
  clip_time_s_ = std::min(clip_time_s_ + dt_s, clips_[clip_].duration_s());
  sample_in_place(clip_, clip_time_s_, target_, ground_);
  const glm::vec2 step = rotate_ground(ground_.origin - before.origin, -static_cast<double>(before.facing_rad));
  placement_.position += rotate_ground(step, static_cast<double>(placement_.facing_rad));
  placement_.facing_rad = static_cast<float>(wrap_angle_rad(static_cast<double>(placement_.facing_rad) +
                                                            wrap_angle_rad(static_cast<double>(ground_.facing_rad) - static_cast<double>(before.facing_rad))));
  prev_out_.swap(out_);
  if (inertializing_) {
    inertial_elapsed_s_ += dt_s;
    apply_inertialization(inertial_, inertial_elapsed_s_, target_, out_);
    inertializing_ = inertial_elapsed_s_ < settings_.blend_time_s;
  } else {
    std::copy(target_.begin(), target_.end(), out_.begin());
  }
  // The springs, kept within reach of the character, and the history.
  sim_ = predict_trajectory(sim_, goal_, settings_.springs, static_cast<double>(dt_s));
  const glm::vec2 lead = sim_.position - placement_.position;
  const float lead_length = std::sqrt(lead.x * lead.x + lead.y * lead.y);
  if (lead_length > settings_.max_simulation_lead) sim_.position = placement_.position + lead * (settings_.max_simulation_lead / lead_length);
  history_.record(now_s_, placement_);
  // The search, when due.
  since_search_s_ += dt_s;
  const std::uint32_t playing = playing_frame();
  if (playing != kNoMotionFrame) last_pose_frame_ = playing;
  const glm::vec2 dv = goal_.velocity - searched_goal_.velocity;
  const bool input_changed =
      std::sqrt(dv.x * dv.x + dv.y * dv.y) > settings_.input_change_speed ||
      std::abs(wrap_angle_rad(static_cast<double>(goal_.facing_rad) - static_cast<double>(searched_goal_.facing_rad))) >
          static_cast<double>(settings_.input_change_facing_rad);
  MotionSearchReason reason = MotionSearchReason::kInterval;
  if (playing == kNoMotionFrame) reason = MotionSearchReason::kNoContinuation;
  else if (input_changed) reason = MotionSearchReason::kInputChange;
  else if (!(since_search_s_ >= settings_.search_interval_s - 1e-6f)) return std::nullopt;
  since_search_s_ = 0.0f;
  searched_goal_ = goal_;
  searched_ = true;
  if (!search(reason)) return std::nullopt;
  // The switch: the new clip at the pick and dt before it, inertialized from what was shown.
  const MotionFrame& pick = db_->frames()[record_.frame];
  const float t = record_.clip_time_s;
  Ground ignored;
  sample_in_place(pick.clip, std::max(0.0f, t - dt_s), new_prev_, ignored);
  clip_ = pick.clip;
  clip_time_s_ = t;
  sample_in_place(clip_, t, target_, ground_);
  start_inertialization(prev_out_, out_, new_prev_, target_, dt_s, settings_.blend_time_s, inertial_);
  inertial_elapsed_s_ = 0.0f;
  inertializing_ = true;
  apply_inertialization(inertial_, 0.0f, target_, out_);
  last_pose_frame_ = record_.frame;
  ++transitions_;
  return std::nullopt;
}

}  // namespace sinew
