// Finding the motions that name a node, and rewriting them.
#include "references.hpp"

#include "sinew/editor/kind_schema.hpp"

namespace sinew::editor {

using graph::NodeKind;

std::vector<MotionPlace> motion_places(const Document& d) {
  std::vector<MotionPlace> out;
  const json& doc = d.data();
  if (doc.contains("root") && doc["root"].is_object()) out.push_back({"root", Change::kWhole, ""});
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    const auto kind = static_cast<NodeKind>(k);
    const char* key = graph::node_kind_items_key(kind);
    if (key == nullptr || !doc.contains(key) || !doc[key].is_array()) continue;
    const json& items = doc[key];
    for (std::size_t i = 0; i < items.size(); ++i) {
      for (const std::string& p : slot_pointers(kind, items[i])) {
        if (object_at(items[i], p) != nullptr) out.push_back({key, i, p});
      }
    }
  }
  return out;
}

std::vector<MotionPlace> references(const Document& d, NodeKind kind, const std::string& name) {
  std::vector<MotionPlace> out;
  const char* key = graph::node_kind_key(kind);
  for (MotionPlace& p : motion_places(d)) {
    const json* o = object_at(base_of(d, p), p.pointer);
    if (o != nullptr && o->contains(key) && (*o)[key].is_string() && (*o)[key].get<std::string>() == name) {
      out.push_back(std::move(p));
    }
  }
  return out;
}

MotionPlace place_of(const Document& d, const Slot& slot) {
  if (slot.node == kGraph) return {"root", Change::kWhole, slot.pointer == "/root" ? std::string() : slot.pointer};
  return {graph::node_kind_items_key(d.kind(slot.node)), d.index(slot.node), slot.pointer};
}

json& base_of(Edit& e, const MotionPlace& p) { return p.index == Change::kWhole ? e.top(p.key) : e.entry(p.key, p.index); }

const json& base_of(const Document& d, const MotionPlace& p) {
  return p.index == Change::kWhole ? d.data()[p.key] : d.data()[p.key][p.index];
}

void write_motion(json& object, const Motion* m) {
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) object.erase(graph::node_kind_key(static_cast<NodeKind>(k)));
  if (m == nullptr || m->kind != NodeKind::kClip) {
    for (const char* key : kPlaybackKeys) object.erase(key);
  }
  if (m != nullptr) object[graph::node_kind_key(m->kind)] = m->name;
}

std::string describe(NodeKind kind, const std::string& name) {
  return std::string(graph::node_kind_label(kind)) + " '" + name + "'";
}

std::string free_name(const Document& d, NodeKind kind, const std::string& base) {
  if (d.find(kind, base) == kGraph) return base;
  for (int n = 2;; ++n) {
    std::string name = base + "_" + std::to_string(n);
    if (d.find(kind, name) == kGraph) return name;
  }
}

void need_version(Edit& e, int version) {
  const json& v = e.doc().contains("version") ? e.doc()["version"] : json();
  if (!v.is_number() || v.get<double>() < version) e.top("version") = version;
}

}  // namespace sinew::editor
