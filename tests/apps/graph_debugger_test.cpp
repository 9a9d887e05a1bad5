// The graph debugger of `sinew view` without a window: the node diagram's layout (no overlapping
// boxes, every transition an arrow between its states' borders, BFS columns), the conditions as
// text, the event log ring and the rewind ring (frames read back equal the states recorded, the
// future discarded on resume), and the debugger's transition log.
#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "event_log.hpp"
#include "graph_debugger.hpp"
#include "graph_diagram_layout.hpp"
#include "rewind.hpp"
#include "sinew/graph/expression.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/scene/scene_component.hpp"

namespace sinew::test {
namespace {

using cli::ArrowShape;
using cli::DiagramBox;
using cli::DiagramPoint;

// Every kind the viewer knows, an any-state transition, a self-transition, opposite pairs.
constexpr const char* kRichGraph = R"({
  "format": "sinew-graph", "version": 2, "asset": "robot.glb",
  "parameters": [
    {"name": "speed", "type": "float"}, {"name": "cheer", "type": "float"},
    {"name": "jump", "type": "trigger"}, {"name": "flag", "type": "bool"}
  ],
  "blends": [{"name": "walk_run", "parameter": "speed", "range": [1.0, 3.0],
              "from": {"clip": "Walking"}, "to": {"clip": "Running"}}],
  "blend_spaces": [{"name": "mood", "parameters": ["speed", "cheer"], "sync": false,
    "samples": [{"clip": "Idle", "position": [0, 0]}, {"clip": "Walking", "position": [1.5, 0]},
                {"clip": "Dance", "position": [0, 1]}, {"clip": "WalkJump", "position": [1.5, 1]}]}],
  "machines": [
    {"name": "ground", "initial": "idle",
     "states": [{"name": "idle", "clip": "Idle"}, {"name": "move", "blend": "walk_run"},
                {"name": "happy", "blend_space": "mood"}],
     "transitions": [
       {"from": "idle", "to": "move", "when": "speed > 0.1", "duration": 0.25},
       {"from": "move", "to": "idle", "when": "speed <= 0.1", "duration": 0.25},
       {"from": "move", "to": "happy", "when": "cheer > 0.5 && !flag", "duration": 0.3},
       {"from": "happy", "to": "idle", "when": "cheer <= 0.5", "duration": 0.3}]},
    {"name": "character", "initial": "ground",
     "states": [{"name": "ground", "machine": "ground"}, {"name": "jump", "clip": "Jump", "mode": "once"},
                {"name": "wave", "clip": "Wave", "mode": "once"}],
     "transitions": [
       {"from": "*", "to": "jump", "when": "jump", "duration": 0.15},
       {"from": "jump", "to": "ground", "when": "finished", "duration": 0.2},
       {"from": "ground", "to": "wave", "when": "flag && speed < 0.1", "duration": 0.2},
       {"from": "wave", "to": "wave", "when": "flag && normalized_time > 0.9", "duration": 0.1},
       {"from": "wave", "to": "ground", "when": "finished", "duration": 0.2}]}
  ],
  "root": {"machine": "character"}
})";

graph::Definition rich_definition() {
  auto def = graph::load_definition_from_string(kRichGraph, "rich.json");
  EXPECT_TRUE(def.ok()) << def.error().message;
  return std::move(def).value();
}

graph::Definition robot_definition() {
  auto def = graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json");
  EXPECT_TRUE(def.ok()) << def.error().message;
  return std::move(def).value();
}

// Distance from p to the nearest point of the box's border.
float border_distance(const DiagramBox& box, DiagramPoint p) {
  const float dx = std::max({box.x - p.x, 0.0f, p.x - (box.x + box.width)});
  const float dy = std::max({box.y - p.y, 0.0f, p.y - (box.y + box.height)});
  if (dx > 0.0f || dy > 0.0f) return std::sqrt(dx * dx + dy * dy);
  return std::min({p.x - box.x, box.x + box.width - p.x, p.y - box.y, box.y + box.height - p.y});
}

std::vector<DiagramBox> all_boxes(const cli::MachineLayout& m) {
  std::vector<DiagramBox> boxes;
  for (const auto& s : m.states) boxes.push_back(s.box);
  for (const auto& c : m.children) boxes.push_back(c.box);
  if (m.has_any_state) boxes.push_back(m.any_state);
  return boxes;
}

