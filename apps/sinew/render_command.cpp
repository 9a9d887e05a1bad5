// sinew render FILE [--clip NAME] [--time T | --frames N --fps F] --out PATH [--size WxH]
//   [--skinning gpu|cpu] [--skeleton] [--camera yaw,pitch[,distance]] [--crowd N] [--timing]
// Draws the character headless (EGL, no display) to a PNG, a PNG sequence, a GIF or an MP4.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/render/camera.hpp"
#include "sinew/render/context.hpp"
#include "sinew/render/frame_writer.hpp"
#include "sinew/render/framing.hpp"
#include "sinew/render/gl_debug.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/render/pose_evaluator.hpp"
#include "sinew/render/renderer.hpp"

namespace sinew::cli {
namespace {

constexpr std::string_view kCommand = "render";

struct RenderArgs {
  std::string file;
  std::string clip;
  double time_s = 0.0;
  int frames = 1;
  double fps = 30.0;
  std::string out;
  std::string size = "960x540";
  std::string skinning = "gpu";
  bool skeleton = false;
  bool grid = true;
  bool bounds = false;
  std::string camera;  // yaw,pitch[,distance]
  int crowd = 1;
  int samples = 4;
  bool timing = false;
  bool gl_debug = false;
};

struct CameraSpec {
  float yaw_deg = 30.0f;
  float pitch_deg = 15.0f;
  std::optional<float> distance;
};

Result<CameraSpec> parse_camera(const std::string& text) {
  CameraSpec spec;
  if (text.empty()) return spec;
  auto values = parse_time_list(text);
  if (!values || values->size() < 2 || values->size() > 3) {
    return Error{"--camera wants yaw,pitch or yaw,pitch,distance (degrees, degrees, world units), got '" + text + "'"};
  }
  spec.yaw_deg = static_cast<float>((*values)[0]);
  spec.pitch_deg = static_cast<float>((*values)[1]);
  if (values->size() == 3) {
    if ((*values)[2] <= 0.0) return Error{"--camera distance must be positive"};
    spec.distance = static_cast<float>((*values)[2]);
  }
  return spec;
}

Result<std::pair<int, int>> parse_size(const std::string& text) {
  int width = 0;
  int height = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width <= 0 || height <= 0 ||
      width > 8192 || height > 8192) {
    return Error{"--size wants WxH in pixels (1..8192), got '" + text + "'"};
  }
  return std::pair{width, height};
}

render::ModelDesc model_desc(const Asset& asset) {
  return {&asset.skeleton, asset.skins, asset.meshes, asset.materials, asset.images};
}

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

struct Timing {
  double draw_ms = 0.0;      // pose evaluation, palettes, draws, glFinish
  double readback_ms = 0.0;  // resolve + glReadPixels
  int frames = 0;
};

int run_render(const RenderArgs& args) {
  auto size = parse_size(args.size);
  if (!size) return fail(kCommand, size.error().message);
  auto camera_spec = parse_camera(args.camera);
  if (!camera_spec) return fail(kCommand, camera_spec.error().message);
  if (args.skinning != "gpu" && args.skinning != "cpu") return fail(kCommand, "--skinning is gpu or cpu");
  const auto [width_px, height_px] = *size;
  const render::FrameFormat format = render::frame_format_for(args.out);
  if (format == render::FrameFormat::kPng && args.frames > 1) {
    return fail(kCommand, "--frames > 1 needs a .gif, .mp4 or folder --out, not a .png");
  }

  auto asset = import_asset(args.file);
  if (!asset) return fail(kCommand, asset.error().message);
  for (const std::string& warning : asset->warnings) std::cerr << "sinew render: warning: " << warning << "\n";
  const Clip* clip = nullptr;
  if (!args.clip.empty()) {
    const auto index = asset->find_clip(args.clip);
    if (!index) {
      std::string names;
      for (std::size_t c = 0; c < asset->clips.size(); ++c) names += (c ? ", " : "") + asset->clip_label(c);
      return fail(kCommand, args.file + ": no clip '" + args.clip + "' (clips: " + (names.empty() ? "none" : names) + ")");
    }
    clip = &asset->clips[*index];
  } else if (!asset->clips.empty()) {
    clip = &asset->clips.front();
  }

  render::ContextOptions context_options;
  context_options.debug = context_options.debug || args.gl_debug;
  auto context = render::HeadlessContext::create(context_options);
  if (!context) return fail(kCommand, context.error().message);
  auto renderer = render::Renderer::create();
  if (!renderer) return fail(kCommand, renderer.error().message);
  auto target = render::OffscreenTarget::create(width_px, height_px, args.samples);
  if (!target) return fail(kCommand, target.error().message);
  const render::ModelDesc desc = model_desc(*asset);
  render::RenderModel model = renderer->upload(desc);
  for (const std::string& warning : model.warnings()) std::cerr << "sinew render: warning: " << warning << "\n";

  // One camera for every frame: framed on the whole clip (and the whole crowd).
  const render::Bounds clip_bounds = render::animated_bounds(desc, clip);
  const glm::vec3 extent = clip_bounds.empty() ? glm::vec3(1.0f) : clip_bounds.size();
  const std::vector<glm::mat4> placements =
      crowd_placements(std::max(args.crowd, 1), 1.3f * std::max(extent.x, extent.z));
  render::Bounds scene_bounds;
  for (const glm::mat4& world_from_model : placements) scene_bounds.extend(clip_bounds.transformed(world_from_model));
  const float aspect = static_cast<float>(width_px) / static_cast<float>(height_px);
  render::OrbitCamera camera = render::frame_bounds(scene_bounds, aspect, camera_spec->yaw_deg, camera_spec->pitch_deg);
  if (camera_spec->distance) camera.distance = *camera_spec->distance;

  auto writer = render::FrameWriter::open(args.out, format, width_px, height_px, args.fps);
  if (!writer) return fail(kCommand, writer.error().message);
  render::PoseEvaluator pose(asset->skeleton);
  const render::DrawOptions draw_options{args.skinning == "cpu" ? render::SkinningMode::kCpu : render::SkinningMode::kGpu, false};
  render::DebugDraw debug;
  Timing timing;
  using Clock = std::chrono::steady_clock;
  for (int frame = 0; frame < args.frames; ++frame) {
    const auto start = Clock::now();
    target->bind();
    renderer->begin_frame(width_px, height_px, camera.clip_from_world(aspect));
    debug.clear();
    if (args.grid) render::add_ground_grid(debug, scene_bounds);
    if (args.bounds) render::add_bounds(debug, scene_bounds);
    renderer->draw_debug(debug, false, 1.5f);
    debug.clear();
    for (std::size_t i = 0; i < placements.size(); ++i) {
      // Crowd members are out of step by 0.137 s each, so each samples its own pose.
      const double time_s = args.time_s + frame / args.fps + 0.137 * static_cast<double>(i);
      if (clip != nullptr) {
        const double duration_s = clip->duration_s();
        const bool wraps = args.frames > 1 || i > 0;
        const double t = wraps && duration_s > 0.0 ? std::fmod(time_s, duration_s) : time_s;
        pose.evaluate(*clip, static_cast<float>(t));
      } else {
        pose.evaluate_rest();
      }
      renderer->draw_model(model, pose.model_from_joint(), placements[i], draw_options);
      if (args.skeleton) render::add_skeleton(debug, asset->skeleton, pose.model_from_joint(), placements[i]);
    }
    if (args.skeleton) renderer->draw_debug(debug, true, std::max(2.0f, static_cast<float>(height_px) / 300.0f),
                                        std::max(6.0f, static_cast<float>(height_px) / 100.0f));
    render::finish_gl_work();
    const auto drawn = Clock::now();
    const Image pixels = target->read_pixels();
    const auto read = Clock::now();
    if (frame > 0 || args.frames == 1) {  // the first frame of a sequence warms caches
      timing.draw_ms += std::chrono::duration<double, std::milli>(drawn - start).count();
      timing.readback_ms += std::chrono::duration<double, std::milli>(read - drawn).count();
      ++timing.frames;
    }
    if (auto error = writer->write(pixels)) return fail(kCommand, error->message);
  }
  if (auto error = writer->finish()) return fail(kCommand, error->message);
  if (render::check_gl_errors("rendering") > 0 || render::gl_error_count() > 0) {
    return fail(kCommand, std::to_string(render::gl_error_count()) + " GL errors while rendering " + args.file);
  }
  if (args.timing) {
    const render::ContextInfo info = render::current_context_info();
    std::printf("timing: %s, %dx%d, %d characters, %d frames: %.3f ms/frame drawing, %.3f ms/frame readback (%s)\n",
                args.file.c_str(), width_px, height_px, static_cast<int>(placements.size()), timing.frames,
                timing.draw_ms / std::max(timing.frames, 1), timing.readback_ms / std::max(timing.frames, 1),
                info.renderer.c_str());
  }
  std::cout << args.out << "\n";
  return 0;
}

}  // namespace

