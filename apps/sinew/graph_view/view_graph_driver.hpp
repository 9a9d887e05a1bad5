// The driver of `sinew view GRAPH.json` (view_graph.hpp): a World holding the graph's character
// actor, the viewer's keys (and the --keys script) mapped to its InputState, and the Dear ImGui
// panel that shows the machine live and edits the parameters, and the graph debugger window
// (graph_debugger.hpp: node diagram, rewind, event log). Its own library so that
// view_graph_alloc_test can run update() and panel() and count allocations.
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "graph_debugger.hpp"
#include "motion_matcher_panel.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/render/viewer.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/transform.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/character.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/scene_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::cli {

// The key legend of the panel: only the keys that do something in this graph (W/S need its float
// `speed`, Space its `jump` trigger, 1 and 2 the gesture triggers, "wave" and "punch" unless the
// map names others), then the keys every graph has.
inline std::string key_legend(const graph::Definition& def, const scene::InputMap& map) {
  auto has = [&](const std::string& name, graph::ParamType type) {
    const auto index = name.empty() ? std::nullopt : def.find_parameter(name);
    return index && def.parameters()[*index].type == type;
  };
  std::string text;
  if (has(map.velocity_parameter, graph::ParamType::kVec3)) {
    text += "W A S D / arrows: walk away, left, towards, right (Shift: run)\n";
  } else {
    if (has(map.speed_parameter, graph::ParamType::kFloat)) text += "W / Up: walk forward (Shift: run)\nS / Down: brake to a stop\n";
    if (has(map.travel_angle_parameter, graph::ParamType::kFloat)) {
      text += "A D: strafe left / right (with W: 45 degrees)\nLeft Right: turn\n";
    } else {
      text += "A D / Left Right: turn\n";
    }
  }
  std::string triggers;
  if (has(map.jump_trigger, graph::ParamType::kTrigger)) triggers += "Space: " + map.jump_trigger;
  const std::array<std::string, 2> gestures{"wave", "punch"};
  for (std::size_t a = 0; a < gestures.size() && a < map.action_triggers.size(); ++a) {
    const std::string& name = map.action_triggers[a].empty() ? gestures[a] : map.action_triggers[a];
    if (has(name, graph::ParamType::kTrigger)) triggers += (triggers.empty() ? "" : "    ") + std::to_string(a + 1) + ": " + name;
  }
  if (!triggers.empty()) text += triggers + "\n";
  text += "P: pause / resume live (rewind)   [ ]: step back / forward\nmouse drag: orbit, wheel: zoom, Esc: quit";
  return text;
}

// The keys --keys may name, and the GLFW key each stands for.
struct NamedKey {
  std::string_view name;
  int glfw_key;
};
inline constexpr std::array<NamedKey, 15> kNamedKeys{{
    {"W", GLFW_KEY_W},
    {"A", GLFW_KEY_A},
    {"S", GLFW_KEY_S},
    {"D", GLFW_KEY_D},
    {"UP", GLFW_KEY_UP},
    {"DOWN", GLFW_KEY_DOWN},
    {"LEFT", GLFW_KEY_LEFT},
    {"RIGHT", GLFW_KEY_RIGHT},
    {"SHIFT", GLFW_KEY_LEFT_SHIFT},
    {"SPACE", GLFW_KEY_SPACE},
    {"1", GLFW_KEY_1},
    {"2", GLFW_KEY_2},
    {"P", GLFW_KEY_P},
    {"[", GLFW_KEY_LEFT_BRACKET},
    {"]", GLFW_KEY_RIGHT_BRACKET},
}};

struct KeyEvent {
  double t_s = 0.0;
  std::size_t key = 0;  // into kNamedKeys
  bool down = true;
};

// "0.5:W,2:SHIFT,4:-SHIFT" -> events in time order (stable for equal times). Errors name the
// item: "--keys: '1:JUMP': unknown key (...)".
Result<std::vector<KeyEvent>> parse_keys(std::string_view text);

