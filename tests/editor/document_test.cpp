// The document's operations and the command log: ids, references, states, undo and redo.
#include "sinew/editor/document.hpp"

#include <string>

#include <gtest/gtest.h>

namespace sinew::editor {
namespace {

using graph::NodeKind;

const char* kTwoStates = R"({
  "format": "sinew-graph", "version": 1,
  "parameters": [{"name": "speed", "type": "float"}],
  "blends": [{"name": "walk_run", "parameter": "speed", "range": [1, 3], "from": {"clip": "Walk"}, "to": {"clip": "Run"}}],
  "machines": [{"name": "loco", "initial": "idle",
    "states": [{"name": "idle", "clip": "Idle"}, {"name": "move", "blend": "walk_run"}],
    "transitions": [{"from": "idle", "to": "move", "when": "speed > 0.1"}, {"from": ["move"], "to": "idle", "when": "speed <= 0.1"}]}],
  "root": {"machine": "loco"}})";

Document load(const char* text) {
  auto d = Document::from_text(text, "test.json");
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return std::move(d).value();
}

TEST(EditorDocument, RefusesTextThatIsNotAJsonObject) {
  auto bad = Document::from_text("{\"format\": ", "bad.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("bad.json: ", 0), 0u) << bad.error().message;
  auto array = Document::from_text("[1, 2]", "array.json");
  ASSERT_FALSE(array.ok());
  EXPECT_EQ(array.error().message, "array.json: expected a graph object at the top level");
}

TEST(EditorDocument, GivesEveryNamedEntryAnIdInTableOrder) {
  Document d = load(kTwoStates);
  const auto ids = d.nodes();
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(d.kind(ids[0]), NodeKind::kMachine);  // the kind table lists machines before blends
  EXPECT_EQ(d.name(ids[0]), "loco");
  EXPECT_EQ(d.kind(ids[1]), NodeKind::kBlend);
  EXPECT_EQ(d.find(NodeKind::kBlend, "walk_run"), ids[1]);
  EXPECT_EQ(d.at("blends", 0), ids[1]);
  const auto slots = d.slots(ids[0]);
  ASSERT_EQ(slots.size(), 2u);
  EXPECT_EQ(slots[1].pointer, "/states/1");
  EXPECT_EQ(d.target(slots[1]), ids[1]);
  EXPECT_EQ(d.target(Slot{}), ids[0]);
}

TEST(EditorDocument, RenameFollowsEveryReferenceAndKeepsTheId) {
  Document d = load(kTwoStates);
  const NodeId blend = d.find(NodeKind::kBlend, "walk_run");
  ASSERT_FALSE(d.rename_node(blend, "locomotion_blend"));
  EXPECT_EQ(d.find(NodeKind::kBlend, "locomotion_blend"), blend);
  EXPECT_EQ(d.data()["machines"][0]["states"][1]["blend"], "locomotion_blend");
  ASSERT_TRUE(d.rename_node(d.find(NodeKind::kMachine, "loco"), "locomotion_blend") == std::nullopt);  // other kind
  EXPECT_TRUE(d.rename_node(blend, "") .has_value());
  EXPECT_EQ(d.data()["root"]["machine"], "locomotion_blend");
}

TEST(EditorDocument, DeleteDisconnectsItsUsersAndUndoBringsAllBack) {
  Document d = load(kTwoStates);
  const std::string before = d.text();
  const NodeId machine = d.find(NodeKind::kMachine, "loco");
  const NodeId blend = d.find(NodeKind::kBlend, "walk_run");
  ASSERT_FALSE(d.delete_nodes({blend}));
  EXPECT_FALSE(d.exists(blend));
  EXPECT_EQ(d.data()["machines"][0]["states"][1], (json{{"name", "move"}}));
  ASSERT_FALSE(d.delete_nodes({machine}));
  EXPECT_FALSE(d.data().contains("root"));
  EXPECT_TRUE(d.undo());
  EXPECT_TRUE(d.undo());
  EXPECT_EQ(d.text(), before);
  EXPECT_EQ(d.find(NodeKind::kBlend, "walk_run"), blend);  // the same id again
  EXPECT_TRUE(d.redo());
  EXPECT_FALSE(d.exists(blend));
}

TEST(EditorDocument, StatesRenameAndRemoveKeepTransitionsConsistent) {
  Document d = load(kTwoStates);
  const NodeId m = d.find(NodeKind::kMachine, "loco");
  ASSERT_FALSE(d.set_property(m, "/states/0/name", "rest"));  // a state's name renames the state
  EXPECT_EQ(d.entry(m)["initial"], "rest");
  EXPECT_EQ(d.entry(m)["transitions"][0]["from"], "rest");
  EXPECT_EQ(d.entry(m)["transitions"][1]["to"], "rest");
  ASSERT_FALSE(d.add_state(m, "jump", Motion{NodeKind::kClip, "Jump"}));
  ASSERT_FALSE(d.add_transition(m, {{"from", json::array({"rest", "move"})}, {"to", "jump"}, {"when", "speed > 5"}}));
  ASSERT_FALSE(d.remove_state(m, "move"));
  // The transitions to "move" and from only "move" went; "move" left the list of the jump.
  ASSERT_EQ(d.entry(m)["transitions"].size(), 1u);
  EXPECT_EQ(d.entry(m)["transitions"][0]["from"], json::array({"rest"}));
  EXPECT_TRUE(d.add_state(m, "jump", std::nullopt).has_value());
  EXPECT_TRUE(d.add_state(m, "*", std::nullopt).has_value());
}

TEST(EditorDocument, PasteRenamesAndRewiresBetweenThePastedNodes) {
  Document d = load(kTwoStates);
  const NodeId m = d.find(NodeKind::kMachine, "loco");
  const NodeId b = d.find(NodeKind::kBlend, "walk_run");
  const Clipboard c = d.copy({m, b});
  auto pasted = d.paste(c);
  ASSERT_TRUE(pasted.ok());
  ASSERT_EQ(pasted->size(), 2u);
  EXPECT_EQ(d.name((*pasted)[0]), "loco_2");
  EXPECT_EQ(d.name((*pasted)[1]), "walk_run_2");
  EXPECT_EQ(d.entry((*pasted)[0])["states"][1]["blend"], "walk_run_2");
  EXPECT_NE((*pasted)[0], m);
  auto dup = d.duplicate_node(b);
  ASSERT_TRUE(dup.ok());
  EXPECT_EQ(d.name(*dup), "walk_run_3");
  EXPECT_EQ(d.undo_label(), "duplicate blend 'walk_run'");
}

TEST(EditorDocument, ConnectChecksTheSlotAndTheTarget) {
  Document d = load(kTwoStates);
  const NodeId b = d.find(NodeKind::kBlend, "walk_run");
  const NodeId m = d.find(NodeKind::kMachine, "loco");
  EXPECT_TRUE(d.connect({b, "/sideways"}, Motion{NodeKind::kClip, "A"}).has_value());
  EXPECT_TRUE(d.connect({b, "/from"}, Motion{NodeKind::kMachine, "nope"}).has_value());
  EXPECT_TRUE(d.connect({b, "/from"}, Motion{NodeKind::kBlend, "walk_run"}).has_value());
  ASSERT_FALSE(d.connect({m, "/states/0"}, Motion{NodeKind::kBlend, "walk_run"}));
  EXPECT_EQ(d.entry(m)["states"][0], (json{{"name", "idle"}, {"blend", "walk_run"}}));
  ASSERT_FALSE(d.disconnect({b, "/to"}));
  EXPECT_FALSE(d.entry(b).contains("to"));
  ASSERT_FALSE(d.connect({b, "/to"}, Motion{NodeKind::kClip, "Sprint"}));
  EXPECT_EQ(d.entry(b)["to"], (json{{"clip", "Sprint"}}));
}

TEST(EditorDocument, AFailedOperationChangesNothingAndLogsNothing) {
  Document d = load(kTwoStates);
  const std::string before = d.text();
  const std::uint64_t revision = d.revision();
  EXPECT_TRUE(d.create_node(NodeKind::kBlend, "walk_run").error().message.find("already") != std::string::npos);
  EXPECT_TRUE(d.set_property(kGraph, "/blends/0/name", "x").has_value());  // nodes go through ids
  EXPECT_TRUE(d.set_property(d.nodes()[0], "/no/such/place", 1).has_value());
  EXPECT_TRUE(d.remove_transition(d.nodes()[0], 7).has_value());
  EXPECT_EQ(d.text(), before);
  EXPECT_EQ(d.revision(), revision);
  EXPECT_FALSE(d.can_undo());
}

TEST(EditorDocument, AVersionTwoKindRaisesTheVersionInTheSameStep) {
  Document d = load(kTwoStates);
  ASSERT_TRUE(d.create_node(NodeKind::kBlendSpace, "move").ok());
  EXPECT_EQ(d.data()["version"], 2);
  d.undo();
  EXPECT_EQ(d.data()["version"], 1);
  EXPECT_FALSE(d.data().contains("blend_spaces"));
}

TEST(EditorDocument, ANewOperationAfterUndoDropsTheRedoSteps) {
  Document d = load(kTwoStates);
  ASSERT_FALSE(d.add_parameter("jump", "trigger", std::nullopt));
  ASSERT_TRUE(d.undo());
  EXPECT_TRUE(d.can_redo());
  ASSERT_FALSE(d.add_parameter("crouch", "bool", json(false)));
  EXPECT_FALSE(d.can_redo());
  EXPECT_EQ(d.data()["parameters"].back(), (json{{"name", "crouch"}, {"type", "bool"}, {"default", false}}));
  EXPECT_TRUE(d.add_parameter("x", "colour", std::nullopt).has_value());
}

}  // namespace
}  // namespace sinew::editor
