// The motion-matching node (docs/graph-format.md, "Motion matchers") on the two O3DE clips in
// assets/ and their database built with examples/motion-matching-schema.json: a graph driving a
// straight run, a turn and a stop makes the same searches, picks, poses and placement as the
// runtime controller driven directly with the same goals; it plays under a blend like any node
// (weight 0: the bare node's pose and root motion; 0.5: half its root motion); a copied instance
// continues bit for bit; bad entries, a missing database, a database for another skeleton and a
// goal the controller refuses are errors or counts naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "../offline/o3de_database.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/motion_matchers.hpp"
#include "sinew/graph/trace.hpp"
#include "sinew/runtime/motion_matcher.hpp"

namespace sinew::graph {
namespace {

constexpr double kPi = 3.14159265358979323846;
using test::O3de;
using test::o3de;

const std::string kSchema = "motion-matching-schema.json";

std::string graph_text(const std::string& root, const std::string& extra_entry = "") {
  return R"({"format": "sinew-graph", "version": 2, "meters_per_unit": 0.01,
    "parameters": [{"name": "velocity", "type": "vec3"}, {"name": "facing", "type": "float", "default": 0},
                   {"name": "w", "type": "float", "default": 0}],
    "motion_matchers": [{"name": "loco", "schema": ")" + kSchema + R"(", "velocity": "velocity", "facing": "facing")" +
         extra_entry + R"(}],
    "blends": [{"name": "mix", "parameter": "w", "range": [0, 1], "from": {"motion_matchers": "loco"}, "to": {"clip": "RunPivotTurn1"}}],
    "root": )" + root + "}";
}

struct Bound {
  std::shared_ptr<const Binding> binding;
  std::string error;
};

Bound bind_text(const std::string& text, const Skeleton* skeleton = nullptr, bool with_database = true) {
  const O3de& d = o3de();
  auto def = load_definition_from_string(text, "mm.json");
  if (!def) return {nullptr, def.error().message};
  static const auto shared_db = std::make_shared<const MotionDatabase>(d.db);
  std::vector<NamedMotionDatabase> dbs;
  if (with_database) dbs.push_back({kSchema, shared_db});
  auto b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), skeleton ? *skeleton : d.asset.skeleton,
                         d.asset.clips, d.asset.meshes, dbs);
  if (!b) return {nullptr, b.error().message};
  return {std::make_shared<const Binding>(std::move(b).value()), ""};
}

// The goal of the script at t: 3.5 m/s ahead for 2 s, then to the right (+X) facing it, then a stop.
void script_goal(double t, glm::dvec3& velocity_m_s, double& facing_deg) {
  if (t < 2.0) {
    velocity_m_s = {0.0, 0.0, 3.5};
    facing_deg = 0.0;
  } else if (t < 4.0) {
    velocity_m_s = {3.5, 0.0, 0.0};
    facing_deg = 90.0;
  } else {
    velocity_m_s = {0.0, 0.0, 0.0};
    facing_deg = 90.0;
  }
}