inline const ImVec4 kCurrentColor{0.45f, 0.95f, 0.45f, 1.0f};
inline const ImVec4 kFadingColor{0.95f, 0.8f, 0.35f, 1.0f};
inline const ImVec4 kIdleColor{0.6f, 0.6f, 0.6f, 1.0f};

// The character actor and what the viewer's driver does with it each frame. Everything is sized
// by spawn(): update() and panel() allocate nothing.
class GraphViewDriver {
 public:
  // Spawns the character into the driver's own world. Errors come from spawn_character.
  std::optional<Error> spawn(const scene::CharacterAssets& assets, std::shared_ptr<const graph::Definition> definition,
                             const scene::CharacterOptions& options, std::vector<KeyEvent> key_events) {
    auto robot = scene::spawn_character(world_, "character", assets, std::move(definition), options);
    if (!robot) return robot.error();
    robot_ = *robot;
    key_events_ = std::move(key_events);
    travel_per_speed_ = options.input.travel_per_speed;
    log_.reserve(kLogCapacity);
    const scene::AnimationComponent& anim = *robot_.animation;
    if (anim.root_machine() != nullptr) {
      root_machine_ = static_cast<std::uint32_t>(anim.root_machine_index());
      log_.push_back({0.0, anim.instance().machine(root_machine_).current});
    }
    if (!options.input.speed_parameter.empty()) speed_param_ = anim.definition().find_parameter(options.input.speed_parameter);
    debugger_ = std::make_unique<GraphDebugger>(anim.instance().shared_binding());
    key_help_ = key_legend(anim.definition(), robot_.input->map());
    strafes_ = robot_.input->binding().travel_angle != scene::kNoParam;
    return std::nullopt;
  }

  // Stands the character on `ground` (docs/scene.md, "Terrain"): the world's ground, the actor's
  // height following it, the foot-placement legs' ground parameters from it.
  void set_ground(std::shared_ptr<const scene::Ground> ground, scene::GroundSmoothing smoothing) {
    world_.set_ground(std::move(ground));
    robot_.animation->set_ground_following(smoothing, true);
  }

  void update(const render::ViewerFrame& frame, std::span<Transform> local, glm::mat4& world_from_model) {
    // Scripted keys run on the viewer's clock, which goes on while the debugger is paused.
    const double now_s = clock_s_;
    clock_s_ += frame.dt_s;
    while (next_key_ < key_events_.size() && key_events_[next_key_].t_s <= now_s + 1e-9) {
      scripted_[key_events_[next_key_].key] = key_events_[next_key_].down;
      ++next_key_;
    }
    auto held = [&](int glfw_key) {
      for (std::size_t k = 0; k < kNamedKeys.size(); ++k) {
        if (kNamedKeys[k].glfw_key == glfw_key && scripted_[k]) return true;
      }
      return frame.key_down && frame.key_down(glfw_key);
    };
    scene::InputState keys;
    keys.forward = held(GLFW_KEY_W) || held(GLFW_KEY_UP);
    keys.back = held(GLFW_KEY_S) || held(GLFW_KEY_DOWN);
    if (strafes_) {  // A and D strafe, the arrows turn
      keys.strafe_left = held(GLFW_KEY_A);
      keys.strafe_right = held(GLFW_KEY_D);
      keys.left = held(GLFW_KEY_LEFT);
      keys.right = held(GLFW_KEY_RIGHT);
    } else {
      keys.left = held(GLFW_KEY_A) || held(GLFW_KEY_LEFT);
      keys.right = held(GLFW_KEY_D) || held(GLFW_KEY_RIGHT);
    }
    keys.run = held(GLFW_KEY_LEFT_SHIFT) || held(GLFW_KEY_RIGHT_SHIFT);
    keys.jump = held(GLFW_KEY_SPACE);
    keys.action[0] = held(GLFW_KEY_1);
    keys.action[1] = held(GLFW_KEY_2);
    // The debugger: P toggles pause (on the press), [ and ] step a frame per frame held. Paused,
    // the world does not tick and the character shows the recorded frame.
    graph::Instance& instance = robot_.animation->instance();
    const bool pause_key = held(GLFW_KEY_P);
    if (pause_key && !pause_key_was_down_) debugger_->toggle_pause(instance, *robot_.scene);
    pause_key_was_down_ = pause_key;
    if (debugger_->paused()) {
      if (held(GLFW_KEY_LEFT_BRACKET)) debugger_->step(-1, instance, *robot_.scene);
      if (held(GLFW_KEY_RIGHT_BRACKET)) debugger_->step(1, instance, *robot_.scene);
      instance.evaluate(local.first(std::min(local.size(), robot_.animation->skeleton().joint_count())));
      world_from_model = robot_.mesh->world_from_model();
      return;
    }
    robot_.input->set_state(keys);
    if (!robot_.input->enabled()) {
      // The panel drives the parameters: the actor moves at the speed parameter, straight on.
      const double speed = speed_param_ ? robot_.animation->instance().param(*speed_param_) : 0.0;
      robot_.scene->set_motion(speed * travel_per_speed_, 0.0);
    }
    world_.tick(frame.dt_s);
    debugger_->after_live_tick(instance, robot_.scene->transform(), frame.dt_s);

    const auto pose = robot_.animation->local_pose();
    std::copy_n(pose.begin(), std::min(pose.size(), local.size()), local.begin());
    world_from_model = robot_.mesh->world_from_model();
    if (root_machine_ != graph::kNoIndex) {
      const std::uint32_t current = robot_.animation->instance().machine(root_machine_).current;
      if (current != log_.back().state && log_.size() < kLogCapacity) log_.push_back({world_.time_s(), current});
    }
  }

