// Box positions saved with the file (docs/editor.md, "Box positions"): the "editor" object in the
// canonical form, read back, accepted by the loader, following renames and deletions, one undo
// step; files without it load as before.
#include <string>

#include <gtest/gtest.h>

#include "sinew/editor/document.hpp"
#include "sinew/editor/validation.hpp"

namespace sinew::editor {
namespace {

using graph::NodeKind;

const char* kLoco = R"({"format": "sinew-graph", "version": 1,
  "parameters": [{"name": "speed", "type": "float"}],
  "blends": [{"name": "walk_run", "parameter": "speed", "range": [1, 3], "from": {"clip": "Walk"}, "to": {"clip": "Run"}}],
  "machines": [{"name": "loco", "states": [{"name": "idle", "clip": "Idle"}, {"name": "move", "blend": "walk_run"}],
    "transitions": [{"from": "idle", "to": "move", "when": "speed > 0.1"}]}],
  "root": {"machine": "loco"}})";

Document load(const std::string& text) {
  auto d = Document::from_text(text, "test.json");
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return std::move(d).value();
}

TEST(EditorPositions, AFileWithoutPositionsHasNone) {
  Document d = load(kLoco);
  EXPECT_FALSE(d.position(kGraph).has_value());
  for (NodeId id : d.nodes()) EXPECT_FALSE(d.position(id).has_value());
  EXPECT_EQ(d.text().find("\"editor\""), std::string::npos);
}

TEST(EditorPositions, AreSavedInTheCanonicalFormReadBackAndLoaded) {
  Document d = load(kLoco);
  const std::string before = d.text();
  const NodeId loco = d.find(NodeKind::kMachine, "loco"), blend = d.find(NodeKind::kBlend, "walk_run");
  ASSERT_FALSE(d.set_positions({{kGraph, {0.0, 0.0}}, {loco, {240.4, 16.0}}, {blend, {479.6, -20.5}}}));
  const std::string saved = d.text();
  // Rounded to whole units (half away from zero), keys in byte order, on one line (<= 120 columns).
  EXPECT_NE(saved.find("\n  \"editor\": {\"positions\": {\"blends/walk_run\": [480, -21], \"machines/loco\": [240, 16], "
                       "\"output\": [0, 0]}}\n"),
            std::string::npos)
      << saved;
  EXPECT_FALSE(validate(d).has_value());  // the loader accepts the editor's object
  Document again = load(saved);
  EXPECT_EQ(again.text(), saved);  // canonical: loading and saving gives the bytes
  ASSERT_TRUE(again.position(again.find(NodeKind::kMachine, "loco")).has_value());
  EXPECT_EQ(again.position(again.find(NodeKind::kMachine, "loco"))->x, 240.0);
  EXPECT_EQ(again.position(again.find(NodeKind::kBlend, "walk_run"))->y, -21.0);
  EXPECT_EQ(again.position(kGraph)->x, 0.0);
  // One step: undo gives the file as loaded, byte for byte.
  ASSERT_TRUE(d.undo());
  EXPECT_EQ(d.text(), before);
  ASSERT_TRUE(d.redo());
  EXPECT_EQ(d.text(), saved);
  // An empty list removes them (and the "editor" object).
  ASSERT_FALSE(d.set_positions({}));
  EXPECT_EQ(d.text(), before);
}

TEST(EditorPositions, FollowRenamesAndGoWithDeletedNodes) {
  Document d = load(kLoco);
  const NodeId loco = d.find(NodeKind::kMachine, "loco"), blend = d.find(NodeKind::kBlend, "walk_run");
  ASSERT_FALSE(d.set_positions({{loco, {240.0, 0.0}}, {blend, {480.0, 0.0}}}));
  ASSERT_FALSE(d.rename_node(blend, "locomotion_blend"));
  ASSERT_TRUE(d.position(blend).has_value());
  EXPECT_EQ(d.position(blend)->x, 480.0);
  EXPECT_NE(d.text().find("\"blends/locomotion_blend\": [480, 0]"), std::string::npos);
  EXPECT_EQ(d.text().find("blends/walk_run"), std::string::npos);
  ASSERT_FALSE(d.delete_nodes({blend}));
  EXPECT_EQ(d.text().find("blends/"), std::string::npos);
  ASSERT_FALSE(d.delete_nodes({loco}));
  EXPECT_EQ(d.text().find("\"editor\""), std::string::npos);  // nothing left: the object goes
  ASSERT_TRUE(d.undo());
  ASSERT_TRUE(d.undo());
  EXPECT_EQ(d.position(blend)->x, 480.0);
  EXPECT_EQ(d.name(blend), "locomotion_blend");
}

TEST(EditorPositions, TheLoaderWantsAnObjectAndReadsNothingInIt) {
  std::string text = kLoco;
  text.insert(text.rfind('}'), R"(, "editor": {"positions": {"machines/loco": "anything"}, "later": [1]})");
  EXPECT_FALSE(validate(load(text)).has_value());
  text = kLoco;
  text.insert(text.rfind('}'), R"(, "editor": 3)");
  const auto issue = validate(load(text));
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->pointer, "/editor");
  EXPECT_EQ(issue->message, "expected an object (the editor's data)");
  Document d = load(text);
  const auto refused = d.set_positions({{kGraph, {1.0, 2.0}}});
  ASSERT_TRUE(refused.has_value());
  EXPECT_EQ(refused->message, "'editor' is not an object");
  EXPECT_FALSE(d.can_undo());
}

}  // namespace
}  // namespace sinew::editor
