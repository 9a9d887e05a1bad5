// Internal to src/editor: where motions name a node, and the small checks the operations share.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "edit.hpp"
#include "sinew/editor/document.hpp"

namespace sinew::editor {

// A motion object in the document: the top-level key it is under, the entry of that array
// (Change::kWhole for the root) and its pointer inside ("" for the root, "/states/0").
struct MotionPlace {
  std::string key;
  std::size_t index = Change::kWhole;
  std::string pointer;
};
// The value a place's pointer is inside (the entry, or the root), to change.
json& base_of(Edit& e, const MotionPlace& p);
const json& base_of(const Document& d, const MotionPlace& p);

// Every motion object of the document (the root and every node's filled slots).
std::vector<MotionPlace> motion_places(const Document& d);
// Those that play `kind` `name`.
std::vector<MotionPlace> references(const Document& d, graph::NodeKind kind, const std::string& name);
// The top-level key and the pointer under it of a node's slot.
MotionPlace place_of(const Document& d, const Slot& slot);

// Sets the object's motion to `m` (replacing any kind key; a clip's playback keys go when it
// stops being a clip), or, for nullptr, removes its motion keys.
void write_motion(json& object, const Motion* m);

// "blend 'walk_run'"
std::string describe(graph::NodeKind kind, const std::string& name);
// A name not taken by another node of `kind` (`base`, `base_2`, `base_3`, ...).
std::string free_name(const Document& d, graph::NodeKind kind, const std::string& base);
// Raises "version" to 2 for the version-2 kinds and keys.
void need_version(Edit& e, int version);

}  // namespace sinew::editor
