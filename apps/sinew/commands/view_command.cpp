// sinew view FILE [--clip NAME] [--frames N --screenshot PATH] [--fallback-out PATH]: the
// interactive viewer, or without a display a headless render of the clip to a file.
// sinew view GRAPH.json [--keys T:KEY,...] [--travel-per-speed X] ...: the same viewer on the
// graph's character as a keyboard-driven scene actor (view_graph.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/render/frame_writer.hpp"
#include "sinew/render/offline_render.hpp"
#include "sinew/render/viewer.hpp"
#ifdef SINEW_HAVE_GRAPH_VIEW
#include "view_graph.hpp"
#endif
#ifdef SINEW_HAVE_GRAPH_EDIT
#include "edit_app.hpp"
#endif

namespace sinew::cli {
namespace {

constexpr std::string_view kCommand = "view";

struct ViewArgs {
  std::string file;
  std::string clip;
  int frames = 0;
  std::string screenshot;
  std::string size = "1280x720";
  std::string joint;
  std::string skinning = "lbs";  // lbs or dqs at start (Q toggles)
  std::string fallback_out;
  std::string keys;               // graphs only
  double travel_per_speed = 1.0;  // graphs only
  double walk_speed_mps = 1.5;    // graphs only
  double run_speed_mps = 3.0;     // graphs only
  std::string debugger_json;      // graphs only
  std::string ground;             // graphs only
  bool edit = false;              // graphs only: the editor (sinew edit) instead
  std::vector<std::string> clip_files;  // asset files only
  std::string retarget;  // --retarget with --clips-from (docs/retargeting.md)
};

// A graph file rather than an asset: by the extension (.json; glTF text files are .gltf).
bool is_graph_file(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

bool display_available() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
}

// No window possible: the clip (one loop at 24 fps, at most 10 s) to `out` instead, headless.
int render_instead(const Asset& asset, std::optional<std::size_t> clip, const std::string& out,
                   const std::string& why) {
  render::OfflineRenderSpec spec;
  if (!asset.clips.empty()) spec.clip = &asset.clips[clip.value_or(0)];
  if (spec.clip != nullptr && render::frame_format_for(out) != render::FrameFormat::kPng) {
    spec.fps = 24.0;
    spec.frames = std::clamp(static_cast<int>(std::lround(static_cast<double>(spec.clip->duration_s()) * spec.fps)), 1, 240);
  }
  spec.width_px = 640;
  spec.height_px = 360;
  auto report = render::render_offline({&asset.skeleton, asset.skins, asset.meshes, asset.materials, asset.images}, spec, out);
  if (!report) return fail(kCommand, why + "; rendering to " + out + " failed too: " + report.error().message);
  std::cerr << "sinew view: " << why << "; rendered to a file instead\n";
  std::cout << out << "\n";
  return 0;
}

int run_view(const ViewArgs& args) {
  const auto size = parse_size("--size", args.size, kMaxRenderSide_px);
  if (!size) return fail(kCommand, size.error().message);
  const auto [width_px, height_px] = *size;
  if (!args.screenshot.empty() && args.frames <= 0) return fail(kCommand, "--screenshot needs --frames N");
  if (args.skinning != "lbs" && args.skinning != "dqs") {
    return fail(kCommand, "--skinning is lbs (linear blend) or dqs (dual quaternion), got '" + args.skinning + "'");
  }
  if (!args.fallback_out.empty()) {
    if (auto bad = check_frames_out("--fallback-out", args.fallback_out)) return fail(kCommand, bad->message);
  }
  if (is_graph_file(args.file)) {
    if (!args.clip.empty()) return fail(kCommand, "--clip is for asset files; a graph chooses its own clips");
    if (!args.clip_files.empty()) {
      return fail(kCommand, "--clips-from is for asset files; a graph names its clip files in its \"clips_from\" list");
    }
#ifdef SINEW_HAVE_GRAPH_VIEW
    render::ViewerOptions options;
    options.frames = args.frames;
    options.screenshot = args.screenshot;
    options.selected_joint = args.joint;
    options.dual_quaternion = args.skinning == "dqs";
    options.width_px = width_px;
    options.height_px = height_px;
#ifdef SINEW_HAVE_GRAPH_EDIT
    if (args.edit) return run_graph_edit(args.file, "", options);
#endif
    return run_graph_view({args.file, args.keys, args.travel_per_speed, args.fallback_out, args.walk_speed_mps,
                           args.run_speed_mps, args.debugger_json, args.ground},
                          options);
#else
    return fail(kCommand, args.file + ": viewing a graph needs the graph and scene modules, and this sinew was built without them");
#endif
  }
  if (!args.keys.empty()) return fail(kCommand, "--keys is for graph files (.json)");
  if (!args.debugger_json.empty()) return fail(kCommand, "--debugger-json is for graph files (.json)");
  if (!args.ground.empty()) return fail(kCommand, "--ground is for graph files (.json)");
  auto asset = import_with_clips(args.file, {}, args.clip_files, args.retarget);
  if (!asset) return fail(kCommand, asset.error().message);
  for (const std::string& warning : asset->warnings) std::cerr << "sinew view: warning: " << warning << "\n";

  render::ViewerScene scene;
  scene.title = std::filesystem::path(args.file).filename().string();
  scene.model = {&asset->skeleton, asset->skins, asset->meshes, asset->materials, asset->images};
  scene.clips = asset->clips;
  for (std::size_t c = 0; c < asset->clips.size(); ++c) scene.clip_labels.push_back(asset->clip_label(c));
  render::ViewerOptions options;
  if (!args.clip.empty()) {
    const auto index = find_clip_or_error(*asset, args.clip);
    if (!index) return fail(kCommand, index.error().message);
    options.clip = *index;
  }
  options.frames = args.frames;
  options.screenshot = args.screenshot;
  options.selected_joint = args.joint;
  options.dual_quaternion = args.skinning == "dqs";
  options.width_px = width_px;
  options.height_px = height_px;
  if (!args.fallback_out.empty() && !display_available()) {
    return render_instead(*asset, options.clip, args.fallback_out, "no display (DISPLAY and WAYLAND_DISPLAY unset)");
  }
  auto result = render::run_viewer(scene, options);
  if (!result && !args.fallback_out.empty()) {
    return render_instead(*asset, options.clip, args.fallback_out, result.error().message);
  }
  if (!result) return fail(kCommand, result.error().message);
  if (!args.screenshot.empty()) std::cout << args.screenshot << "\n";
  return *result;
}

}  // namespace

void register_view(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* command = app.add_subcommand(
      "view",
      "Open a window on a character: clips, time line, skeleton, joint transforms.\n"
      "Given an animation graph (a .json file, docs/graph-format.md) it opens the graph's character as a\n"
      "keyboard-driven actor instead: W/S or Up/Down walk and brake, A/D or Left/Right turn, Shift runs,\n"
      "Space jumps, 1/2 wave/punch; the panel shows the state machine live and edits the parameters,\n"
      "and the graph debugger window draws the machines as a node diagram, logs transitions and\n"
      "rewinds the last 600 frames (P pauses and resumes, [ ] step back and forward).\n"
      "With --frames N it prints 'state: NAME', 'speed: M/S' and 'states: NAME@T ...' when it ends.");
  command->add_option("file", args->file, "glTF/GLB, FBX, DAE, ... file, or a graph .json")->required();
  command->add_option("--clip", args->clip, "clip name or #N to start with");
  command->add_option("--frames", args->frames, "run N frames at 1/60 s steps, then exit")->check(CLI::Range(1, 1000000));
  command->add_option("--screenshot", args->screenshot, "PNG of the last frame (with --frames)");
  command->add_option("--size", args->size, "window WxH in pixels, each 1..8192 (default 1280x720)");
  command->add_option("--joint", args->joint, "joint to select in the tree at start");
  command->add_option("--skinning", args->skinning,
                      "lbs (linear blend, default) or dqs (dual quaternion) at start; Q or the panel switches");
  command->add_option("--fallback-out", args->fallback_out,
                      "without a display, render the clip (a graph: the driven run) headless to this "
                      "PNG/GIF/MP4/folder instead");
  command->add_option("--keys", args->keys,
                      "graphs: keys held by script, 'T:KEY' presses and 'T:-KEY' releases at T seconds, "
                      "comma-separated; KEY is W A S D UP DOWN LEFT RIGHT SHIFT SPACE 1 2 P [ ] "
                      "(e.g. --frames 150 --keys 0.1:W,1:SHIFT)");
  command->add_option("--travel-per-speed", args->travel_per_speed,
                      "graphs: world units the actor moves per m/s of speed (default 1; about 2.2 keeps "
                      "RobotExpressive's walking feet planted)");
  command->add_option("--walk-speed", args->walk_speed_mps, "graphs: the speed parameter W asks for, m/s (default 1.5)");
  command->add_option("--run-speed", args->run_speed_mps,
                      "graphs: the speed W with Shift asks for, m/s (default 3; 5 runs the PAB biped)");
  command->add_flag("--edit", args->edit, "graphs: open the graph in the editor (sinew edit, docs/editor.md)");
  command->add_option("--ground", args->ground,
                      "graphs: a ground file (steps and ramps in metres, docs/scene.md \"Terrain\") to walk on");
  command->add_option("--debugger-json", args->debugger_json,
                      "graphs: when the window closes, write the graph debugger's state (diagram boxes in "
                      "window pixels, active states, rewind, event log) to this JSON file");
  add_clips_from_option(*command, args->clip_files, &args->retarget);
  command->footer(
      "Examples:\n"
      "  sinew view assets/CesiumMan/CesiumMan.glb\n"
      "  sinew view assets/Fox/Fox.glb --clip Run --frames 60 --screenshot fox.png\n"
      "  sinew view assets/PabLocomotion/skeleton.fbx --clips-from assets/PabLocomotion/locomotions.fbx --clip walk\n"
      "  sinew view examples/robot-locomotion.json --frames 150 --keys 0.1:W,1:SHIFT --fallback-out robot.gif");
  command->callback([args, &exit_code] { exit_code = run_view(*args); });
}

}  // namespace sinew::cli
