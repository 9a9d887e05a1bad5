// The motion-matching controller (docs/motion-matching.md, "The controller"): playback with root
// motion, the springs and the history, the query, the search and the inertialized switch.
#include "sinew/runtime/motion_matcher.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <new>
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

namespace {
constexpr std::size_t kAlign = alignof(std::max_align_t);
std::size_t aligned(std::size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }
}  // namespace

// The block's buffers, as typed views of one character's bytes.
struct MotionMatcherRig::Block {
  MotionMatcherStatus* status = nullptr;
  std::span<CursorGroup> cursors;  // every clip's groups
  std::span<Transform> target, out[2], new_prev;
  std::span<InertialJoint> inertial;
  std::span<RootHistorySample> history;
  std::span<float> raw_query, query, channel_costs;
  std::span<Transform> current() const { return out[status->out_buffer & 1u]; }
  std::span<Transform> previous() const { return out[(status->out_buffer + 1u) & 1u]; }
};

Result<MotionMatcherRig> MotionMatcherRig::create(const MotionDatabase& db, const Skeleton& skeleton, std::span<const Clip* const> clips,
                                                  const MotionMatcherSettings& s) {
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
    if (clips[c] == nullptr || clips[c]->name() != d.clips[c].name || !(std::abs(clips[c]->duration_s() - d.clips[c].duration_s) <= 1e-4f)) {
      return Error{"motion matcher: clip " + std::to_string(c) + " is '" + (clips[c] ? clips[c]->name() : std::string("none")) + "' (" +
                   std::to_string(clips[c] ? clips[c]->duration_s() : 0.0f) + " s); the database's is '" + d.clips[c].name + "' (" +
                   std::to_string(d.clips[c].duration_s) + " s)"};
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
  MotionMatcherRig m;
  m.db_ = &db;
  m.skeleton_ = &skeleton;
  m.clips_.assign(clips.begin(), clips.end());
  m.settings_ = s;
  m.root_ = skeleton.find(d.root_joint);
  if (m.root_ == kNoJoint) return Error{"motion matcher: the skeleton has no joint '" + d.root_joint + "' (the database's root)"};
  for (JointIndex j = skeleton.parents()[static_cast<std::size_t>(m.root_)]; j != kNoJoint; j = skeleton.parents()[static_cast<std::size_t>(j)]) {
    m.root_ancestors_.insert(m.root_ancestors_.begin(), j);
  }
  // The layout: the status, each clip's cursor groups, four poses, the inertial joints, the
  // history samples, the queries and channel costs.
  std::size_t at = aligned(sizeof(MotionMatcherStatus));
  for (const Clip* c : clips) {
    m.cursor_offsets_.push_back(at);
    at += aligned(SamplingCursors::group_count(*c) * sizeof(CursorGroup));
  }
  m.cursor_offsets_.push_back(at);
  const std::size_t joints = skeleton.joint_count();
  m.poses_ = at;
  at += 4 * aligned(joints * sizeof(Transform));
  m.inertial_ = at;
  at += aligned(joints * sizeof(InertialJoint));
  m.history_ = at;
  at += aligned(s.history_capacity * sizeof(RootHistorySample));
  m.raw_query_ = at;
  at += aligned(db.dims() * sizeof(float));
  m.query_ = at;
  at += aligned(db.dims() * sizeof(float));
  m.channel_costs_ = at;
  at += aligned(db.channels().size() * sizeof(float));
  m.bytes_ = at;
  return m;
}

MotionMatcherRig::Block MotionMatcherRig::block(std::span<std::byte> state) const {
  assert(state.size() >= bytes_);
  std::byte* base = state.data();
  const std::size_t joints = skeleton_->joint_count();
  Block b;
  b.status = reinterpret_cast<MotionMatcherStatus*>(base);
  b.cursors = {reinterpret_cast<CursorGroup*>(base + cursor_offsets_.front()), (cursor_offsets_.back() - cursor_offsets_.front()) / sizeof(CursorGroup)};
  const std::size_t pose_bytes = aligned(joints * sizeof(Transform));
  const auto pose = [&](int k) { return std::span<Transform>(reinterpret_cast<Transform*>(base + poses_ + k * pose_bytes), joints); };
  b.target = pose(0);
  b.out[0] = pose(1);
  b.out[1] = pose(2);
  b.new_prev = pose(3);
  b.inertial = {reinterpret_cast<InertialJoint*>(base + inertial_), joints};
  b.history = {reinterpret_cast<RootHistorySample*>(base + history_), settings_.history_capacity};
  b.raw_query = {reinterpret_cast<float*>(base + raw_query_), db_->dims()};
  b.query = {reinterpret_cast<float*>(base + query_), db_->dims()};
  b.channel_costs = {reinterpret_cast<float*>(base + channel_costs_), db_->channels().size()};
  return b;
}

const MotionMatcherStatus& MotionMatcherRig::status(std::span<const std::byte> state) const {
  return *reinterpret_cast<const MotionMatcherStatus*>(state.data());
}

std::span<const Transform> MotionMatcherRig::pose(std::span<const std::byte> state) const {
  // The block's views are writable; nothing is written through them here.
  return block(std::span<std::byte>(const_cast<std::byte*>(state.data()), state.size())).current();
}

std::span<const float> MotionMatcherRig::last_query(std::span<const std::byte> state) const {
  return block(std::span<std::byte>(const_cast<std::byte*>(state.data()), state.size())).raw_query;
}

MotionSearchRecord MotionMatcherRig::last_search(std::span<const std::byte> state) const {
  MotionSearchRecord r = status(state).record;
  r.channel_costs = block(std::span<std::byte>(const_cast<std::byte*>(state.data()), state.size())).channel_costs;
  return r;
}

std::optional<Error> MotionMatcherRig::start(std::span<std::byte> state, const GroundPlacement& placement, std::uint32_t start_frame) const {
  if (state.size() < bytes_) return Error{"motion matcher: the state block has " + std::to_string(state.size()) + " bytes, not " + std::to_string(bytes_)};
  if (!std::isfinite(placement.position.x) || !std::isfinite(placement.position.y) || !std::isfinite(placement.facing_rad)) {
    return Error{"motion matcher: the start placement is not finite"};
  }
  if (start_frame >= db_->frame_count()) {
    return Error{"motion matcher: start frame " + std::to_string(start_frame) + " is not below the frame count " + std::to_string(db_->frame_count())};
  }
  std::memset(static_cast<void*>(state.data()), 0, bytes_);
  new (state.data()) MotionMatcherStatus{};
  const Block b = block(state);
  for (std::size_t c = 0; c < clips_.size(); ++c) {
    const std::size_t first = (cursor_offsets_[c] - cursor_offsets_.front()) / sizeof(CursorGroup);
    SamplingCursors::bind(*clips_[c], b.cursors.subspan(first, SamplingCursors::group_count(*clips_[c])));
  }
  std::fill(b.target.begin(), b.target.end(), Transform{});
  std::fill(b.inertial.begin(), b.inertial.end(), InertialJoint{});
  MotionMatcherStatus& st = *b.status;
  st.history.step_s = 1.0 / static_cast<double>(db_->desc().sample_rate_hz);
  const MotionFrame& f = db_->frames()[start_frame];
  st.clip = f.clip;
  st.clip_time_s = static_cast<float>(f.key / static_cast<double>(db_->desc().sample_rate_hz));
  st.last_pose_frame = start_frame;
  sample_in_place(b, st.clip, st.clip_time_s, b.target, st.ground_origin, st.ground_facing_rad);
  std::copy(b.target.begin(), b.target.end(), b.out[0].begin());
  std::copy(b.target.begin(), b.target.end(), b.out[1].begin());
  st.out_buffer = 0;
  st.placement = placement;
  st.simulated.position = placement.position;
  st.simulated.facing_rad = placement.facing_rad;
  st.goal.facing_rad = placement.facing_rad;
  st.searched_goal = st.goal;
  st.history.reset(b.history, 0.0, placement);
  st.since_search_s = settings_.search_interval_s;  // the first update searches
  return std::nullopt;
}

void MotionMatcherRig::sample_in_place(const Block& b, std::uint32_t clip, float time_s, std::span<Transform> out, glm::vec2& origin,
                                       float& facing_rad) const {
  const std::size_t first = (cursor_offsets_[clip] - cursor_offsets_.front()) / sizeof(CursorGroup);
  SamplingCursors cursors{clips_[clip], b.cursors.subspan(first, SamplingCursors::group_count(*clips_[clip]))};
  sample_clip(*clips_[clip], skeleton_->rest_local(), time_s, cursors, out);
  glm::mat4 above(1.0f);
  for (const JointIndex j : root_ancestors_) above = above * matrix_from_transform(out[static_cast<std::size_t>(j)]);
  Transform& root = out[static_cast<std::size_t>(root_)];
  const glm::mat4 model = above * matrix_from_transform(root);
  const glm::vec3& fwd = db_->desc().root_forward;
  const glm::vec3 f = glm::vec3(model[0]) * fwd.x + glm::vec3(model[1]) * fwd.y + glm::vec3(model[2]) * fwd.z;
  origin = glm::vec2(model[3].x, model[3].z);
  // A root pointing straight up or down between keys keeps the facing it had.
  if (f.x * f.x + f.z * f.z > 1e-12f) facing_rad = std::atan2(f.x, f.z);
  // The root with its ground frame removed: above^-1 G^-1 above root.
  const glm::mat4 g = ground_matrix(origin, facing_rad);
  root = transform_from_matrix(root_ancestors_.empty() ? glm::inverse(g) * model : glm::inverse(above) * glm::inverse(g) * model);
}

std::uint32_t MotionMatcherRig::playing_frame(std::span<const std::byte> state) const {
  const MotionMatcherStatus& st = status(state);
  const double key = std::round(static_cast<double>(st.clip_time_s) * static_cast<double>(db_->desc().sample_rate_hz));
  return db_->frame_of(st.clip, static_cast<std::uint32_t>(key));
}

GroundPlacement MotionMatcherRig::trajectory_at(std::span<const std::byte> state, float offset_s) const {
  const MotionMatcherStatus& st = status(state);
  if (offset_s > 0.0f) {
    const TrajectoryState s = predict_trajectory(st.simulated, st.goal, settings_.springs, static_cast<double>(offset_s));
    return {s.position, s.facing_rad};
  }
  const Block b = block(std::span<std::byte>(const_cast<std::byte*>(state.data()), state.size()));
  return st.history.at(b.history, st.now_s + static_cast<double>(offset_s));
}

glm::mat4 ground_placement_matrix(const GroundPlacement& p) { return ground_matrix(p.position, p.facing_rad); }
glm::mat4 MotionMatcher::placement_matrix() const { return ground_placement_matrix(placement()); }

void MotionMatcherRig::build_query(const Block& b, std::uint32_t pose_frame) const {
  const MotionMatcherStatus& st = *b.status;
  const std::span<const float> raw = db_->raw_features(pose_frame);
  std::copy(raw.begin(), raw.end(), b.raw_query.begin());
  const glm::vec2 forward(std::sin(st.placement.facing_rad), std::cos(st.placement.facing_rad));
  const glm::vec2 side(forward.y, -forward.x);
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(b.status), bytes_);
  for (const MotionChannel& ch : db_->channels()) {
    if (!is_trajectory(ch.kind)) continue;
    for (std::size_t i = 0; i < ch.offsets_s.size(); ++i) {
      const GroundPlacement p = trajectory_at(bytes, ch.offsets_s[i]);
      const glm::vec2 v = ch.kind == MotionChannelKind::kTrajectoryPosition
                              ? p.position - st.placement.position
                              : glm::vec2(std::sin(p.facing_rad), std::cos(p.facing_rad));
      b.raw_query[ch.first_dim + 2 * i] = v.x * side.x + v.y * side.y;
      b.raw_query[ch.first_dim + 2 * i + 1] = v.x * forward.x + v.y * forward.y;
    }
  }
}

