// Each kind's slots and new entry (docs/graph-format.md gives the keys; docs/editor.md the
// templates).
#include "sinew/editor/kind_schema.hpp"

#include <string>

namespace sinew::editor {

using graph::NodeKind;
using nlohmann::json;

const KindSchema& kind_schema(NodeKind kind) {
  static const KindSchema kClip{NodeKind::kClip, {}, "", "", {}, false};
  static const KindSchema kMachine{NodeKind::kMachine, {}, "states", "", {}, false};
  static const KindSchema kBlend{NodeKind::kBlend, {"/from", "/to"}, "", "", {}, false};
  static const KindSchema kBlendSpace{NodeKind::kBlendSpace, {}, "samples", "", {}, true};
  static const KindSchema kLayer{NodeKind::kLayer, {"/base"}, "layers", "/motion", {}, false};
  static const KindSchema kAdditive{NodeKind::kAdditive, {"/base", ""}, "", "", {""}, false};
  static const KindSchema kInput{NodeKind::kTwoBoneIk, {"/input"}, "", "", {}, false};
  static const KindSchema kMotionMatchers{NodeKind::kMotionMatchers, {}, "", "", {}, false};  // a leaf
  switch (kind) {
    case NodeKind::kClip: return kClip;
    case NodeKind::kMachine: return kMachine;
    case NodeKind::kBlend: return kBlend;
    case NodeKind::kBlendSpace: return kBlendSpace;
    case NodeKind::kLayer: return kLayer;
    case NodeKind::kAdditive: return kAdditive;
    case NodeKind::kMotionMatchers: return kMotionMatchers;
    default: return kInput;  // the IK kinds, the mirror and the foot locks: one "input"
  }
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
  json e = {{"name", name}};
  switch (kind) {
    case NodeKind::kClip: return json();
    case NodeKind::kMachine: e["states"] = json::array(); break;
    case NodeKind::kBlend:
      e["parameter"] = "";
      e["range"] = {0.0, 1.0};
      break;
    case NodeKind::kBlendSpace:
      e["parameters"] = json::array();
      e["samples"] = json::array();
      break;
    case NodeKind::kLayer: e["layers"] = json::array(); break;
    case NodeKind::kAdditive: e["reference"] = "first_frame"; break;
    case NodeKind::kTwoBoneIk:
      e["root"] = "";
      e["mid"] = "";
      e["end"] = "";
      e["target"] = {0.0, 0.0, 0.0};
      e["pole"] = {0.0, 0.0, 1.0};
      break;
    case NodeKind::kAim:
      e["chain"] = json::array();
      e["target"] = {0.0, 0.0, 1.0};
      break;
    case NodeKind::kFootPlacement:
      e["pelvis"] = "";
      e["legs"] = json::array();
      break;
    case NodeKind::kMirror: e["axis"] = "x"; break;
    case NodeKind::kFootLocks:
      e["pelvis"] = "";
      e["legs"] = json::array();
      break;
    case NodeKind::kMotionMatchers:
      e["schema"] = "";
      e["velocity"] = {0.0, 0.0, 0.0};
      break;
    default: break;
  }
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
