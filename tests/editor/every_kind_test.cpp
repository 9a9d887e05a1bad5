// Every node kind of the table created, wired and saved through the model alone, from an empty
// document; the saved text loads (parse and compile, as `sinew graph check` before binding).
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "sinew/editor/document.hpp"
#include "sinew/editor/kind_schema.hpp"
#include "sinew/editor/validation.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/node_editing.hpp"

namespace sinew::editor {
namespace {

using graph::NodeKind;

NodeId make(Document& d, NodeKind kind, const std::string& name) {
  auto id = d.create_node(kind, name);
  EXPECT_TRUE(id.ok()) << (id.ok() ? "" : id.error().message);
  return id.ok() ? *id : kGraph;
}

void ok(const Status& s) { EXPECT_FALSE(s.has_value()) << s->message; }

TEST(EditorEveryKind, AGraphOfEveryKindBuiltFromEmptyLoads) {
  Document d = Document::empty("../assets/RobotExpressive/RobotExpressive.glb");
  ok(d.add_parameter("speed", "float", json(0.0)));
  ok(d.add_parameter("turn", "float", std::nullopt));
  ok(d.add_parameter("wave", "float", json(1.0)));
  ok(d.add_parameter("look_target", "vec3", json::array({0, 3, 4})));
  ok(d.add_parameter("ground", "vec3", std::nullopt));
  ok(d.add_mask({{"name", "upper"}, {"branch", "Abdomen"}}));

  const NodeId machine = make(d, NodeKind::kMachine, "loco");
  const NodeId blend = make(d, NodeKind::kBlend, "walk_run");
  const NodeId space = make(d, NodeKind::kBlendSpace, "move");
  const NodeId layer = make(d, NodeKind::kLayer, "waving");
  const NodeId additive = make(d, NodeKind::kAdditive, "nod");
  const NodeId ik = make(d, NodeKind::kTwoBoneIk, "reach");
  const NodeId aim = make(d, NodeKind::kAim, "look");
  const NodeId feet = make(d, NodeKind::kFootPlacement, "feet");
  const NodeId mirror = make(d, NodeKind::kMirror, "mirrored");
  const NodeId locks = make(d, NodeKind::kFootLocks, "planted");
  const NodeId stride = make(d, NodeKind::kStrideWarps, "strides");
  const NodeId turn = make(d, NodeKind::kOrientationWarps, "strafe");
  const NodeId face = make(d, NodeKind::kModifyCurves, "face");
  const NodeId matcher = make(d, NodeKind::kMotionMatchers, "matched");

  // Before wiring the graph does not load, and validation says where.
  auto issue = validate(d);
  ASSERT_TRUE(issue.has_value());

  // blend: parameter, range, two clips
  ok(d.set_property(blend, "/parameter", "speed"));
  ok(d.set_property(blend, "/range", json::array({1.0, 3.0})));
  ok(d.connect({blend, "/from"}, {NodeKind::kClip, "Walking"}));
  ok(d.connect({blend, "/to"}, {NodeKind::kClip, "Running"}));
  // blend space: 2D, three samples
  ok(d.set_property(space, "/parameters", json::array({"speed", "turn"})));
  ok(d.add_sample(space, "Walking", json::array({1.0, 0.0})));
  ok(d.add_sample(space, "Running", json::array({3.0, 0.0})));
  ok(d.add_sample(space, "Idle", json::array({0.0, 1.0})));
  ok(d.set_property(space, "/sync", false));
  // machine: three states (a clip, the blend, the space), transitions
  ok(d.add_state(machine, "idle", Motion{NodeKind::kClip, "Idle"}));
  ok(d.add_state(machine, "walk", Motion{NodeKind::kBlend, "walk_run"}));
  ok(d.add_state(machine, "strafe", std::nullopt));
  ok(d.add_state(machine, "matched", Motion{NodeKind::kMotionMatchers, "matched"}));
  ok(d.set_property(matcher, "/schema", "motion-matching-schema.json"));
  ok(d.set_property(matcher, "/velocity", "look_target"));
  ok(d.connect({machine, "/states/2"}, {NodeKind::kBlendSpace, "move"}));
  ok(d.add_transition(machine, {{"from", "idle"}, {"to", "walk"}, {"when", "speed > 0.1"}, {"duration", 0.2}}));
  ok(d.add_transition(machine, {{"from", "walk"}, {"to", "strafe"}, {"when", "turn > 0.5"}}));
  ok(d.add_transition(machine, {{"from", "walk"}, {"to", "matched"}, {"when", "speed > 5"}}));
  ok(d.add_transition(machine, {{"from", "*"}, {"to", "idle"}, {"when", "speed <= 0.1"}, {"priority", -1}}));
  // layer over the machine, with a masked wave
  ok(d.connect({layer, "/base"}, {NodeKind::kMachine, "loco"}));
  ok(d.add_layer(layer, {NodeKind::kClip, "Wave"}, {{"weight", "wave"}, {"mask", "upper"}}));
  // additive over the layer
  ok(d.connect({additive, "/base"}, {NodeKind::kLayer, "waving"}));
  ok(d.connect({additive, ""}, {NodeKind::kClip, "Yes"}));
  // aim, two-bone IK, foot placement, mirror in a chain
  ok(d.connect({aim, "/input"}, {NodeKind::kAdditive, "nod"}));
  ok(d.set_property(aim, "/chain", json::array({"Neck", "Head"})));
  ok(d.set_property(aim, "/target", "look_target"));
  ok(d.connect({ik, "/input"}, {NodeKind::kAim, "look"}));
  ok(d.set_property(ik, "/root", "UpperArmR"));
  ok(d.set_property(ik, "/mid", "LowerArmR"));
  ok(d.set_property(ik, "/end", "Palm2R"));
  ok(d.connect({feet, "/input"}, {NodeKind::kTwoBoneIk, "reach"}));
  ok(d.set_property(feet, "/pelvis", "Hips"));
  ok(d.set_property(feet, "/legs/-", {{"hip", "UpperLegL"}, {"knee", "LowerLegL"}, {"ankle", "FootL"},
                                      {"ground_point", "ground"}}));
  ok(d.connect({mirror, "/input"}, {NodeKind::kFootPlacement, "feet"}));
  ok(d.set_property(mirror, "/pairs", json::array({json::array({"HandL", "HandR"})})));
  // foot locks after the mirror, on the graph's contacts (a top-level property)
  ok(d.set_property(kGraph, "/contacts", {{"feet", json::array({{{"name", "left"}, {"joint", "ToesL"}}})}}));
  ok(d.connect({locks, "/input"}, {NodeKind::kMirror, "mirrored"}));
  ok(d.set_property(locks, "/pelvis", "Hips"));
  ok(d.set_property(locks, "/legs/-", {{"contact", "left"}, {"hip", "UpperLegL"}, {"knee", "LowerLegL"}, {"ankle", "FootL"}}));
  // stride warp after the foot locks, orientation warp after it, at the root
  ok(d.connect({stride, "/input"}, {NodeKind::kFootLocks, "planted"}));
  ok(d.set_property(stride, "/speed", "speed"));
  ok(d.set_property(stride, "/pelvis", "Hips"));
  ok(d.set_property(stride, "/legs/-", {{"hip", "UpperLegL"}, {"knee", "LowerLegL"}, {"ankle", "FootL"}}));
  ok(d.connect({turn, "/input"}, {NodeKind::kStrideWarps, "strides"}));
  ok(d.set_property(turn, "/angle", "turn"));
  ok(d.set_property(turn, "/pelvis", "Hips"));
  ok(d.set_property(turn, "/spine/-", "Abdomen"));
  // modify_curves last: a curve set from a parameter
  ok(d.connect({face, "/input"}, {NodeKind::kOrientationWarps, "strafe"}));
  ok(d.set_property(face, "/curves/-", {{"curve", "smile"}, {"op", "set"}, {"value", "wave"}}));
  ok(d.connect(Slot{}, {NodeKind::kModifyCurves, "face"}));

  issue = validate(d);
  EXPECT_FALSE(issue.has_value()) << issue->pointer << ": " << issue->message;
  const std::string text = d.text();
  auto loaded = graph::load_definition_from_string(text, "every-kind.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message << "\n" << text;

  // Every kind of the table is in the saved file (a kind added to the table must be added here).
  std::set<NodeKind> kinds{NodeKind::kClip};
  for (NodeId id : d.nodes()) kinds.insert(d.kind(id));
  EXPECT_EQ(kinds.size(), graph::kNodeKindCount);
  EXPECT_EQ(d.data()["version"], 2);

  // Loading the saved text again gives the same document, and the same text.
  auto again = Document::from_text(text, "every-kind.json");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->text(), text);
  EXPECT_EQ(again->nodes().size(), 14u);
}

TEST(EditorEveryKind, EachKindHasSlotsAndANewEntryNamedAsAsked) {
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    const auto kind = static_cast<NodeKind>(k);
    const json e = new_entry(kind, "n");
    if (kind == NodeKind::kClip) {
      EXPECT_TRUE(e.is_null());
      continue;
    }
    EXPECT_EQ(e["name"], "n") << graph::node_kind_key(kind);
    const KindSchema& s = kind_schema(kind);
    if (kind == NodeKind::kMotionMatchers) {  // a leaf: it plays a database, no input motion
      EXPECT_TRUE(s.fixed_slots.empty() && s.list_key.empty());
      continue;
    }
    EXPECT_TRUE(!s.fixed_slots.empty() || !s.list_key.empty()) << graph::node_kind_key(kind);
  }
}

// The editor reads each kind's description from the kind (src/graph/nodes/<kind>/editing.cpp):
// its new-entry text is a JSON object without the name or a slot, its slots are JSON pointers,
// and a kind with entries has a way to be played into (a fixed slot or a list).
TEST(EditorEveryKind, EachKindsEditingDescriptionIsWellFormed) {
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    const auto kind = static_cast<NodeKind>(k);
    const graph::NodeEditing& e = graph::node_editing(kind);
    const std::string key = graph::node_kind_key(kind);
    EXPECT_EQ(e.new_entry_keys == nullptr, graph::node_kind_items_key(kind) == nullptr) << key;
    if (e.new_entry_keys == nullptr) continue;
    const json keys = json::parse(e.new_entry_keys, nullptr, false);
    ASSERT_TRUE(keys.is_object()) << key << ": " << e.new_entry_keys;
    EXPECT_FALSE(keys.contains("name")) << key;
    for (const char* slot : e.fixed_slots) {
      const std::string p = slot;
      EXPECT_TRUE(p.empty() || (p[0] == '/' && p.find('/', 1) == std::string::npos)) << key << ": " << p;
      if (!p.empty()) {
        EXPECT_FALSE(keys.contains(p.substr(1))) << key << ": a new entry leaves its slot " << p << " empty";
      }
    }
    const std::string list = e.list_key;
    if (!list.empty()) {
      EXPECT_TRUE(keys.contains(list) && keys[list].is_array()) << key << ": starts with an empty " << list;
    }
    // Every kind with entries plays motions through slots, but a leaf: the motion matcher plays its
    // database's clips.
    if (kind != NodeKind::kMotionMatchers) {
      EXPECT_TRUE(!e.fixed_slots.empty() || !list.empty()) << key;
    } else {
      EXPECT_TRUE(e.fixed_slots.empty() && list.empty()) << key;
    }
    EXPECT_EQ(new_entry(kind, "n").size(), keys.size() + 1) << key;
  }
}

}  // namespace
}  // namespace sinew::editor