bool MotionMatcherRig::search(const Block& b, MotionSearchReason reason) const {
  MotionMatcherStatus& st = *b.status;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(b.status), bytes_);
  const std::uint32_t continuing = playing_frame(bytes);
  build_query(b, continuing != kNoMotionFrame ? continuing : st.last_pose_frame);
  const auto start = std::chrono::steady_clock::now();
  MotionMatch m;
  MotionSearchOptions o;
  o.continuing_frame = continuing;
  o.transition_cost = settings_.transition_cost;
  o.required_tags = settings_.required_tags;
  o.forbidden_tags = settings_.forbidden_tags;
  if (!db_->normalise(b.raw_query, b.query)) m = search_boxes(*db_, b.query, o);
  const auto end = std::chrono::steady_clock::now();
  ++st.searches;
  MotionSearchRecord& r = st.record;
  r.time_s = st.now_s;
  r.reason = reason;
  r.frame = m.frame;
  r.cost = m.cost;
  r.search_us = std::chrono::duration<double, std::micro>(end - start).count();
  r.continuing_frame = continuing;
  r.continuing_cost = continuing != kNoMotionFrame ? motion_distance(*db_, b.query, continuing) : -1.0f;
  r.switched = false;
  if (m.frame == kNoMotionFrame) {
    std::fill(b.channel_costs.begin(), b.channel_costs.end(), 0.0f);
    return false;
  }
  const MotionFrame& pick = db_->frames()[m.frame];
  const double rate = static_cast<double>(db_->desc().sample_rate_hz);
  r.clip = pick.clip;
  r.clip_time_s = static_cast<float>(pick.key / rate);
  motion_channel_costs(*db_, b.query, m.frame, b.channel_costs);
  if (m.frame == continuing) return false;
  if (continuing != kNoMotionFrame && pick.clip == st.clip) {
    const double gap = std::abs(static_cast<double>(pick.key) - static_cast<double>(db_->frames()[continuing].key)) / rate;
    if (gap <= static_cast<double>(settings_.same_clip_window_s)) return false;
  }
  r.switched = true;
  return true;
}

