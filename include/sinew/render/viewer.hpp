// The interactive viewer: a GLFW window drawing one character with the renderer, a Dear ImGui
// panel (clips, time line, speed, loop, toggles, joint tree with transforms) and an orbit camera.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sinew/render/model_desc.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::render {

struct ViewerScene {
  std::string title;  // window title, e.g. the file name
  ModelDesc model;    // model.skeleton is required
  std::span<const Clip> clips;
  std::vector<std::string> clip_labels;  // one per clip, for the list
};

struct ViewerOptions {
  std::optional<std::size_t> clip;  // first clip to play (default: the first clip, if any)
  // > 0: run this many frames with a fixed step of 1/60 s, then close (tests, screenshots).
  int frames = 0;
  std::filesystem::path screenshot;  // written after the last frame when not empty
  std::string selected_joint;        // joint name to select in the tree at start (may be empty)
  int width_px = 1280;
  int height_px = 720;
};

// Runs until the window closes (or `frames` frames have run). Errors: no display, no GL 3.3,
// a screenshot that cannot be written.
Result<int> run_viewer(const ViewerScene& scene, const ViewerOptions& options);

}  // namespace sinew::render
