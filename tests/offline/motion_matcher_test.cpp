// The motion-matching controller (docs/motion-matching.md, "The controller") on a database of the
// two O3DE clips in assets/: it follows a straight desired run, turns, and stops; every search's
// pick is brute force's on the same query; the per-channel costs sum to the cost; root motion moves
// the placement by the clip's ground motion; an update allocates nothing; bad goals, steps,
// settings, clips and skeletons are errors naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "o3de_database.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/import/motion_schema_file.hpp"
#include "sinew/offline/motion_database_build.hpp"
#include "sinew/runtime/motion_matcher.hpp"
#include "sinew/runtime/pose_ops.hpp"

#include "count_allocations.hpp"

namespace sinew {
namespace {

constexpr double kPi = 3.14159265358979323846;
using test::kDir;
using test::kSchemaFile;
using test::O3de;
using test::o3de;

MotionMatcher make_matcher(const MotionMatcherSettings& settings = {}) {
  const O3de& d = o3de();
  Result<MotionMatcher> m = MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, settings);
  EXPECT_TRUE(m.ok()) << m.error().message;
  return std::move(m).value();
}

glm::vec2 direction(double yaw) { return {static_cast<float>(std::sin(yaw)), static_cast<float>(std::cos(yaw))}; }

double angle_between(glm::vec2 a, glm::vec2 b) {
  return std::abs(wrap_angle_rad(std::atan2(static_cast<double>(a.x), static_cast<double>(a.y)) -
                                 std::atan2(static_cast<double>(b.x), static_cast<double>(b.y))));
}

// Runs `seconds` at 60 Hz towards `goal`, checking every search against brute force.
void run(MotionMatcher& m, const TrajectoryGoal& goal, double seconds, int* searches_checked = nullptr) {
  const O3de& d = o3de();
  ASSERT_FALSE(m.set_goal(goal).has_value());
  const int updates = static_cast<int>(std::lround(seconds * 60.0));
  std::vector<float> q(d.db.dims());
  for (int i = 0; i < updates; ++i) {
    ASSERT_FALSE(m.update(1.0f / 60.0f).has_value());
    if (!m.searched() || !searches_checked) continue;
    const MotionSearchRecord r = m.last_search();
    ASSERT_FALSE(d.db.normalise(m.last_query(), q).has_value());
    MotionSearchOptions o;
    o.continuing_frame = r.continuing_frame;
    o.transition_cost = MotionMatcherSettings{}.transition_cost;  // the default, 0.5
    const MotionMatch brute = search_brute_force(d.db, q, o);
    ASSERT_EQ(r.frame, brute.frame) << "search at " << r.time_s << " s";
    ASSERT_EQ(r.cost, brute.cost);
    const float parts = std::accumulate(r.channel_costs.begin(), r.channel_costs.end(), 0.0f);
    // The parts are the distance: the cost less the transition cost unless the pick continues.
    EXPECT_NEAR(parts + (r.frame == r.continuing_frame ? 0.0f : o.transition_cost), r.cost, 1e-4f * (1.0f + r.cost));
    ++*searches_checked;
  }
}

TEST(MotionMatcherO3de, RunsStraightTurnsAndStops) {
  MotionMatcher m = make_matcher();
  int checked = 0;
  // Run along +Z (the start facing) at 350 cm/s for 3 s.
  TrajectoryGoal goal;
  goal.velocity = {0.0f, 350.0f};
  run(m, goal, 2.0, &checked);
  glm::vec2 p0 = m.placement().position;
  run(m, goal, 1.0, &checked);
  glm::vec2 travelled = m.placement().position - p0;
  const double speed_run = std::sqrt(static_cast<double>(travelled.x * travelled.x + travelled.y * travelled.y));
  std::printf("straight: %.1f cm/s, heading %.1f deg, facing %.1f deg\n", speed_run,
              180.0 / kPi * std::atan2(travelled.x, travelled.y), 180.0 / kPi * m.placement().facing_rad);
  EXPECT_GT(speed_run, 200.0);
  EXPECT_LT(speed_run, 550.0);
  EXPECT_LT(angle_between(travelled, {0.0f, 1.0f}), 20.0 * kPi / 180.0);
  // Turn to run along +X, facing it, for 3 s: the last second heads and faces +X.
  goal.velocity = {350.0f, 0.0f};
  goal.facing_rad = static_cast<float>(kPi / 2);
  run(m, goal, 2.0, &checked);
  p0 = m.placement().position;
  run(m, goal, 1.0, &checked);
  travelled = m.placement().position - p0;
  std::printf("turned: %.1f cm/s, heading %.1f deg, facing %.1f deg\n", glm::length(travelled),
              180.0 / kPi * std::atan2(travelled.x, travelled.y), 180.0 / kPi * m.placement().facing_rad);
  EXPECT_LT(angle_between(travelled, {1.0f, 0.0f}), 20.0 * kPi / 180.0);
  EXPECT_LT(angle_between(direction(m.placement().facing_rad), {1.0f, 0.0f}), 25.0 * kPi / 180.0);
  EXPECT_GT(glm::length(travelled), 200.0f);
  // Stop: 2 s later the character stands (under 30 cm in the last second).
  goal.velocity = {0.0f, 0.0f};
  run(m, goal, 2.0, &checked);
  p0 = m.placement().position;
  run(m, goal, 1.0, &checked);
  travelled = m.placement().position - p0;
  std::printf("stopped: %.1f cm/s; %d searches, %llu transitions\n", glm::length(travelled), checked,
              static_cast<unsigned long long>(m.transition_count()));
  EXPECT_LT(glm::length(travelled), 30.0f);
  // A search every 0.1 s at least: 9 s -> at least 90, and every one equal to brute force.
  EXPECT_GE(checked, 90);
  EXPECT_EQ(static_cast<std::uint64_t>(checked), m.search_count());
  EXPECT_GT(m.transition_count(), 2u);
}

// Root motion: with no transition (one search interval longer than the run), the placement moves
// by the clip's own ground motion: from the start frame's ground frame to the one 0.5 s later.
TEST(MotionMatcherO3de, RootMotionIsTheClipsGroundMotion) {
  const O3de& d = o3de();
  MotionMatcherSettings s;
  s.search_interval_s = 50.0f;
  s.input_change_speed = 1e9f;
  s.input_change_facing_rad = 10.0f;
  // A frame that runs: 1 s ahead it is more than 2 m away (the trajectory's last offset).
  const MotionChannel& traj = d.db.channels()[static_cast<std::size_t>(d.db.find_channel("trajectory_position"))];
  std::uint32_t start = 0;
  while (start < d.db.frame_count()) {
    const std::span<const float> f = d.db.raw_features(start).subspan(traj.first_dim + traj.dims - 2, 2);
    if (std::hypot(f[0], f[1]) > 200.0f) break;
    ++start;
  }
  ASSERT_LT(start + 120, d.db.frame_count());
  start += 60;
  Result<MotionMatcher> made = MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, s, {}, start);
  ASSERT_TRUE(made.ok());
  MotionMatcher& m = *made;
  // The first update searches; keep the goal the start frame's own trajectory so that it continues.
  ASSERT_FALSE(m.update(1.0f / 60.0f).has_value());
  const std::uint32_t clip = m.clip();
  const float t0 = m.clip_time_s();
  const GroundPlacement p0 = m.placement();
  for (int i = 0; i < 30; ++i) ASSERT_FALSE(m.update(1.0f / 60.0f).has_value());
  ASSERT_EQ(m.clip(), clip);  // no search ran
  const float t1 = m.clip_time_s();
  // The root's ground frame at t0 and t1, from sampled poses.
  const Skeleton& sk = d.asset.skeleton;
  const JointIndex root = sk.find(d.db.desc().root_joint);
  auto ground = [&](float t) {
    std::vector<Transform> local(sk.joint_count());
    std::vector<glm::mat4> model(sk.joint_count());
    SamplingCache cache;
    sample_clip(d.asset.clips[clip], sk.rest_local(), t, cache, local);
    local_to_model(sk.parents(), local, model);
    const glm::mat4& r = model[static_cast<std::size_t>(root)];
    const glm::vec3 f = glm::vec3(r[2]);
    return std::pair<glm::vec2, double>{{r[3].x, r[3].z}, std::atan2(f.x, f.z)};
  };
  const auto [o0, f0] = ground(t0);
  const auto [o1, f1] = ground(t1);
  // Expected: the displacement in the clip's frame at t0, turned into the placement's frame.
  const glm::vec2 dw = o1 - o0;
  const double c = std::cos(-f0), sn = std::sin(-f0);
  const glm::vec2 local(static_cast<float>(dw.x * c + dw.y * sn), static_cast<float>(-dw.x * sn + dw.y * c));
  const double pc = std::cos(p0.facing_rad), ps = std::sin(p0.facing_rad);
  const glm::vec2 expected = p0.position + glm::vec2(static_cast<float>(local.x * pc + local.y * ps), static_cast<float>(-local.x * ps + local.y * pc));
  EXPECT_GT(glm::length(dw), 10.0f);  // it moved
  EXPECT_NEAR(m.placement().position.x, expected.x, 1e-2);
  EXPECT_NEAR(m.placement().position.y, expected.y, 1e-2);
  EXPECT_NEAR(wrap_angle_rad(m.placement().facing_rad - p0.facing_rad - (f1 - f0)), 0.0, 1e-4);
  // The pose's root is in place: its model position on the ground is the origin, facing +Z.
  const Transform& r = m.pose()[static_cast<std::size_t>(root)];
  EXPECT_NEAR(r.translation.x, 0.0f, 1e-3f);
  EXPECT_NEAR(r.translation.z, 0.0f, 1e-3f);
  const glm::vec3 fwd = r.rotation * glm::vec3(0, 0, 1);
  EXPECT_NEAR(std::atan2(fwd.x, fwd.z), 0.0, 1e-4);
}

