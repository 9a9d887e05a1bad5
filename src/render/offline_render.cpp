#include "sinew/render/offline_render.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sinew/render/camera.hpp"
#include "sinew/render/frame_writer.hpp"
#include "sinew/render/framing.hpp"
#include "sinew/render/gl_debug.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/render/pose_evaluator.hpp"

namespace sinew::render {
namespace {

constexpr double kCrowdTimeOffset_s = 0.137;

// Instances on a square grid in the XZ plane, `spacing` apart, centred on the origin.
std::vector<glm::mat4> crowd_placements(int count, float spacing) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  std::vector<glm::mat4> placements;
  for (int i = 0; i < count; ++i) {
    const float x = (static_cast<float>(i % columns) - 0.5f * static_cast<float>(columns - 1)) * spacing;
    const float z = (static_cast<float>(i / columns) - 0.5f * static_cast<float>(columns - 1)) * spacing;
    glm::mat4 world_from_model(1.0f);
    world_from_model[3] = glm::vec4(x, 0.0f, z, 1.0f);
    placements.push_back(world_from_model);
  }
  return placements;
}

// Clip time of crowd member `member` in frame `frame`: wrapped into the clip for animations and
// crowds, as given for a single still.
float clip_time_s(const OfflineRenderSpec& spec, int frame, std::size_t member) {
  const double time_s = spec.start_time_s + frame / spec.fps + kCrowdTimeOffset_s * static_cast<double>(member);
  const double duration_s = spec.clip->duration_s();
  const bool wraps = spec.frames > 1 || member > 0;
  return static_cast<float>(wraps && duration_s > 0.0 ? std::fmod(time_s, duration_s) : time_s);
}

}  // namespace

Result<OfflineRenderReport> render_offline(const ModelDesc& model, const OfflineRenderSpec& spec,
                                           const std::filesystem::path& out) {
  if (model.skeleton == nullptr) return Error{"rendering needs a skeleton"};
  if (spec.frames < 1 || spec.fps <= 0.0) return Error{"rendering needs frames >= 1 and fps > 0"};
  const FrameFormat format = frame_format_for(out);
  if (format == FrameFormat::kPng && spec.frames > 1) {
    return Error{out.string() + ": more than one frame needs a .gif, .mp4 or folder output, not a .png"};
  }
  auto context = HeadlessContext::create(spec.context);
  if (!context) return context.error();
  const std::size_t errors_before = gl_error_count();
  auto renderer = Renderer::create();
  if (!renderer) return renderer.error();
  auto target = OffscreenTarget::create(spec.width_px, spec.height_px, spec.samples);
  if (!target) return target.error();
  RenderModel render_model = renderer->upload(model);
  OfflineRenderReport report;
  report.warnings.assign(render_model.warnings().begin(), render_model.warnings().end());
  report.context = current_context_info();

  // One camera for every frame: framed on the whole clip (and the whole crowd).
  const Bounds clip_bounds = animated_bounds(model, spec.clip);
  const glm::vec3 extent = clip_bounds.empty() ? glm::vec3(1.0f) : clip_bounds.size();
  const std::vector<glm::mat4> placements =
      crowd_placements(std::max(spec.crowd, 1), 1.3f * std::max(extent.x, extent.z));
  Bounds scene_bounds;
  for (const glm::mat4& world_from_model : placements) scene_bounds.extend(clip_bounds.transformed(world_from_model));
  const float aspect = static_cast<float>(spec.width_px) / static_cast<float>(spec.height_px);
  OrbitCamera camera = frame_bounds(scene_bounds, aspect, spec.yaw_deg, spec.pitch_deg);
  if (spec.distance) camera.distance = *spec.distance;

  auto writer = FrameWriter::open(out, format, spec.width_px, spec.height_px, spec.fps);
  if (!writer) return writer.error();
  PoseEvaluator pose(*model.skeleton);
  const DrawOptions draw_options{spec.skinning, false, spec.method};
  const float line_width_px = std::max(2.0f, static_cast<float>(spec.height_px) / 300.0f);
  const float point_size_px = std::max(6.0f, static_cast<float>(spec.height_px) / 100.0f);
  const bool draw_skeleton = spec.skeleton || !has_vertices(model);
  DebugDraw debug;
  double draw_ms = 0.0;
  double readback_ms = 0.0;
  using Clock = std::chrono::steady_clock;
  for (int frame = 0; frame < spec.frames; ++frame) {
    const auto start = Clock::now();
    target->bind();
    renderer->begin_frame(spec.width_px, spec.height_px, camera.clip_from_world(aspect));
    debug.clear();
    if (spec.grid) add_ground_grid(debug, scene_bounds);
    if (spec.bounds) add_bounds(debug, scene_bounds);
    renderer->draw_debug(debug, false, 1.5f);
    debug.clear();
    for (std::size_t member = 0; member < placements.size(); ++member) {
      if (spec.clip != nullptr) {
        pose.evaluate(*spec.clip, clip_time_s(spec, frame, member));
      } else {
        pose.evaluate_rest();
      }
      set_clip_morph_weights(render_model, model.meshes, spec.clip,
                             spec.clip != nullptr ? clip_time_s(spec, frame, member) : 0.0f);
      renderer->draw_model(render_model, pose.model_from_joint(), placements[member], draw_options);
      if (draw_skeleton) add_skeleton(debug, *model.skeleton, pose.model_from_joint(), placements[member]);
    }
    if (draw_skeleton) renderer->draw_debug(debug, true, line_width_px, point_size_px);
    finish_gl_work();
    const auto drawn = Clock::now();
    const Image pixels = target->read_pixels();
    const auto read = Clock::now();
    if (frame > 0 || spec.frames == 1) {
      draw_ms += std::chrono::duration<double, std::milli>(drawn - start).count();
      readback_ms += std::chrono::duration<double, std::milli>(read - drawn).count();
      ++report.timed_frames;
    }
    if (auto error = writer->write(pixels)) return *error;
    if (spec.on_frame) spec.on_frame(frame + 1);
  }
  if (auto error = writer->finish()) return *error;
  check_gl_errors("rendering");
  if (gl_error_count() > errors_before) {
    return Error{std::to_string(gl_error_count() - errors_before) + " GL errors while rendering to " + out.string()};
  }
  report.draw_ms_per_frame = draw_ms / std::max(report.timed_frames, 1);
  report.readback_ms_per_frame = readback_ms / std::max(report.timed_frames, 1);
  return report;
}

}  // namespace sinew::render
