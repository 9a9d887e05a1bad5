// Each kind's slots and new entry, read from the kind's own editing description
// (sinew/graph/node_editing.hpp, defined in src/graph/nodes/<kind>/editing.cpp): the editor keeps
// no list of kinds of its own.
#include "sinew/editor/kind_schema.hpp"

#include <array>
#include <string>

#include "sinew/graph/node_editing.hpp"

namespace sinew::editor {

using graph::NodeKind;
using nlohmann::json;

namespace {

KindSchema schema_of(NodeKind kind) {
  const graph::NodeEditing& e = graph::node_editing(kind);
  KindSchema s{kind, {}, e.list_key, e.list_motion, {}, e.list_clip_only};
  for (const char* p : e.fixed_slots) s.fixed_slots.emplace_back(p);
  for (const char* p : e.clip_only_slots) s.clip_only_slots.emplace_back(p);
  return s;
}

}  // namespace

const KindSchema& kind_schema(NodeKind kind) {
  static const auto kSchemas = [] {
    std::array<KindSchema, graph::kNodeKindCount> out{};
    for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) out[k] = schema_of(static_cast<NodeKind>(k));
    return out;
  }();
  return kSchemas[static_cast<std::size_t>(kind) < graph::kNodeKindCount ? static_cast<std::size_t>(kind) : 0];
}

std::vector<std::string> slot_pointers(NodeKind kind, const json& entry) {
  const KindSchema& schema = kind_schema(kind);
  std::vector<std::string> out = schema.fixed_slots;
  if (entry.is_object() && !schema.list_key.empty() && entry.contains(schema.list_key) && entry[schema.list_key].is_array()) {
    for (std::size_t i = 0; i < entry[schema.list_key].size(); ++i) {
      out.push_back("/" + schema.list_key + "/" + std::to_string(i) + schema.list_motion);
    }
  }
  return out;
}

json new_entry(NodeKind kind, const std::string& name) {
  const char* keys = graph::node_editing(kind).new_entry_keys;
  if (keys == nullptr) return json();
  // The kind's own text (EditorEveryKind checks every kind's parses to an object).
  json e = json::parse(keys, nullptr, false);
  if (!e.is_object()) e = json::object();
  e["name"] = name;
  return e;
}

bool kind_from_key(const std::string& key, NodeKind& out) {
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    if (key == graph::node_kind_key(static_cast<NodeKind>(k))) {
      out = static_cast<NodeKind>(k);
      return true;
    }
  }
  return false;
}

}  // namespace sinew::editor