TEST(MotionMatcherO3de, AnUpdateAllocatesNothing) {
  MotionMatcher m = make_matcher();
  TrajectoryGoal goal;
  goal.velocity = {0.0f, 300.0f};
  ASSERT_FALSE(m.set_goal(goal).has_value());
  for (int i = 0; i < 30; ++i) ASSERT_FALSE(m.update(1.0f / 60.0f).has_value());
  const long before = sinew::test::g_allocations.load();
  for (int i = 0; i < 600; ++i) {
    if (i % 90 == 0) {
      goal.velocity = 300.0f * direction(i * 0.05);
      goal.facing_rad = static_cast<float>(i * 0.05);
      (void)m.set_goal(goal);
    }
    (void)m.update(1.0f / 60.0f);
    (void)m.last_search();
  }
  EXPECT_EQ(sinew::test::g_allocations.load(), before);
  EXPECT_GT(m.search_count(), 60u);
  EXPECT_GT(m.transition_count(), 0u);
}

TEST(MotionMatcherO3de, BadInputIsAnErrorNamingTheField) {
  const O3de& d = o3de();
  MotionMatcher m = make_matcher();
  TrajectoryGoal goal;
  goal.velocity = {0.0f, 300.0f};
  ASSERT_FALSE(m.set_goal(goal).has_value());
  TrajectoryGoal bad = goal;
  bad.velocity.x = std::nanf("");
  ASSERT_TRUE(m.set_goal(bad).has_value());
  EXPECT_EQ(m.set_goal(bad)->message, "motion matcher goal: velocity.x: not a finite number");
  EXPECT_EQ(m.goal().velocity.y, 300.0f);  // kept
  bad = goal;
  bad.facing_rad = -INFINITY;
  EXPECT_EQ(m.set_goal(bad)->message, "motion matcher goal: facing: not a finite number");
  for (float dt : {0.0f, -0.1f, std::nanf(""), 2.0f}) {
    ASSERT_TRUE(m.update(dt).has_value()) << dt;
    EXPECT_NE(m.update(dt)->message.find("motion matcher update: dt"), std::string::npos);
  }
  EXPECT_EQ(m.time_s(), 0.0);  // nothing advanced
  // Settings.
  MotionMatcherSettings s;
  s.search_interval_s = 0.0f;
  Result<MotionMatcher> e = MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, s);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("search_interval_s"), std::string::npos) << e.error().message;
  s = {};
  s.springs.velocity_halflife_s = std::nanf("");
  e = MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, s);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("springs.velocity_halflife_s"), std::string::npos) << e.error().message;
  s = {};
  s.transition_cost = -1.0f;
  EXPECT_FALSE(MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, s).ok());
  // Clips: one missing, the order swapped.
  e = MotionMatcher::create(d.db, d.asset.skeleton, std::span<const Clip>(d.asset.clips).first(1), {});
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().message, "motion matcher: 1 clips given, the database has 2");
  const std::vector<Clip> swapped = {d.asset.clips[1], d.asset.clips[0]};
  e = MotionMatcher::create(d.db, d.asset.skeleton, swapped, {});
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("motion matcher: clip 0 is 'WalkPivotTurn1'"), std::string::npos) << e.error().message;
  // Another skeleton.
  std::vector<Transform> rest(2);
  const Skeleton other = Skeleton::create({kNoJoint, 0}, {"root", "hips"}, rest).value();
  e = MotionMatcher::create(d.db, other, d.asset.clips, {});
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("made for another skeleton (182 joints; this one has 2)"), std::string::npos) << e.error().message;
  // The start frame.
  e = MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, {}, {}, d.db.frame_count());
  EXPECT_FALSE(e.ok());
}

