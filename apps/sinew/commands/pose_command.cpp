// sinew pose FILE --clip NAME --time T1,T2,... --json [--vertices [--morph-targets] [--skinning lbs|dqs]] [--all-nodes]
// The contract of shared/golden/CONTRACT.md (a copy lives in tests/data/golden/).
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::cli {
namespace {

struct PoseArgs {
  std::string file;
  std::string clip;
  std::string times;
  bool json = false;
  bool vertices = false;
  bool morph_targets = false;
  std::string skinning = "lbs";  // with --vertices: lbs or dqs
  bool all_nodes = false;
  std::vector<std::string> clip_files;
  std::string retarget;  // --retarget with --clips-from (docs/retargeting.md)
};

// --time takes at most this many times, and a run prints at most kMaxPoseNumbers numbers (16 per
// reported joint and 3 per vertex with --vertices, per time), checked before anything is printed.
constexpr std::size_t kMaxPoseTimes = 10000;
constexpr std::uint64_t kMaxPoseNumbers = 20000000;

int run_pose(const PoseArgs& args) {
  if (!args.json) return fail("pose", "only --json output is supported; pass --json");
  if (args.skinning != "lbs" && args.skinning != "dqs") {
    return fail("pose", "--skinning is lbs (linear blend) or dqs (dual quaternion), got '" + args.skinning + "'");
  }
  const SkinningMethod method = args.skinning == "dqs" ? SkinningMethod::kDualQuaternion : SkinningMethod::kLinear;
  auto times = parse_time_list("--time", args.times, kMaxPoseTimes);
  if (!times) return fail("pose", times.error().message);
  ImportOptions options;
  options.all_nodes = args.all_nodes;
  auto asset = import_with_clips(args.file, options, args.clip_files, args.retarget);
  if (!asset) return fail("pose", asset.error().message);
  if (!args.clip_files.empty()) {  // what --clips-from dropped or renamed (the JSON stays the contract's)
    for (const std::string& warning : asset->warnings) std::cerr << "sinew pose: warning: " << warning << "\n";
  }
  const auto clip_index = find_clip_or_error(*asset, args.clip);
  if (!clip_index) return fail("pose", clip_index.error().message);
  const Clip& clip = asset->clips[*clip_index];
  const Skeleton& skeleton = asset->skeleton;
  const ReportedJoints reported = reported_joints(*asset, args.all_nodes);

  std::uint64_t vertices = 0;
  if (args.vertices) {
    for (const Mesh& mesh : asset->meshes) {
      if (mesh.skin >= 0 || args.morph_targets) vertices += mesh.positions.size();
    }
  }
  const std::uint64_t numbers = times->size() * (16 * reported.joints.size() + 3 * vertices);
  if (numbers > kMaxPoseNumbers) {
    return fail("pose", args.file + ": " + std::to_string(times->size()) + " times of " +
                            std::to_string(reported.joints.size()) + " joints" +
                            (args.vertices ? " and " + std::to_string(vertices) + " vertices" : std::string()) + " are " +
                            std::to_string(numbers) + " numbers, over the limit of " + std::to_string(kMaxPoseNumbers) +
                            " per run (ask for fewer times)");
  }

  // Streamed: the head, then one sample at a time: the same bytes as one dump of the whole
  // document (nlohmann orders its keys "clip", "joints", "samples"), with one sample in memory.
  const std::string clip_name = asset->clip_label(*clip_index);
  const nlohmann::json clip_json = {{"name", clip_name}, {"duration", static_cast<double>(clip.duration_s())}};
  std::cout << "{\"clip\":" << dump_json(clip_json) << ",\"joints\":" << dump_json(joints_json(*asset, reported))
            << ",\"samples\":[";
  std::vector<Transform> local(skeleton.joint_count());
  std::vector<glm::mat4> model(skeleton.joint_count());
  SamplingCache cache(clip);
  for (std::size_t i = 0; i < times->size(); ++i) {
    const double t = (*times)[i];
    sample_clip(clip, skeleton.rest_local(), static_cast<float>(t), cache, local);
    local_to_model(skeleton.parents(), local, model);
    nlohmann::json sample = {{"time", t}, {"model", model_json(model, reported)}};
    if (args.vertices) {
      sample["vertices"] = skinned_vertices_json(*asset, model, args.morph_targets ? &clip : nullptr, static_cast<float>(t),
                                                 method);
    }
    // Never null for a number: a non-finite result ends the run with an error naming where it is,
    // and the document is left unfinished (exit 1), so no reader takes it for a whole one.
    if (auto at = first_non_finite(sample)) {
      std::cout << std::endl;
      return fail("pose", args.file + ": clip '" + clip_name + "' at time " + std::to_string(t) +
                              " s: the pose has a number that is not finite (samples/" + std::to_string(i) + *at + ")");
    }
    std::cout << (i > 0 ? "," : "") << dump_json(sample);
  }
  std::cout << "]}\n";
  return 0;
}

}  // namespace

void register_pose(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PoseArgs>();
  CLI::App* cmd = app.add_subcommand("pose", "Print model-space joint matrices (and skinned vertices) of a clip at given times");
  cmd->add_option("FILE", args->file, "Model file (.glb, .gltf, .fbx, .dae, .bvh, ...)")->required();
  cmd->add_option("--clip", args->clip, "Clip name, or #N for clip index N")->required();
  cmd->add_option("--time", args->times, "Comma-separated times in seconds (clamped to the clip), at most 10000; the output is at most "
                  "20000000 numbers (16 per joint and 3 per vertex, per time), printed one sample at a time")->required();
  cmd->add_flag("--json", args->json, "Print JSON (the only format)");
  cmd->add_flag("--vertices", args->vertices, "Add every skinned vertex to each sample");
  cmd->add_flag("--morph-targets", args->morph_targets,
                "With --vertices: apply morph targets (weights from the clip, else the mesh's) before skinning");
  cmd->add_option("--skinning", args->skinning,
                  "With --vertices: lbs (linear blend, the default) or dqs (dual quaternion, docs/render.md)");
  cmd->add_flag("--all-nodes", args->all_nodes, "Report every node instead of the skins' joints");
  add_clips_from_option(*cmd, args->clip_files, &args->retarget);
  cmd->footer(
      "Examples:\n"
      "  sinew pose assets/Fox/Fox.glb --clip Run --time 0,0.4 --json\n"
      "  sinew pose assets/CesiumMan/CesiumMan.glb --clip '#0' --time 1 --json --vertices\n"
      "  sinew pose examples/models/twist-cylinder.gltf --clip twist --time 1 --json --vertices --skinning dqs\n"
      "  sinew pose assets/PabLocomotion/skeleton.fbx --clips-from assets/PabLocomotion/locomotions.fbx \\\n"
      "      --clip walk --time 0.5 --json");
  cmd->callback([args, &exit_code] { exit_code = run_pose(*args); });
}

}  // namespace sinew::cli
