// The loader's JSON-pointer errors placed on nodes and fields.
#include "sinew/editor/validation.hpp"

#include <gtest/gtest.h>

namespace sinew::editor {
namespace {

using graph::NodeKind;

TEST(EditorValidation, AnErrorInsideAnEntryNamesTheNodeAndTheField) {
  auto d = Document::from_text(R"({"format": "sinew-graph", "version": 1,
    "parameters": [{"name": "speed", "type": "float"}],
    "blends": [{"name": "b", "parameter": "speed", "range": [1, 3], "from": {"clip": "A"}, "to": {"clip": "B"}}],
    "machines": [{"name": "m", "states": [{"name": "a", "clip": "A"}, {"name": "b", "blend": "b"}],
      "transitions": [{"from": "a", "to": "b", "when": "speed >"}]}],
    "root": {"machine": "m"}})", "t.json");
  ASSERT_TRUE(d.ok());
  auto issue = validate(*d);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->node, d->find(NodeKind::kMachine, "m"));
  EXPECT_EQ(issue->pointer, "/machines/0/transitions/0/when");
  EXPECT_EQ(issue->field, "/transitions/0/when");
  EXPECT_FALSE(issue->message.empty());
  // Fixed, the file loads.
  ASSERT_FALSE(d->set_property(issue->node, issue->field, "speed > 0.1"));
  EXPECT_FALSE(validate(*d).has_value());
}

TEST(EditorValidation, TopLevelErrorsAndMessagesWithoutPointerStayOnTheGraph) {
  auto d = Document::from_text(R"({"format": "sinew-graph", "version": 1, "root": {"clip": "A"}, "extra": 1})", "t.json");
  ASSERT_TRUE(d.ok());
  auto issue = validate(*d);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->node, kGraph);
  EXPECT_EQ(issue->pointer, "/extra");
  EXPECT_EQ(issue->message, "unknown key 'extra'");
  const Issue plain = place_error(*d, "t.json: cannot open the asset", "t.json");
  EXPECT_EQ(plain.node, kGraph);
  EXPECT_EQ(plain.pointer, "");
  EXPECT_EQ(plain.message, "cannot open the asset");
}

TEST(EditorValidation, AMissingSlotIsReportedAtTheNode) {
  Document d = Document::empty("");
  auto blend = d.create_node(NodeKind::kBlend, "b");
  ASSERT_TRUE(blend.ok());
  ASSERT_FALSE(d.connect(Slot{}, {NodeKind::kBlend, "b"}));
  auto issue = validate(d);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->node, *blend);
  EXPECT_EQ(issue->message, "missing key 'from'");
}

}  // namespace
}  // namespace sinew::editor
