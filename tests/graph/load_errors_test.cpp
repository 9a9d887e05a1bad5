// Every malformed graph gives one error naming the file and the JSON pointer at fault.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "sinew/graph/load.hpp"
#include "test_rig.hpp"

namespace sinew::graph::test {
namespace {

// A graph with machine "m" (states a, b) plus whatever `extra` adds at the top level.
std::string graph(const std::string& states, const std::string& transitions, const std::string& extra = "") {
  return R"({"format": "sinew-graph", "version": 1,
  "parameters": [{"name": "speed", "type": "float", "default": 0},
                 {"name": "jump", "type": "trigger"}],
  "machines": [{"name": "m", "states": [)" + states + R"(], "transitions": [)" + transitions + R"(]}],
  "root": {"machine": "m"})" + extra + "}";
}

const std::string kStatesAB = R"({"name": "a", "clip": "A"}, {"name": "b", "clip": "B"})";
const std::string kToB = R"({"from": "a", "to": "b", "when": "speed > 1"})";

std::string load_error(const std::string& text) {
  Result<Definition> def = load_definition_from_string(text, "examples/x.json");
  EXPECT_FALSE(def.ok()) << "loaded:\n" << text;
  return def.ok() ? "" : def.error().message;
}

TEST(GraphLoad, ValidGraphLoadsAndBinds) {
  Result<Definition> def = load_definition_from_string(graph(kStatesAB, kToB), "examples/x.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  const Rig rig = make_rig();
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  EXPECT_TRUE(Binding::bind(shared, rig.skeleton, rig.clips).ok());
}

TEST(GraphLoad, JsonSyntaxErrorGivesLineAndColumn) {
  const std::string message = load_error("{\n  \"format\": \"sinew-graph\",\n  \"version\": 1,,\n}");
  EXPECT_EQ(message.rfind("examples/x.json:3:16: JSON syntax error", 0), 0u) << message;
}

TEST(GraphLoad, UnknownMachine) {
  EXPECT_EQ(load_error(graph(R"({"name": "a", "clip": "A"}, {"name": "b", "machine": "nope"})", kToB)),
            "examples/x.json: /machines/0/states/1/machine: unknown machine 'nope'");
}

TEST(GraphLoad, UnknownBlendAsRoot) {
  std::string text = graph(kStatesAB, kToB);
  text.replace(text.find(R"({"machine": "m"})"), 16, R"({"blend": "mix"})");
  EXPECT_EQ(load_error(text), "examples/x.json: /root/blend: unknown blend 'mix'");
}

TEST(GraphLoad, UnknownState) {
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "c"})")),
            "examples/x.json: /machines/0/transitions/0/to: unknown state 'c'");
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": ["a", "z"], "to": "b"})")),
            "examples/x.json: /machines/0/transitions/0/from/1: unknown state 'z'");
}

TEST(GraphLoad, UnknownParameterInExpression) {
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "when": "sped > 1"})")),
            "examples/x.json: /machines/0/transitions/0/when: column 1: unknown parameter 'sped'");
}

TEST(GraphLoad, UnknownParameterInBlend) {
  const std::string blends = R"(, "blends": [{"name": "ab", "parameter": "pace", "range": [0, 1],
      "from": {"clip": "A"}, "to": {"clip": "B"}}])";
  EXPECT_EQ(load_error(graph(kStatesAB, kToB, blends)),
            "examples/x.json: /blends/0/parameter: unknown parameter 'pace'");
}

TEST(GraphLoad, ExpressionThatDoesNotParse) {
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "when": "speed > 0.1 && (jump"})")),
            "examples/x.json: /machines/0/transitions/0/when: column 21: expected ')' to close the '(' at "
            "column 16");
}

TEST(GraphLoad, TypeMismatchInExpression) {
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "when": "jump > 1"})")),
            "examples/x.json: /machines/0/transitions/0/when: column 6: type mismatch: '>' needs number "
            "operands, got true/false");
}

TEST(GraphLoad, TypeMismatchOfDefault) {
  std::string text = graph(kStatesAB, kToB);
  text.replace(text.find(R"("default": 0)"), 12, R"("default": true)");
  EXPECT_EQ(load_error(text),
            "examples/x.json: /parameters/0/default: type mismatch: parameter 'speed' is a number, default "
            "is a boolean");
}

TEST(GraphLoad, TypeMismatchOfBlendParameter) {
  const std::string blends = R"(, "blends": [{"name": "ab", "parameter": "jump", "range": [0, 1],
      "from": {"clip": "A"}, "to": {"clip": "B"}}])";
  EXPECT_EQ(load_error(graph(kStatesAB, kToB, blends)),
            "examples/x.json: /blends/0/parameter: type mismatch: blend parameter 'jump' must be float or int");
}

TEST(GraphLoad, TypeMismatchOfJsonValue) {
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "duration": "fast"})")),
            "examples/x.json: /machines/0/transitions/0/duration: expected a number, got a string");
}

TEST(GraphLoad, UnknownKeyAndEnumValue) {
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "durration": 0.2})")),
            "examples/x.json: /machines/0/transitions/0/durration: unknown key 'durration'");
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "curve": "cubic"})")),
            "examples/x.json: /machines/0/transitions/0/curve: unknown value 'cubic' (expected 'linear', "
            "'smoothstep')");
}

