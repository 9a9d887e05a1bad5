// Operations on nodes: create, delete, duplicate, copy and paste, connect, rename, properties.
#include <algorithm>
#include <set>
#include <string>

#include "edit.hpp"
#include "positions.hpp"
#include "references.hpp"
#include "sinew/editor/document.hpp"
#include "sinew/editor/kind_schema.hpp"

namespace sinew::editor {

using graph::NodeKind;

namespace {

Status check_name(const Document& d, NodeKind kind, const std::string& name, NodeId self) {
  if (name.empty()) return Error{"a " + std::string(graph::node_kind_label(kind)) + " needs a name"};
  const NodeId other = d.find(kind, name);
  if (other != kGraph && other != self) return Error{"there is already a " + describe(kind, name)};
  return std::nullopt;
}

json& entry_ref(Edit& e, const Document& d, NodeId id) {
  return e.entry(graph::node_kind_items_key(d.kind(id)), d.index(id));
}

bool is_items_key(const std::string& key) {
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    const char* items = graph::node_kind_items_key(static_cast<NodeKind>(k));
    if (items != nullptr && key == items) return true;
  }
  return false;
}

void erase_at(json& base, const json::json_pointer& jp) {
  json& parent = base.at(jp.parent_pointer());
  if (parent.is_object()) {
    parent.erase(jp.back());
  } else if (parent.is_array()) {
    parent.erase(static_cast<std::size_t>(std::stoull(jp.back())));
  }
}

std::string first_token(const std::string& pointer) {
  const std::size_t end = pointer.find('/', 1);
  return pointer.substr(1, end == std::string::npos ? std::string::npos : end - 1);
}

}  // namespace

Result<NodeId> Document::create_node(NodeKind kind, const std::string& name) {
  const char* key = graph::node_kind_items_key(kind);
  if (key == nullptr) return Error{"a clip is not a node of its own: connect a slot to it"};
  if (auto bad = check_name(*this, kind, name, kGraph)) return *bad;
  Edit e(*this, "create " + describe(kind, name));
  json* items = e.array(key);
  if (items == nullptr) return Error{"'" + std::string(key) + "' is not an array"};
  need_version(e, graph::node_kind_version(kind));
  items->push_back(new_entry(kind, name));
  const NodeId id = e.new_id();
  auto& ids = e.ids(key);
  ids.resize(items->size() - 1, 0);  // a file whose array was not one: no ids yet
  ids.push_back(id);
  e.commit();
  return id;
}

Status Document::delete_nodes(const std::vector<NodeId>& ids) {
  std::vector<NodeId> gone;
  for (NodeId id : ids) {
    if (!exists(id)) return Error{"no node " + std::to_string(id)};
    if (std::find(gone.begin(), gone.end(), id) == gone.end()) gone.push_back(id);
  }
  if (gone.empty()) return std::nullopt;
  Edit e(*this, gone.size() == 1 ? "delete " + describe(kind(gone[0]), name(gone[0])) : "delete " + std::to_string(gone.size()) + " nodes");
  for (NodeId id : gone) {
    const NodeKind k = kind(id);
    const std::string n = name(id);
    // Disconnect its users first (their places shift once the entry goes).
    for (const MotionPlace& p : references(*this, k, n)) {
      json* o = object_at(base_of(e, p), p.pointer);
      if (o != nullptr) write_motion(*o, nullptr);
    }
    drop_position(e, position_key(k, n));
    const std::string key = graph::node_kind_items_key(k);
    const std::size_t i = index(id);
    json& items = e.top(key);
    items.erase(i);
    auto& list = e.ids(key);
    list.erase(list.begin() + static_cast<std::ptrdiff_t>(i));
  }
  // A root left without a motion goes with it.
  if (doc_.contains("root") && doc_["root"].is_object() && doc_["root"].empty()) e.erase("root");
  e.commit();
  return std::nullopt;
}

Result<NodeId> Document::duplicate_node(NodeId id) {
  if (!exists(id)) return Error{"no node " + std::to_string(id)};
  Clipboard c = copy({id});
  auto pasted = paste(c);
  if (!pasted) return pasted.error();
  log_.back().label = "duplicate " + describe(kind(id), name(id));
  return pasted->front();
}

Clipboard Document::copy(const std::vector<NodeId>& ids) const {
  Clipboard c;
  for (NodeId id : ids) {
    if (!exists(id)) continue;
    c.nodes.push_back({{"kind", graph::node_kind_key(kind(id))}, {"entry", entry(id)}});
  }
  return c;
}

