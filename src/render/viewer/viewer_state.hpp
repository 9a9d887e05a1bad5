// What the viewer shows and how: the state its panel and input edit each frame.
#pragma once

#include <cstddef>
#include <optional>

#include "sinew/render/camera.hpp"
#include "sinew/render/playback.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::render::detail {

struct ViewerState {
  std::optional<std::size_t> clip;  // none: the rest pose
  Playback playback;
  OrbitCamera camera;
  OrbitCamera framed_camera;  // what "reset camera" returns to
  Bounds clip_bounds;         // model space, over the whole clip
  bool show_skeleton = true;
  bool show_grid = true;
  bool show_bounds = false;
  bool wireframe = false;
  SkinningMode skinning = SkinningMode::kGpu;
  SkinningMethod skinning_method = SkinningMethod::kLinear;  // Q toggles dual quaternions
  JointIndex selected_joint = kNoJoint;
  bool reframe_requested = false;  // the clip changed: frame its bounds again
  float panel_width_px = 0.0f;     // the panel's width last frame; the 3D view centres right of it
};

}  // namespace sinew::render::detail
