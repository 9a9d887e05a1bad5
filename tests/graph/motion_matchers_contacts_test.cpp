// Contacts out of the motion-matching node (docs/graph-format.md, "Motion matchers", "Curves") on
// the two O3DE clips in assets/: every update the node's contact curves are those of the clip the
// controller plays at its clip time (authored ranges on the walk's left foot, checked by hand; the
// rule's derived ranges elsewhere), switches included (the destination's); a foot_locks node over
// it holds a locked toe at its planted point and cuts the toes' world speed during contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../offline/o3de_database.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/contacts.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/foot_locks.hpp"
#include "sinew/graph/nodes/motion_matchers.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph {
namespace {

using test::O3de;
using test::o3de;

const std::string kSchema = "motion-matching-schema.json";

// The example's contacts and locks (examples/motion-matching-locked.json), plus authored ranges
// for the walk's left foot.
std::string graph_text(const std::string& root) {
  return R"({"format": "sinew-graph", "version": 2, "meters_per_unit": 0.01,
    "parameters": [{"name": "velocity", "type": "vec3"}],
    "clips": [{"clip": "WalkPivotTurn1", "contacts": {"left": [[0.1, 0.2], [5.1, 5.2], [38.2, 38.4]]}}],
    "contacts": {"feet": [{"name": "left", "joint": "L_toe_JNT"}, {"name": "right", "joint": "R_toe_JNT"}],
                 "speed_threshold": 0.3, "speed_per_travel_speed": 0.12, "height_band": 0.05, "min_run": 0.05},
    "motion_matchers": [{"name": "loco", "schema": ")" + kSchema + R"(", "velocity": "velocity"}],
    "foot_locks": [{"name": "planted", "input": {"motion_matchers": "loco"}, "pelvis": "C_pelvis_JNT",
       "legs": [{"hip": "L_leg_JNT", "knee": "L_knee_JNT", "ankle": "L_foot_JNT", "contact": "left"},
                {"hip": "R_leg_JNT", "knee": "R_knee_JNT", "ankle": "R_foot_JNT", "contact": "right"}],
       "max_pelvis_drop": 6, "max_extension": 0.99, "release_radius": 40, "release_time": 0.15}],
    "root": )" + root + "}";
}

std::shared_ptr<const Binding> bind(const std::string& root) {
  const O3de& d = o3de();
  auto def = load_definition_from_string(graph_text(root), "mm-contacts.json");
  EXPECT_TRUE(def.ok()) << def.error().message;
  static const auto db = std::make_shared<const MotionDatabase>(d.db);
  const std::vector<NamedMotionDatabase> dbs{{kSchema, db}};
  auto b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), d.asset.skeleton, d.asset.clips, d.asset.meshes, dbs);
  EXPECT_TRUE(b.ok()) << b.error().message;
  return b.ok() ? std::make_shared<const Binding>(std::move(b).value()) : nullptr;
}

// examples/scripts/mm-path.json's first 10 s: ahead 3.5 m/s, right, back, a stop, a 1.5 m/s walk.
glm::dvec3 path_velocity(double t) {
  if (t < 2.5) return {0.0, 0.0, 3.5};
  if (t < 4.5) return {3.5, 0.0, 0.0};
  if (t < 6.5) return {0.0, 0.0, -3.5};
  if (t < 8.0) return {0.0, 0.0, 0.0};
  return {0.0, 0.0, 1.5};
}

bool in_ranges(std::span<const std::array<double, 2>> ranges, double t) {
  for (const auto& r : ranges) {
    if (t >= r[0] && t <= r[1]) return true;
  }
  return false;
}

TEST(MotionMatchersContacts, AreThePlayingClipsAtItsClipTimeSwitchesIncluded) {
  const O3de& d = o3de();
  const auto binding = bind(R"({"motion_matchers": "loco"})");
  ASSERT_TRUE(binding);
  const Skeleton& skeleton = d.asset.skeleton;
  ASSERT_EQ(binding->curve_names()[0], "left");
  ASSERT_EQ(binding->curve_names()[1], "right");
  // The rule's ranges per database clip and foot; the walk's left foot is authored instead.
  const ContactRuleDesc rule{0.3, 0.12, 0.05, 0.05};
  const JointIndex toes[2] = {skeleton.find("L_toe_JNT"), skeleton.find("R_toe_JNT")};
  std::vector<std::array<double, 2>> derived[2][2];
  const std::uint32_t walk = d.db.desc().clips[1].name == "WalkPivotTurn1" ? 1u : 0u;
  ASSERT_EQ(d.db.desc().clips[walk].name, "WalkPivotTurn1");
  for (std::uint32_t c = 0; c < 2; ++c) {
    ASSERT_EQ(d.asset.clips[c].name(), d.db.desc().clips[c].name);
    for (int f = 0; f < 2; ++f) {
      derived[c][f] = derive_contact_ranges(d.asset.clips[c], skeleton.rest_local(), skeleton.parents(), toes[f], rule, 0.01);
      EXPECT_GE(derived[c][f].size(), 20u) << "clip " << c << " foot " << f;  // tens of plants in 36 s of turns
    }
  }
  derived[walk][0] = {{0.1, 0.2}, {5.1, 5.2}, {38.2, 38.4}};

  Instance graph(binding);
  const auto velocity = *binding->definition().find_parameter("velocity");
  const MotionMatchersNode& node = motion_matchers_nodes(graph.definition()).front();
  const BoundMotionMatchers& bound = motion_matchers_bound(*binding).front();
  std::vector<Transform> pose(skeleton.joint_count());
  int planted[2] = {0, 0}, walk_left_on = 0, switches_seen = 0, switches_changing = 0;
  float before[2] = {0.0f, 0.0f};
  for (int i = 1; i <= 600; ++i) {
    graph.set_vec3(velocity, path_velocity((i - 1) / 60.0));
    graph.update(1.0 / 60.0);
    graph.evaluate(pose);
    const MotionMatcherView view = motion_matcher_view(bound, graph.node_state(node.node));
    const MotionMatcherStatus& st = view.rig->status(view.state);
    const auto clip_s = static_cast<double>(st.clip_time_s);
    for (int f = 0; f < 2; ++f) {
      // Ranges are stored as floats: the clip time is compared with the float ends.
      std::vector<std::array<double, 2>> as_float;
      for (const auto& r : derived[st.clip][f]) as_float.push_back({static_cast<float>(r[0]), static_cast<float>(r[1])});
      const float expected = in_ranges(as_float, clip_s) ? 1.0f : 0.0f;
      ASSERT_EQ(graph.curves()[f], expected) << "update " << i << " clip " << st.clip << " at " << clip_s << " s, foot " << f;
      planted[f] += expected > 0.5f ? 1 : 0;
    }
    if (st.clip == walk) walk_left_on += graph.curves()[0] > 0.5f ? 1 : 0;
    if (st.searched && view.rig->last_search(view.state).switched) {
      ++switches_seen;
      switches_changing += graph.curves()[0] != before[0] || graph.curves()[1] != before[1] ? 1 : 0;
    }
    before[0] = graph.curves()[0];
    before[1] = graph.curves()[1];
  }
  // Both feet plant a good part of the 10 s, the authored walk ranges were played, and some
  // switches changed a contact at once (the destination's, not a blend).
  EXPECT_GT(planted[0], 100);
  EXPECT_GT(planted[1], 100);
  EXPECT_GT(walk_left_on, 0);
  EXPECT_GE(switches_seen, 10);
  EXPECT_GE(switches_changing, 3);
}