Result<std::vector<NodeId>> Document::paste(const Clipboard& clipboard) {
  if (!clipboard.nodes.is_array() || clipboard.nodes.empty()) return Error{"nothing to paste"};
  struct Item {
    NodeKind kind;
    std::string old_name, new_name;
    json entry;
  };
  std::vector<Item> items;
  for (const json& n : clipboard.nodes) {
    NodeKind k{};
    if (!n.is_object() || !n.contains("kind") || !n["kind"].is_string() || !kind_from_key(n["kind"].get<std::string>(), k) ||
        graph::node_kind_items_key(k) == nullptr || !n.contains("entry") || !n["entry"].is_object()) {
      return Error{"the clipboard holds no graph nodes"};
    }
    const json& entry = n["entry"];
    const std::string old = entry.contains("name") && entry["name"].is_string() ? entry["name"].get<std::string>() : "node";
    items.push_back({k, old, "", entry});
  }
  // Names: free in the document and among the pasted nodes.
  std::set<std::pair<NodeKind, std::string>> taken;
  for (Item& it : items) {
    std::string n = free_name(*this, it.kind, it.old_name.empty() ? "node" : it.old_name);
    for (int s = 2; taken.count({it.kind, n}) != 0; ++s) n = free_name(*this, it.kind, it.old_name + "_" + std::to_string(s));
    taken.insert({it.kind, n});
    it.new_name = n;
    it.entry["name"] = n;
  }
  Edit e(*this, items.size() == 1 ? "paste " + describe(items[0].kind, items[0].new_name) : "paste " + std::to_string(items.size()) + " nodes");
  std::vector<NodeId> out;
  for (Item& it : items) {
    // References between pasted nodes follow the new names.
    const std::vector<std::string> pointers = slot_pointers(it.kind, it.entry);
    for (const std::string& p : pointers) {
      json* o = object_at(it.entry, p);
      if (o == nullptr) continue;
      for (const Item& other : items) {
        const char* key = graph::node_kind_key(other.kind);
        if (o->contains(key) && (*o)[key] == other.old_name) (*o)[key] = other.new_name;
      }
    }
    const char* key = graph::node_kind_items_key(it.kind);
    json* list = e.array(key);
    if (list == nullptr) return Error{"'" + std::string(key) + "' is not an array"};
    need_version(e, graph::node_kind_version(it.kind));
    list->push_back(it.entry);
    auto& ids = e.ids(key);
    ids.resize(list->size() - 1, 0);
    ids.push_back(e.new_id());
    out.push_back(ids.back());
  }
  e.commit();
  return out;
}

Status Document::connect(const Slot& slot, const Motion& m) {
  if (slot.node != kGraph && !exists(slot.node)) return Error{"no node " + std::to_string(slot.node)};
  if (slot.node == kGraph && slot.pointer != "/root") return Error{"the graph's one slot is /root"};
  if (m.name.empty()) return Error{"connect: empty name"};
  const auto own = slots(slot.node);
  if (std::none_of(own.begin(), own.end(), [&](const Slot& s) { return s.pointer == slot.pointer; })) {
    return Error{"'" + slot.pointer + "' is no slot of " + describe(kind(slot.node), name(slot.node))};
  }
  if (slot.node != kGraph) {
    const KindSchema& schema = kind_schema(kind(slot.node));
    const bool list_slot = !schema.list_key.empty() && slot.pointer.rfind("/" + schema.list_key + "/", 0) == 0;
    const bool clip_only = list_slot ? schema.list_clip_only
                                     : std::find(schema.clip_only_slots.begin(), schema.clip_only_slots.end(), slot.pointer) !=
                                           schema.clip_only_slots.end();
    if (clip_only && m.kind != NodeKind::kClip) return Error{"'" + slot.pointer + "' plays a clip only"};
  }
  if (m.kind != NodeKind::kClip) {
    const NodeId t = find(m.kind, m.name);
    if (t == kGraph) return Error{"no " + describe(m.kind, m.name)};
    if (t == slot.node) return Error{"a node cannot play itself"};
  }
  Edit e(*this, "connect " + (slot.node == kGraph ? std::string("root") : name(slot.node) + slot.pointer) + " to " + describe(m.kind, m.name));
  const MotionPlace p = place_of(*this, slot);
  json& top = base_of(e, p);
  if (slot.node == kGraph && !top.is_object()) top = json::object();
  const std::string& pointer = p.pointer;
  if (object_at(top, pointer) == nullptr) {
    // A fixed slot not yet written: "/from" of a new blend.
    json::json_pointer jp(pointer);
    json* owner = object_at(top, jp.parent_pointer().to_string());
    if (owner == nullptr) return Error{"'" + slot.pointer + "' cannot hold a motion"};
    (*owner)[jp.back()] = json::object();
  }
  write_motion(*object_at(top, pointer), &m);
  need_version(e, graph::node_kind_version(m.kind));
  e.commit();
  return std::nullopt;
}

Status Document::disconnect(const Slot& slot) {
  const MotionPlace p = place_of(*this, slot);
  if (slot.node != kGraph && !exists(slot.node)) return Error{"no node " + std::to_string(slot.node)};
  if (!doc_.contains(p.key) || object_at(base_of(*this, p), p.pointer) == nullptr) return std::nullopt;
  Edit e(*this, "disconnect " + (slot.node == kGraph ? std::string("root") : name(slot.node) + slot.pointer));
  if (slot.node == kGraph) {
    e.erase("root");
  } else {
    const KindSchema& schema = kind_schema(kind(slot.node));
    const bool fixed = std::find(schema.fixed_slots.begin(), schema.fixed_slots.end(), slot.pointer) != schema.fixed_slots.end();
    json& top = base_of(e, p);
    if (fixed && !slot.pointer.empty()) {
      json::json_pointer jp(p.pointer);
      object_at(top, jp.parent_pointer().to_string())->erase(jp.back());
    } else {
      write_motion(*object_at(top, p.pointer), nullptr);
    }
  }
  e.commit();
  return std::nullopt;
}

