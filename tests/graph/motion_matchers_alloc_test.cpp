// The motion-matching node allocates nothing per frame (docs/graph-format.md, "Motion matchers",
// "Per-character state"): a graph of foot locks over the node on the two O3DE clips, driven along a
// run, turns, a stop and a walk for 20 s at 60 updates per second, update + evaluate every frame,
// searches (every 0.1 s and on input changes) and switches included, after the instance's one
// block. Its own binary: it replaces the global operator new.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "../offline/o3de_database.hpp"
#include "count_allocations.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/motion_matchers.hpp"

namespace sinew::graph {
namespace {

using sinew::test::g_allocations;

TEST(MotionMatchersAllocation, UpdateAndEvaluateAllocateNothingSearchesIncluded) {
  const test::O3de& d = test::o3de();
  const std::string text = R"({"format": "sinew-graph", "version": 2, "meters_per_unit": 0.01,
    "parameters": [{"name": "velocity", "type": "vec3"}, {"name": "strafe", "type": "float"}],
    "contacts": {"feet": [{"name": "left", "joint": "L_toe_JNT"}, {"name": "right", "joint": "R_toe_JNT"}], "speed_threshold": 0.3, "min_run": 0.05},
    "motion_matchers": [{"name": "loco", "schema": "s.json", "velocity": "velocity", "strafe": "strafe"}],
    "foot_locks": [{"name": "planted", "input": {"motion_matchers": "loco"}, "pelvis": "C_pelvis_JNT",
       "legs": [{"hip": "L_leg_JNT", "knee": "L_knee_JNT", "ankle": "L_foot_JNT", "contact": "left"},
                {"hip": "R_leg_JNT", "knee": "R_knee_JNT", "ankle": "R_foot_JNT", "contact": "right"}]}],
    "root": {"foot_locks": "planted"}})";
  auto def = load_definition_from_string(text, "mm-alloc.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  const std::vector<NamedMotionDatabase> dbs{{"s.json", std::make_shared<const MotionDatabase>(d.db)}};
  auto bound = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), d.asset.skeleton, d.asset.clips, d.asset.meshes, dbs);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const auto binding = std::make_shared<const Binding>(std::move(bound).value());
  const auto velocity = *binding->definition().find_parameter("velocity");
  const auto strafe = *binding->definition().find_parameter("strafe");
  std::vector<Transform> pose(d.asset.skeleton.joint_count());

  const long before_create = g_allocations.load();
  Instance graph(binding);
  EXPECT_EQ(g_allocations.load() - before_create, 1);  // the one block
  graph.set_vec3(velocity, {0.0, 0.0, 3.5});
  graph.update(1.0 / 60.0);  // the first frame: the first search
  graph.evaluate(pose);

  const MotionMatchersNode& node = motion_matchers_nodes(graph.definition()).front();
  const BoundMotionMatchers& mm = motion_matchers_bound(*binding).front();
  const auto status = [&]() -> const MotionMatcherStatus& {
    const MotionMatcherView v = motion_matcher_view(mm, graph.node_state(node.node));
    return v.rig->status(v.state);
  };
  const std::uint64_t searches_before = status().searches, transitions_before = status().transitions;
  const glm::dvec3 goals[] = {{0.0, 0.0, 3.5}, {3.5, 0.0, 0.0}, {0.0, 0.0, -3.5}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.5}, {1.0, 0.0, 0.0}};
  float contacts_on = 0.0f;
  const long before_frames = g_allocations.load();
  for (int frame = 1; frame < 20 * 60; ++frame) {
    const int phase = (frame / 120) % 6;
    graph.set_vec3(velocity, goals[phase]);
    graph.set_number(strafe, phase == 5 ? 1.0 : 0.0);
    graph.update(1.0 / 60.0);
    graph.evaluate(pose);
    contacts_on += graph.curves()[0] + graph.curves()[1];
  }
  EXPECT_EQ(g_allocations.load() - before_frames, 0);
  // The frames searched (every 0.1 s at least), switched clips and planted feet.
  EXPECT_GE(status().searches - searches_before, 199u);
  EXPECT_GE(status().transitions - transitions_before, 20u);
  EXPECT_GT(contacts_on, 200.0f);
}

}  // namespace
}  // namespace sinew::graph
