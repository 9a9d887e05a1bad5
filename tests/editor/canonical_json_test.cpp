// The canonical form (docs/editor.md): key order, one-line values within 120 columns, layout.
#include "sinew/editor/canonical_json.hpp"

#include <string>

#include <gtest/gtest.h>

namespace sinew::editor {
namespace {

using nlohmann::json;

TEST(CanonicalJson, NameFirstThenTheListedOrderThenByteOrder) {
  EXPECT_TRUE(canonical_key_less("name", "$schema"));
  EXPECT_TRUE(canonical_key_less("format", "version"));
  EXPECT_TRUE(canonical_key_less("parameters", "machines"));
  EXPECT_TRUE(canonical_key_less("machines", "root"));
  EXPECT_TRUE(canonical_key_less("from", "to"));
  EXPECT_TRUE(canonical_key_less("to", "when"));
  EXPECT_TRUE(canonical_key_less("duration", "priority"));
  EXPECT_TRUE(canonical_key_less("clip", "mode"));
  EXPECT_TRUE(canonical_key_less("min_weight", "aardvark"));  // listed before unlisted
  EXPECT_TRUE(canonical_key_less("aardvark", "zebra"));       // unlisted: byte order
  EXPECT_FALSE(canonical_key_less("to", "from"));
}

TEST(CanonicalJson, WritesShortValuesOnOneLineAndLongOnesExpanded) {
  const json doc = json::parse(R"({"version": 1, "format": "sinew-graph",
    "parameters": [{"type": "float", "name": "speed", "default": 0.0}],
    "root": {"machine": "m"}})");
  EXPECT_EQ(canonical_json(doc),
            "{\n"
            "  \"format\": \"sinew-graph\",\n"
            "  \"version\": 1,\n"
            "  \"parameters\": [{\"name\": \"speed\", \"type\": \"float\", \"default\": 0.0}],\n"
            "  \"root\": {\"machine\": \"m\"}\n"
            "}\n");
}

TEST(CanonicalJson, TheLineWidthCountsIndentKeyAndComma) {
  // A string value that makes the line exactly 120 columns stays on one line; one more breaks it.
  // Line: 2 spaces + "\"a\": " (5) + ["x..."] + "," = 120 -> the array text is 112 = 2 brackets + 110.
  const std::string s88(108, 'x');  // quoted: 110
  json doc = {{"a", json::array({s88})}, {"b", 1}};
  EXPECT_EQ(canonical_json(doc), "{\n  \"a\": [\"" + s88 + "\"],\n  \"b\": 1\n}\n");
  const std::string s89(109, 'x');
  doc = {{"a", json::array({s89})}, {"b", 1}};
  EXPECT_EQ(canonical_json(doc), "{\n  \"a\": [\n    \"" + s89 + "\"\n  ],\n  \"b\": 1\n}\n");
}

TEST(CanonicalJson, EmptyContainersAndNumbersAsParsed) {
  const json doc = json::parse(R"({"b": [], "a": {}, "c": [1, 2.0, 0.1, -3e-05, true, null]})");
  EXPECT_EQ(canonical_json(doc), "{\n  \"a\": {},\n  \"b\": [],\n  \"c\": [1, 2.0, 0.1, -3e-05, true, null]\n}\n");
}

TEST(CanonicalJson, IsStableUnderReparsing) {
  const json doc = json::parse(R"({"format": "sinew-graph", "version": 2, "machines": [{"name": "m",
    "states": [{"name": "a", "clip": "A"}, {"name": "b", "clip": "B", "mode": "once", "speed": 1.5, "start_time": 0.25}],
    "transitions": [{"from": ["a", "b"], "to": "b", "when": "speed > 0.1 && !crouch", "duration": 0.2, "priority": -1}]}],
    "root": {"machine": "m"}})");
  const std::string once = canonical_json(doc);
  EXPECT_EQ(canonical_json(json::parse(once)), once);
  EXPECT_NE(once.find("\"states\": [\n"), std::string::npos) << once;
}

}  // namespace
}  // namespace sinew::editor
