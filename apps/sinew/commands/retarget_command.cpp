// sinew retarget SOURCE TARGET --out FILE.sinew|FILE.glb [--clips A,B] [--report]: the target
// character with the source's clips retargeted onto it (docs/retargeting.md).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/import/gltf_writer.hpp"
#include "sinew/import/native.hpp"
#include "sinew/offline/retarget_clip.hpp"
#include "sinew/offline/retarget_profile.hpp"

namespace sinew::cli {
namespace {

struct RetargetArgs {
  std::string source, target, out, clips, source_profile, target_profile, reference = "tpose";
  float fps = 60.0f;
  bool report = false;
  bool json = false;
};

Result<offline::RetargetProfile> read_profile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file + ": cannot open the retarget profile"};
  std::stringstream text;
  text << in.rdbuf();
  return offline::parse_profile(text.str(), file);
}

nlohmann::ordered_json quality_json(const offline::RetargetQuality& q) {
  nlohmann::ordered_json feet = nlohmann::ordered_json::array(), chains = nlohmann::ordered_json::array();
  for (const auto& f : q.feet)
    feet.push_back({{"chain", f.chain}, {"planted_frames", f.planted_frames}, {"source_speed", f.source_speed},
                    {"target_speed", f.target_speed}, {"source_speed_hips", f.source_speed_hips},
                    {"target_speed_hips", f.target_speed_hips},
                    {"source_cm_s", f.source_speed_hips * offline::kReportHipHeightCm}, {"target_cm_s", f.target_speed_hips * offline::kReportHipHeightCm}});
  for (const auto& c : q.chains)
    chains.push_back({{"chain", c.name}, {"bones", c.bones}, {"mean_direction_deg", c.mean_direction_deg}, {"max_direction_deg", c.max_direction_deg}});
  return {{"clip", q.clip},
          {"rate_hz", q.rate_hz},
          {"hip_height_ratio", q.hip_height_ratio},
          {"max_source_step_deg", q.max_source_step_deg},
          {"max_target_step_deg", q.max_target_step_deg},
          {"max_target_step_joint", q.max_target_step_joint},
          {"feet", feet},
          {"chains", chains}};
}

// The report as text: one block per clip (docs/retargeting.md, "Quality report").
void print_quality(std::ostream& os, const nlohmann::ordered_json& q) {
  char line[256];
  std::snprintf(line, sizeof line, "clip '%s' at %.0f Hz: hip height ratio %.3f; largest per-frame rotation change source %.1f deg, target %.1f deg (%s)\n",
                q["clip"].get<std::string>().c_str(), q["rate_hz"].get<double>(), q["hip_height_ratio"].get<double>(),
                q["max_source_step_deg"].get<double>(), q["max_target_step_deg"].get<double>(), q["max_target_step_joint"].get<std::string>().c_str());
  os << line;
  for (const auto& f : q["feet"]) {
    std::snprintf(line, sizeof line, "  foot skate %-10s %4d planted steps: source %6.2f cm/s, target %6.2f cm/s (%.4f / %.4f hip heights/s)\n",
                  f["chain"].get<std::string>().c_str(), f["planted_frames"].get<int>(), f["source_cm_s"].get<double>(),
                  f["target_cm_s"].get<double>(), f["source_speed_hips"].get<double>(), f["target_speed_hips"].get<double>());
    os << line;
  }
  for (const auto& c : q["chains"]) {
    if (c["bones"].get<int>() == 0) {
      std::snprintf(line, sizeof line, "  bone direction %-14s (one joint on a side: no bone to compare)\n", c["chain"].get<std::string>().c_str());
    } else {
      std::snprintf(line, sizeof line, "  bone direction %-14s mean %5.1f deg, max %5.1f deg over %d bones\n", c["chain"].get<std::string>().c_str(),
                    c["mean_direction_deg"].get<double>(), c["max_direction_deg"].get<double>(), c["bones"].get<int>());
    }
    os << line;
  }
}