struct SkateFigures {
  double mean_cm_s = 0.0;
  int pairs = 0;
  int locked_checked = 0;
};

// The toes' world speed over consecutive updates that both have the foot's contact on (the
// meter's --contacts rule), from 1 s on; with locks, also the locked toe against its planted point.
SkateFigures run_path(const std::shared_ptr<const Binding>& binding, bool locked) {
  const O3de& d = o3de();
  const Skeleton& skeleton = d.asset.skeleton;
  const JointIndex toes[2] = {skeleton.find("L_toe_JNT"), skeleton.find("R_toe_JNT")};
  Instance graph(binding);
  const auto velocity = *binding->definition().find_parameter("velocity");
  std::vector<Transform> pose(skeleton.joint_count());
  std::vector<glm::mat4> model(skeleton.joint_count());
  ActorMotion actor;
  glm::dvec3 last[2];
  bool last_on[2] = {false, false};
  SkateFigures out;
  double sum = 0.0;
  for (int i = 1; i <= 600; ++i) {
    graph.set_vec3(velocity, path_velocity((i - 1) / 60.0));
    graph.update(1.0 / 60.0);
    actor.apply(graph.root_motion());
    graph.evaluate(pose);
    local_to_model(skeleton.parents(), pose, model);
    const double c = std::cos(actor.yaw_rad), s = std::sin(actor.yaw_rad);
    const FootLocksState* st = nullptr;
    if (locked) {
      const auto bytes = graph.node_state(foot_locks_nodes(graph.definition()).front().node);
      st = reinterpret_cast<const FootLocksState*>(bytes.data());
    }
    for (int f = 0; f < 2; ++f) {
      const glm::dvec3 p{glm::vec3(model[toes[f]][3])};
      const glm::dvec3 w = actor.position + glm::dvec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
      const bool on = graph.curves()[f] >= 0.5f;
      if (on && last_on[f] && i > 60) {
        sum += glm::length(w - last[f]) * 60.0;
        ++out.pairs;
      }
      // A leg locked at full weight, within its reach, holds the toe on its planted point.
      if (st != nullptr && st->legs[f].phase == FootLockPhase::kLocked && st->legs[f].alpha == 1.0f && st->legs[f].extension < 0.985f) {
        EXPECT_LT(glm::length(w - st->legs[f].planted_world), 0.05) << "update " << i << " foot " << f;
        ++out.locked_checked;
      }
      last[f] = w;
      last_on[f] = on;
    }
  }
  out.mean_cm_s = out.pairs > 0 ? sum / out.pairs : 0.0;
  return out;
}

TEST(MotionMatchersContacts, FootLocksOverTheNodeHoldPlantedToesAndCutTheSkate) {
  const auto free_feet = bind(R"({"motion_matchers": "loco"})");
  const auto locked = bind(R"({"foot_locks": "planted"})");
  ASSERT_TRUE(free_feet && locked);
  const SkateFigures a = run_path(free_feet, false), b = run_path(locked, true);
  // The same contacts (the locks pass their input's curves on), so the same pairs are measured.
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_GT(a.pairs, 200);
  EXPECT_GT(b.locked_checked, 150);
  // Measured 74 cm/s free and 17 cm/s locked (docs/motion-matching.md, "Feet over motion
  // matching"): what remains is the locks letting go after switches that land the foot far away.
  EXPECT_GT(a.mean_cm_s, 40.0);
  EXPECT_LT(b.mean_cm_s, 0.4 * a.mean_cm_s) << "free " << a.mean_cm_s << " locked " << b.mean_cm_s;
}

}  // namespace
}  // namespace sinew::graph
