// What a graph editor needs of each node kind beyond its key and label (node_kinds.hpp): where the
// kind's entry plays its input motions (its slots) and the keys a new entry starts with. Each kind
// defines its own in its folder, src/graph/nodes/<kind>/editing.cpp (`const NodeEditing
// k<Name>Editing`), and the list in node_kinds.hpp puts it in the table (nodes/kinds.cpp): adding
// a kind adds nothing to an editor (sinew::editor reads this, docs/editor.md "Slots").
#pragma once

#include <span>

#include "sinew/graph/node_kinds.hpp"

namespace sinew::graph {

struct NodeEditing {
  // JSON pointers inside the entry that always hold one motion ("/from", "/base", "/input"); ""
  // is the entry itself (an additive's own clip, whose keys sit beside its name).
  std::span<const char* const> fixed_slots;
  // The array whose every element holds a motion ("states", "samples", "layers"), "" for none,
  // and the pointer of the motion inside an element ("" for the element itself, "/motion").
  const char* list_key = "";
  const char* list_motion = "";
  // Slots that take a clip only (an additive's own clip ""), and whether the list's do (samples).
  std::span<const char* const> clip_only_slots;
  bool list_clip_only = false;
  // The keys of a new entry besides its name, as a JSON object's text: the kind's required
  // non-motion keys with neutral values (`{"parameter": "", "range": [0.0, 1.0]}`), its input
  // slots left out (an editor's validation reports them until they are connected). nullptr: the
  // kind has no entries (clips).
  const char* new_entry_keys = nullptr;
};

// The editing description of `kind` (O(1)).
const NodeEditing& node_editing(NodeKind kind);

}  // namespace sinew::graph
