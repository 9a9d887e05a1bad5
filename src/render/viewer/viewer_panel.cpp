#include "viewer_panel.hpp"

#include <imgui.h>

#include <cstdio>
#include <initializer_list>
#include <string>

#include <glm/gtc/quaternion.hpp>

namespace sinew::render::detail {
namespace {

void draw_clip_list(ViewerState& state, const ViewerScene& scene) {
  if (scene.clips.empty()) {
    ImGui::TextDisabled("no clips: rest pose");
    return;
  }
  if (ImGui::BeginListBox("##clips", ImVec2(-1.0f, 5.5f * ImGui::GetTextLineHeightWithSpacing()))) {
    for (std::size_t i = 0; i < scene.clips.size(); ++i) {
      const bool selected = state.clip == i;
      const std::string label = scene.clip_labels[i] + "  (" +
                                std::to_string(static_cast<double>(scene.clips[i].duration_s())).substr(0, 5) + " s)";
      if (ImGui::Selectable((label + "##" + std::to_string(i)).c_str(), selected) && !selected) {
        state.clip = i;
        state.playback.time_s = 0.0;
        state.reframe_requested = true;
      }
    }
    ImGui::EndListBox();
  }
}

void draw_playback(ViewerState& state, const ViewerScene& scene) {
  const double duration_s = state.clip ? static_cast<double>(scene.clips[*state.clip].duration_s()) : 0.0;
  if (ImGui::Button(state.playback.playing ? "Pause" : "Play")) {
    state.playback.playing = !state.playback.playing;
  }
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &state.playback.loop);
  ImGui::SameLine();
  if (ImGui::Button("|<")) state.playback.seek(0.0, duration_s);
  auto time_s = static_cast<float>(state.playback.time_s);
  if (ImGui::SliderFloat("time (s)", &time_s, 0.0f, static_cast<float>(duration_s), "%.3f")) {
    state.playback.seek(time_s, duration_s);
  }
  auto speed = static_cast<float>(state.playback.speed);
  if (ImGui::SliderFloat("speed", &speed, -2.0f, 3.0f, "%.2fx")) state.playback.speed = speed;
}

// A driver poses the character: its label, pause and speed (what the driver's dt_s is scaled
// by), then the driver's own widgets.
void draw_driver(ViewerState& state, const ViewerDriver& driver) {
  ImGui::Text("driven by %s", driver.label.empty() ? "the host" : driver.label.c_str());
  if (ImGui::Button(state.playback.playing ? "Pause" : "Play")) state.playback.playing = !state.playback.playing;
  auto speed = static_cast<float>(state.playback.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.0f, 3.0f, "%.2fx")) state.playback.speed = speed;
  if (driver.panel) driver.panel();
}

void draw_toggles(ViewerState& state) {
  ImGui::Checkbox("Skeleton", &state.show_skeleton);
  ImGui::SameLine();
  ImGui::Checkbox("Wireframe", &state.wireframe);
  ImGui::Checkbox("Grid", &state.show_grid);
  ImGui::SameLine();
  ImGui::Checkbox("Bounds", &state.show_bounds);
  int skinning = state.skinning == SkinningMode::kGpu ? 0 : 1;
  ImGui::RadioButton("GPU skinning", &skinning, 0);
  ImGui::SameLine();
  ImGui::RadioButton("CPU", &skinning, 1);
  state.skinning = skinning == 0 ? SkinningMode::kGpu : SkinningMode::kCpu;
  int method = state.skinning_method == SkinningMethod::kLinear ? 0 : 1;
  ImGui::RadioButton("Linear blend", &method, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Dual quaternion (Q)", &method, 1);
  state.skinning_method = method == 0 ? SkinningMethod::kLinear : SkinningMethod::kDualQuaternion;
  if (ImGui::Button("Reset camera")) state.camera = state.framed_camera;
}

void draw_joint_node(ViewerState& state, const Skeleton& skeleton, JointIndex joint) {
  const auto children = skeleton.children(joint);
  const std::string& name = skeleton.names()[static_cast<std::size_t>(joint)];
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_DefaultOpen |
                             ImGuiTreeNodeFlags_SpanAvailWidth;
  if (children.empty()) flags |= ImGuiTreeNodeFlags_Leaf;
  if (state.selected_joint == joint) flags |= ImGuiTreeNodeFlags_Selected;
  const std::string label = (name.empty() ? "joint" : name) + " #" + std::to_string(joint);
  const bool open = ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::intptr_t>(joint)),
                                      flags, "%s", label.c_str());
  if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) state.selected_joint = joint;
  if (!open) return;
  for (JointIndex child : children) draw_joint_node(state, skeleton, child);
  ImGui::TreePop();
}

// "label  v0 v1 v2 ..." with fixed-width numbers.
void text_row(const char* label, std::initializer_list<float> values) {
  std::string line = label;
  char number[32];
  for (float value : values) {
    std::snprintf(number, sizeof(number), " %9.4f", static_cast<double>(value));
    line += number;
  }
  ImGui::TextUnformatted(line.c_str());
}

void draw_selected_joint(const ViewerState& state, const PoseEvaluator& pose) {
  if (state.selected_joint == kNoJoint) {
    ImGui::TextDisabled("select a joint in the tree");
    return;
  }
  const auto joint = static_cast<std::size_t>(state.selected_joint);
  const Transform& local = pose.local()[joint];
  const glm::vec3 euler_deg = glm::degrees(glm::eulerAngles(local.rotation));
  ImGui::TextUnformatted("local (parent space)");
  text_row("  translation  ", {local.translation.x, local.translation.y, local.translation.z});
  text_row("  rotation xyzw", {local.rotation.x, local.rotation.y, local.rotation.z, local.rotation.w});
  text_row("  euler XYZ deg", {euler_deg.x, euler_deg.y, euler_deg.z});
  text_row("  scale        ", {local.scale.x, local.scale.y, local.scale.z});
  const glm::mat4& model = pose.model_from_joint()[joint];
  ImGui::TextUnformatted("model_from_joint (rows)");
  for (int row = 0; row < 4; ++row) text_row("  ", {model[0][row], model[1][row], model[2][row], model[3][row]});
}

}  // namespace

void draw_viewer_panel(ViewerState& state, const ViewerScene& scene, const PoseEvaluator& pose,
                       const FrameStats& stats, double frame_ms) {
  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(440.0f, 660.0f), ImGuiCond_FirstUseEver);
  ImGui::Begin("sinew view");
  state.panel_width_px = ImGui::GetWindowPos().x + ImGui::GetWindowSize().x;
  ImGui::Text("%s", scene.title.c_str());
  ImGui::Text("%.2f ms/frame, %zu draws", frame_ms, stats.draw_calls);
  if (scene.driver.update) {
    if (ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) draw_driver(state, scene.driver);
  } else {
    if (ImGui::CollapsingHeader("Clips", ImGuiTreeNodeFlags_DefaultOpen)) draw_clip_list(state, scene);
    if (ImGui::CollapsingHeader("Playback", ImGuiTreeNodeFlags_DefaultOpen)) draw_playback(state, scene);
  }
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) draw_toggles(state);
  if (ImGui::CollapsingHeader("Joints", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_selected_joint(state, pose);
    ImGui::BeginChild("joint tree", ImVec2(0.0f, 0.0f), true);
    for (JointIndex root : scene.model.skeleton->roots()) draw_joint_node(state, *scene.model.skeleton, root);
    ImGui::EndChild();
  }
  ImGui::End();
  if (scene.driver.windows) scene.driver.windows();
}

}  // namespace sinew::render::detail