// The query by the documented rule: the playing frame's raw features, with the trajectory channels
// replaced by the prediction (future offsets) and the root history (past offsets), in the
// character's frame. A schema with a past offset, built on the same clips.
TEST(MotionMatcherO3de, TheQueryFollowsTheDocumentedRule) {
  const O3de& d = o3de();
  Result<MotionSchema> schema = parse_motion_schema(R"({
    "version": 1, "sample_rate_hz": 60, "root": "root", "skip_first_keys": 1,
    "channels": [
      {"name": "left_foot_position", "type": "bone_position", "joint": "L_foot_JNT"},
      {"name": "hips_velocity", "type": "bone_velocity", "joint": "C_pelvis_JNT"},
      {"name": "trajectory_position", "type": "trajectory_position", "offsets_s": [-0.5, 0.5, 1.0]},
      {"name": "trajectory_direction", "type": "trajectory_direction", "offsets_s": [-0.5, 1.0]}
    ]})", "past.json");
  ASSERT_TRUE(schema.ok()) << schema.error().message;
  Result<MotionDatabase> db = build_motion_database(*schema, d.asset.skeleton, d.asset.clips);
  ASSERT_TRUE(db.ok()) << db.error().message;
  Result<MotionMatcher> made = MotionMatcher::create(*db, d.asset.skeleton, d.asset.clips, {});
  ASSERT_TRUE(made.ok()) << made.error().message;
  MotionMatcher& m = *made;
  TrajectoryGoal goal;
  goal.velocity = {120.0f, 200.0f};
  goal.facing_rad = 0.7f;
  ASSERT_FALSE(m.set_goal(goal).has_value());
  int checked = 0;
  for (int i = 0; i < 150; ++i) {
    // A switch moves neither the placement nor the springs nor the history: trajectory_at now
    // reads what the search read.
    ASSERT_FALSE(m.update(1.0f / 60.0f).has_value());
    if (!m.searched() || m.last_search().continuing_frame == kNoMotionFrame) continue;
    const std::span<const float> q = m.last_query();
    const std::uint32_t pose = m.last_search().continuing_frame;
    // Pose channels: the playing frame's raw features (dims 0..5).
    for (std::uint32_t k = 0; k < 6; ++k) EXPECT_EQ(q[k], db->raw_features(pose)[k]);
    const GroundPlacement& p = m.placement();
    const glm::vec2 f(std::sin(p.facing_rad), std::cos(p.facing_rad)), side(f.y, -f.x);
    const float offsets[] = {-0.5f, 0.5f, 1.0f};
    for (int o = 0; o < 3; ++o) {
      const glm::vec2 v = m.trajectory_at(offsets[o]).position - p.position;
      EXPECT_NEAR(q[6 + 2 * o], glm::dot(v, side), 1e-3f) << o;
      EXPECT_NEAR(q[7 + 2 * o], glm::dot(v, f), 1e-3f) << o;
    }
    // The past offset reads the history: where the character was 0.5 s ago (after 0.5 s of running).
    if (m.time_s() > 0.6) {
      EXPECT_LT(q[7], -20.0f);  // behind it
    }
    const float dir_offsets[] = {-0.5f, 1.0f};
    for (int o = 0; o < 2; ++o) {
      const float a = m.trajectory_at(dir_offsets[o]).facing_rad;
      const glm::vec2 v(std::sin(a), std::cos(a));
      EXPECT_NEAR(q[12 + 2 * o], glm::dot(v, side), 1e-5f) << o;
      EXPECT_NEAR(q[13 + 2 * o], glm::dot(v, f), 1e-5f) << o;
    }
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // The future offset 1 s is the closed form from the simulated state.
  const TrajectoryState s = predict_trajectory(m.simulated(), m.goal(), MotionMatcherSettings{}.springs, 1.0);
  EXPECT_EQ(m.trajectory_at(1.0f).position, s.position);
}

