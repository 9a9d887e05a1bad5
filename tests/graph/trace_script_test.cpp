// The exact --trace line shape, nested state paths, parameter scripts and tool views.
#include <gtest/gtest.h>

#include "sinew/graph/inspect.hpp"
#include "sinew/graph/script.hpp"
#include "sinew/graph/trace.hpp"
#include "test_rig.hpp"

namespace sinew::graph::test {
namespace {

GraphDesc two_level_graph() {
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat).parameter("lives", ParamType::kInt, 3).parameter("hit", ParamType::kTrigger);
  MachineDesc& inner = g.machine("ground");
  add_state(inner, "walk", clip_motion("A"));
  add_state(inner, "run", clip_motion("B"));
  add_transition(inner, "walk", "run", "speed > 2");
  MachineDesc& outer = g.machine("top");
  add_state(outer, "ground", machine_motion("ground"));
  add_state(outer, "air", clip_motion("C", PlayMode::kOnce));
  add_transition(outer, "ground", "air", "hit", 0.5);
  add_transition(outer, "air", "ground", "finished");
  g.root(machine_motion("top"));
  return std::move(g).take();
}

TEST(Trace, LineHasTheDocumentedKeysInOrder) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(two_level_graph(), rig));
  EXPECT_EQ(trace_json(0.0, instance).dump(),
            R"({"t":0.0,"state":"ground/walk","status":"normal","transition":null,)"
            R"("params":{"speed":0.0,"lives":3,"hit":false},"events":[]})");
  instance.fire(2);
  instance.update(0.1);  // ground -> air fires, consuming hit
  instance.update(0.125);
  EXPECT_EQ(trace_json(0.225, instance).dump(),
            R"({"t":0.225,"state":"air","status":"transitioning",)"
            R"("transition":{"from":"ground","to":"air","weight":0.25},)"
            R"("params":{"speed":0.0,"lives":3,"hit":false},"events":[]})");
}

TEST(Trace, NestedStatePath) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(two_level_graph(), rig));
  instance.set_number(0, 3.0);
  instance.update(0.1);
  EXPECT_EQ(state_path(instance), "ground/run");
}

TEST(Trace, ShortestDouble) {
  EXPECT_EQ(shortest_double(0.4f), 0.4);
  EXPECT_EQ(shortest_double(1.0f / 3.0f), 0.33333334);
}

TEST(Script, ParsesSortsAndApplies) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(two_level_graph(), rig));
  Result<Script> script = parse_script(
      R"({"events": [{"t": 2.0, "fire": "hit"}, {"t": 1.0, "set": {"speed": 1.5, "lives": 2}},
                     {"t": 1.0, "set": {"speed": 2.5}}]})",
      "s.json", instance.definition());
  ASSERT_TRUE(script.ok()) << script.error().message;
  ASSERT_EQ(script->events.size(), 4u);
  std::size_t next = apply_script(*script, 0, 0.5, instance);
  EXPECT_EQ(next, 0u);
  next = apply_script(*script, next, 1.0, instance);
  EXPECT_EQ(next, 3u);
  EXPECT_EQ(instance.param(0), 2.5);  // equal times apply in file order
  EXPECT_EQ(instance.param(1), 2.0);
  next = apply_script(*script, next, 2.0, instance);
  EXPECT_EQ(next, 4u);
  EXPECT_EQ(instance.param(2), 1.0);
}

TEST(Script, ErrorsNameFileAndPath) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(two_level_graph(), rig));
  const auto error = [&](const char* text) {
    Result<Script> s = parse_script(text, "s.json", instance.definition());
    EXPECT_FALSE(s.ok()) << text;
    return s.ok() ? std::string() : s.error().message;
  };
  EXPECT_EQ(error(R"({"events": [{"t": 1, "fire": "speed"}]})"),
            "s.json: /events/0/fire: type mismatch: 'speed' is not a trigger");
  EXPECT_EQ(error(R"({"events": [{"t": 1, "set": {"speed": true}}]})"),
            "s.json: /events/0/set/speed: type mismatch: 'speed' takes a number");
  EXPECT_EQ(error(R"({"events": [{"t": 1, "set": {"jump": 1}}]})"),
            "s.json: /events/0/set/jump: unknown parameter 'jump'");
  EXPECT_EQ(error(R"({"events": [{"set": {"speed": 1}}]})"), "s.json: /events/0/t: expected a time in seconds");
  EXPECT_EQ(error(R"({"events": [{"t": 1, "sett": {}}]})"), "s.json: /events/0/sett: unknown key 'sett'");
}

}  // namespace
}  // namespace sinew::graph::test


namespace sinew::graph::test {
namespace {

TEST(Inspect, MachineViewShowsWeightsPerState) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(two_level_graph(), rig));
  MachineView top = machine_view(instance, 0);
  EXPECT_EQ(top.name, "top");
  ASSERT_EQ(top.states.size(), 2u);
  EXPECT_TRUE(top.states[0].current);
  EXPECT_FLOAT_EQ(top.states[0].weight, 1.0f);
  EXPECT_FALSE(top.transitioning);

  instance.fire(2);
  instance.update(0.1);  // ground -> air (0.5 s) from the frozen ground pose
  instance.update(0.2);  // weight 0.4
  top = machine_view(instance, 0);
  ASSERT_TRUE(top.transitioning);
  EXPECT_EQ(top.transition.from, "ground");
  EXPECT_EQ(top.transition.to, "air");
  EXPECT_NEAR(top.transition.weight, 0.4f, 1e-6f);
  EXPECT_NEAR(top.transition.elapsed_s, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(top.transition.duration_s, 0.5);
  EXPECT_TRUE(top.transition.from_snapshot);
  EXPECT_NEAR(top.states[0].weight, 0.6f, 1e-6f);
  EXPECT_NEAR(top.states[1].weight, 0.4f, 1e-6f);
  EXPECT_TRUE(top.states[1].current);
  EXPECT_EQ(top.status, MachineStatus::kTransitioning);

  const std::vector<ParamView> params = param_views(instance);
  ASSERT_EQ(params.size(), 3u);
  EXPECT_EQ(params[1].name, "lives");
  EXPECT_EQ(params[1].type, ParamType::kInt);
  EXPECT_EQ(params[1].value, 3.0);
  EXPECT_EQ(params[2].value, 0.0);  // hit was consumed
}

}  // namespace
}  // namespace sinew::graph::test
