// Hostile graphs and scripts (issue 10): every limit of docs/graph-format.md "Limits" gives one
// error naming the file and the JSON pointer, and nothing recurses, throws or allocates without
// bound on the way there.
#include <gtest/gtest.h>

#include <string>

#include "sinew/graph/limits.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/contacts.hpp"
#include "sinew/graph/nodes/foot_locks.hpp"
#include "sinew/graph/script.hpp"

namespace sinew::graph::test {
namespace {

const std::string kFile = "examples/x.json";

// A graph with parameters speed (float), jump (trigger), count (int) and machine "m" (a -> b).
std::string graph(const std::string& when = "speed > 1", const std::string& transition_extra = "",
                  const std::string& count_default = "0") {
  return R"({"format": "sinew-graph", "version": 1,
  "parameters": [{"name": "speed", "type": "float"}, {"name": "jump", "type": "trigger"},
                 {"name": "count", "type": "int", "default": )" + count_default + R"(}],
  "machines": [{"name": "m", "states": [{"name": "a", "clip": "A"}, {"name": "b", "clip": "B"}],
                "transitions": [{"from": "a", "to": "b", "when": ")" + when + "\"" + transition_extra + R"(}]}],
  "root": {"machine": "m"}})";
}

std::string load_error(const std::string& text) {
  Result<Definition> def = load_definition_from_string(text, kFile);
  EXPECT_FALSE(def.ok()) << "loaded: " << text.substr(0, 200);
  return def.ok() ? "" : def.error().message;
}

std::string compile_error(const GraphDesc& desc) {
  Result<Definition> def = compile(desc, kFile);
  EXPECT_FALSE(def.ok());
  return def.ok() ? "" : def.error().message;
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

TEST(GraphHostileJson, OutOfRangeNumberIsNamedWithItsByte) {
  std::string text = graph();
  const std::size_t at = text.find("\"version\": 1") + 11;
  text.replace(at, 1, "1e999");
  EXPECT_EQ(at + 5, 42u);
  EXPECT_EQ(load_error(text), kFile + ": invalid JSON at byte 42: number overflow parsing '1e999'");
}

TEST(GraphHostileJson, DeepNestingIsRefusedBeforeAnyRecursion) {
  const std::string deep = R"({"format": "sinew-graph", "version": 1, "asset": )" + repeat("[", 100000) +
                           repeat("]", 100000) + "}";
  EXPECT_EQ(load_error(deep), kFile + ": JSON nests deeper than 128 levels");
  // 128 levels are still JSON (the shape check then rejects the array).
  const std::string ok_depth = R"({"format": "sinew-graph", "version": 1, "asset": )" + repeat("[", 127) +
                               repeat("]", 127) + "}";
  EXPECT_EQ(load_error(ok_depth), kFile + ": /asset: expected a string, got an array");
}

TEST(GraphHostileJson, PriorityMustBeAnInt32) {
  EXPECT_EQ(load_error(graph("speed > 1", R"(, "priority": 1e20)")),
            kFile + ": /machines/0/transitions/0/priority: 1e20 is not an integer in [-2^31, 2^31)");
  EXPECT_EQ(load_error(graph("speed > 1", R"(, "priority": 2147483648)")),
            kFile + ": /machines/0/transitions/0/priority: 2147483648 is not an integer in [-2^31, 2^31)");
  EXPECT_EQ(load_error(graph("speed > 1", R"(, "priority": -2.5)")),
            kFile + ": /machines/0/transitions/0/priority: -2.5 is not an integer in [-2^31, 2^31)");
  EXPECT_EQ(load_error(graph("speed > 1", R"(, "priority": 18446744073709551615)")),
            kFile + ": /machines/0/transitions/0/priority: 18446744073709551616 is not an integer in [-2^31, 2^31)");
  for (const char* fine : {R"(, "priority": -2147483648)", R"(, "priority": 2147483647)", R"(, "priority": 3.0)"}) {
    Result<Definition> def = load_definition_from_string(graph("speed > 1", fine), kFile);
    EXPECT_TRUE(def.ok()) << fine << ": " << (def.ok() ? "" : def.error().message);
  }
}

TEST(GraphHostileJson, IntDefaultMustBeAnInt32) {
  EXPECT_EQ(load_error(graph("speed > 1", "", "1e20")),
            kFile + ": /parameters/2/default: 1e20 is not an integer in [-2^31, 2^31)");
  EXPECT_EQ(load_error(graph("speed > 1", "", "-2147483649")),
            kFile + ": /parameters/2/default: -2147483649 is not an integer in [-2^31, 2^31)");
}

TEST(GraphHostileJson, UnknownKeysArePointerEscaped) {
  EXPECT_EQ(load_error(graph("speed > 1", R"(, "a/b~c": 1)")),
            kFile + ": /machines/0/transitions/0/a~1b~0c: unknown key 'a/b~c'");
}

TEST(GraphHostileExpression, HundredThousandParenthesesStopAtTheNestingLimit) {
  const std::string parens = "speed > 2 && " + repeat("(", 100000) + "jump" + repeat(")", 100000);
  // Column of the 65th '(' (13 characters before the first).
  EXPECT_EQ(load_error(graph(parens)),
            kFile + ": /machines/0/transitions/0/when: column 78: nested deeper than 64 levels");
}

TEST(GraphHostileExpression, HundredThousandUnaryOperatorsStopAtTheNestingLimit) {
  EXPECT_EQ(load_error(graph(repeat("!", 100000) + "jump")),
            kFile + ": /machines/0/transitions/0/when: column 65: nested deeper than 64 levels");
  EXPECT_EQ(load_error(graph(repeat("-", 100000) + "speed > 0")),
            kFile + ": /machines/0/transitions/0/when: column 65: nested deeper than 64 levels");
}

TEST(GraphHostileExpression, PendingOperandsAreBounded) {
  // "jump && (jump && (... jump))": n levels of parentheses keep n + 1 operands pending.
  const auto nested = [](std::size_t n) {
    std::string text = repeat("jump && (", n) + "jump" + repeat(")", n);
    return text;
  };
  EXPECT_TRUE(load_definition_from_string(graph(nested(kMaxExpressionStack - 1)), kFile).ok());
  EXPECT_EQ(load_error(graph(nested(kMaxExpressionStack))),
            kFile + ": /machines/0/transitions/0/when: column 1: expression nests deeper than 32 operands");
}

TEST(GraphHostileExpression, LongerThanTheLimitIsRefusedAfterEarlierErrors) {
  const std::string long_text = "speed > 1" + repeat(" ", kMaxExpressionLength - 9 + 1);
  EXPECT_EQ(load_error(graph(long_text)),
            kFile + ": /machines/0/transitions/0/when: column 4097: expression longer than 4096 bytes");
  // A parse error before column 4097 is the one reported.
  EXPECT_EQ(load_error(graph("sped" + long_text)),
            kFile + ": /machines/0/transitions/0/when: column 1: unknown parameter 'spedspeed'");
  EXPECT_EQ(load_error(graph(long_text + "&&")),
            kFile + ": /machines/0/transitions/0/when: column 4097: expression longer than 4096 bytes");
  EXPECT_TRUE(load_definition_from_string(graph(long_text.substr(0, kMaxExpressionLength)), kFile).ok());
}

// blends b0 -> b1 -> ... -> b<n-1> -> clip, with b0 the root.
GraphDesc blend_chain(std::size_t n) {
  GraphBuilder g;
  g.parameter("x", ParamType::kFloat);
  for (std::size_t i = 0; i < n; ++i) {
    const MotionDesc next = i + 1 < n ? blend_motion("b" + std::to_string(i + 1)) : clip_motion("A");
    g.blend("b" + std::to_string(i), "x", 0.0, 1.0, clip_motion("A"), next);
  }
  g.root(blend_motion("b0"));
  return std::move(g).take();
}

TEST(GraphHostileNesting, BlendsNestAtMostTheLimit) {
  EXPECT_TRUE(compile(blend_chain(kMaxNestingDepth), kFile).ok());
  EXPECT_EQ(compile_error(blend_chain(kMaxNestingDepth + 1)),
            kFile + ": /blends/31/to/blend: blends and machines nest deeper than 32 levels");
  EXPECT_EQ(compile_error(blend_chain(kMaxBlends)),
            kFile + ": /blends/31/to/blend: blends and machines nest deeper than 32 levels");
}

TEST(GraphHostileNesting, HeightCountsWhateverOrderTheFileUses) {
  // b<i> plays b<i-1> (b0 a clip), the root plays b32: walked from b0, each blend is walked
  // once, yet the 33 levels are found at b32's reference to b31 (height 32).
  GraphBuilder g;
  g.parameter("x", ParamType::kFloat);
  for (std::size_t i = 0; i <= kMaxNestingDepth; ++i) {
    const MotionDesc inner = i == 0 ? clip_motion("A") : blend_motion("b" + std::to_string(i - 1));
    g.blend("b" + std::to_string(i), "x", 0.0, 1.0, clip_motion("A"), inner);
  }
  g.root(clip_motion("A"));  // unused blends are checked too
  EXPECT_EQ(compile_error(g.desc()), kFile + ": /blends/32/to/blend: blends and machines nest deeper than 32 levels");
}

TEST(GraphHostileCounts, DeclaredCountsAreBounded) {
  GraphDesc params;
  for (std::size_t i = 0; i <= kMaxParameters; ++i) params.parameters.push_back({"p" + std::to_string(i)});
  params.root = clip_motion("A");
  EXPECT_EQ(compile_error(params), kFile + ": /parameters: the graph declares more than 65535 parameters");

  GraphDesc blends;
  blends.blends.resize(kMaxBlends + 1);
  EXPECT_EQ(compile_error(blends), kFile + ": /blends: the graph declares more than 4096 blends");

  GraphDesc machines;
  machines.machines.resize(kMaxMachines + 1);
  EXPECT_EQ(compile_error(machines), kFile + ": /machines: the graph declares more than 4096 machines");

  GraphDesc states;
  states.machines.resize(2);
  states.machines[0].states.resize(kMaxStates - 1);
  states.machines[1].states.resize(2);
  EXPECT_EQ(compile_error(states),
            kFile + ": /machines/1/states: the graph declares more than 65536 states (all machines together)");

  GraphDesc transitions;
  transitions.machines.resize(1);
  transitions.machines[0].transitions.resize(kMaxTransitions / 2);
  for (TransitionDesc& t : transitions.machines[0].transitions) t.from = {"a", "b"};
  transitions.machines[0].transitions.emplace_back().from = {"a"};
  EXPECT_EQ(compile_error(transitions),
            kFile + ": /machines/0/transitions/32768: the graph declares more than 65536 transitions "
                    "(all machines together, one per 'from' state)");
}

// Contacts and foot locks (docs/graph-format.md, "Limits"): feet, authored ranges and entries are
// bounded when read; a huge or non-finite rule value is one error naming it.
TEST(GraphHostileCounts, ContactsAndFootLocksAreBounded) {
  const auto with = [](const std::string& contacts, const std::string& extra = "") {
    return R"({"format": "sinew-graph", "version": 2, "contacts": )" + contacts + extra + R"(, "root": {"clip": "A"}})";
  };
  std::string feet;
  for (int i = 0; i < 9; ++i) feet += std::string(i == 0 ? "" : ", ") + R"({"name": "f)" + std::to_string(i) + R"(", "joint": "j"})";
  EXPECT_EQ(load_error(with(R"({"feet": [)" + feet + "]}")), kFile + ": /contacts/feet: contacts have 1 to 8 feet");
  EXPECT_EQ(load_error(with(R"({"feet": []})")), kFile + ": /contacts/feet: contacts have 1 to 8 feet");
  EXPECT_EQ(load_error(with(R"({"feet": [{"name": "l", "joint": "j"}], "speed_threshold": 1e400})")),
            kFile + ": invalid JSON at byte 116: number overflow parsing '1e400'");
  EXPECT_EQ(load_error(with(R"({"feet": [{"name": "l", "joint": "j"}], "height_band": "tall"})")),
            kFile + ": /contacts/height_band: expected a number, got a string");
  const std::string ranges = "[" + repeat("[0, 0], ", kMaxContactRanges) + "[0, 0]]";
  EXPECT_EQ(load_error(with(R"({"feet": [{"name": "l", "joint": "j"}]})", R"(, "clips": [{"clip": "A", "contacts": {"l": )" + ranges + "}}]")),
            kFile + ": /clips/0/contacts/l: more than 4096 ranges");
  const std::string lock = R"({"name": "x", "input": {"clip": "A"}, "pelvis": "p", "legs": [{"contact": "l", "hip": "h", "knee": "k", "ankle": "a"}]})";
  const std::string locks = "[" + repeat(lock + ", ", kMaxFootLocks) + lock + "]";
  EXPECT_EQ(load_error(with(R"({"feet": [{"name": "l", "joint": "j"}]})", R"(, "foot_locks": )" + locks)),
            kFile + ": /foot_locks: more than 1024 foot locks");
  EXPECT_EQ(load_error(R"({"format": "sinew-graph", "version": 1, "contacts": {"feet": []}, "root": {"clip": "A"}})"),
            kFile + ": /contacts: 'contacts' needs \"version\": 2");
}

TEST(GraphHostileCounts, AnyStateCandidatesAreBounded) {
  // 1100 states x 1000 any-state transitions = 1,099,000 candidates.
  GraphBuilder g;
  MachineDesc& m = g.machine("m");
  for (int s = 0; s < 1100; ++s) add_state(m, "s" + std::to_string(s), clip_motion("A"));
  for (int t = 0; t < 1000; ++t) add_transition(m, "*", "s" + std::to_string(t), "");
  g.root(machine_motion("m"));
  EXPECT_EQ(compile_error(g.desc()), kFile + ": /machines/0/transitions: the graph's states check more than "
                                             "1048576 transitions in all (an any-state transition counts once per state)");
}

TEST(GraphHostileCounts, ExpansionCopiesAreBounded) {
  // "inner" has 30,000 transitions; "outer" plays it in 9 states: 270,000 expanded transitions.
  GraphBuilder g;
  MachineDesc& inner = g.machine("inner");
  add_state(inner, "a", clip_motion("A"));
  add_state(inner, "b", clip_motion("B"));
  for (int t = 0; t < 15000; ++t) {
    add_transition(inner, "a", "b", "");
    add_transition(inner, "b", "a", "");
  }
  MachineDesc& outer = g.machine("outer");
  for (int s = 0; s < 9; ++s) add_state(outer, "s" + std::to_string(s), machine_motion("inner"));
  for (int s = 1; s < 9; ++s) add_transition(outer, "s0", "s" + std::to_string(s), "");
  g.root(machine_motion("outer"));
  EXPECT_EQ(compile_error(g.desc()),
            kFile + ": /machines/1/states/8/machine: the graph expands to more than 262144 transitions "
                    "(each use of a machine copies its states and transitions)");
}

// Scripts: against a graph with speed (float), jump (trigger), count (int).
class ScriptHostile : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Definition> def = load_definition_from_string(graph(), kFile);
    ASSERT_TRUE(def.ok()) << def.error().message;
    definition_ = std::move(def).value();
  }
  std::string error(const std::string& text) {
    Result<Script> s = parse_script(text, "s.json", definition_);
    EXPECT_FALSE(s.ok()) << text.substr(0, 200);
    return s.ok() ? "" : s.error().message;
  }
  Definition definition_;
};

TEST_F(ScriptHostile, OutOfRangeNumberAndDepth) {
  EXPECT_EQ(error(R"({"events": [{"t": 1e999, "fire": "jump"}]})"),
            "s.json: invalid JSON at byte 23: number overflow parsing '1e999'");
  EXPECT_EQ(error(R"({"events": )" + repeat("[", 100000) + "}"), "s.json: JSON nests deeper than 128 levels");
}

TEST_F(ScriptHostile, IntValuesMustFitAfterRounding) {
  EXPECT_EQ(error(R"({"events": [{"t": 0, "set": {"count": 1e20}}]})"),
            "s.json: /events/0/set/count: 1e20 is not an integer in [-2^31, 2^31)");
  EXPECT_EQ(error(R"({"events": [{"t": 0, "set": {"count": 2147483647.6}}]})"),
            "s.json: /events/0/set/count: 2147483647.6 is not an integer in [-2^31, 2^31)");
  Result<Script> rounds = parse_script(R"({"events": [{"t": 0, "set": {"count": 2147483647.4}}]})", "s.json",
                                       definition_);
  ASSERT_TRUE(rounds.ok()) << rounds.error().message;
}

TEST_F(ScriptHostile, EventCountIsBounded) {
  std::string text = R"({"events": [)";
  text.reserve(kMaxScriptEvents * 24);
  for (std::size_t i = 0; i <= kMaxScriptEvents; ++i) text += i == 0 ? R"({"t":0,"fire":"jump"})" : R"(,{"t":0,"fire":"jump"})";
  text += "]}";
  EXPECT_EQ(error(text), "s.json: /events/1048576/fire: the script has more than 1048576 events (one per parameter set)");
}

TEST_F(ScriptHostile, KeysArePointerEscaped) {
  EXPECT_EQ(error(R"({"events": [{"t": 0, "set": {"sp/e~d": 1}}]})"),
            "s.json: /events/0/set/sp~1e~0d: unknown parameter 'sp/e~d'");
}

}  // namespace
}  // namespace sinew::graph::test