void expect_sound_layout(const graph::Definition& def, const cli::DiagramLayout& layout) {
  ASSERT_EQ(layout.machines.size(), def.machines().size());
  for (std::size_t a = 0; a < layout.machines.size(); ++a) {
    const cli::MachineLayout& m = layout.machines[a];
    const auto boxes = all_boxes(m);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      EXPECT_GT(boxes[i].width, 0.0f);
      EXPECT_GT(boxes[i].height, 0.0f);
      // Inside the machine's section, below its title, and on the diagram.
      EXPECT_GE(boxes[i].y, m.bounds.y);
      EXPECT_LE(boxes[i].y + boxes[i].height, m.bounds.y + m.bounds.height);
      EXPECT_LE(boxes[i].x + boxes[i].width, layout.bounds.width);
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        EXPECT_FALSE(boxes[i].overlaps(boxes[j])) << "machine " << a << ": boxes " << i << " and " << j;
      }
    }
    for (std::size_t b = a + 1; b < layout.machines.size(); ++b) {
      EXPECT_FALSE(m.bounds.overlaps(layout.machines[b].bounds)) << a << " " << b;
    }
    // One arrow per transition of the machine, each from its source's border to its target's.
    std::set<std::uint32_t> transitions;
    const graph::MachineNode& machine = def.machines()[m.machine];
    for (std::uint32_t s = 0; s < machine.state_count; ++s) {
      const auto& state = def.state(machine, s);
      for (std::uint32_t c = 0; c < state.candidate_count; ++c) transitions.insert(def.candidates()[state.first_candidate + c]);
    }
    EXPECT_EQ(m.arrows.size(), transitions.size());
    for (const cli::TransitionArrow& arrow : m.arrows) {
      EXPECT_EQ(transitions.count(arrow.transition), 1u);
      const graph::TransitionNode& tr = def.transitions()[arrow.transition];
      EXPECT_EQ(arrow.from, tr.from);
      EXPECT_EQ(arrow.to, tr.to);
      ASSERT_LT(arrow.to, m.states.size());
      EXPECT_LT(border_distance(m.states[arrow.to].box, arrow.end), 0.01f) << arrow.tooltip;
      const DiagramBox& source = tr.from == graph::kAnyStateIndex ? m.any_state : m.states[tr.from].box;
      EXPECT_LT(border_distance(source, arrow.start), 0.01f) << arrow.tooltip;
      EXPECT_EQ(arrow.shape, tr.from == graph::kAnyStateIndex ? ArrowShape::kFromAnyState
                             : tr.from == tr.to             ? ArrowShape::kSelfLoop
                                                            : ArrowShape::kStraight);
      EXPECT_NE(arrow.tooltip.find("when "), std::string::npos);
    }
  }
}

TEST(GraphDiagramLayout, RobotLocomotionColumnsByBfsAndSoundBoxes) {
  const graph::Definition def = robot_definition();
  const cli::DiagramLayout layout = cli::layout_diagram(def);
  expect_sound_layout(def, layout);
  ASSERT_EQ(layout.machines.size(), 1u);
  const cli::MachineLayout& m = layout.machines[0];
  EXPECT_FALSE(m.has_any_state);
  EXPECT_TRUE(m.children.empty());  // all clip states
  // idle reaches every other state in one transition: idle in column 0, the five others in 1.
  ASSERT_EQ(m.states.size(), 6u);
  EXPECT_EQ(m.states[0].label, "idle");
  EXPECT_EQ(m.states[0].column, 0u);
  EXPECT_EQ(m.states[0].sublabel, "Idle");
  for (std::size_t s = 1; s < 6; ++s) EXPECT_EQ(m.states[s].column, 1u) << m.states[s].label;
  // 3 "from" names in the jump line + 4 idle + 2 walk + 2 run + 3 jump + 2 wave/punch.
  EXPECT_EQ(m.arrows.size(), 16u);
  // walk -> run and run -> walk: parallel, 2 * parallel_offset apart.
  const cli::TransitionArrow* walk_run = nullptr;
  const cli::TransitionArrow* run_walk = nullptr;
  for (const auto& a : m.arrows) {
    if (a.from == 1 && a.to == 2) walk_run = &a;
    if (a.from == 2 && a.to == 1) run_walk = &a;
  }
  ASSERT_TRUE(walk_run && run_walk);
  // walk and run are stacked in one column: vertical arrows, 10 px apart in x.
  EXPECT_NEAR(std::abs(walk_run->start.x - run_walk->end.x), 10.0f, 1e-3f);
  EXPECT_NEAR(walk_run->start.x, walk_run->end.x, 1e-3f);
  EXPECT_EQ(walk_run->tooltip, "walk -> run\nwhen speed > 2\n0.2 s linear, priority 0");
}