void register_render(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* command = app.add_subcommand("render", "Draw a character headless (EGL) to PNG, PNG frames, GIF or MP4");
  command->add_option("file", args->file, "glTF/GLB, FBX, DAE, ... file")->required()->check(CLI::ExistingFile);
  command->add_option("--clip", args->clip, "clip name or #N (default: the first clip)");
  command->add_option("--time", args->time_s, "seconds since clip start (of the first frame)");
  auto* frames = command->add_option("--frames", args->frames, "number of frames")->check(CLI::Range(1, 100000));
  command->add_option("--fps", args->fps, "frames per second of an animation")->check(CLI::Range(0.1, 1000.0))->needs(frames);
  command->add_option("--out", args->out, "PATH.png, PATH.gif, PATH.mp4 or a folder for numbered PNGs")->required();
  command->add_option("--size", args->size, "WxH in pixels (default 960x540)");
  command->add_option("--skinning", args->skinning, "gpu (vertex shader) or cpu (runtime skin_vertices)");
  command->add_flag("--skeleton", args->skeleton, "draw bones and joints over the mesh");
  command->add_flag("!--no-grid", args->grid, "no ground grid");
  command->add_flag("--bounds", args->bounds, "draw the bounds the camera frames");
  command->add_option("--camera", args->camera, "yaw,pitch[,distance] in degrees and world units");
  command->add_option("--crowd", args->crowd, "draw N copies on a grid (for timing)")->check(CLI::Range(1, 10000));
  command->add_option("--samples", args->samples, "MSAA samples per pixel (default 4)")->check(CLI::Range(1, 16));
  command->add_flag("--timing", args->timing, "print milliseconds per frame");
  command->add_flag("--gl-debug", args->gl_debug, "KHR_debug context; GL errors fail the command");
  command->callback([args, &exit_code] { exit_code = run_render(*args); });
}

}  // namespace sinew::cli
