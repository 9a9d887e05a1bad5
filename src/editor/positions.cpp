// Box positions: read, replaced as one step, and following renames and deletions.
#include "positions.hpp"

#include <cmath>

#include "references.hpp"

namespace sinew::editor {

namespace {

constexpr const char* kEditor = "editor";
constexpr const char* kPositions = "positions";
constexpr const char* kOutput = "output";

const json* positions_of(const json& doc) {
  if (!doc.contains(kEditor) || !doc[kEditor].is_object()) return nullptr;
  const json& editor = doc[kEditor];
  if (!editor.contains(kPositions) || !editor[kPositions].is_object()) return nullptr;
  return &editor[kPositions];
}

bool has_position(const json& doc, const std::string& key) {
  const json* p = positions_of(doc);
  return p != nullptr && p->contains(key);
}

}  // namespace

std::string position_key(graph::NodeKind kind, const std::string& name) {
  const char* items = graph::node_kind_items_key(kind);
  return std::string(items == nullptr ? "" : items) + "/" + name;
}

void rename_position(Edit& e, const std::string& from, const std::string& to) {
  if (!has_position(e.doc(), from)) return;
  json& positions = e.top(kEditor)[kPositions];
  positions[to] = positions[from];
  positions.erase(from);
}

void drop_position(Edit& e, const std::string& key) {
  if (!has_position(e.doc(), key)) return;
  json& editor = e.top(kEditor);
  editor[kPositions].erase(key);
  if (editor[kPositions].empty()) editor.erase(kPositions);
  if (editor.empty()) e.erase(kEditor);
}

std::optional<Position> Document::position(NodeId id) const {
  const json* p = positions_of(doc_);
  if (p == nullptr) return std::nullopt;
  if (id != kGraph && !exists(id)) return std::nullopt;
  const std::string key = id == kGraph ? std::string(kOutput) : position_key(kind(id), name(id));
  const auto it = p->find(key);
  if (it == p->end() || !it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number()) return std::nullopt;
  return Position{(*it)[0].get<double>(), (*it)[1].get<double>()};
}

Status Document::set_positions(const std::vector<std::pair<NodeId, Position>>& positions) {
  json out = json::object();
  for (const auto& [id, at] : positions) {
    if (id != kGraph && !exists(id)) return Error{"no node " + std::to_string(id)};
    if (!std::isfinite(at.x) || !std::isfinite(at.y)) return Error{"a box position is two finite numbers"};
    const std::string key = id == kGraph ? std::string(kOutput) : position_key(kind(id), name(id));
    out[key] = json::array({std::lround(at.x), std::lround(at.y)});
  }
  if (doc_.contains(kEditor) && !doc_[kEditor].is_object()) return Error{"'editor' is not an object"};
  Edit e(*this, "move " + std::to_string(positions.size()) + " box(es)");
  json& editor = e.top(kEditor);
  if (editor.is_null()) editor = json::object();
  if (out.empty()) {
    editor.erase(kPositions);
  } else {
    editor[kPositions] = std::move(out);
  }
  if (editor.empty()) e.erase(kEditor);
  e.commit();
  return std::nullopt;
}

}  // namespace sinew::editor
