// EditorApp: the frame's update and the editor window.
#include "edit_app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "edit_panels.hpp"
#include "mask_editor.hpp"
#include "sinew/graph/instance.hpp"

namespace sinew::cli {

using editor::kGraph;
using editor::NodeId;

void EditorApp::update(const render::ViewerFrame& frame, std::span<Transform> local, glm::mat4& world_from_model) {
  const auto now = std::chrono::steady_clock::now();
  if (record_times_ && last_update_ != std::chrono::steady_clock::time_point{}) frame_ms_.push_back(std::chrono::duration<double, std::milli>(now - last_update_).count());
  last_update_ = now;
  session_->refresh();
  world_from_model = glm::mat4(1.0f);
  graph::Instance* instance = session_->instance();
  if (instance == nullptr || local.size() != instance->binding().skeleton().joint_count()) return;
  instance->update(frame.dt_s);
  instance->evaluate(local);
}

void EditorApp::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || !io.KeyCtrl) {
    if (!io.WantTextInput && ImGui::IsKeyPressed(GLFW_KEY_DELETE, false) && !canvas_.selection().empty()) {
      const std::vector<NodeId> ids(canvas_.selection().begin(), canvas_.selection().end());
      if (auto e = session_->document().delete_nodes(ids)) status_ = e->message;
      canvas_.selection().clear();
    }
    return;
  }
  editor::Document& doc = session_->document();
  if (ImGui::IsKeyPressed(GLFW_KEY_Z, false)) {
    const bool ok = io.KeyShift ? doc.redo() : doc.undo();
    status_ = ok ? (io.KeyShift ? "redone" : "undone") : (io.KeyShift ? "nothing to redo" : "nothing to undo");
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
    auto saved = session_->save();
    status_ = saved ? *saved : saved.error().message;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_C, false)) {
    clipboard_ = doc.copy(std::vector<NodeId>(canvas_.selection().begin(), canvas_.selection().end()));
    status_ = "copied " + std::to_string(clipboard_.nodes.size()) + " node(s)";
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_V, false)) {
    auto pasted = doc.paste(clipboard_);
    if (pasted) {
      canvas_.selection() = std::set<NodeId>(pasted->begin(), pasted->end());
      for (NodeId id : *pasted) canvas_.place_new(id);
    }
    status_ = pasted ? "pasted " + std::to_string(pasted->size()) + " node(s)" : pasted.error().message;
  }
}

void EditorApp::windows() {
  const auto now = std::chrono::steady_clock::now();
  draw_windows(now);
  if (record_times_) window_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now).count());
}

void EditorApp::draw_windows(std::chrono::steady_clock::time_point now) {
  session_->autosave(now, std::chrono::seconds(5));
  if (now - last_disk_check_ > std::chrono::seconds(1)) {
    last_disk_check_ = now;
    disk_changed_ = disk_changed_ || session_->changed_on_disk();
  }
  const ImGuiIO& io = ImGui::GetIO();
  width_px_ = std::min(io.DisplaySize.x * 0.68f, std::max(700.0f, io.DisplaySize.x - 420.0f));
  ImGui::SetNextWindowPos({io.DisplaySize.x - width_px_, 0.0f});
  ImGui::SetNextWindowSize({width_px_, io.DisplaySize.y});
  ImGui::Begin("Graph editor", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  shortcuts();
  editor::Document& doc = session_->document();
  if (ImGui::Button("Save")) {
    auto saved = session_->save();
    status_ = saved ? *saved : saved.error().message;
  }
  ImGui::SameLine();
  if (ImGui::Button("Undo")) doc.undo();
  ImGui::SameLine();
  if (ImGui::Button("Redo")) doc.redo();
  ImGui::SameLine();
  ImGui::Text("%s%s | rebuild %.1f ms | %s", session_->file().filename().string().c_str(), session_->dirty() ? " *" : "",
              session_->last_rebuild_ms(), status_.c_str());
  if (!session_->load_error().empty()) ImGui::TextColored({1.0f, 0.4f, 0.4f, 1.0f}, "%s", session_->load_error().c_str());
  if (const auto& issue = session_->issue()) {
    const std::string where = issue->node == kGraph ? issue->pointer : doc.name(issue->node) + " " + issue->field;
    ImGui::TextColored({1.0f, 0.4f, 0.4f, 1.0f}, "%s: %s (the last valid graph keeps playing)", where.c_str(), issue->message.c_str());
  } else {
    ImGui::TextColored({0.5f, 0.9f, 0.5f, 1.0f}, "the graph is valid and playing");
  }
  if (disk_changed_) {
    ImGui::TextColored({1.0f, 0.8f, 0.3f, 1.0f}, "The file changed on disk.");
    ImGui::SameLine();
    if (ImGui::Button("Reload")) {
      if (auto e = session_->reload()) status_ = e->message;
      canvas_.selection().clear();
      canvas_.invalidate();
      disk_changed_ = false;
    }
    ImGui::SameLine();
    if (ImGui::Button("Keep mine")) disk_changed_ = false;
  }

  PanelContext context{doc, canvas_, session_->instance(), session_->issue() ? nullptr : session_->binding(),
                       session_->asset() != nullptr ? &session_->asset()->skeleton : nullptr, {}, {}};
  if (const Asset* asset = session_->asset()) {
    for (const Clip& clip : asset->clips) context.clip_names.push_back(clip.name());
  }
  ImGui::BeginChild("side", {380.0f, 0.0f}, true);
  if (ImGui::CollapsingHeader("Palette", ImGuiTreeNodeFlags_DefaultOpen)) draw_palette(context);
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) draw_parameters(context);
  if (ImGui::CollapsingHeader("Properties", ImGuiTreeNodeFlags_DefaultOpen)) {
    draw_properties(context, canvas_.selection().size() == 1 ? *canvas_.selection().begin() : kGraph);
  }
  if (ImGui::CollapsingHeader("Keys", ImGuiTreeNodeFlags_DefaultOpen)) draw_legend(doc);
  if (ImGui::CollapsingHeader("Masks")) draw_masks(context);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("canvas", {0.0f, 0.0f}, true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  std::map<NodeId, std::string> live;
  if (graph::Instance* instance = session_->instance()) {
    const auto machines = instance->definition().machines();
    for (std::size_t m = 0; m < machines.size(); ++m) {
      const NodeId id = doc.find(graph::NodeKind::kMachine, machines[m].name);
      if (id == kGraph || live.count(id) != 0) continue;
      const auto& rt = instance->machine(m);
      live[id] = instance->definition().states()[machines[m].first_state + rt.current].name;
    }
  }
  canvas_.draw(doc, session_->issue(), live);
  ImGui::EndChild();
  if (!context.message.empty()) status_ = context.message;
  if (!canvas_.message().empty() && context.message.empty()) status_ = canvas_.message();
  ImGui::End();
}

}  // namespace sinew::cli