std::optional<Error> MotionMatcherRig::set_goal(std::span<std::byte> state, const TrajectoryGoal& goal) const {
  if (auto e = check_trajectory_goal(goal, "motion matcher goal: ")) return e;
  MotionMatcherStatus& st = *block(state).status;
  st.goal = goal;
  st.goal.facing_rad = static_cast<float>(wrap_angle_rad(static_cast<double>(goal.facing_rad)));
  return std::nullopt;
}

std::optional<Error> MotionMatcherRig::update(std::span<std::byte> state, float dt_s) const {
  if (!(dt_s > 0.0f && dt_s <= 1.0f)) return Error{"motion matcher update: dt " + std::to_string(dt_s) + " s is not in (0, 1]"};
  const Block b = block(state);
  MotionMatcherStatus& st = *b.status;
  st.now_s += static_cast<double>(dt_s);
  st.searched = false;
  // Playback of the clip playing, and its root motion: the ground frame's change, in the
  // character's frame, applied to the placement.
  const glm::vec2 before_origin = st.ground_origin;
  const float before_facing = st.ground_facing_rad;
  st.clip_time_s = std::min(st.clip_time_s + dt_s, clips_[st.clip]->duration_s());
  sample_in_place(b, st.clip, st.clip_time_s, b.target, st.ground_origin, st.ground_facing_rad);
  const glm::vec2 step = rotate_ground(st.ground_origin - before_origin, -static_cast<double>(before_facing));
  st.placement.position += rotate_ground(step, static_cast<double>(st.placement.facing_rad));
  st.placement.facing_rad = static_cast<float>(wrap_angle_rad(static_cast<double>(st.placement.facing_rad) +
                                                               wrap_angle_rad(static_cast<double>(st.ground_facing_rad) - static_cast<double>(before_facing))));
  st.out_buffer ^= 1u;  // the current output becomes the previous one
  const std::span<Transform> out = b.current();
  if (st.inertializing) {
    st.inertial_elapsed_s += dt_s;
    apply_inertialization(b.inertial, st.inertial_elapsed_s, b.target, out);
    st.inertializing = st.inertial_elapsed_s < settings_.blend_time_s;
  } else {
    std::copy(b.target.begin(), b.target.end(), out.begin());
  }
  // The springs, kept within reach of the character, and the history.
  st.simulated = predict_trajectory(st.simulated, st.goal, settings_.springs, static_cast<double>(dt_s));
  const glm::vec2 lead = st.simulated.position - st.placement.position;
  const float lead_length = std::sqrt(lead.x * lead.x + lead.y * lead.y);
  if (lead_length > settings_.max_simulation_lead) {
    st.simulated.position = st.placement.position + lead * (settings_.max_simulation_lead / lead_length);
  }
  st.history.record(b.history, st.now_s, st.placement);
  // The search, when due.
  st.since_search_s += dt_s;
  const std::uint32_t playing = playing_frame(state);
  if (playing != kNoMotionFrame) st.last_pose_frame = playing;
  const glm::vec2 dv = st.goal.velocity - st.searched_goal.velocity;
  const bool input_changed =
      std::sqrt(dv.x * dv.x + dv.y * dv.y) > settings_.input_change_speed ||
      std::abs(wrap_angle_rad(static_cast<double>(st.goal.facing_rad) - static_cast<double>(st.searched_goal.facing_rad))) >
          static_cast<double>(settings_.input_change_facing_rad);
  MotionSearchReason reason = MotionSearchReason::kInterval;
  if (playing == kNoMotionFrame) reason = MotionSearchReason::kNoContinuation;
  else if (input_changed) reason = MotionSearchReason::kInputChange;
  else if (!(st.since_search_s >= settings_.search_interval_s - 1e-6f)) return std::nullopt;
  st.since_search_s = 0.0f;
  st.searched_goal = st.goal;
  st.searched = true;
  if (!search(b, reason)) return std::nullopt;
  // The switch: the new clip at the pick and dt before it, inertialized from what was shown.
  const MotionFrame& pick = db_->frames()[st.record.frame];
  const float t = st.record.clip_time_s;
  glm::vec2 ignored_origin{0.0f};
  float ignored_facing = st.ground_facing_rad;
  sample_in_place(b, pick.clip, std::max(0.0f, t - dt_s), b.new_prev, ignored_origin, ignored_facing);
  st.clip = pick.clip;
  st.clip_time_s = t;
  sample_in_place(b, st.clip, t, b.target, st.ground_origin, st.ground_facing_rad);
  start_inertialization(b.previous(), out, b.new_prev, b.target, dt_s, settings_.blend_time_s, b.inertial);
  st.inertial_elapsed_s = 0.0f;
  st.inertializing = true;
  apply_inertialization(b.inertial, 0.0f, b.target, out);
  st.last_pose_frame = st.record.frame;
  ++st.transitions;
  return std::nullopt;
}

MotionMatcher::MotionMatcher(MotionMatcherRig rig) : rig_(std::move(rig)) {
  storage_.resize((rig_.state_bytes() + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t));
}

Result<MotionMatcher> MotionMatcher::create(const MotionDatabase& db, const Skeleton& skeleton, std::span<const Clip> clips,
                                            const MotionMatcherSettings& s, const GroundPlacement& placement,
                                            std::uint32_t start_frame) {
  std::vector<const Clip*> pointers;
  for (const Clip& c : clips) pointers.push_back(&c);
  Result<MotionMatcherRig> rig = MotionMatcherRig::create(db, skeleton, pointers, s);
  if (!rig) return rig.error();
  MotionMatcher m(std::move(rig).value());
  if (auto e = m.rig_.start(m.block(), placement, start_frame)) return *e;
  return m;
}

}  // namespace sinew
