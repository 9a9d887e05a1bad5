// Operations on the lists inside nodes and at the top: states and transitions of a machine,
// parameters, masks, blend-space samples, layers.
#include <string>

#include "edit.hpp"
#include "references.hpp"
#include "sinew/editor/document.hpp"

namespace sinew::editor {

using graph::NodeKind;

namespace {

Status need_kind(const Document& d, NodeId id, NodeKind kind) {
  if (!d.exists(id)) return Error{"no node " + std::to_string(id)};
  if (d.kind(id) != kind) return Error{describe(d.kind(id), d.name(id)) + " is not a " + graph::node_kind_label(kind)};
  return std::nullopt;
}

json& entry_of(Edit& e, Document& d, NodeId id) { return e.entry(graph::node_kind_items_key(d.kind(id)), d.index(id)); }

// The array `key` of an entry (made when absent), or nullptr when the key holds something else.
json* list_in(json& entry, const char* key) {
  if (!entry.contains(key)) entry[key] = json::array();
  return entry[key].is_array() ? &entry[key] : nullptr;
}

bool named(const json& item, const std::string& name) {
  return item.is_object() && item.contains("name") && item["name"] == name;
}

std::ptrdiff_t find_named(const json& list, const std::string& name) {
  for (std::size_t i = 0; list.is_array() && i < list.size(); ++i) {
    if (named(list[i], name)) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

}  // namespace

Status Document::add_state(NodeId machine, const std::string& name, const std::optional<Motion>& motion) {
  if (auto bad = need_kind(*this, machine, NodeKind::kMachine)) return bad;
  if (name.empty() || name == "*") return Error{"a state needs a name (not '*')"};
  const json& e0 = entry(machine);
  if (e0.contains("states") && find_named(e0["states"], name) >= 0) return Error{"the machine already has a state '" + name + "'"};
  if (motion && motion->kind != NodeKind::kClip && find(motion->kind, motion->name) == kGraph) {
    return Error{"no " + describe(motion->kind, motion->name)};
  }
  Edit e(*this, "add state '" + name + "' to " + this->name(machine));
  json* states = list_in(entry_of(e, *this, machine), "states");
  if (states == nullptr) return Error{"'states' is not an array"};
  json state = {{"name", name}};
  if (motion) write_motion(state, &*motion);
  states->push_back(state);
  e.commit();
  return std::nullopt;
}

Status Document::remove_state(NodeId machine, const std::string& name) {
  if (auto bad = need_kind(*this, machine, NodeKind::kMachine)) return bad;
  const json& e0 = entry(machine);
  const std::ptrdiff_t at = e0.contains("states") ? find_named(e0["states"], name) : -1;
  if (at < 0) return Error{"the machine has no state '" + name + "'"};
  Edit e(*this, "remove state '" + name + "' from " + this->name(machine));
  json& m = entry_of(e, *this, machine);
  m["states"].erase(static_cast<std::size_t>(at));
  if (m.contains("initial") && m["initial"] == name) m.erase("initial");
  if (m.contains("transitions") && m["transitions"].is_array()) {
    json kept = json::array();
    for (json t : m["transitions"]) {
      if (t.is_object() && t.contains("to") && t["to"] == name) continue;
      if (t.is_object() && t.contains("from")) {
        json& from = t["from"];
        if (from == name) continue;
        if (from.is_array()) {
          json rest = json::array();
          for (const json& f : from) {
            if (f != name) rest.push_back(f);
          }
          if (rest.empty()) continue;
          from = rest;
        }
      }
      kept.push_back(t);
    }
    m["transitions"] = kept;
  }
  e.commit();
  return std::nullopt;
}

Status Document::rename_state(NodeId machine, const std::string& from, const std::string& to) {
  if (auto bad = need_kind(*this, machine, NodeKind::kMachine)) return bad;
  const json& e0 = entry(machine);
  const std::ptrdiff_t at = e0.contains("states") ? find_named(e0["states"], from) : -1;
  if (at < 0) return Error{"the machine has no state '" + from + "'"};
  if (from == to) return std::nullopt;
  if (to.empty() || to == "*") return Error{"a state needs a name (not '*')"};
  if (find_named(e0["states"], to) >= 0) return Error{"the machine already has a state '" + to + "'"};
  Edit e(*this, "rename state '" + from + "' to '" + to + "'");
  json& m = entry_of(e, *this, machine);
  m["states"][static_cast<std::size_t>(at)]["name"] = to;
  if (m.contains("initial") && m["initial"] == from) m["initial"] = to;
  if (m.contains("transitions") && m["transitions"].is_array()) {
    for (json& t : m["transitions"]) {
      if (!t.is_object()) continue;
      if (t.contains("to") && t["to"] == from) t["to"] = to;
      if (t.contains("from") && t["from"] == from) t["from"] = to;
      if (t.contains("from") && t["from"].is_array()) {
        for (json& f : t["from"]) {
          if (f == from) f = to;
        }
      }
    }
  }
  e.commit();
  return std::nullopt;
}

Status Document::add_transition(NodeId machine, const json& transition) {
  if (auto bad = need_kind(*this, machine, NodeKind::kMachine)) return bad;
  if (!transition.is_object() || !transition.contains("from") || !transition.contains("to")) {
    return Error{"a transition is an object with 'from' and 'to'"};
  }
  Edit e(*this, "add transition to " + name(machine));
  json* list = list_in(entry_of(e, *this, machine), "transitions");
  if (list == nullptr) return Error{"'transitions' is not an array"};
  list->push_back(transition);
  if (transition.contains("sync") || transition.contains("blend")) need_version(e, 2);
  e.commit();
  return std::nullopt;
}

Status Document::remove_transition(NodeId machine, std::size_t index) {
  if (auto bad = need_kind(*this, machine, NodeKind::kMachine)) return bad;
  const json& e0 = entry(machine);
  if (!e0.contains("transitions") || !e0["transitions"].is_array() || index >= e0["transitions"].size()) {
    return Error{"the machine has no transition " + std::to_string(index)};
  }
  Edit e(*this, "remove transition " + std::to_string(index) + " of " + name(machine));
  entry_of(e, *this, machine)["transitions"].erase(index);
  e.commit();
  return std::nullopt;
}

Status Document::add_parameter(const std::string& name, const std::string& type, const std::optional<json>& value) {
  if (name.empty()) return Error{"a parameter needs a name"};
  if (type != "float" && type != "int" && type != "bool" && type != "trigger" && type != "vec3") {
    return Error{"unknown parameter type '" + type + "' (expected float, int, bool, trigger or vec3)"};
  }
  if (doc_.contains("parameters") && find_named(doc_["parameters"], name) >= 0) return Error{"there is already a parameter '" + name + "'"};
  Edit e(*this, "add parameter '" + name + "'");
  json* list = e.array("parameters");
  if (list == nullptr) return Error{"'parameters' is not an array"};
  json p = {{"name", name}, {"type", type}};
  if (value) p["default"] = *value;
  list->push_back(p);
  if (type == "vec3") need_version(e, 2);
  e.commit();
  return std::nullopt;
}

Status Document::remove_parameter(const std::string& name) {
  const std::ptrdiff_t at = doc_.contains("parameters") ? find_named(doc_["parameters"], name) : -1;
  if (at < 0) return Error{"no parameter '" + name + "'"};
  Edit e(*this, "remove parameter '" + name + "'");
  e.top("parameters").erase(static_cast<std::size_t>(at));
  e.commit();
  return std::nullopt;
}

Status Document::add_mask(const json& mask) {
  if (!mask.is_object() || !mask.contains("name") || !mask["name"].is_string() || mask["name"].get<std::string>().empty()) {
    return Error{"a mask is an object with a name"};
  }
  const std::string name = mask["name"].get<std::string>();
  if (doc_.contains("masks") && find_named(doc_["masks"], name) >= 0) return Error{"there is already a mask '" + name + "'"};
  Edit e(*this, "add mask '" + name + "'");
  json* list = e.array("masks");
  if (list == nullptr) return Error{"'masks' is not an array"};
  list->push_back(mask);
  need_version(e, 2);
  e.commit();
  return std::nullopt;
}

Status Document::remove_mask(const std::string& name) {
  const std::ptrdiff_t at = doc_.contains("masks") ? find_named(doc_["masks"], name) : -1;
  if (at < 0) return Error{"no mask '" + name + "'"};
  Edit e(*this, "remove mask '" + name + "'");
  e.top("masks").erase(static_cast<std::size_t>(at));
  e.commit();
  return std::nullopt;
}

Status Document::add_sample(NodeId space, const std::string& clip, const json& position) {
  if (auto bad = need_kind(*this, space, NodeKind::kBlendSpace)) return bad;
  if (clip.empty()) return Error{"a sample plays a clip (a name)"};
  Edit e(*this, "add sample '" + clip + "' to " + name(space));
  json* list = list_in(entry_of(e, *this, space), "samples");
  if (list == nullptr) return Error{"'samples' is not an array"};
  list->push_back({{"clip", clip}, {"position", position}});
  e.commit();
  return std::nullopt;
}

Status Document::remove_sample(NodeId space, std::size_t index) {
  if (auto bad = need_kind(*this, space, NodeKind::kBlendSpace)) return bad;
  const json& e0 = entry(space);
  if (!e0.contains("samples") || !e0["samples"].is_array() || index >= e0["samples"].size()) {
    return Error{"the blend space has no sample " + std::to_string(index)};
  }
  Edit e(*this, "remove sample " + std::to_string(index) + " of " + name(space));
  entry_of(e, *this, space)["samples"].erase(index);
  e.commit();
  return std::nullopt;
}

Status Document::add_layer(NodeId layer, const Motion& motion, const json& settings) {
  if (auto bad = need_kind(*this, layer, NodeKind::kLayer)) return bad;
  if (!settings.is_object() && !settings.is_null()) return Error{"a layer's settings are an object"};
  if (motion.kind != NodeKind::kClip && find(motion.kind, motion.name) == kGraph) return Error{"no " + describe(motion.kind, motion.name)};
  Edit e(*this, "add layer to " + name(layer));
  json* list = list_in(entry_of(e, *this, layer), "layers");
  if (list == nullptr) return Error{"'layers' is not an array"};
  json item = settings.is_object() ? settings : json::object();
  json m = json::object();
  write_motion(m, &motion);
  item["motion"] = m;
  list->push_back(item);
  e.commit();
  return std::nullopt;
}

Status Document::remove_layer(NodeId layer, std::size_t index) {
  if (auto bad = need_kind(*this, layer, NodeKind::kLayer)) return bad;
  const json& e0 = entry(layer);
  if (!e0.contains("layers") || !e0["layers"].is_array() || index >= e0["layers"].size()) {
    return Error{"the layer node has no layer " + std::to_string(index)};
  }
  Edit e(*this, "remove layer " + std::to_string(index) + " of " + name(layer));
  entry_of(e, *this, layer)["layers"].erase(index);
  e.commit();
  return std::nullopt;
}

}  // namespace sinew::editor
