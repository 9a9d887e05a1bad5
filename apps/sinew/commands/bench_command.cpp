// sinew bench FILE --clips A,B --frames N [--fps 60] [--weight 0.5] [--characters K] [--threads T]
//                  [--keys reduced|raw] [--unit M] [--random] [--compressed] [--draw [--draw-separate]] --json
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "blend_character.hpp"
#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/import/native_compressed.hpp"
#include "sinew/parallel/pool.hpp"
#include "sinew/offline/key_reduction.hpp"
#ifdef SINEW_HAVE_RENDER
#include "bench_draw.hpp"
#endif

namespace sinew::cli {
namespace {

// CPU time of every thread of the process so far, in ns.
double process_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

struct BenchArgs {
  std::string file;
  std::string clips;
  long frames = 0;
  double fps = 60.0;
  double weight = 0.5;
  long characters = 1;
  long threads = 0;  // 0: every hardware thread
  std::optional<std::string> keys;  // unset: reduced for a model file, as written for a .sinew file
  float unit_m = 1.0f;               // the length of one unit of FILE, in metres (for --keys reduced)
  bool random = false;
  bool compressed = false;  // sample the file's compressed clips (kind-7 sections) instead of its clips
  bool draw = false;
  bool draw_separate = false;
  bool json = false;
};

// The timed crowd of characters sampling clips `a` and `b` (Clip or CompressedClip); `raw_a` is
// clip A's keys, for --draw's layout.
template <class ClipT>
int time_crowd(const BenchArgs& args, const Asset& asset, const ClipT& a, const ClipT& b, const Clip& raw_a,
               const nlohmann::json& keys) {
  using Character = BasicBlendCharacter<ClipT>;
  parallel::Pool pool(static_cast<std::size_t>(args.threads));
  std::vector<Character> characters;
  characters.reserve(static_cast<std::size_t>(args.characters));
  for (long k = 0; k < args.characters; ++k) {
    characters.emplace_back(asset, a, b, static_cast<float>(args.weight), 0.037 * static_cast<double>(k),
                            static_cast<std::uint32_t>(k + 1));
  }
  std::vector<BlendScratch> scratch;
  scratch.reserve(pool.threads());
  for (std::size_t t = 0; t < pool.threads(); ++t) scratch.emplace_back(asset.skeleton);

#ifdef SINEW_HAVE_RENDER
  std::unique_ptr<BenchDraw> drawer;
  std::vector<BenchDrawFrame> drawn;
  if (args.draw || args.draw_separate) {
    BenchDrawOptions options;
    options.separate = args.draw_separate;
    auto made = BenchDraw::create(asset, raw_a, characters.size(), options);
    if (!made) return fail("bench", "--draw: " + made.error().message);
    drawer = std::move(*made);
    drawer->draw(std::span<const Character>(characters));  // warm-up: the driver's first-use work, not timed
    drawn.reserve(static_cast<std::size_t>(args.frames));
  }
#else
  (void)raw_a;
  if (args.draw || args.draw_separate) return fail("bench", "--draw needs a build with the renderer");
#endif
  std::chrono::steady_clock::duration drawing{0};

  const double dt_s = 1.0 / args.fps;
  constexpr std::size_t kGrain = 16;  // characters per task at least (~10 us of work for the Fox)
  auto forward = [&](std::size_t begin, std::size_t end) {
    BlendScratch& s = scratch[parallel::Pool::thread_index()];
    for (std::size_t k = begin; k < end; ++k) characters[k].update(dt_s, s);
  };
  auto random = [&](std::size_t begin, std::size_t end) {
    BlendScratch& s = scratch[parallel::Pool::thread_index()];
    for (std::size_t k = begin; k < end; ++k) characters[k].update_random(s);
  };
  const double cpu_start_ns = process_cpu_ns();
  const auto start = std::chrono::steady_clock::now();
  for (long f = 0; f < args.frames; ++f) {
    if (args.random) {
      pool.for_ranges(characters.size(), kGrain, random);
    } else {
      pool.for_ranges(characters.size(), kGrain, forward);
    }
#ifdef SINEW_HAVE_RENDER
    if (drawer != nullptr) {
      const auto before = std::chrono::steady_clock::now();
      drawn.push_back(drawer->draw(std::span<const Character>(characters)));
      drawing += std::chrono::steady_clock::now() - before;
    }
#endif
  }
  const auto stop = std::chrono::steady_clock::now();
  const double cpu_ns = process_cpu_ns() - cpu_start_ns;
  const double ns = std::chrono::duration<double, std::nano>(stop - start - drawing).count();
  const double frames = static_cast<double>(args.frames);
  const double per_frame = args.frames > 0 ? ns / frames : 0.0;
  const double per_character_frame = per_frame / static_cast<double>(args.characters);
  // Keep the result observable so the work cannot be optimised away.
  if (!characters.front().palettes().empty()) {
    volatile float sink = characters.front().palettes().back()[3][0];
    (void)sink;
  }
  nlohmann::json out = {{"frames", args.frames},
                        {"characters", args.characters},
                        {"joints", asset.skeleton.joint_count()},
                        {"threads", pool.threads()},
                        {"mode", args.random ? "random" : "forward"},
                        {"clips", args.compressed ? "compressed" : "raw"},
                        {"keys", keys},
                        {"state_bytes_per_character", characters.front().state_bytes()},
                        {"scratch_bytes_per_thread", scratch.front().bytes()},
                        {"ns_per_frame", per_frame},
                        {"ns_per_character_frame", per_character_frame}};
  // CPU time of all threads over the timed loop (with --draw, the drawing's included): on a
  // machine shared with other work, CPU time per character-frame at 1 and N threads tells how
  // much the parallel loop adds (N x cpu(1) / cpu(N) is the speedup N free cores would give).
  if (args.frames > 0 && !(args.draw || args.draw_separate)) {
    out["cpu_ns_per_character_frame"] = cpu_ns / frames / static_cast<double>(args.characters);
  }
#ifdef SINEW_HAVE_RENDER
  if (drawer != nullptr && !drawn.empty()) {
    std::vector<double> ms;
    for (const BenchDrawFrame& f : drawn) ms.push_back(f.ms);
    std::sort(ms.begin(), ms.end());
    double sum = 0.0;
    for (double m : ms) sum += m;
    out["draw"] = {{"mode", args.draw_separate ? "separate" : "instanced"},
                   {"renderer", drawer->renderer_name()},
                   {"width", BenchDrawOptions{}.width_px},
                   {"height", BenchDrawOptions{}.height_px},
                   {"draw_calls_per_frame", drawn.back().draw_calls},
                   {"ms_per_frame_median", ms[ms.size() / 2]},
                   {"ms_per_frame_mean", sum / static_cast<double>(ms.size())},
                   {"ms_per_frame_min", ms.front()}};
  }
#endif
  if (args.json) {
    std::cout << dump_json(out) << "\n";
  } else {
    std::cout << args.frames << " frames x " << args.characters << " characters, " << asset.skeleton.joint_count()
              << " joints, " << pool.threads() << " threads, keys " << keys["mode"].get<std::string>()
              << (args.random ? ", random times" : "") << (args.compressed ? ", compressed clips" : "") << ": "
              << per_character_frame << " ns per character-frame, " << characters.front().state_bytes()
              << " bytes per character\n";
  }
  return 0;
}


int run_bench(const BenchArgs& args) {
  if (args.frames < 0) return fail("bench", "--frames must be >= 0");
  if (args.characters < 1) return fail("bench", "--characters must be >= 1");
  if (args.threads < 0) return fail("bench", "--threads must be >= 0 (0: every hardware thread)");
  if (!(args.fps > 0.0)) return fail("bench", "--fps must be > 0");
  if (!(args.weight >= 0.0 && args.weight <= 1.0)) return fail("bench", "--weight must be in [0, 1]");
  const std::size_t comma = args.clips.find(',');
  if (comma == std::string::npos) return fail("bench", "--clips wants two clip names: A,B");
  // The keys: reduced by default for a model file, as written for a .sinew file (checked before
  // the file is read).
  const bool native = std::filesystem::path(args.file).extension() == ".sinew";
  if (args.compressed && args.keys) return fail("bench", "--keys and --compressed: the compressed clips are sampled as written");
  if (native && args.keys) {
    return fail("bench", args.file + ": a .sinew file's clips are sampled as written (--keys is for model files; "
                                     "choose the keys with sinew convert --keys)");
  }
  const std::string mode = args.compressed ? "compressed" : native ? "as written" : args.keys.value_or("reduced");
  if (mode != "compressed" && mode != "as written" && mode != "reduced" && mode != "raw") {
    return fail("bench", "--keys must be reduced or raw, not '" + mode + "'");
  }
  if (!(args.unit_m > 0.0f) || !std::isfinite(args.unit_m)) return fail("bench", "--unit must be a positive number of metres");
  auto asset = import_asset(args.file);
  if (!asset) return fail("bench", asset.error().message);
  const std::string names[2] = {args.clips.substr(0, comma), args.clips.substr(comma + 1)};
  std::size_t indices[2];
  for (int i = 0; i < 2; ++i) {
    const auto index = find_clip_or_error(*asset, names[i]);
    if (!index) return fail("bench", index.error().message);
    indices[i] = *index;
  }
  if (!args.compressed) {
    nlohmann::json keys = {{"mode", mode}};
    if (mode == "reduced") {
      // What sinew convert's default gives (and ozz's gltf2ozz, by default): 1 mm at 10 cm, in the file's unit.
      const KeyReductionSettings defaults;
      const KeyReductionSettings settings{defaults.tolerance_m / args.unit_m, defaults.virtual_vertex_distance_m / args.unit_m};
      keys["tolerance_m"] = defaults.tolerance_m;
      keys["virtual_vertex_distance_m"] = defaults.virtual_vertex_distance_m;
      keys["unit_m"] = args.unit_m;
      for (int i = 0; i < 2; ++i) {
        if (i == 1 && indices[1] == indices[0]) break;  // A,A: reduced once
        Clip& clip = asset->clips[indices[i]];
        auto reduced = reduce_keys(asset->skeleton, asset->skeleton.rest_local(), clip, settings);
        if (!reduced) return fail("bench", args.file + ": clip '" + asset->clip_label(indices[i]) + "': " + reduced.error().message);
        clip = std::move(reduced->clip);
      }
    }
    keys["key_counts"] = {asset->clips[indices[0]].key_count(), asset->clips[indices[1]].key_count()};
    return time_crowd(args, *asset, asset->clips[indices[0]], asset->clips[indices[1]], asset->clips[indices[0]], keys);
  }
  // The file's kind-7 sections (sinew convert --keys compressed), matched to its clips.
  const std::string hint = " (write them with: sinew convert IN OUT.sinew --keys compressed)";
  if (!native) {
    return fail("bench", args.file + ": --compressed reads the compressed clips of a .sinew file" + hint);
  }
  const auto compressed = load_compressed_clips(args.file, *asset);
  if (!compressed) return fail("bench", compressed.error().message);
  const CompressedClip* twins[2];
  for (int i = 0; i < 2; ++i) {
    twins[i] = compressed->twin_of(indices[i]);
    if (twins[i] == nullptr) {
      return fail("bench", args.file + ": clip '" + asset->clip_label(indices[i]) + "' has no compressed twin (no kind-7 section" +
                               (compressed->clips.empty() ? " in the file" : "; the compressor kept it raw") + ")" + hint);
    }
  }
  return time_crowd(args, *asset, *twins[0], *twins[1], asset->clips[indices[0]], nlohmann::json{{"mode", mode}});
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
  cmd->add_option("--threads", args->threads, "Threads updating the characters (default 0: every hardware thread)");
  cmd->add_option("--keys", args->keys,
                  "Keys of a model file's clips: reduced (the default: error-bounded reduction on load, 1 mm at 10 cm as "
                  "sinew convert and ozz's gltf2ozz do by default) or raw (every key); a .sinew file's clips are sampled as written");
  cmd->add_option("--unit", args->unit_m, "Length of one unit of FILE in metres, for --keys reduced (0.01 for centimetres; default 1, as glTF)");
  cmd->add_flag("--random", args->random, "Sample both clips at random times every frame (random access)");
  cmd->add_flag("--compressed", args->compressed,
                "Sample the clips' compressed twins: FILE is a .sinew file from sinew convert --keys compressed");
  cmd->add_flag("--draw", args->draw,
                "Also draw the crowd every frame, headless at 1280x720: one instanced draw per submesh (timed apart)");
  cmd->add_flag("--draw-separate", args->draw_separate, "Like --draw, with one draw per character and submesh");
  cmd->add_flag("--json", args->json, "Print JSON");
  cmd->callback([args, &exit_code] { exit_code = run_bench(*args); });
}

}  // namespace sinew::cli
