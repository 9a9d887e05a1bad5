// sinew bench FILE --clips A,B --frames N [--fps 60] [--weight 0.5] [--characters K] --json
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "blend_character.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace sinew::cli {
namespace {

struct BenchArgs {
  std::string file;
  std::string clips;
  long frames = 0;
  double fps = 60.0;
  double weight = 0.5;
  long characters = 1;
  bool json = false;
};

int run_bench(const BenchArgs& args) {
  if (args.frames < 0) return fail("bench", "--frames must be >= 0");
  if (args.characters < 1) return fail("bench", "--characters must be >= 1");
  if (!(args.fps > 0.0)) return fail("bench", "--fps must be > 0");
  if (!(args.weight >= 0.0 && args.weight <= 1.0)) return fail("bench", "--weight must be in [0, 1]");
  const std::size_t comma = args.clips.find(',');
  if (comma == std::string::npos) return fail("bench", "--clips wants two clip names: A,B");
  auto asset = import_asset(args.file);
  if (!asset) return fail("bench", asset.error().message);
  const std::string names[2] = {args.clips.substr(0, comma), args.clips.substr(comma + 1)};
  const Clip* clips[2];
  for (int i = 0; i < 2; ++i) {
    const auto index = find_clip_or_error(*asset, names[i]);
    if (!index) return fail("bench", index.error().message);
    clips[i] = &asset->clips[*index];
  }
  std::vector<BlendCharacter> characters;
  characters.reserve(static_cast<std::size_t>(args.characters));
  for (long k = 0; k < args.characters; ++k) {
    characters.emplace_back(*asset, *clips[0], *clips[1], static_cast<float>(args.weight), 0.037 * static_cast<double>(k));
  }
  const double dt_s = 1.0 / args.fps;
  const auto start = std::chrono::steady_clock::now();
  for (long f = 0; f < args.frames; ++f) {
    for (BlendCharacter& c : characters) c.update(dt_s);
  }
  const auto stop = std::chrono::steady_clock::now();
  const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
  const double frames = static_cast<double>(args.frames);
  const double per_frame = args.frames > 0 ? ns / frames : 0.0;
  const double per_character_frame = per_frame / static_cast<double>(args.characters);
  // Keep the result observable so the work cannot be optimised away.
  volatile float sink = characters.front().model().back()[3][0];
  (void)sink;
  nlohmann::json out = {{"frames", args.frames},
                        {"characters", args.characters},
                        {"joints", asset->skeleton.joint_count()},
                        {"ns_per_frame", per_frame},
                        {"ns_per_character_frame", per_character_frame}};
  if (args.json) {
    std::cout << dump_json(out) << "\n";
  } else {
    std::cout << args.frames << " frames x " << args.characters << " characters, " << asset->skeleton.joint_count()
              << " joints: " << per_character_frame << " ns per character-frame\n";
  }
  return 0;
}

}  // namespace

void register_bench(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the per-character frame: sample two clips, blend, local-to-model, skinning palette");
  cmd->add_option("FILE", args->file, "Model file")->required();
  cmd->add_option("--clips", args->clips, "Two clips to blend: A,B")->required();
  cmd->add_option("--frames", args->frames, "Frames to run")->required();
  cmd->add_option("--fps", args->fps, "Frames per second (dt = 1/fps)");
  cmd->add_option("--weight", args->weight, "Blend weight of the second clip, 0..1");
  cmd->add_option("--characters", args->characters, "Characters updated per frame");
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args, &exit_code] { exit_code = run_bench(*args); });
}

}  // namespace sinew::cli