TEST(MotionMatchersNode, MakesTheControllersPicksOnARunATurnAndAStop) {
  const O3de& d = o3de();
  const Bound b = bind_text(graph_text(R"({"motion_matchers": "loco"})"));
  ASSERT_TRUE(b.binding) << b.error;
  Instance graph(b.binding);
  std::vector<Transform> pose(d.asset.skeleton.joint_count());
  MotionMatcherSettings s;  // the node's defaults in centimetres
  s.input_change_speed = 50.0f;
  s.max_simulation_lead = 50.0f;
  s.input_change_facing_rad = static_cast<float>(28.6478897565 * kPi / 180.0);
  auto made = MotionMatcher::create(d.db, d.asset.skeleton, d.asset.clips, s);
  ASSERT_TRUE(made.ok()) << made.error().message;
  MotionMatcher& m = *made;
  const auto velocity = *b.binding->definition().find_parameter("velocity");
  const auto facing = *b.binding->definition().find_parameter("facing");
  ActorMotion actor;
  const MotionMatchersNode& node = motion_matchers_nodes(graph.definition()).front();
  int searches = 0, transitions = 0;
  for (int i = 1; i <= 6 * 60; ++i) {
    const double t = (i - 1) / 60.0;
    glm::dvec3 v;
    double f = 0.0;
    script_goal(t, v, f);
    graph.set_vec3(velocity, v);
    graph.set_number(facing, f);
    TrajectoryGoal goal;
    goal.velocity = glm::vec2(static_cast<float>(static_cast<double>(static_cast<float>(v.x)) * 100.0),
                              static_cast<float>(static_cast<double>(static_cast<float>(v.z)) * 100.0));
    goal.facing_rad = static_cast<float>(f * kPi / 180.0);
    ASSERT_FALSE(m.set_goal(goal).has_value());
    graph.update(1.0 / 60.0);
    graph.evaluate(pose);
    ASSERT_FALSE(m.update(1.0f / 60.0f).has_value());
    actor.apply(graph.root_motion());

    const MotionMatcherView view = motion_matcher_view(motion_matchers_bound(*b.binding).front(), graph.node_state(node.node));
    ASSERT_NE(view.rig, nullptr);
    const MotionMatcherStatus& st = view.rig->status(view.state);
    ASSERT_EQ(st.searched, m.searched()) << "update " << i;
    if (m.searched()) {
      const MotionSearchRecord a = view.rig->last_search(view.state), e = m.last_search();
      ASSERT_EQ(a.frame, e.frame) << "search at " << t << " s";
      ASSERT_EQ(a.cost, e.cost);
      ASSERT_EQ(a.switched, e.switched);
      ++searches;
      transitions += e.switched ? 1 : 0;
    }
    ASSERT_EQ(st.clip, m.clip());
    ASSERT_EQ(st.clip_time_s, m.clip_time_s());
    // The graph's pose is the controller's (root in place), bit for bit.
    for (std::size_t j = 0; j < pose.size(); ++j) {
      ASSERT_EQ(pose[j].translation, m.pose()[j].translation) << "joint " << j << " update " << i;
      ASSERT_EQ(pose[j].rotation, m.pose()[j].rotation) << "joint " << j << " update " << i;
    }
    // The actor moved by the graph's root motion is where the controller placed the character.
    EXPECT_NEAR(actor.position.x, m.placement().position.x, 1e-2) << "update " << i;
    EXPECT_NEAR(actor.position.z, m.placement().position.y, 1e-2) << "update " << i;
    EXPECT_NEAR(wrap_angle(actor.yaw_rad - static_cast<double>(m.placement().facing_rad)), 0.0, 1e-4) << "update " << i;
  }
  EXPECT_GE(searches, 55);   // every 0.1 s at least
  EXPECT_GE(transitions, 2);  // the turn and the stop need other clips' frames
  // It ran, turned right and stopped: placed well ahead and to the right, facing +X within 30 degrees.
  EXPECT_GT(m.placement().position.y, 300.0f);
  EXPECT_GT(m.placement().position.x, 200.0f);
  EXPECT_LT(std::abs(wrap_angle(static_cast<double>(m.placement().facing_rad) - kPi / 2)), kPi / 6);
}

TEST(MotionMatchersNode, PlaysUnderABlendLikeAnyNode) {
  const Bound bare = bind_text(graph_text(R"({"motion_matchers": "loco"})"));
  const Bound mixed = bind_text(graph_text(R"({"blend": "mix"})"));
  ASSERT_TRUE(bare.binding && mixed.binding) << bare.error << mixed.error;
  Instance a(bare.binding), b(mixed.binding);
  std::vector<Transform> pa(o3de().asset.skeleton.joint_count()), pb(pa.size());
  const auto velocity = *bare.binding->definition().find_parameter("velocity");
  const auto w = *mixed.binding->definition().find_parameter("w");
  for (Instance* g : {&a, &b}) g->set_vec3(velocity, {0.0, 0.0, 3.5});
  for (int i = 0; i < 90; ++i) {
    a.update(1.0 / 60.0);
    b.update(1.0 / 60.0);
    a.evaluate(pa);
    b.evaluate(pb);
    // At weight 0 the blend is the node: its pose and its root motion.
    EXPECT_EQ(b.root_motion().translation, a.root_motion().translation) << i;
    EXPECT_EQ(b.root_motion().yaw_rad, a.root_motion().yaw_rad) << i;
    for (std::size_t j = 0; j < pa.size(); ++j) ASSERT_EQ(pb[j].translation, pa[j].translation);
  }
  // At 0.5 it takes half the node's root motion (the clip extracts none).
  b.set_number(w, 0.5);
  a.update(1.0 / 60.0);
  b.update(1.0 / 60.0);
  EXPECT_NEAR(b.root_motion().translation.z, 0.5f * a.root_motion().translation.z, 1e-5f);
  EXPECT_GT(a.root_motion().translation.z, 1.0f);  // running: more than 1 cm per update
}

