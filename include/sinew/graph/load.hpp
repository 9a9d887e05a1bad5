// Loading graphs from JSON (docs/graph-format.md, docs/graph.schema.json).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::graph {

// JSON text -> GraphDesc. Checks the text first without recursion (syntax, numbers in range,
// nesting at most kMaxJsonDepth), then the shape (keys, JSON types, enum spellings, integers);
// errors read "<source>: <json pointer>: <what>", or "<source>: invalid JSON at byte N: ..." /
// "<source>: JSON nests deeper than 128 levels" (docs/graph-format.md, "Limits").
Result<GraphDesc> parse_graph_json(std::string_view text, const std::string& source);

// parse_graph_json + compile.
Result<Definition> load_definition_from_string(std::string_view text, const std::string& source);

// Reads `file` and loads it; messages name the file as given.
Result<Definition> load_definition(const std::filesystem::path& file);

}  // namespace sinew::graph