Status Document::rename_node(NodeId id, const std::string& new_name) {
  if (!exists(id)) return Error{"no node " + std::to_string(id)};
  const NodeKind k = kind(id);
  const std::string old = name(id);
  if (old == new_name) return std::nullopt;
  if (auto bad = check_name(*this, k, new_name, id)) return bad;
  const auto refs = references(*this, k, old);
  Edit e(*this, "rename " + describe(k, old) + " to '" + new_name + "'");
  entry_ref(e, *this, id)["name"] = new_name;
  rename_position(e, position_key(k, old), position_key(k, new_name));
  for (const MotionPlace& p : refs) (*object_at(base_of(e, p), p.pointer))[graph::node_kind_key(k)] = new_name;
  e.commit();
  return std::nullopt;
}

Status Document::set_property(NodeId id, const std::string& pointer, const json& value) {
  if (pointer.empty() || pointer[0] != '/') return Error{"'" + pointer + "' is not a JSON pointer inside the entry"};
  if (id != kGraph && !exists(id)) return Error{"no node " + std::to_string(id)};
  if (id == kGraph && is_items_key(first_token(pointer))) return Error{"'" + pointer + "': edit nodes through their ids"};
  if (id != kGraph && pointer == "/name") {
    if (!value.is_string()) return Error{"a name is a string"};
    return rename_node(id, value.get<std::string>());
  }
  if (id != kGraph && kind(id) == NodeKind::kMachine && pointer.rfind("/states/", 0) == 0 &&
      pointer.size() > 13 && pointer.compare(pointer.size() - 5, 5, "/name") == 0) {
    const json* state = object_at(entry(id), pointer.substr(0, pointer.size() - 5));
    if (state != nullptr && state->contains("name") && (*state)["name"].is_string() && value.is_string()) {
      return rename_state(id, (*state)["name"].get<std::string>(), value.get<std::string>());
    }
  }
  json::json_pointer jp;
  try {
    jp = json::json_pointer(pointer);
  } catch (const json::exception&) {
    return Error{"'" + pointer + "' is not a JSON pointer"};
  }
  const json& base = entry(id);
  const json::json_pointer parent_pointer = jp.parent_pointer();
  if (!base.contains(parent_pointer)) return Error{"'" + parent_pointer.to_string() + "' does not exist"};
  const json& parent = base.at(parent_pointer);
  const std::string last = jp.back();
  if (parent.is_array()) {
    if (last != "-" && (last.empty() || last.find_first_not_of("0123456789") != std::string::npos || std::stoull(last) >= parent.size())) {
      return Error{"'" + pointer + "': no such element"};
    }
  } else if (!parent.is_object()) {
    return Error{"'" + parent_pointer.to_string() + "' holds no keys"};
  }
  if (base.contains(jp) && base.at(jp) == value) return std::nullopt;
  Edit e(*this, "set " + (id == kGraph ? std::string() : name(id)) + pointer);
  json& target = id == kGraph ? e.top(first_token(pointer)) : entry_ref(e, *this, id);
  if (id == kGraph) {
    const std::string rest = pointer.substr(1 + first_token(pointer).size());
    if (rest.empty()) {
      target = value;
    } else {
      target[json::json_pointer(rest)] = value;
    }
  } else {
    target[jp] = value;
  }
  e.commit();
  return std::nullopt;
}

Status Document::remove_property(NodeId id, const std::string& pointer) {
  if (pointer.empty() || pointer[0] != '/') return Error{"'" + pointer + "' is not a JSON pointer inside the entry"};
  if (id != kGraph && !exists(id)) return Error{"no node " + std::to_string(id)};
  if (id != kGraph && pointer == "/name") return Error{"a node keeps its name"};
  if (id == kGraph && is_items_key(first_token(pointer))) return Error{"'" + pointer + "': edit nodes through their ids"};
  json::json_pointer jp;
  try {
    jp = json::json_pointer(pointer);
  } catch (const json::exception&) {
    return Error{"'" + pointer + "' is not a JSON pointer"};
  }
  if (!entry(id).contains(jp)) return Error{"'" + pointer + "' does not exist"};
  Edit e(*this, "remove " + (id == kGraph ? std::string() : name(id)) + pointer);
  if (id == kGraph) {
    const std::string rest = pointer.substr(1 + first_token(pointer).size());
    if (rest.empty()) {
      e.erase(first_token(pointer));
    } else {
      erase_at(e.top(first_token(pointer)), json::json_pointer(rest));
    }
  } else {
    erase_at(entry_ref(e, *this, id), jp);
  }
  e.commit();
  return std::nullopt;
}

}  // namespace sinew::editor