TEST(GraphLoad, UnreachableState) {
  const std::string states = kStatesAB + R"(, {"name": "island", "clip": "C"})";
  EXPECT_EQ(load_error(graph(states, kToB)),
            "examples/x.json: /machines/0/states/2: state 'island' is unreachable from the initial state 'a'");
}

TEST(GraphLoad, AnyStateTransitionMakesItsTargetReachable) {
  const std::string states = kStatesAB + R"(, {"name": "c", "clip": "C"})";
  const std::string transitions = kToB + R"(, {"from": "*", "to": "c", "when": "jump"})";
  Result<Definition> def = load_definition_from_string(graph(states, transitions), "examples/x.json");
  EXPECT_TRUE(def.ok()) << def.error().message;
}

TEST(GraphLoad, SubGraphThatContainsItself) {
  const std::string text = R"({"format": "sinew-graph", "version": 1,
    "machines": [
      {"name": "outer", "states": [{"name": "a", "clip": "A"}, {"name": "in", "machine": "inner"}],
       "transitions": [{"from": "a", "to": "in"}]},
      {"name": "inner", "states": [{"name": "x", "blend": "mix"}]}],
    "parameters": [{"name": "speed", "type": "float"}],
    "blends": [{"name": "mix", "parameter": "speed", "range": [0, 1],
                "from": {"clip": "A"}, "to": {"machine": "outer"}}],
    "root": {"machine": "outer"}})";
  EXPECT_EQ(load_error(text),
            "examples/x.json: /blends/0/to/machine: sub-graph cycle: machine 'outer' contains itself ('outer' "
            "-> 'inner' -> 'mix' -> 'outer')");
}

TEST(GraphLoad, MissingClipIsFoundWhenBinding) {
  Result<Definition> def = load_definition_from_string(
      graph(R"({"name": "a", "clip": "A"}, {"name": "b", "clip": "Wlk"})", kToB), "examples/x.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  const Rig rig = make_rig();
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  Result<Binding> binding = Binding::bind(shared, rig.skeleton, rig.clips);
  ASSERT_FALSE(binding.ok());
  EXPECT_EQ(binding.error().message,
            "examples/x.json: /machines/0/states/1/clip: unknown clip 'Wlk' (the asset has 'A', 'B', 'C')");
}

TEST(GraphLoad, MotionNeedsExactlyOneSource) {
  EXPECT_EQ(load_error(graph(R"({"name": "a", "clip": "A", "machine": "m"})", "")),
            "examples/x.json: /machines/0/states/0: needs exactly one of 'clip', 'blend' or 'machine'");
}

TEST(GraphLoad, DuplicateNamesAndBadNumbers) {
  EXPECT_EQ(load_error(graph(R"({"name": "a", "clip": "A"}, {"name": "a", "clip": "B"})", "")),
            "examples/x.json: /machines/0/states/1/name: duplicate state 'a'");
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "duration": -1})")),
            "examples/x.json: /machines/0/transitions/0/duration: duration must be a number >= 0 (seconds)");
  EXPECT_EQ(load_error(graph(kStatesAB, R"({"from": "a", "to": "b", "exit_time": 1.5})")),
            "examples/x.json: /machines/0/transitions/0/exit_time: exit time must be a normalized time in [0, 1]");
}

TEST(GraphLoad, MissingFile) {
  Result<Definition> def = load_definition("/nonexistent/graph.json");
  ASSERT_FALSE(def.ok());
  EXPECT_EQ(def.error().message, "/nonexistent/graph.json: cannot open the graph file");
}

}  // namespace
}  // namespace sinew::graph::test

namespace sinew::graph::test {
namespace {

TEST(GraphLoad, CycleInAnUnusedMachineIsStillAnError) {
  const std::string text = R"({"format": "sinew-graph", "version": 1,
    "machines": [
      {"name": "main", "states": [{"name": "a", "clip": "A"}]},
      {"name": "loop", "states": [{"name": "x", "machine": "loop"}]}],
    "root": {"machine": "main"}})";
  EXPECT_EQ(load_error(text),
            "examples/x.json: /machines/1/states/0/machine: sub-graph cycle: machine 'loop' contains itself "
            "('loop' -> 'loop')");
}

// The same graph from JSON and from GraphBuilder: same expanded nodes, same playback.
TEST(GraphLoad, BuilderAndJsonBuildTheSameGraph) {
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

}  // namespace
}  // namespace sinew::graph::test

namespace sinew::graph::test {
namespace {

TEST(GraphBind, ClipsByNameOrIndex) {
  const Rig rig = make_rig();
  EXPECT_EQ(find_clip_index(rig.clips, "B"), 1);
  EXPECT_EQ(find_clip_index(rig.clips, "#2"), 2);
  EXPECT_EQ(find_clip_index(rig.clips, "#3"), -1);
  EXPECT_EQ(find_clip_index(rig.clips, "#1x"), -1);
  EXPECT_EQ(find_clip_index(rig.clips, "b"), -1);  // names are case-sensitive
}

}  // namespace
}  // namespace sinew::graph::test

namespace sinew::graph::test {
namespace {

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
