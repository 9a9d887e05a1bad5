// The document: loading, node ids, slots and what they play.
#include "sinew/editor/document.hpp"

#include <exception>
#include <string>

#include "common/json_guard.hpp"
#include "edit.hpp"
#include "sinew/editor/canonical_json.hpp"
#include "sinew/editor/kind_schema.hpp"

namespace sinew::editor {

using graph::NodeKind;

Result<Document> Document::from_text(std::string_view text, const std::string& source) {
  if (auto problem = json_guard::check(text)) return Error{source + ": " + *problem};
  Document d;
  try {
    d.doc_ = json::parse(text);
  } catch (const std::exception& e) {
    return Error{source + ": " + json_guard::without_id(e.what())};
  }
  if (!d.doc_.is_object()) return Error{source + ": expected a graph object at the top level"};
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    const char* key = graph::node_kind_items_key(static_cast<NodeKind>(k));
    if (key == nullptr || !d.doc_.contains(key) || !d.doc_[key].is_array()) continue;
    auto& ids = d.ids_[key];
    for (std::size_t i = 0; i < d.doc_[key].size(); ++i) ids.push_back(d.next_id_++);
  }
  return d;
}

Document Document::empty(const std::string& asset) {
  Document d;
  d.doc_ = {{"format", "sinew-graph"}, {"version", 1}};
  if (!asset.empty()) d.doc_["asset"] = asset;
  return d;
}

std::string Document::text() const { return canonical_json(doc_); }

std::vector<NodeId>* Document::ids_of(const std::string& items_key) {
  auto it = ids_.find(items_key);
  return it == ids_.end() ? nullptr : &it->second;
}
const std::vector<NodeId>* Document::ids_of(const std::string& items_key) const {
  auto it = ids_.find(items_key);
  return it == ids_.end() ? nullptr : &it->second;
}

bool Document::locate(NodeId id, NodeKind& kind, std::size_t& index) const {
  if (id == kGraph) return false;
  if (!places_valid_) {
    places_.clear();
    for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
      const char* key = graph::node_kind_items_key(static_cast<NodeKind>(k));
      const auto* ids = key == nullptr ? nullptr : ids_of(key);
      for (std::size_t i = 0; ids != nullptr && i < ids->size(); ++i) places_[(*ids)[i]] = {static_cast<NodeKind>(k), i};
    }
    places_valid_ = true;
  }
  const auto it = places_.find(id);
  if (it == places_.end()) return false;
  kind = it->second.first;
  index = it->second.second;
  return true;
}

std::vector<NodeId> Document::nodes() const {
  std::vector<NodeId> out;
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    const char* key = graph::node_kind_items_key(static_cast<NodeKind>(k));
    if (key == nullptr) continue;
    if (const auto* ids = ids_of(key)) out.insert(out.end(), ids->begin(), ids->end());
  }
  return out;
}

bool Document::exists(NodeId id) const {
  NodeKind k{};
  std::size_t i = 0;
  return locate(id, k, i);
}

NodeKind Document::kind(NodeId id) const {
  NodeKind k = NodeKind::kClip;
  std::size_t i = 0;
  locate(id, k, i);
  return k;
}

std::size_t Document::index(NodeId id) const {
  NodeKind k{};
  std::size_t i = 0;
  locate(id, k, i);
  return i;
}

const json& Document::entry(NodeId id) const {
  static const json kNone;
  if (id == kGraph) return doc_;
  NodeKind k{};
  std::size_t i = 0;
  if (!locate(id, k, i)) return kNone;
  return doc_[graph::node_kind_items_key(k)][i];
}

std::string Document::name(NodeId id) const {
  const json& e = entry(id);
  return e.is_object() && e.contains("name") && e["name"].is_string() ? e["name"].get<std::string>() : std::string();
}

NodeId Document::find(NodeKind kind, std::string_view name) const {
  const char* key = graph::node_kind_items_key(kind);
  if (key == nullptr || !doc_.contains(key) || !doc_[key].is_array()) return kGraph;
  const json& items = doc_[key];
  const auto* ids = ids_of(key);
  for (std::size_t i = 0; ids != nullptr && i < items.size() && i < ids->size(); ++i) {
    const json& e = items[i];
    if (e.is_object() && e.contains("name") && e["name"].is_string() && e["name"].get<std::string>() == name) return (*ids)[i];
  }
  return kGraph;
}

NodeId Document::at(const std::string& items_key, std::size_t index) const {
  const auto* ids = ids_of(items_key);
  return ids != nullptr && index < ids->size() ? (*ids)[index] : kGraph;
}

std::vector<Slot> Document::slots(NodeId id) const {
  if (id == kGraph) return {Slot{kGraph, "/root"}};
  std::vector<Slot> out;
  NodeKind k{};
  std::size_t i = 0;
  if (!locate(id, k, i)) return out;
  for (std::string& p : slot_pointers(k, doc_[graph::node_kind_items_key(k)][i])) out.push_back({id, std::move(p)});
  return out;
}

std::optional<Motion> Document::motion(const Slot& slot) const {
  const json* o = object_at(entry(slot.node), slot.pointer);
  if (o == nullptr) return std::nullopt;
  std::optional<Motion> found;
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    const auto kind = static_cast<NodeKind>(k);
    const char* key = graph::node_kind_key(kind);
    if (!o->contains(key)) continue;
    if (found || !(*o)[key].is_string()) return std::nullopt;  // two kinds, or not a name
    found = Motion{kind, (*o)[key].get<std::string>()};
  }
  return found;
}

NodeId Document::target(const Slot& slot) const {
  const auto m = motion(slot);
  return m && m->kind != NodeKind::kClip ? find(m->kind, m->name) : kGraph;
}

}  // namespace sinew::editor
