// sinew convert IN OUT.sinew [--keys raw|reduced|compressed] [--tolerance M] [--distance M] [--report] [--json]:
// any model file to the native format, its clips with every key or with error-bounded key
// reduction (docs/clip-formats.md).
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
#include "sinew/import/native.hpp"
#include "sinew/offline/clip_compressor.hpp"
#include "sinew/offline/key_reduction.hpp"
#include "sinew/runtime/clip_error.hpp"
#include "sinew/runtime/compressed_clip.hpp"

namespace sinew::cli {
namespace {

struct ConvertArgs {
  std::string input;
  std::string output;
  std::string keys = "reduced";
  // Unset: the mode's default (reduced: 1 mm at 10 cm, ozz's; compressed: 0.01 cm at 3 cm, ACL's).
  std::optional<float> tolerance_m;
  std::optional<float> distance_m;
  float unit_m = 1.0f;  // the length of one unit of the file, in metres
  bool no_meshes = false;
  bool report = false;
  bool json = false;
  bool all_nodes = false;
  int repeats = 5;
};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Bytes of a clip's keys as raw floats: times plus values (3 floats per vec3, 4 per quaternion).
std::size_t key_bytes(const Clip& clip) {
  return 4 * (clip.times().size() + 3 * clip.vec3_values().size() + 4 * clip.quat_values().size() + clip.weight_values().size());
}

struct ClipReport {
  std::string name;
  std::size_t keys_before = 0, keys_after = 0, bytes_before = 0, bytes_after = 0;
  ClipError error;  // of the clip read back from OUT against the source (compressed: the compressor's)
  bool measured = false;  // error already known (compressed clips: measured on the compressed samples)
  std::size_t raw_pose_bytes = 0;  // compressed: ACL's raw size (raw_pose_bytes)
  int passes = 0;
  double reduce_seconds = 0;
};

int run_convert(const ConvertArgs& args) {
  const bool reduce = args.keys == "reduced";
  const bool compress = args.keys == "compressed";
  if (!reduce && !compress && args.keys != "raw") {
    return fail("convert", "--keys must be raw, reduced or compressed, not '" + args.keys + "'");
  }
  if (!(args.unit_m > 0.0f) || !std::isfinite(args.unit_m)) return fail("convert", "--unit must be a positive number of metres");
  // The reduction works in the file's unit; the report speaks metres.
  const float tolerance_m = args.tolerance_m.value_or(compress ? CompressionSettings{}.tolerance : KeyReductionSettings{}.tolerance_m);
  const float distance_m = args.distance_m.value_or(compress ? CompressionSettings{}.virtual_vertex_distance
                                                             : KeyReductionSettings{}.virtual_vertex_distance_m);
  if (!(tolerance_m > 0.0f) || !std::isfinite(tolerance_m)) return fail("convert", "--tolerance must be a positive number of metres");
  if (!(distance_m > 0.0f) || !std::isfinite(distance_m)) return fail("convert", "--distance must be a positive number of metres");
  const KeyReductionSettings settings{tolerance_m / args.unit_m, distance_m / args.unit_m};
  const double unit = args.unit_m;
  ImportOptions options;
  options.all_nodes = args.all_nodes;
  const auto import_start = Clock::now();
  Result<Asset> imported = import_asset(args.input, options);
  std::vector<double> imports = {seconds_since(import_start)};
  if (!imported) return fail("convert", imported.error().message);
  // The import timed again for the report (median of --repeat), against the load of OUT below.
  for (int i = 1; (args.report || args.json) && i < args.repeats; ++i) {
    const auto start = Clock::now();
    const Result<Asset> again = import_asset(args.input, options);
    imports.push_back(seconds_since(start));
  }
  std::sort(imports.begin(), imports.end());
  const double import_seconds = imports[imports.size() / 2];
  Asset& source = *imported;

  Asset out_asset;
  out_asset.source = source.source;
  out_asset.skeleton = source.skeleton;
  out_asset.joint_node = source.joint_node;
  out_asset.is_skin_joint = source.is_skin_joint;
  out_asset.skins = source.skins;
  out_asset.meshes = source.meshes;
  out_asset.materials = source.materials;
  out_asset.images = source.images;
  NativeWriteOptions write_options;
  write_options.meshes = !args.no_meshes;
  std::vector<ClipReport> reports;
  const auto rest = source.skeleton.rest_local();
  for (std::size_t c = 0; c < source.clips.size(); ++c) {
    const Clip& clip = source.clips[c];
    ClipReport rep{source.clip_label(c), clip.key_count(), clip.key_count(), key_bytes(clip), key_bytes(clip), {}, 0, 0};
    if (compress) {
      // A kind-7 section with the compressed blob (what the runtime samples), and as the clip
      // section the blob decompressed (one LINEAR key per sample), which every command reads.
      CompressionSettings cs;
      cs.tolerance = settings.tolerance_m;
      cs.virtual_vertex_distance = settings.virtual_vertex_distance_m;
      const auto start = Clock::now();
      CompressionReport report;
      Result<CompressedClip> compressed = compress_clip(source.skeleton, clip, cs, &report);
      rep.reduce_seconds = seconds_since(start);
      Result<Clip> decompressed = compressed ? decompress_clip(*compressed) : Result<Clip>(compressed.error());
      if (!decompressed) {
        std::cerr << "sinew convert: " << args.input << ": " << decompressed.error().message << "; clip kept raw\n";
        out_asset.clips.push_back(clip);
        write_options.clip_origins.push_back({});
      } else {
        rep.bytes_after = compressed->bytes().size();
        rep.error = report.error;
        rep.measured = true;
        rep.raw_pose_bytes = report.raw_pose_bytes;
        write_options.extra_sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kCompressedClip),
                                                {compressed->bytes().begin(), compressed->bytes().end()}});
        out_asset.clips.push_back(std::move(decompressed.value()));
        write_options.clip_origins.push_back({});
      }
    } else if (reduce) {
      const auto start = Clock::now();
      Result<KeyReduction> r = reduce_keys(source.skeleton, rest, clip, settings);
      rep.reduce_seconds = seconds_since(start);
      if (!r) return fail("convert", args.input + ": " + r.error().message);
      rep.keys_after = r->keys_after;
      rep.bytes_after = key_bytes(r->clip);
      rep.passes = r->passes;
      out_asset.clips.push_back(std::move(r->clip));
      write_options.clip_origins.push_back({true, settings.tolerance_m, settings.virtual_vertex_distance_m});
    } else {
      out_asset.clips.push_back(clip);
      write_options.clip_origins.push_back({});
    }
    reports.push_back(std::move(rep));
  }
  const auto write_start = Clock::now();
  Result<std::size_t> written = write_native(args.output, out_asset, write_options);
  const double write_seconds = seconds_since(write_start);
  if (!written) return fail("convert", written.error().message);

  if (!args.report && !args.json) {
    std::cout << "wrote " << args.output << " (" << *written << " bytes, " << out_asset.clips.size() << " clips, keys " << args.keys << ")\n";
    return 0;
  }
  // The file read back, its clips measured against the source (the error a user of OUT gets),
  // and the load timed (median of a few reads) against the import above.
  std::vector<double> loads;
  Result<Asset> loaded = Error{""};
  for (int i = 0; i < std::max(1, args.repeats); ++i) {
    const auto start = Clock::now();
    loaded = import_asset(args.output);
    loads.push_back(seconds_since(start));
    if (!loaded) return fail("convert", "reading back: " + loaded.error().message);
  }
  std::sort(loads.begin(), loads.end());
  const double load_seconds = loads[loads.size() / 2];
  std::size_t keys_before = 0, keys_after = 0, bytes_before = 0, bytes_after = 0;
  float max_error = 0, max_p99 = 0;
  for (std::size_t c = 0; c < reports.size(); ++c) {
    const Clip& clip = source.clips[c];
    if (!reports[c].measured) {
      reports[c].error = measure_clip_error(source.skeleton, rest, clip, clip_pose_sampler(loaded->clips[c], rest),
                                            settings.virtual_vertex_distance_m, error_sample_times(clip));
    }
    keys_before += reports[c].keys_before;
    keys_after += reports[c].keys_after;
    bytes_before += reports[c].bytes_before;
    bytes_after += reports[c].bytes_after;
    reports[c].error.max_m = static_cast<float>(static_cast<double>(reports[c].error.max_m) * unit);
    reports[c].error.p99_m = static_cast<float>(static_cast<double>(reports[c].error.p99_m) * unit);
    max_error = std::max(max_error, reports[c].error.max_m);
    max_p99 = std::max(max_p99, reports[c].error.p99_m);
  }
  auto ratio = [](std::size_t a, std::size_t b) { return b == 0 ? 1.0 : static_cast<double>(a) / static_cast<double>(b); };
  if (args.json) {
    nlohmann::json clips = nlohmann::json::array();
    for (const ClipReport& r : reports) {
      clips.push_back({{"name", r.name}, {"keys_before", r.keys_before}, {"keys_after", r.keys_after},
                       {"ratio", ratio(r.bytes_before, r.bytes_after)}, {"max_error_m", r.error.max_m},
                       {"pose_ratio", compress && r.raw_pose_bytes > 0 ? nlohmann::json(ratio(r.raw_pose_bytes, r.bytes_after)) : nlohmann::json(nullptr)},
                       {"p99_error_m", r.error.p99_m},
                       {"worst_joint", r.error.worst_joint == kNoJoint ? nlohmann::json(nullptr)
                                                                       : nlohmann::json(source.skeleton.names()[static_cast<std::size_t>(r.error.worst_joint)])},
                       {"worst_time_s", r.error.worst_time_s}, {"error_samples", r.error.sample_count},
                       {"passes", r.passes}, {"reduce_seconds", r.reduce_seconds}});
    }
    const nlohmann::json doc = {
        {"input", args.input}, {"output", args.output}, {"bytes", *written}, {"keys", args.keys},
        {"tolerance_m", tolerance_m}, {"virtual_vertex_distance_m", distance_m}, {"unit_m", args.unit_m},
        {"keys_before", keys_before}, {"keys_after", keys_after}, {"ratio", ratio(bytes_before, bytes_after)},
        {"max_error_m", max_error}, {"p99_error_m", max_p99},
        {"import_seconds", import_seconds}, {"write_seconds", write_seconds}, {"load_seconds", load_seconds},
        {"load_speedup", load_seconds > 0 ? import_seconds / load_seconds : 0.0}, {"clips", clips}};
    std::cout << dump_json(doc, 2) << "\n";
    return 0;
  }
  std::printf("%s -> %s: %zu bytes, keys %s", args.input.c_str(), args.output.c_str(), *written, args.keys.c_str());
  if (reduce || compress) std::printf(" (tolerance %g m at %g m)", static_cast<double>(tolerance_m), static_cast<double>(distance_m));
  if (args.unit_m != 1.0f) std::printf(", 1 file unit = %g m", unit);
  std::printf("\n%-24s %10s %10s %7s %12s %12s %8s%s\n", "clip", "keys", "kept", "ratio", "max err (m)", "p99 err (m)", "time (s)",
              compress ? "  ACL ratio (40 B per joint and sample)" : "");
  for (const ClipReport& r : reports) {
    std::printf("%-24s %10zu %10zu %6.2f:1 %12.3g %12.3g %8.3f", r.name.c_str(), r.keys_before, r.keys_after,
                ratio(r.bytes_before, r.bytes_after), static_cast<double>(r.error.max_m), static_cast<double>(r.error.p99_m), r.reduce_seconds);
    if (compress && r.raw_pose_bytes > 0) std::printf("  %6.2f:1", ratio(r.raw_pose_bytes, r.bytes_after));
    std::printf("\n");
  }
  std::printf("%-24s %10zu %10zu %6.2f:1 %12.3g %12.3g\n", "all", keys_before, keys_after, ratio(bytes_before, bytes_after),
              static_cast<double>(max_error), static_cast<double>(max_p99));
  std::printf("import %.6f s, load %.6f s (medians of %zu): load %.1fx faster; write %.6f s\n", import_seconds,
              load_seconds, loads.size(), load_seconds > 0 ? import_seconds / load_seconds : 0.0, write_seconds);
  return 0;
}

}  // namespace