  void panel() {
    ImGui::Separator();
    ImGui::TextUnformatted(key_help_.c_str());
    bool keys_drive = robot_.input->enabled();
    if (ImGui::Checkbox("keys drive the parameters", &keys_drive)) robot_.input->set_enabled(keys_drive);
    if (keys_drive) {
      ImGui::TextDisabled("(an edited speed eases back to the keys' target)");
    } else {
      ImGui::TextDisabled("(keys off: the actor moves at the speed parameter)");
    }
    const double speed = speed_param_ ? robot_.animation->instance().param(*speed_param_) : 0.0;
    ImGui::Text("t %.2f s   speed %.2f m/s   jumps %zu", world_.time_s(), speed, robot_.input->jumps_fired());
    if (root_machine_ != graph::kNoIndex) {
      ImGui::Separator();
      draw_machine(root_machine_, 0, 1.0f);
    } else if (const graph::Node& root = robot_.animation->definition().nodes()[0]; root.kind == graph::NodeKind::kBlendSpace) {
      ImGui::Separator();
      draw_blend_space(root.index, 1.0f);
    }
    if (robot_.animation->instance().binding().extracts_root_motion()) {
      const Transform& at = robot_.scene->transform();
      ImGui::Text("root motion: actor at (%.2f, %.2f, %.2f)", static_cast<double>(at.translation.x),
                  static_cast<double>(at.translation.y), static_cast<double>(at.translation.z));
    }
    motion_matchers_.draw(robot_.animation->instance());
    ImGui::Separator();
    draw_parameters();
  }

  // The graph debugger's window (the viewer draws it after its panel).
  void windows() { debugger_->window(robot_.animation->instance(), *robot_.scene); }

  const scene::Character& robot() const { return robot_; }
  GraphDebugger& debugger() { return *debugger_; }
  const GraphDebugger& debugger() const { return *debugger_; }

  // "idle@0 walk@0.517 ..." (root machine states entered, world seconds); "" without a machine.
  std::string states_entered() const {
    std::string line;
    char time_text[32];
    const graph::Definition& def = robot_.animation->definition();
    for (const StateChange& change : log_) {
      std::snprintf(time_text, sizeof(time_text), "@%.3f", change.t_s);
      if (!line.empty()) line += ' ';
      line += def.state(def.machines()[root_machine_], change.state).name + time_text;
    }
    return line;
  }