int run_retarget(const RetargetArgs& args) {
  const bool glb = args.out.size() >= 4 && args.out.compare(args.out.size() - 4, 4, ".glb") == 0;
  const bool native = args.out.size() >= 6 && args.out.compare(args.out.size() - 6, 6, ".sinew") == 0;
  if (!args.out.empty() && !native && !glb)
    return fail("retarget", "--out " + args.out + ": the output must be a .sinew or a .glb file");
  if (args.reference != "tpose" && args.reference != "rest")
    return fail("retarget", "--reference " + args.reference + ": tpose or rest");
  if (!(args.fps > 0.0f && args.fps <= 1000.0f)) return fail("retarget", "--fps: in (0, 1000]");
  auto source = import_asset(args.source);
  if (!source) return fail("retarget", source.error().message);
  auto target = import_asset(args.target);
  if (!target) return fail("retarget", target.error().message);
  if (source->clips.empty()) return fail("retarget", args.source + ": no clips to retarget");
  std::vector<std::size_t> clips;
  if (args.clips.empty()) {
    for (std::size_t c = 0; c < source->clips.size(); ++c) clips.push_back(c);
  } else {
    std::stringstream list(args.clips);
    std::string name;
    while (std::getline(list, name, ',')) {
      const auto c = source->find_clip(name);
      if (!c) return fail("retarget", "--clips: " + args.source + " has no clip '" + name + "'");
      clips.push_back(*c);
    }
  }
  offline::RetargetProfile profiles[2];
  const offline::RetargetProfile* given[2] = {nullptr, nullptr};
  const std::string* files[2] = {&args.source_profile, &args.target_profile};
  for (int i = 0; i < 2; ++i) {
    if (files[i]->empty()) continue;
    auto p = read_profile(*files[i]);
    if (!p) return fail("retarget", p.error().message);
    profiles[i] = std::move(*p);
    given[i] = &profiles[i];
  }
  std::vector<std::string> notes;
  auto retargeter = offline::make_retargeter({&source->skeleton, args.source, given[0], args.source_profile},
                                             {&target->skeleton, args.target, given[1], args.target_profile},
                                             args.reference == "rest" ? offline::ReferencePose::kRest : offline::ReferencePose::kTPose,
                                             {}, &notes);
  if (!retargeter) return fail("retarget", retargeter.error().message);

  // The retargeter points at both skeletons: bake everything before the target asset is moved.
  std::vector<Clip> baked_clips;
  nlohmann::ordered_json reports = nlohmann::ordered_json::array();
  for (std::size_t c : clips) {
    auto baked = offline::bake_retargeted_clip(*retargeter, source->clips[c], args.fps);
    if (!baked) return fail("retarget", args.source + ": clip '" + source->clip_label(c) + "': " + baked.error().message);
    baked_clips.push_back(std::move(*baked));
    if (args.report) reports.push_back(quality_json(offline::measure_retarget(*retargeter, source->clips[c])));
  }
  Asset out = std::move(*target);
  out.clips = std::move(baked_clips);
  std::size_t bytes = 0;
  if (glb) {
    auto written = write_glb(args.out, out);
    if (!written) return fail("retarget", written.error().message);
    bytes = written->bytes;
    for (const std::string& n : written->notes) notes.push_back(n);
  } else if (native) {
    auto written = write_native(args.out, out);
    if (!written) return fail("retarget", written.error().message);
    bytes = *written;
  }
  if (args.json) {
    nlohmann::ordered_json doc = {{"source", args.source}, {"target", args.target}, {"out", args.out},
                                  {"clips", out.clips.size()}, {"bytes", bytes}, {"notes", notes}};
    if (args.report) doc["report"] = reports;
    std::cout << doc.dump(2) << "\n";
    return 0;
  }
  for (const std::string& n : notes) std::cout << "note: " << n << "\n";
  if (args.report)
    for (const auto& r : reports) print_quality(std::cout, r);
  if (!args.out.empty()) std::cout << "wrote " << args.out << " (" << bytes << " bytes, " << out.clips.size() << " retargeted clips)\n";
  return 0;
}

}  // namespace

void register_retarget(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RetargetArgs>();
  CLI::App* cmd = app.add_subcommand("retarget", "Put the clips of one humanoid on another (docs/retargeting.md)");
  cmd->add_option("SOURCE", args->source, "The file whose clips are retargeted")->required();
  cmd->add_option("TARGET", args->target, "The character they are put on")->required();
  cmd->add_option("--out", args->out, "The .sinew or .glb file to write: the target with the retargeted clips");
  cmd->add_option("--clips", args->clips, "Comma-separated clip names of SOURCE (default: every clip)");
  cmd->add_option("--fps", args->fps, "Key rate of the written clips (default 60)");
  cmd->add_option("--source-profile", args->source_profile, "Retarget profile JSON for SOURCE (default: the humanoid auto map)");
  cmd->add_option("--target-profile", args->target_profile, "Retarget profile JSON for TARGET (default: the humanoid auto map)");
  cmd->add_option("--reference", args->reference, "Reference pose of both: tpose (the default) or rest");
  cmd->add_flag("--report", args->report, "Print the quality figures per clip (foot skate, the largest per-frame rotation change at 120 Hz, bone directions per chain)");
  cmd->add_flag("--json", args->json, "Print the summary as JSON");
  cmd->footer(
      "Examples:\n"
      "  sinew retarget assets/PabLocomotion/locomotions.fbx assets/RobotExpressive/RobotExpressive.glb --clips walk,run --out robot-pab.sinew\n"
      "  sinew retarget assets/CMU_01_01/01_01.bvh assets/PabLocomotion/skeleton.fbx --report --out pab-cmu.sinew");
  cmd->callback([args, &exit_code] { exit_code = run_retarget(*args); });
}

}  // namespace sinew::cli