TEST(GraphDiagramLayout, AnyStateSelfLoopAndChildBoxes) {
  const graph::Definition def = rich_definition();
  const cli::DiagramLayout layout = cli::layout_diagram(def);
  expect_sound_layout(def, layout);
  ASSERT_EQ(layout.machines.size(), 2u);
  // Definition order is the expansion's (from the root), not the file's: find them by name.
  const bool ground_first = layout.machines[0].title == "machine 'ground'";
  const cli::MachineLayout& ground = layout.machines[ground_first ? 0 : 1];
  const cli::MachineLayout& character = layout.machines[ground_first ? 1 : 0];
  EXPECT_EQ(ground.title, "machine 'ground'");
  EXPECT_EQ(character.title, "machine 'character'");
  ASSERT_EQ(ground.children.size(), 2u);
  EXPECT_EQ(ground.children[0].shape, cli::ChildKind::kBlend);
  EXPECT_EQ(ground.children[0].label, "blend 'walk_run' (speed)");
  EXPECT_EQ(ground.children[1].shape, cli::ChildKind::kBlendSpace2D);
  EXPECT_EQ(ground.children[1].box.height, cli::DiagramStyle{}.plot_size);
  // idle (0) -> move (1) -> happy (2): three columns; children sit right under their state.
  EXPECT_EQ(ground.states[1].column, 1u);
  EXPECT_EQ(ground.states[2].column, 2u);
  EXPECT_NEAR(ground.children[0].box.y, ground.states[1].box.y + ground.states[1].box.height + 8.0f, 1e-4f);
  EXPECT_EQ(ground.children[0].box.x, ground.states[1].box.x);

  EXPECT_TRUE(character.has_any_state);
  EXPECT_LT(character.any_state.x + character.any_state.width, character.states[0].box.x);
  ASSERT_EQ(character.children.size(), 1u);
  EXPECT_EQ(character.children[0].shape, cli::ChildKind::kMachine);
  EXPECT_EQ(character.children[0].label, "machine 'ground'");
  int any = 0;
  int loops = 0;
  for (const auto& a : character.arrows) {
    if (a.shape == ArrowShape::kFromAnyState) ++any;
    if (a.shape == ArrowShape::kSelfLoop) {
      ++loops;
      const DiagramBox& box = character.states[a.to].box;
      EXPECT_EQ(a.start.y, box.y);
      EXPECT_EQ(a.end.y, box.y);
      EXPECT_LT(a.control.y, box.y - 10.0f);  // rises above the box
      EXPECT_EQ(a.tooltip, "wave -> wave\nwhen flag && normalized_time > 0.9\n0.1 s linear, priority 0");
    }
  }
  EXPECT_EQ(any, 1);
  EXPECT_EQ(loops, 1);
  // The sections stack in Definition order.
  EXPECT_GE(layout.machines[1].bounds.y, layout.machines[0].bounds.y + layout.machines[0].bounds.height);
}

TEST(GraphDiagramLayout, RootBlendSpaceGetsAPlot) {
  auto def = graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/robot-blendspace-2d.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  const cli::DiagramLayout layout = cli::layout_diagram(*def);
  EXPECT_TRUE(layout.machines.empty());
  ASSERT_TRUE(layout.root_space.present);
  EXPECT_EQ(layout.root_space.shape, cli::ChildKind::kBlendSpace2D);
  EXPECT_EQ(layout.root_space.label, "blend space 'mood'");
  EXPECT_GT(layout.root_space.box.width, 100.0f);
}

