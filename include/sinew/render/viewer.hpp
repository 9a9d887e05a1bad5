// The interactive viewer: a GLFW window drawing one character with the renderer, a Dear ImGui
// panel (clips, time line, speed, loop, toggles, joint tree with transforms) and an orbit camera.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sinew/render/model_desc.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::render {

class DebugDraw;

// What a driver gets each frame.
struct ViewerFrame {
  double dt_s = 0.0;  // seconds to advance: the frame's step x speed, 0 while paused
  // Whether a key is held (GLFW key codes, e.g. GLFW_KEY_W); false while the panel has the keyboard.
  std::function<bool(int glfw_key)> key_down;
};

// Something other than the clip list poses the character: an animation graph, a scene. With a
// driver the clip list is replaced by its panel and the viewer's one-letter shortcuts are off (the
// keys are the driver's); pause and speed still apply, and the camera follows world_from_model.
struct ViewerDriver {
  std::string label;  // shown in the panel
  // Once per frame: write the local pose (parent space, one Transform per skeleton joint; it holds
  // the previous frame's pose, the rest pose at first) and where the model stands in the world.
  std::function<void(const ViewerFrame& frame, std::span<Transform> local, glm::mat4& world_from_model)> update;
  // Optional: extra Dear ImGui widgets inside the viewer's panel (link Dear ImGui to call them).
  std::function<void()> panel;
  // Optional: Dear ImGui windows of the driver's own, drawn after the panel every frame.
  std::function<void()> windows;
  // Optional: world-space lines the driver adds each frame, drawn with the ground grid (a
  // trajectory on the ground).
  std::function<void(DebugDraw& lines_world)> lines;
  // Optional: the width of a window the driver keeps at the right edge (e.g. a debugger); the 3D
  // view then centres between the viewer's panel and it.
  std::function<float()> right_inset_px;
  // Optional: the morph weights of mesh `mesh` this frame (one per target, into `out`), e.g. an
  // animation graph's curves; without it a driven model shows its meshes' default weights.
  std::function<void(std::size_t mesh, std::span<float> out)> morph_weights;
};

struct ViewerScene {
  std::string title;  // window title, e.g. the file name
  ModelDesc model;    // model.skeleton is required
  // Optional: static geometry in world space (a terrain: rigid meshes on its own skeleton, drawn at
  // its rest pose). When set, the viewer draws no ground grid of its own (the driver's lines may).
  ModelDesc environment;
  std::span<const Clip> clips;
  std::vector<std::string> clip_labels;  // one per clip, for the list
  ViewerDriver driver;  // empty update: the viewer plays the clips itself
};

struct ViewerOptions {
  std::optional<std::size_t> clip;  // first clip to play (default: the first clip, if any)
  // > 0: run this many frames with a fixed step of 1/60 s, then close (tests, screenshots).
  int frames = 0;
  std::filesystem::path screenshot;  // written after the last frame when not empty
  std::string selected_joint;        // joint name to select in the tree at start (may be empty)
  int width_px = 1280;
  int height_px = 720;
  bool dual_quaternion = false;  // start with dual-quaternion skinning (Q or the panel toggles it)
};

// Runs until the window closes (or `frames` frames have run). Errors: no display, no GL 3.3,
// a screenshot that cannot be written.
Result<int> run_viewer(const ViewerScene& scene, const ViewerOptions& options);

}  // namespace sinew::render