// No candidate (a required tag no frame has): every search finds none, playback runs to the clip's
// end and holds its last pose; nothing crashes and the pose stays finite.
TEST(MotionMatcherO3de, NoCandidateHoldsTheClipEnd) {
  const O3de& d = o3de();
  MotionMatcherSettings s;
  s.required_tags = 1;
  const std::uint32_t last_of_first_clip = d.db.frame_of(0, d.db.desc().clips[0].key_count - 62);
  ASSERT_NE(last_of_first_clip, kNoMotionFrame);
  Result<MotionMatcher> made = MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, s, {}, last_of_first_clip - 30);
  ASSERT_TRUE(made.ok()) << made.error().message;
  MotionMatcher& m = *made;
  for (int i = 0; i < 180; ++i) ASSERT_FALSE(m.update(1.0f / 60.0f).has_value());
  EXPECT_EQ(m.last_search().frame, kNoMotionFrame);
  EXPECT_EQ(m.last_search().reason, MotionSearchReason::kNoContinuation);
  EXPECT_EQ(m.playing_frame(), kNoMotionFrame);
  EXPECT_EQ(m.clip_time_s(), d.asset.clips[0].duration_s());
  EXPECT_EQ(m.transition_count(), 0u);
  for (const Transform& t : m.pose()) {
    EXPECT_TRUE(std::isfinite(t.translation.x) && std::isfinite(t.rotation.w));
  }
}

}  // namespace
}  // namespace sinew