namespace sinew::cli {

int run_graph_edit(const std::string& file, const std::string& new_asset, const render::ViewerOptions& options) {
  auto session = EditSession::open(file, new_asset);
  if (!session) {
    std::fprintf(stderr, "sinew edit: %s\n", session.error().message.c_str());
    return 1;
  }
  if (!(*session)->load_error().empty()) std::fprintf(stderr, "sinew edit: %s\n", (*session)->load_error().c_str());
  if (auto error = (*session)->load_asset()) {
    std::fprintf(stderr, "sinew edit: %s\n", error->message.c_str());
    return 1;
  }
  auto app = std::make_unique<EditorApp>(std::move(session).value());
  app->session().refresh();
  const Asset& asset = *app->session().asset();
  render::ViewerScene scene;
  scene.title = "sinew edit " + std::filesystem::path(file).filename().string();
  scene.model = {&asset.skeleton, asset.skins, asset.meshes, asset.materials, asset.images};
  scene.driver.label = "editing " + std::filesystem::path(file).filename().string();
  EditorApp* a = app.get();
  a->record_times(options.frames > 0);
  scene.driver.update = [a](const render::ViewerFrame& frame, std::span<Transform> local, glm::mat4& world_from_model) {
    a->update(frame, local, world_from_model);
  };
  scene.driver.windows = [a] { a->windows(); };
  scene.driver.right_inset_px = [a] { return a->width_px(); };
  auto result = render::run_viewer(scene, options);
  if (!result) {
    std::fprintf(stderr, "sinew edit: %s\n", result.error().message.c_str());
    return 1;
  }
  EditSession& s = app->session();
  std::printf("%s: %zu nodes, %zu rebuilds (last %.1f ms)%s\n", file.c_str(), s.document().nodes().size(), s.rebuilds(),
              s.last_rebuild_ms(), s.dirty() ? ", unsaved changes (autosave: " : "");
  if (s.dirty()) std::printf("%s)\n", s.autosave_path().string().c_str());
  if (const auto& issue = s.issue()) std::printf("error: %s: %s\n", issue->pointer.c_str(), issue->message.c_str());
  if (options.frames > 0) {
    // Medians over the frames after the first (which builds the fonts and the first layout).
    auto median = [](std::vector<double> v) {
      if (v.size() > 1) v.erase(v.begin());
      if (v.empty()) return 0.0;
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    std::printf("frames: %d, editor window %.2f ms (median), whole frame %.1f ms (median); canvas drew %zu of %zu boxes, %zu wires\n",
                options.frames, median(app->window_ms()), median(app->frame_ms()), app->canvas().stats().boxes_drawn,
                app->canvas().stats().boxes, app->canvas().stats().wires_drawn);
  }
  if (!options.screenshot.empty()) std::printf("%s\n", options.screenshot.string().c_str());
  return *result;
}

}  // namespace sinew::cli
