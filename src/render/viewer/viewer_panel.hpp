// The viewer's Dear ImGui panel: clips, time line, playback, toggles, joint tree and transforms.
#pragma once

#include "sinew/render/pose_evaluator.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/render/viewer.hpp"
#include "viewer_state.hpp"

namespace sinew::render::detail {

// Between ImGui::NewFrame and ImGui::Render. `frame_ms` is the last frame's time.
void draw_viewer_panel(ViewerState& state, const ViewerScene& scene, const PoseEvaluator& pose,
                       const FrameStats& stats, double frame_ms);

}  // namespace sinew::render::detail
