// sinew render FILE [--clip NAME] [--time T | --frames N --fps F] --out PATH [--size WxH]
//   [--skinning gpu|cpu|lbs|dqs[,...]] [--skeleton] [--camera yaw,pitch[,distance]] [--crowd N] [--timing]
// Draws the character headless (EGL, no display) to a PNG, a PNG sequence, a GIF or an MP4.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/render/frame_writer.hpp"
#include "sinew/render/offline_render.hpp"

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
  std::vector<std::string> clip_files;
  std::string retarget;  // --retarget with --clips-from (docs/retargeting.md)
};

// --skinning: a comma-separated list of where (gpu, the default, or cpu) and how (lbs, the
// default, or dqs), at most one of each: "dqs", "cpu", "cpu,dqs".
Result<std::pair<render::SkinningMode, SkinningMethod>> parse_skinning(const std::string& text) {
  std::pair<render::SkinningMode, SkinningMethod> out{render::SkinningMode::kGpu, SkinningMethod::kLinear};
  bool where = false, how = false;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string word = text.substr(start, comma - start);
    bool* seen = (word == "gpu" || word == "cpu") ? &where : (word == "lbs" || word == "dqs") ? &how : nullptr;
    if (seen == nullptr || *seen) {
      return Error{"--skinning takes gpu or cpu and lbs or dqs, at most one of each, comma-separated (got '" + text + "')"};
    }
    *seen = true;
    if (word == "cpu") out.first = render::SkinningMode::kCpu;
    if (word == "dqs") out.second = SkinningMethod::kDualQuaternion;
    start = comma + 1;
  }
  return out;
}

render::ModelDesc model_desc(const Asset& asset) {
  return {&asset.skeleton, asset.skins, asset.meshes, asset.materials, asset.images};
}

int run_render(const RenderArgs& args) {
  auto size = parse_size("--size", args.size, kMaxRenderSide_px);
  if (!size) return fail(kCommand, size.error().message);
  auto camera = parse_camera(args.camera);
  if (!camera) return fail(kCommand, camera.error().message);
  auto skinning = parse_skinning(args.skinning);
  if (!skinning) return fail(kCommand, skinning.error().message);
  if (auto bad = check_frames_out("--out", args.out)) return fail(kCommand, bad->message);
  if (render::frame_format_for(args.out) == render::FrameFormat::kPng && args.frames > 1) {
    return fail(kCommand, "--frames > 1 needs a .gif, .mp4 or FOLDER/ --out, not a .png");
  }
  auto asset = import_with_clips(args.file, {}, args.clip_files, args.retarget);
  if (!asset) return fail(kCommand, asset.error().message);
  for (const std::string& warning : asset->warnings) std::cerr << "sinew render: warning: " << warning << "\n";

  render::OfflineRenderSpec spec;
  if (!args.clip.empty()) {
    const auto index = find_clip_or_error(*asset, args.clip);
    if (!index) return fail(kCommand, index.error().message);
    spec.clip = &asset->clips[*index];
  } else if (!asset->clips.empty()) {
    spec.clip = &asset->clips.front();
  }
  spec.start_time_s = args.time_s;
  spec.frames = args.frames;
  spec.fps = args.fps;
  spec.width_px = size->first;
  spec.height_px = size->second;
  spec.samples = args.samples;
  spec.skinning = skinning->first;
  spec.method = skinning->second;
  spec.skeleton = args.skeleton;
  spec.grid = args.grid;
  spec.bounds = args.bounds;
  spec.yaw_deg = camera->yaw_deg;
  spec.pitch_deg = camera->pitch_deg;
  spec.distance = camera->distance;
  spec.crowd = args.crowd;
  spec.context.debug = spec.context.debug || args.gl_debug;

  ProgressLine progress("sinew render: frame", static_cast<std::size_t>(spec.frames));
  if (spec.frames > 1) spec.on_frame = [&progress](int written) { progress.update(static_cast<std::size_t>(written)); };
  auto report = render::render_offline(model_desc(*asset), spec, args.out);
  progress.finish();
  if (!report) return fail(kCommand, report.error().message);
  for (const std::string& warning : report->warnings) std::cerr << "sinew render: warning: " << warning << "\n";
  if (args.timing) {
    std::printf("timing: %s, %dx%d, %d characters, %d frames: %.3f ms/frame drawing, %.3f ms/frame readback (%s)\n",
                args.file.c_str(), spec.width_px, spec.height_px, spec.crowd, report->timed_frames,
                report->draw_ms_per_frame, report->readback_ms_per_frame, report->context.renderer.c_str());
  }
  std::cout << args.out << "\n";
  return 0;
}

}  // namespace

void register_render(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* command = app.add_subcommand("render", "Draw a character headless (EGL) to PNG, PNG frames, GIF or MP4");
  command->add_option("file", args->file, "glTF/GLB, FBX, DAE, ... file")->required();
  command->add_option("--clip", args->clip, "clip name or #N (default: the first clip)");
  command->add_option("--time", args->time_s, "seconds since clip start (of the first frame)");
  auto* frames = command->add_option("--frames", args->frames, "number of frames")->check(CLI::Range(1, 100000));
  command->add_option("--fps", args->fps, "frames per second of an animation")->check(CLI::Range(0.1, 1000.0))->needs(frames);
  command->add_option("--out", args->out, "PATH.png, PATH.gif, PATH.mp4, or FOLDER/ (trailing '/') for numbered PNGs")->required();
  command->add_option("--size", args->size, "WxH in pixels, each 1..8192 (default 960x540)");
  command->add_option("--skinning", args->skinning,
                      "where and how, comma-separated: gpu (vertex shader, default) or cpu (runtime), lbs (linear "
                      "blend, default) or dqs (dual quaternion); e.g. dqs, cpu, cpu,dqs");
  command->add_flag("--skeleton", args->skeleton, "draw bones and joints over the mesh");
  command->add_flag("!--no-grid", args->grid, "no ground grid");
  command->add_flag("--bounds", args->bounds, "draw the bounds the camera frames");
  command->add_option("--camera", args->camera, "yaw,pitch[,distance] in degrees and world units");
  command->add_option("--crowd", args->crowd, "draw N copies on a grid (for timing)")->check(CLI::Range(1, 10000));
  command->add_option("--samples", args->samples, "MSAA samples per pixel (default 4)")->check(CLI::Range(1, 16));
  command->add_flag("--timing", args->timing, "print milliseconds per frame");
  command->add_flag("--gl-debug", args->gl_debug, "KHR_debug context; GL errors fail the command");
  add_clips_from_option(*command, args->clip_files, &args->retarget);
  command->footer(
      "A progress line shows on a terminal (stderr) while frames render.\n"
      "Examples:\n"
      "  sinew render assets/Fox/Fox.glb --clip Run --frames 28 --fps 24 --out fox.gif\n"
      "  sinew render assets/CesiumMan/CesiumMan.glb --time 0.5 --out man.png --skeleton\n"
      "  sinew render examples/models/twist-cylinder.gltf --clip twist --time 1 --out twist.png --skinning dqs\n"
      "  sinew render assets/Fox/Fox.glb --clip Walk --frames 48 --out frames/   # frames/frame_0000.png ...\n"
      "  sinew render assets/PabLocomotion/skeleton.fbx --clips-from assets/PabLocomotion/locomotions.fbx \\\n"
      "      --clip run --frames 16 --out run.mp4");
  command->callback([args, &exit_code] { exit_code = run_render(*args); });
}

}  // namespace sinew::cli