TEST(GraphDiagramLayout, EveryNodeKindHasAName) {
  EXPECT_STREQ(cli::node_kind_name(graph::NodeKind::kBlend), "blend");
  EXPECT_STREQ(cli::node_kind_name(graph::NodeKind::kBlendSpace), "blend space");
  EXPECT_STREQ(cli::node_kind_name(graph::NodeKind::kLayer), "layer");
  EXPECT_STREQ(cli::node_kind_name(graph::NodeKind::kFootPlacement), "foot placement");
  for (std::size_t k = 0; k < graph::kNodeKindCount; ++k) {
    EXPECT_STRNE(cli::node_kind_name(static_cast<graph::NodeKind>(k)), "kind ?") << k;
  }
  EXPECT_STREQ(cli::node_kind_name(static_cast<graph::NodeKind>(graph::kNodeKindCount)), "kind ?");
}

// The text reads back to the same code, with parentheses only where precedence needs them.
TEST(ConditionText, RoundTripsThroughTheParser) {
  const graph::Definition def = rich_definition();
  const struct {
    const char* in;
    const char* out;
  } cases[] = {
      {"speed > 0.1 && !flag", "speed > 0.1 && !flag"},
      {"(speed > 1 || cheer > 1) && flag", "(speed > 1 || cheer > 1) && flag"},
      {"speed > 1 || cheer > 1 && flag", "speed > 1 || cheer > 1 && flag"},
      {"((flag))", "flag"},
      {"!(speed < 2)", "!(speed < 2)"},
      {"-speed >= -1.25", "-speed >= -1.25"},
      {"flag == (speed > 1)", "flag == speed > 1"},  // relations bind tighter than ==
      {"(flag == flag) == flag", "flag == flag == flag"},
      {"flag == (flag == flag)", "flag == (flag == flag)"},
      {"finished && state_time > 0.5", "finished && state_time > 0.5"},
      {"jump", "jump"},
  };
  for (const auto& c : cases) {
    auto parsed = graph::parse_expression(c.in, def.parameters());
    ASSERT_TRUE(parsed.ok()) << c.in << ": " << parsed.error().message;
    const std::string text = cli::condition_text(*parsed, def);
    EXPECT_EQ(text, c.out) << c.in;
    auto again = graph::parse_expression(text, def.parameters());
    ASSERT_TRUE(again.ok()) << text;
    ASSERT_EQ(again->code.size(), parsed->code.size()) << text;
    for (std::size_t i = 0; i < parsed->code.size(); ++i) {
      EXPECT_EQ(again->code[i].op, parsed->code[i].op) << text;
      EXPECT_EQ(again->code[i].index, parsed->code[i].index) << text;
      EXPECT_EQ(again->code[i].number, parsed->code[i].number) << text;
    }
  }
  EXPECT_EQ(cli::condition_text(graph::Expression{}, def), "true");
}

TEST(EventLog, RingKeepsTheNewestAndTruncatesNames) {
  cli::EventLog log(3);
  for (int i = 0; i < 5; ++i) log.add(i * 0.5, "e" + std::to_string(i), 0.25f * static_cast<float>(i));
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log.dropped(), 2u);
  EXPECT_EQ(log.entry(0).text(), "e2");
  EXPECT_EQ(log.entry(2).text(), "e4");
  EXPECT_EQ(log.entry(2).t_s, 2.0);
  EXPECT_EQ(log.entry(1).weight, 0.75f);
  log.discard_after(1.2);  // drops e3 (1.5) and e4 (2.0)
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log.entry(0).text(), "e2");
  log.add(3.0, std::string(100, 'x'), 1.0f, cli::EventSource::kTransition);
  EXPECT_EQ(log.entry(1).text(), std::string(cli::EventLog::kMaxNameBytes, 'x'));
  EXPECT_EQ(log.entry(1).source, cli::EventSource::kTransition);
}

// The robot asset and its locomotion graph, bound (the asset outlives the binding).
struct Robot {
  Asset asset;
  std::shared_ptr<const graph::Binding> binding;
};