 private:
  static constexpr std::size_t kLogCapacity = 256;
  static constexpr int kMaxDepth = 4;
  struct StateChange {
    double t_s;
    std::uint32_t state;
  };

  // Every state of machine `machine_index`, the current one highlighted, weights as bars (shares
  // of the graph's output: a nested machine's are scaled by its state's weight above); nested
  // machines below their state; then the active transition, the status and the times.
  void draw_machine(std::uint32_t machine_index, int depth, float share) {
    const graph::Instance& instance = robot_.animation->instance();
    const graph::Definition& def = instance.definition();
    const graph::MachineNode& machine = def.machines()[machine_index];
    const graph::MachineRuntime& rt = instance.machine(machine_index);
    ImGui::PushID(static_cast<int>(machine_index));
    ImGui::Text("machine '%s': %s", machine.name.c_str(), graph::status_name(rt.status));
    const bool fading = rt.transition != graph::kNoIndex;
    for (std::uint32_t s = 0; s < machine.state_count; ++s) {
      const graph::StateNode& state = def.state(machine, s);
      float weight = s == rt.current ? rt.weight : 0.0f;
      if (fading && (rt.play_source == s || (rt.snapshot_is_from_state && rt.from == s))) weight += 1.0f - rt.weight;
      weight *= share;
      const bool current = s == rt.current && share > 0.0f;
      ImGui::ProgressBar(weight, ImVec2(60.0f, 0.0f), "");
      ImGui::SameLine();
      ImGui::TextColored(current ? kCurrentColor : (weight > 0.0f ? kFadingColor : kIdleColor), "%s %s",
                         current ? ">" : " ", state.name.c_str());
      const graph::Node& node = def.nodes()[state.node];
      if (node.kind == graph::NodeKind::kBlend) {
        const graph::BlendNode& blend = def.blends()[node.index];
        ImGui::SameLine();
        ImGui::TextDisabled("blend '%s' %.2f", blend.name.c_str(), static_cast<double>(instance.blend_weight(node.index)));
      } else if (node.kind == graph::NodeKind::kMachine && depth < kMaxDepth) {
        ImGui::Indent();
        draw_machine(node.index, depth + 1, weight);
        ImGui::Unindent();
      } else if (node.kind == graph::NodeKind::kBlendSpace) {
        ImGui::Indent();
        draw_blend_space(node.index, weight);
        ImGui::Unindent();
      }
    }
    if (fading) {
      const graph::MachineRuntime& r = rt;
      ImGui::Text("transition %s -> %s", r.from != graph::kNoIndex ? def.state(machine, r.from).name.c_str() : "?",
                  def.state(machine, r.current).name.c_str());
      char overlay[48];
      std::snprintf(overlay, sizeof(overlay), "%.2f  (%.2f / %.2f s)", static_cast<double>(r.weight), r.fade_elapsed_s,
                    r.fade_duration_s);
      ImGui::ProgressBar(r.weight, ImVec2(-1.0f, 0.0f), overlay);
    } else {
      ImGui::TextDisabled("transition: none");
    }
    const graph::Node& current_node = def.nodes()[def.state(machine, rt.current).node];
    if (current_node.kind == graph::NodeKind::kClip) {
      const graph::Player& player = instance.clip(current_node.index).player;
      ImGui::Text("state time %.2f s   normalized %.2f (clip %.2f / %.2f s)", rt.state_time_s,
                  player.normalized_time(), player.time_s(), player.duration_s());
    } else {
      ImGui::Text("state time %.2f s", rt.state_time_s);
    }
    ImGui::PopID();
  }