TEST(MotionMatchersNode, ACopiedInstanceContinuesBitForBit) {
  const Bound b = bind_text(graph_text(R"({"motion_matchers": "loco"})"));
  ASSERT_TRUE(b.binding) << b.error;
  Instance a(b.binding), c(b.binding);
  std::vector<Transform> pa(o3de().asset.skeleton.joint_count()), pc(pa.size());
  const auto velocity = *b.binding->definition().find_parameter("velocity");
  a.set_vec3(velocity, {0.0, 0.0, 3.5});
  for (int i = 0; i < 100; ++i) a.update(1.0 / 60.0);
  c.copy_state_from(a);
  a.set_vec3(velocity, {2.0, 0.0, 0.0});
  c.set_vec3(velocity, {2.0, 0.0, 0.0});
  for (int i = 0; i < 100; ++i) {
    a.update(1.0 / 60.0);
    c.update(1.0 / 60.0);
    a.evaluate(pa);
    c.evaluate(pc);
    ASSERT_EQ(a.root_motion().translation, c.root_motion().translation) << i;
    for (std::size_t j = 0; j < pa.size(); ++j) ASSERT_EQ(pa[j].rotation, pc[j].rotation);
  }
}

TEST(MotionMatchersNode, BadInputNamesTheFieldOrTheDatabase) {
  // Entries.
  EXPECT_NE(bind_text(graph_text(R"({"motion_matchers": "loco"})", R"(, "search_interval": 0)")).error.find(
                "mm.json: /motion_matchers/0/search_interval: expected a number in (0, 60] s"),
            std::string::npos);
  EXPECT_NE(bind_text(graph_text(R"({"motion_matchers": "loco"})", R"(, "database": "x.mmdb")")).error.find(
                "/motion_matchers/0: give exactly one of \"database\""),
            std::string::npos);
  EXPECT_NE(bind_text(graph_text(R"({"motion_matchers": "loco"})", R"(, "velocity_halflife": 0)")).error.find(
                "/motion_matchers/0/velocity_halflife"),
            std::string::npos);
  std::string v1 = graph_text(R"({"motion_matchers": "loco"})");
  v1.replace(v1.find("\"version\": 2"), 12, "\"version\": 1");
  EXPECT_NE(bind_text(v1).error.find("needs \"version\": 2"), std::string::npos) << bind_text(v1).error;
  std::string typo = graph_text(R"({"motion_matchers": "loco"})");
  typo.replace(typo.find("\"velocity\": \"velocity\""), 22, "\"velocity\": \"facing\"");
  EXPECT_NE(bind_text(typo).error.find("/motion_matchers/0/velocity: type mismatch"), std::string::npos) << bind_text(typo).error;
  // No database handed over.
  const Bound missing = bind_text(graph_text(R"({"motion_matchers": "loco"})"), nullptr, false);
  EXPECT_NE(missing.error.find("mm.json: /motion_matchers/0/schema: 'motion-matching-schema.json': no motion database was loaded"),
            std::string::npos)
      << missing.error;
  // A database for another skeleton: the O3DE clips' names, but a skeleton of two joints.
  auto other = Skeleton::create({kNoJoint, 0}, {"root", "L_foot_JNT"}, std::vector<Transform>(2));
  ASSERT_TRUE(other.ok());
  const Bound wrong = bind_text(graph_text(R"({"motion_matchers": "loco"})"), &*other);
  EXPECT_NE(wrong.error.find("/motion_matchers/0/schema: 'motion-matching-schema.json': motion matcher: the database was made for another skeleton"),
            std::string::npos)
      << wrong.error;
}

TEST(MotionMatchersNode, AGoalTheControllerRefusesKeepsTheGoalAndIsCounted) {
  const Bound b = bind_text(graph_text(R"({"motion_matchers": "loco"})"));
  ASSERT_TRUE(b.binding) << b.error;
  Instance g(b.binding);
  const auto velocity = *b.binding->definition().find_parameter("velocity");
  g.set_vec3(velocity, {0.0, 0.0, 2.0});
  g.update(1.0 / 60.0);
  g.set_vec3(velocity, {0.0, 0.0, 2e4});  // 2e6 cm/s: beyond the controller's 1e6 units/s
  g.update(1.0 / 60.0);
  const MotionMatchersNode& node = motion_matchers_nodes(g.definition()).front();
  const MotionMatcherView view = motion_matcher_view(motion_matchers_bound(*b.binding).front(), g.node_state(node.node));
  EXPECT_EQ(view.extra->rejected_goals, 1u);
  EXPECT_EQ(view.rig->status(view.state).goal.velocity.y, 200.0f);  // the goal before it
  const std::string line = trace_json(2.0 / 60.0, g).dump();
  EXPECT_NE(line.find("\"rejected_goals\":1"), std::string::npos) << line;
  EXPECT_NE(line.find("\"motion_matchers\":{\"loco\":{\"clip\":"), std::string::npos) << line;
}

}  // namespace
}  // namespace sinew::graph