Robot load_robot(const char* graph_file = "/examples/robot-locomotion.json") {
  Robot robot;
  auto asset = import_asset(std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb");
  EXPECT_TRUE(asset.ok()) << asset.error().message;
  robot.asset = std::move(asset).value();
  auto def = graph::load_definition(std::string(SINEW_SOURCE_DIR) + graph_file);
  EXPECT_TRUE(def.ok()) << def.error().message;
  auto definition = std::make_shared<const graph::Definition>(std::move(def).value());
  auto binding = graph::Binding::bind(definition, robot.asset.skeleton, robot.asset.clips);
  EXPECT_TRUE(binding.ok()) << binding.error().message;
  robot.binding = std::make_shared<const graph::Binding>(std::move(binding).value());
  return robot;
}

float max_pose_difference(std::span<const Transform> a, std::span<const Transform> b) {
  float d = 0.0f;
  for (std::size_t j = 0; j < a.size(); ++j) {
    d = std::max(d, glm::length(a[j].translation - b[j].translation));
    d = std::max(d, std::abs(std::abs(glm::dot(a[j].rotation, b[j].rotation)) - 1.0f));
  }
  return d;
}

// speed 0 for 20 frames, 1.0 from then on: idle -> walk (speed > 0.1) on frame 20.
void drive(graph::Instance& instance, int frame) {
  const auto speed = *instance.definition().find_parameter("speed");
  instance.set_number(speed, frame >= 20 ? 1.0 : 0.0);
  instance.update(1.0 / 60.0);
}

TEST(RewindRing, FramesReadBackAsRecordedAndTheOldestGo) {
  Robot robot = load_robot();
  const std::size_t joints = robot.asset.skeleton.joint_count();
  cli::RewindRing ring(robot.binding, 16);
  EXPECT_EQ(ring.capacity(), 16u);
  graph::Instance live(robot.binding);
  std::vector<std::vector<Transform>> poses;  // the live pose after each frame
  std::vector<std::uint32_t> states;
  for (int f = 0; f < 40; ++f) {
    drive(live, f);
    Transform actor;
    actor.translation = glm::vec3(0.1f * static_cast<float>(f), 0.0f, 0.0f);
    ring.record(live, actor, f / 60.0);
    std::vector<Transform> pose(joints);
    live.evaluate(pose);
    poses.push_back(pose);
    states.push_back(live.machine(0).current);
  }
  ASSERT_EQ(ring.size(), 16u);  // frames 24..39
  EXPECT_NEAR(ring.time_s(0), 24 / 60.0, 1e-12);
  EXPECT_NEAR(ring.time_s(15), 39 / 60.0, 1e-12);
  graph::Instance view(robot.binding);
  std::vector<Transform> pose(joints);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const int f = 24 + static_cast<int>(i);
    EXPECT_FLOAT_EQ(ring.actor(i).translation.x, 0.1f * static_cast<float>(f));
    EXPECT_EQ(ring.instance(i).machine(0).current, states[static_cast<std::size_t>(f)]);
    view.copy_state_from(ring.instance(i));
    view.evaluate(pose);
    EXPECT_LT(max_pose_difference(pose, poses[static_cast<std::size_t>(f)]), 1e-6f) << "frame " << f;
  }
  // A frame mid-fade (walk entered on frame 20, a 0.2 s fade): its weight came back too.
  EXPECT_EQ(ring.instance(0).machine(0).status, graph::MachineStatus::kTransitioning);
  ring.discard_after(3);
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_NEAR(ring.time_s(3), 27 / 60.0, 1e-12);
  EXPECT_GT(ring.state_bytes(), 16u * 1000u);
}