void register_convert(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "Write a model as a native .sinew file, its clips raw or key-reduced");
  cmd->add_option("IN", args->input, "Model file (.glb, .gltf, .fbx, .dae, .bvh, .sinew, ...)")->required();
  cmd->add_option("OUT", args->output, "The .sinew file to write")->required();
  cmd->add_option("--keys", args->keys, "raw (every key), reduced (error-bounded key reduction; the default) or compressed (docs/clip-formats.md, Compressed clips: kind-7 sections, the clips decompressed for the tools)");
  cmd->add_option("--tolerance", args->tolerance_m, "Largest virtual-vertex error, in metres (default: reduced 0.001, compressed 0.0001)");
  cmd->add_option("--distance", args->distance_m, "Distance of the virtual vertices from each joint, in metres (default: reduced 0.1, compressed 0.03)");
  cmd->add_option("--unit", args->unit_m, "Length of one unit of IN in metres (0.01 for centimetres; default 1, as glTF)");
  cmd->add_flag("--no-meshes", args->no_meshes, "Write the skeleton and clips only (no skins, meshes, materials, images)");
  cmd->add_flag("--report", args->report, "Print keys kept, ratio, max and 99th-percentile error per clip, and times");
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_flag("--all-nodes", args->all_nodes, "glTF: make every node a joint");
  cmd->add_option("--repeat", args->repeats, "Imports of IN and loads of OUT timed for the report (medians; default 5)")
      ->check(CLI::Range(1, 1000));
  cmd->callback([args, &exit_code] { exit_code = run_convert(*args); });
}

}  // namespace sinew::cli
