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

TEST(GraphLoad, JsonSyntaxErrorGivesByteLineAndColumn) {
  // The second ',' is byte 45 (1-based), line 3, column 16.
  EXPECT_EQ(load_error("{\n  \"format\": \"sinew-graph\",\n  \"version\": 1,,\n}"),
            "examples/x.json: invalid JSON at byte 45: parse error at line 3, column 16: syntax error while "
            "parsing object key - unexpected ','; expected string literal");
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
  EXPECT_EQ(def.error().message, "/nonexistent/graph.json: no such file");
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

}  // namespace
}  // namespace sinew::graph::test