  // A blend space: its inputs (after smoothing), the shared phase, and one bar per sample with its
  // weight in the output (scaled by `share`) and its clip's time.
  void draw_blend_space(std::uint32_t space_index, float share) {
    const graph::Instance& instance = robot_.animation->instance();
    const graph::Definition& def = instance.definition();
    const graph::BlendSpaceNode& space = def.blend_spaces()[space_index];
    const graph::BlendSpaceRuntime& rt = instance.blend_space(space_index);
    ImGui::PushID(static_cast<int>(10000 + space_index));
    if (space.axis_count == 1) {
      ImGui::Text("blend space '%s': input %.2f", space.name.c_str(), rt.input[0]);
    } else {
      ImGui::Text("blend space '%s': input (%.2f, %.2f)", space.name.c_str(), rt.input[0], rt.input[1]);
    }
    if (space.sync) ImGui::TextDisabled("synced, phase %.2f", rt.phase);
    const auto weights = instance.blend_space_weights(space_index);
    const auto samples = def.samples(space);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const std::uint32_t clip = def.nodes()[samples[k].clip_node].index;
      const float w = weights[k] * share;
      ImGui::ProgressBar(w, ImVec2(60.0f, 0.0f), "");
      ImGui::SameLine();
      ImGui::TextColored(w > 0.0f ? kCurrentColor : kIdleColor, "%s  %.2f  (%.2f s)", def.clips()[clip].clip.c_str(),
                         static_cast<double>(weights[k]), instance.clip(clip).player.time_s());
    }
    ImGui::PopID();
  }

  // One widget per parameter; edits go to the graph instance.
  void draw_parameters() {
    graph::Instance& instance = robot_.animation->instance();
    const auto params = instance.definition().parameters();
    ImGui::TextUnformatted("parameters");
    ImGui::PushID("parameters");  // the viewer's own "speed" slider is in the same window
    for (std::size_t i = 0; i < params.size(); ++i) {
      const graph::ParamDesc& p = params[i];
      const auto index = static_cast<graph::ParamIndex>(i);
      double value = instance.param(index);
      switch (p.type) {
        case graph::ParamType::kFloat:
          if (ImGui::DragScalar(p.name.c_str(), ImGuiDataType_Double, &value, 0.02f, nullptr, nullptr, "%.2f")) {
            instance.set_number(index, value);
          }
          break;
        case graph::ParamType::kInt: {
          int number = static_cast<int>(std::lround(value));
          if (ImGui::DragInt(p.name.c_str(), &number)) instance.set_number(index, number);
          break;
        }
        case graph::ParamType::kBool: {
          bool on = value != 0.0;
          if (ImGui::Checkbox(p.name.c_str(), &on)) instance.set_bool(index, on);
          break;
        }
        case graph::ParamType::kTrigger:
          if (ImGui::Button(p.name.c_str())) instance.fire(index);
          ImGui::SameLine();
          ImGui::TextDisabled(value != 0.0 ? "trigger (set)" : "trigger");
          break;
        case graph::ParamType::kVec3: {
          glm::dvec3 v = instance.vec3(index);
          if (ImGui::DragScalarN(p.name.c_str(), ImGuiDataType_Double, &v.x, 3, 0.02f, nullptr, nullptr, "%.2f")) {
            instance.set_vec3(index, v);
          }
          break;
        }
      }
    }
    ImGui::PopID();
  }

  scene::World world_;
  scene::Character robot_;
  std::vector<KeyEvent> key_events_;
  std::size_t next_key_ = 0;
  std::array<bool, kNamedKeys.size()> scripted_{};  // keys held by --keys now
  double travel_per_speed_ = 1.0;
  bool strafes_ = false;  // the graph has a travel angle: A and D strafe
  std::optional<graph::ParamIndex> speed_param_;
  std::uint32_t root_machine_ = graph::kNoIndex;
  std::vector<StateChange> log_;  // root machine states entered, capacity reserved up front
  std::unique_ptr<GraphDebugger> debugger_;
  std::string key_help_;  // key_legend(), made at spawn
  MotionMatcherPanel motion_matchers_;
  double clock_s_ = 0.0;  // viewer seconds (the sum of the frames' dt_s)
  bool pause_key_was_down_ = false;
};

}  // namespace sinew::cli
