// Internal to src/editor: the box positions the editor keeps in a graph file's "editor" object
// (docs/editor.md, "Box positions"), followed by the operations that rename and delete nodes.
#pragma once

#include <string>

#include "edit.hpp"

namespace sinew::editor {

// The key of a node's position: "<items_key>/<name>" ("machines/locomotion").
std::string position_key(graph::NodeKind kind, const std::string& name);
// Moves the position saved under `from` to `to` (a renamed node); nothing when there is none.
void rename_position(Edit& e, const std::string& from, const std::string& to);
// Forgets the position saved under `key` (a deleted node), and the "editor" object left empty.
void drop_position(Edit& e, const std::string& key);

}  // namespace sinew::editor
