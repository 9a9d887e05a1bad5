// Loading graphs from JSON (docs/graph-format.md, docs/graph.schema.json).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::graph {

// JSON text -> GraphDesc. Checks the shape (keys, JSON types, enum spellings); errors read
// "<source>: <json pointer>: <what>", or "<source>:<line>:<column>: JSON syntax error ...".
Result<GraphDesc> parse_graph_json(std::string_view text, const std::string& source);

// parse_graph_json + compile.
Result<Definition> load_definition_from_string(std::string_view text, const std::string& source);

// Reads `file` and loads it; messages name the file as given.
Result<Definition> load_definition(const std::filesystem::path& file);

}  // namespace sinew::graph