TEST(GraphDebugger, LogsTransitionsAndRewindResumesFromTheShownFrame) {
  Robot robot = load_robot();
  cli::GraphDebugger debugger(robot.binding, 120);
  graph::Instance live(robot.binding);
  scene::SceneComponent actor;
  for (int f = 0; f < 60; ++f) {
    drive(live, f);
    Transform at;
    at.translation = glm::vec3(0.0f, 0.0f, 0.05f * static_cast<float>(f));
    actor.set_transform(at);
    debugger.after_live_tick(live, actor.transform(), 1.0 / 60.0);
  }
  EXPECT_EQ(debugger.rewind().size(), 60u);
  EXPECT_NEAR(debugger.time_s(), 1.0, 1e-9);
  ASSERT_EQ(debugger.events().size(), 1u);
  EXPECT_EQ(debugger.events().entry(0).text(), "locomotion: idle -> walk");
  EXPECT_NEAR(debugger.events().entry(0).t_s, 21 / 60.0, 1e-9);  // frame 20's update, at t = 21/60
  EXPECT_EQ(debugger.events().entry(0).source, cli::EventSource::kTransition);

  debugger.toggle_pause(live, actor);
  ASSERT_TRUE(debugger.paused());
  EXPECT_EQ(debugger.shown_frame(), 59u);
  debugger.step(-50, live, actor);  // frame 9: idle, actor at z = 0.45
  EXPECT_EQ(debugger.shown_frame(), 9u);
  EXPECT_EQ(live.machine(0).current, 0u);
  EXPECT_FLOAT_EQ(actor.transform().translation.z, 0.45f);
  EXPECT_NEAR(debugger.time_s(), 10 / 60.0, 1e-9);
  debugger.step(-100, live, actor);  // clamped to the oldest
  EXPECT_EQ(debugger.shown_frame(), 0u);
  debugger.show_frame(9, live, actor);
  debugger.after_live_tick(live, actor.transform(), 1.0 / 60.0);  // paused: nothing recorded
  EXPECT_EQ(debugger.rewind().size(), 60u);

  debugger.resume(live, actor);
  EXPECT_FALSE(debugger.paused());
  EXPECT_EQ(debugger.rewind().size(), 10u);  // frames 0..9 kept
  ASSERT_EQ(debugger.events().size(), 1u);   // the walk transition was in the dropped future
  EXPECT_EQ(debugger.events().entry(0).source, cli::EventSource::kRewind);
  // Live again from frame 9, with speed 0: it stays idle, and the timeline goes on from there.
  const auto speed = *live.definition().find_parameter("speed");
  for (int f = 0; f < 30; ++f) {
    live.set_number(speed, 0.0);
    live.update(1.0 / 60.0);
    debugger.after_live_tick(live, actor.transform(), 1.0 / 60.0);
  }
  EXPECT_EQ(live.machine(0).current, 0u);
  EXPECT_EQ(debugger.rewind().size(), 40u);
  EXPECT_NEAR(debugger.time_s(), 40 / 60.0, 1e-9);
  EXPECT_EQ(debugger.events().size(), 1u);

  std::ostringstream json;
  debugger.write_json(json, live, actor.transform());
  const auto doc = nlohmann::json::parse(json.str());
  EXPECT_EQ(doc["machines"][0]["current"], "idle");
  EXPECT_EQ(doc["machines"][0]["states"].size(), 6u);
  EXPECT_EQ(doc["rewind"]["frames"], 40);
  EXPECT_EQ(doc["events"][0]["source"], "rewind");
  EXPECT_FLOAT_EQ(doc["actor"][2].get<float>(), 0.45f);
}

}  // namespace
}  // namespace sinew::test

// The view's key legend lists only the keys the graph uses (issue 23: the PAB graph's legend
// offered wave and punch, which it does not have).
#include "sinew/graph/load.hpp"
#include "view_graph_driver.hpp"

namespace sinew::cli {
namespace {

TEST(KeyLegend, ListsOnlyTheKeysOfTheGraphsParameters) {
  auto pab = graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/pab-locomotion.json");
  ASSERT_TRUE(pab.ok()) << pab.error().message;
  const std::string legend = key_legend(*pab, scene::InputMap{});
  EXPECT_NE(legend.find("W / Up: walk forward"), std::string::npos);
  EXPECT_NE(legend.find("Space: jump"), std::string::npos);
  EXPECT_EQ(legend.find("wave"), std::string::npos) << legend;
  EXPECT_EQ(legend.find("punch"), std::string::npos) << legend;
  auto robot = graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json");
  ASSERT_TRUE(robot.ok());
  const std::string all = key_legend(*robot, scene::InputMap{});
  EXPECT_NE(all.find("Space: jump    1: wave    2: punch"), std::string::npos) << all;
}

}  // namespace
}  // namespace sinew::cli
