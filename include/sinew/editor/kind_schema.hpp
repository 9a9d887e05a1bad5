// What the editor knows of each node kind beyond the graph's kind table: where in a kind's entry
// its input motions go (its slots), and the entry a new node of the kind starts as. Both are read
// from the kind's own editing description (sinew/graph/node_editing.hpp, in the kind's folder).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinew/graph/node_kinds.hpp"

namespace sinew::editor {

struct KindSchema {
  graph::NodeKind kind;
  // JSON pointers inside the entry that always hold one motion ("/from", "/base", "/input"); ""
  // is the entry itself (an additive's own clip, whose keys sit beside its name).
  std::vector<std::string> fixed_slots;
  // The array whose every element holds a motion ("states", "samples", "layers"), "" for none,
  // and the pointer of the motion inside an element ("" for the element itself, "/motion").
  std::string list_key;
  std::string list_motion;
  // Slots that take a clip only (a blend-space sample, an additive's own clip).
  std::vector<std::string> clip_only_slots;
  bool list_clip_only = false;
};

// The schema of `kind` (clips have no entries: no slots).
const KindSchema& kind_schema(graph::NodeKind kind);

// The slot pointers of an entry of `kind`: its fixed slots, then one per list element.
std::vector<std::string> slot_pointers(graph::NodeKind kind, const nlohmann::json& entry);

// The entry a new node named `name` starts as: the kind's required keys with neutral values, its
// input slots left empty (validation reports them until they are connected).
nlohmann::json new_entry(graph::NodeKind kind, const std::string& name);

// The kind whose motion key is `key` ("blend_space"), or false.
bool kind_from_key(const std::string& key, graph::NodeKind& out);

// The keys of a motion object besides the kind's: a clip's playback.
inline constexpr const char* kPlaybackKeys[] = {"mode", "speed", "start_time", "sync_group"};

}  // namespace sinew::editor
