// Offline rendering: a character (or a crowd of it) over a clip, headless, to a picture or video
// file. What `sinew render` runs, and `sinew view` when there is no display.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sinew/render/context.hpp"
#include "sinew/render/model_desc.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::render {

struct OfflineRenderSpec {
  const Clip* clip = nullptr;  // null: the rest pose
  double start_time_s = 0.0;   // clip time of the first frame
  int frames = 1;
  double fps = 30.0;           // frame i is at start_time_s + i / fps, wrapped into the clip
  int width_px = 960;
  int height_px = 540;
  int samples = 4;             // MSAA samples per pixel
  SkinningMode skinning = SkinningMode::kGpu;
  SkinningMethod method = SkinningMethod::kLinear;  // linear blend or dual quaternion
  bool skeleton = false;  // the overlay; always on for a model without vertices
  bool grid = true;
  bool bounds = false;
  float yaw_deg = 30.0f;
  float pitch_deg = 15.0f;
  std::optional<float> distance;  // world units; default: framed on the clip's bounds
  int crowd = 1;                  // copies on a grid, each 0.137 s further into the clip
  ContextOptions context;
  // Called after each frame is written with the number written so far (a progress line).
  std::function<void(int frames_written)> on_frame;
};

struct OfflineRenderReport {
  int timed_frames = 0;            // frames after the first (which warms caches), or 1
  double draw_ms_per_frame = 0.0;  // sampling, palettes, draws, glFinish
  double readback_ms_per_frame = 0.0;  // MSAA resolve + glReadPixels
  std::vector<std::string> warnings;   // RenderModel warnings
  ContextInfo context;
};

// Creates a headless context, renders, writes `out` (format by frame_format_for). Fails on any
// GL error reported while it ran, as well as on context, size and output errors.
Result<OfflineRenderReport> render_offline(const ModelDesc& model, const OfflineRenderSpec& spec,
                                           const std::filesystem::path& out);

}  // namespace sinew::render
