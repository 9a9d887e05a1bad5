// GraphBuilder and Binding: the builder makes the same graph as JSON, clips bind by name or index.
#include <gtest/gtest.h>

#include <string>

#include "sinew/graph/load.hpp"
#include "test_rig.hpp"

namespace sinew::graph::test {
namespace {

// The same graph from JSON and from GraphBuilder: same expanded nodes, same playback.
TEST(GraphBuilder, BuildsTheSameGraphAsJson) {
  const std::string json_text = R"({"format": "sinew-graph", "version": 1,
    "parameters": [{"name": "speed", "type": "float", "default": 0.5}, {"name": "hit", "type": "trigger"}],
    "blends": [{"name": "ab", "parameter": "speed", "range": [0, 1], "from": {"clip": "A"}, "to": {"clip": "B", "speed": 2}}],
    "machines": [{"name": "m", "initial": "move",
      "states": [{"name": "move", "blend": "ab"}, {"name": "c", "clip": "C", "mode": "once"}],
      "transitions": [{"from": "*", "to": "c", "when": "hit", "duration": 0.3, "curve": "smoothstep"},
                      {"from": "c", "to": "move", "when": "finished", "duration": 0.2, "exit_time": 0.5}]}],
    "root": {"machine": "m"}})";
  Result<GraphDesc> from_json = parse_graph_json(json_text, "x.json");
  ASSERT_TRUE(from_json.ok()) << from_json.error().message;

  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat, 0.5).parameter("hit", ParamType::kTrigger);
  g.blend("ab", "speed", 0.0, 1.0, clip_motion("A"), clip_motion("B", PlayMode::kLoop, 2.0));
  MachineDesc& m = g.machine("m");
  m.initial = "move";
  add_state(m, "move", blend_motion("ab"));
  add_state(m, "c", clip_motion("C", PlayMode::kOnce));
  add_transition(m, "*", "c", "hit", 0.3).curve = Curve::kSmoothstep;
  add_transition(m, "c", "move", "finished", 0.2).exit_time = 0.5;
  g.root(machine_motion("m"));

  const Rig rig = make_rig();
  Instance a(bind_or_die(*from_json, rig));
  Instance b(bind_or_die(g.desc(), rig));
  ASSERT_EQ(a.definition().nodes().size(), b.definition().nodes().size());
  ASSERT_EQ(a.definition().transitions().size(), b.definition().transitions().size());
  for (int frame = 0; frame < 120; ++frame) {
    if (frame == 10) {
      a.fire(1);
      b.fire(1);
    }
    a.update(1.0 / 60.0);
    b.update(1.0 / 60.0);
    const glm::vec3 ta = root_translation(a), tb = root_translation(b);
    ASSERT_EQ(ta, tb) << frame;
    ASSERT_EQ(a.machine(0).current, b.machine(0).current) << frame;
  }
  EXPECT_EQ(state_name(a), "move");  // c (0.5 s) finished and faded back
}

TEST(GraphBind, ClipsByNameOrIndex) {
  const Rig rig = make_rig();
  EXPECT_EQ(find_clip_index(rig.clips, "B"), 1);
  EXPECT_EQ(find_clip_index(rig.clips, "#2"), 2);
  EXPECT_EQ(find_clip_index(rig.clips, "#3"), -1);
  EXPECT_EQ(find_clip_index(rig.clips, "#1x"), -1);
  EXPECT_EQ(find_clip_index(rig.clips, "b"), -1);  // names are case-sensitive
}

// The builder example of docs/graph-format.md, verbatim: it must keep compiling and validating.
TEST(GraphBuilderDocs, ExampleCompiles) {
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat).parameter("jump", ParamType::kTrigger);
  MachineDesc& m = g.machine("locomotion");
  add_state(m, "idle", clip_motion("Idle"));
  add_state(m, "walk", clip_motion("Walking"));
  add_state(m, "jump", clip_motion("Jump", PlayMode::kOnce));
  add_transition(m, "idle", "walk", "speed > 0.1", 0.2);
  add_transition(m, "walk", "idle", "speed <= 0.1", 0.2);
  add_transition(m, "*", "jump", "jump", 0.2).priority = -1;
  add_transition(m, "jump", "idle", "finished", 0.2);
  g.root(machine_motion("locomotion"));
  Result<Definition> definition = compile(g.desc(), "locomotion (code)");
  ASSERT_TRUE(definition.ok()) << definition.error().message;
  EXPECT_EQ(definition->nodes().size(), 4u);  // the machine and three clips
  EXPECT_EQ(definition->clips()[2].mode, PlayMode::kOnce);
  // "*" -> jump is checked first from idle and walk, and not from jump itself.
  const StateNode& idle = definition->states()[0];
  EXPECT_EQ(definition->transitions()[definition->candidates()[idle.first_candidate]].to, 2u);
  EXPECT_EQ(definition->states()[2].candidate_count, 1u);
}

}  // namespace
}  // namespace sinew::graph::test
