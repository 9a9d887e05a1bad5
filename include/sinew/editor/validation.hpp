// The graph loader's errors placed on the editor's nodes: a message "<source>: <JSON pointer>:
// <what>" becomes the node whose entry the pointer is in and the field inside it.
#pragma once

#include <optional>
#include <string>

#include "sinew/editor/document.hpp"

namespace sinew::editor {

struct Issue {
  NodeId node = kGraph;   // kGraph: a top-level key, or no pointer at all
  std::string pointer;    // the whole pointer ("/machines/0/transitions/1/when"), "" when none
  std::string field;      // inside the node's entry ("/transitions/1/when"); kGraph: the pointer
  std::string message;    // what is wrong, without the source and the pointer
};

// Loads the document's text as `sinew graph check` would (parse_graph_json, compile): nothing
// when it loads, else its first error placed.
std::optional<Issue> validate(const Document& document);

// Places a loader message that begins with "<source>: " (a binding error from the asset, say).
Issue place_error(const Document& document, const std::string& message, const std::string& source);

}  // namespace sinew::editor
