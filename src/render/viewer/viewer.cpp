#include "sinew/render/viewer.hpp"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "sinew/render/context.hpp"
#include "sinew/render/framing.hpp"
#include "sinew/render/gl_debug.hpp"
#include "sinew/render/image_file.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/render/pose_evaluator.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "viewer_panel.hpp"
#include "viewer_state.hpp"

namespace sinew::render {
namespace {

using detail::ViewerState;

// Mouse and keys the panel did not take: left drag orbits, scroll zooms, keys toggle.
struct InputState {
  ViewerState* state = nullptr;
  bool driven = false;  // a driver owns the keys: no one-letter shortcuts
  double last_x = 0.0;
  double last_y = 0.0;
  bool dragging = false;
};

void on_scroll(GLFWwindow* window, double /*dx*/, double dy) {
  auto* input = static_cast<InputState*>(glfwGetWindowUserPointer(window));
  if (ImGui::GetIO().WantCaptureMouse) return;
  input->state->camera.distance *= static_cast<float>(std::pow(0.9, dy));
}

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  auto* input = static_cast<InputState*>(glfwGetWindowUserPointer(window));
  if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (input->driven) return;
  ViewerState& state = *input->state;
  switch (key) {
    case GLFW_KEY_SPACE: state.playback.playing = !state.playback.playing; break;
    case GLFW_KEY_K: state.show_skeleton = !state.show_skeleton; break;
    case GLFW_KEY_W: state.wireframe = !state.wireframe; break;
    case GLFW_KEY_L: state.playback.loop = !state.playback.loop; break;
    case GLFW_KEY_F: state.camera = state.framed_camera; break;
    case GLFW_KEY_Q:
      state.skinning_method = state.skinning_method == SkinningMethod::kLinear ? SkinningMethod::kDualQuaternion
                                                                               : SkinningMethod::kLinear;
      break;
    default: break;
  }
}

void orbit_with_mouse(GLFWwindow* window, InputState& input) {
  double x = 0.0;
  double y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  const bool pressed = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  if (pressed && !input.dragging && !ImGui::GetIO().WantCaptureMouse) input.dragging = true;
  if (!pressed) input.dragging = false;
  if (input.dragging) {
    OrbitCamera& camera = input.state->camera;
    camera.yaw_deg -= static_cast<float>(x - input.last_x) * 0.4f;
    camera.pitch_deg = std::clamp(camera.pitch_deg + static_cast<float>(y - input.last_y) * 0.4f, -89.0f, 89.0f);
  }
  input.last_x = x;
  input.last_y = y;
}

// Frames the camera on the bounds of the whole clip, or of the rest pose for a driver (the grid
// sits under them).
void frame_clip(const ViewerScene& scene, ViewerState& state, float aspect) {
  const Clip* clip = state.clip ? &scene.clips[*state.clip] : nullptr;
  state.clip_bounds = animated_bounds(scene.model, clip);
  // A driver's poses are unknown ahead (jumps, turns): frame the rest pose with room around it.
  const float margin = scene.driver.update ? 1.8f : 1.15f;
  state.framed_camera = frame_bounds(state.clip_bounds, aspect, 30.0f, 15.0f, margin);
  state.camera = state.framed_camera;
}

// ImGui context and backends, shut down in reverse order.
struct ImGuiSession {
  explicit ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

}  // namespace

Result<int> run_viewer(const ViewerScene& scene, const ViewerOptions& options) {
  if (scene.model.skeleton == nullptr) return Error{"the viewer needs a skeleton"};
  auto context = WindowContext::create("sinew view: " + scene.title, options.width_px, options.height_px);
  if (!context) return context.error();
  auto renderer = Renderer::create();
  if (!renderer) return renderer.error();
  RenderModel model = renderer->upload(scene.model);
  std::optional<RenderModel> environment;
  std::vector<glm::mat4> environment_pose;
  if (scene.environment.skeleton != nullptr) {
    environment = renderer->upload(scene.environment);
    environment_pose.resize(scene.environment.skeleton->joint_count());
    local_to_model(scene.environment.skeleton->parents(), scene.environment.skeleton->rest_local(), environment_pose);
  }
  for (const std::string& warning : model.warnings()) std::fprintf(stderr, "sinew view: warning: %s\n", warning.c_str());

  ViewerState state;
  if (!options.selected_joint.empty()) {
    state.selected_joint = scene.model.skeleton->find(options.selected_joint);
    if (state.selected_joint == kNoJoint) return Error{"no joint named '" + options.selected_joint + "'"};
  }
  if (options.dual_quaternion) state.skinning_method = SkinningMethod::kDualQuaternion;
  if (!scene.clips.empty()) state.clip = std::min(options.clip.value_or(0), scene.clips.size() - 1);
  int width_px = 0;
  int height_px = 0;
  context->framebuffer_size(width_px, height_px);
  frame_clip(scene, state, static_cast<float>(width_px) / static_cast<float>(std::max(height_px, 1)));

  InputState input;
  input.state = &state;
  const bool driven = static_cast<bool>(scene.driver.update);
  input.driven = driven;
  GLFWwindow* window = context->window();
  glfwSetWindowUserPointer(window, &input);
  glfwSetScrollCallback(window, on_scroll);
  glfwSetKeyCallback(window, on_key);
  ImGuiSession imgui(window);  // after our callbacks, so the backend chains to them

  PoseEvaluator pose(*scene.model.skeleton);
  std::vector<Transform> driven_local(pose.local().begin(), pose.local().end());
  std::vector<float> driven_weights;  // one driven mesh's morph weights (ViewerDriver::morph_weights)
  glm::mat4 world_from_model(1.0f);
  ViewerFrame driver_frame;
  driver_frame.key_down = [window](int key) {
    return !ImGui::GetIO().WantCaptureKeyboard && glfwGetKey(window, key) == GLFW_PRESS;
  };
  Result<OffscreenTarget> target = Error{"not created"};
  DebugDraw debug;
  double frame_ms = 0.0;
  auto last = std::chrono::steady_clock::now();
  for (int frame = 0; !context->should_close(); ++frame) {
    if (options.frames > 0 && frame >= options.frames) break;
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    frame_ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    const double dt_s = options.frames > 0 ? 1.0 / 60.0 : std::min(frame_ms / 1000.0, 0.1);

    context->framebuffer_size(width_px, height_px);
    if (width_px <= 0 || height_px <= 0) continue;  // minimised
    if (!target || target->width() != width_px || target->height() != height_px) {
      target = OffscreenTarget::create(width_px, height_px);
      if (!target) return target.error();
    }
    const float aspect = static_cast<float>(width_px) / static_cast<float>(height_px);
    if (state.reframe_requested) {
      frame_clip(scene, state, aspect);
      state.reframe_requested = false;
    }
    orbit_with_mouse(window, input);

    const Clip* clip = state.clip && !driven ? &scene.clips[*state.clip] : nullptr;
    if (driven) {
      driver_frame.dt_s = state.playback.playing ? dt_s * state.playback.speed : 0.0;
      scene.driver.update(driver_frame, driven_local, world_from_model);
      pose.set_local(driven_local);
      // Follow the character: the orbit centre moves with its position in the world.
      state.camera.target_world = state.framed_camera.target_world + glm::vec3(world_from_model[3]);
    } else if (clip != nullptr) {
      state.playback.advance(dt_s, clip->duration_s());
      pose.evaluate(*clip, static_cast<float>(state.playback.time_s));
    } else {
      pose.evaluate_rest();
    }
    set_clip_morph_weights(model, scene.model.meshes, clip, static_cast<float>(state.playback.time_s));
    if (driven && scene.driver.morph_weights) {
      for (std::size_t m = 0; m < scene.model.meshes.size(); ++m) {
        if (scene.model.meshes[m].morph_targets.empty()) continue;
        driven_weights.resize(scene.model.meshes[m].morph_targets.size());
        scene.driver.morph_weights(m, driven_weights);
        model.set_morph_weights(m, driven_weights);
      }
    }

    target->bind();
    // Shift the projection so the view centres in the part of the window the panel leaves free.
    const float right_px = scene.driver.right_inset_px ? scene.driver.right_inset_px() : 0.0f;
    const float free_fraction =
        std::clamp((state.panel_width_px - right_px) / static_cast<float>(width_px), -0.5f, 0.5f);
    const glm::mat4 shift = glm::translate(glm::mat4(1.0f), glm::vec3(free_fraction, 0.0f, 0.0f));
    renderer->begin_frame(width_px, height_px, shift * state.camera.clip_from_world(aspect));
    const Bounds bounds = posed_bounds(scene.model, pose.model_from_joint()).transformed(world_from_model);
    debug.clear();
    if (state.show_grid && !environment) add_ground_grid(debug, state.clip_bounds.transformed(world_from_model));
    if (scene.driver.lines) scene.driver.lines(debug);
    if (state.show_bounds) add_bounds(debug, bounds);
    if (environment) renderer->draw_model(*environment, environment_pose, glm::mat4(1.0f));
    renderer->draw_debug(debug, false, 1.5f);
    renderer->draw_model(model, pose.model_from_joint(), world_from_model, {state.skinning, state.wireframe, state.skinning_method});
    if (state.show_skeleton) {
      debug.clear();
      SkeletonStyle style;
      style.selected = state.selected_joint;
      add_skeleton(debug, *scene.model.skeleton, pose.model_from_joint(), world_from_model, style);
      renderer->draw_debug(debug, true, 2.5f, 7.0f);
    }
    const FrameStats stats = renderer->stats();
    target->blit_to(0, width_px, height_px);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    detail::draw_viewer_panel(state, scene, pose, stats, frame_ms);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    const bool last_frame = options.frames > 0 && frame + 1 == options.frames;
    if (last_frame && !options.screenshot.empty()) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
      glReadBuffer(GL_BACK);
      if (auto error = write_png(options.screenshot, read_framebuffer_pixels(width_px, height_px))) return *error;
    }
    context->swap_buffers();
  }
  check_gl_errors("the viewer's last frame");
  return 0;
}

}  // namespace sinew::render
