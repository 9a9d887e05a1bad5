// sinew mm build SCHEMA.json --clips-from FILES... --out DB [--json]: a motion-matching database
// from clip files (docs/motion-matching.md); sinew mm info DB [--json]: what a database holds;
// sinew mm features DB --frames N,M,... [--json]: frames' clip, key and raw / normalised features;
// sinew mm run: mm_run_command.cpp.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "sinew/import/motion_database_file.hpp"
#include "sinew/import/motion_schema_file.hpp"
#include "sinew/offline/motion_database_build.hpp"

namespace sinew::cli {

void register_mm_run(CLI::App& mm, int& exit_code);  // mm_run_command.cpp

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct BuildArgs {
  std::string schema;
  std::vector<std::string> clip_files;
  std::string out;
  bool json = false;
};

int run_build(const BuildArgs& args) {
  const auto start = Clock::now();
  Result<MotionSchema> schema = load_motion_schema(args.schema);
  if (!schema) return fail("mm build", schema.error().message);
  if (args.clip_files.empty()) return fail("mm build", "--clips-from: give at least one clip file");
  // The first file's skeleton; the others' clips are matched to it by joint name.
  ProgressLine progress("sinew mm build: importing", args.clip_files.size() + 1);
  ImportOptions options;
  Result<Asset> asset = import_asset(args.clip_files[0], options);
  if (!asset) return fail("mm build", "--clips-from: " + asset.error().message);
  progress.update(1);
  for (std::size_t i = 1; i < args.clip_files.size(); ++i) {
    Result<Asset> more = import_asset(args.clip_files[i], options);
    if (!more) return fail("mm build", "--clips-from: " + more.error().message);
    if (auto error = add_clips_from(*asset, *more)) return fail("mm build", "--clips-from: " + error->message);
    progress.update(i + 1);
  }
  progress.finish();
  const double import_s = seconds_since(start);
  const auto build_start = Clock::now();
  ProgressLine clips_progress("sinew mm build: clip", asset->clips.size());
  Result<MotionDatabase> db = build_motion_database(*schema, asset->skeleton, asset->clips,
                                                    [&](std::size_t done, std::size_t) { clips_progress.update(done); });
  clips_progress.finish();
  if (!db) return fail("mm build", db.error().message);
  Result<std::size_t> bytes = write_motion_database(args.out, *db, asset->skeleton);
  if (!bytes) return fail("mm build", bytes.error().message);
  const double build_s = seconds_since(build_start);
  std::size_t keys = 0;
  for (const MotionClipInfo& c : db->desc().clips) keys += c.key_count;
  if (args.json) {
    nlohmann::json doc = {{"out", args.out},          {"clips", db->desc().clips.size()}, {"keys", keys},
                          {"frames", db->frame_count()}, {"features", db->dims()},        {"channels", db->channels().size()},
                          {"bytes", *bytes},          {"import_s", import_s},          {"build_s", build_s}};
    std::cout << dump_json(doc, 2) << "\n";
  } else {
    std::printf("%s: %u frames searchable of %zu keys in %zu clips, %u features in %zu channels, %zu bytes; import %.2f s, build %.2f s\n",
                args.out.c_str(), db->frame_count(), keys, db->desc().clips.size(), db->dims(), db->channels().size(), *bytes,
                import_s, build_s);
  }
  return 0;
}

nlohmann::json channels_json(const MotionDatabase& db) {
  nlohmann::json out = nlohmann::json::array();
  for (const MotionChannel& ch : db.channels()) {
    nlohmann::json c = {{"name", ch.name},          {"type", motion_channel_kind_name(ch.kind)}, {"weight", ch.weight},
                        {"group", ch.group},        {"first_dim", ch.first_dim},                {"dims", ch.dims}};
    if (!ch.joint.empty()) c["joint"] = ch.joint;
    if (!ch.offsets_s.empty()) c["offsets_s"] = ch.offsets_s;
    std::vector<float> mean(db.desc().mean.begin() + ch.first_dim, db.desc().mean.begin() + ch.first_dim + ch.dims);
    std::vector<float> scale(db.desc().scale.begin() + ch.first_dim, db.desc().scale.begin() + ch.first_dim + ch.dims);
    c["mean"] = mean;
    c["scale"] = scale;
    out.push_back(c);
  }
  return out;
}

int run_info(const std::string& file, bool json) {
  Result<MotionDatabase> db = read_motion_database(file);
  if (!db) return fail("mm info", db.error().message);
  const MotionDatabaseDesc& d = db->desc();
  if (json) {
    nlohmann::json clips = nlohmann::json::array();
    for (const MotionClipInfo& c : d.clips) clips.push_back({{"name", c.name}, {"duration_s", c.duration_s}, {"keys", c.key_count}});
    nlohmann::json doc = {{"frames", db->frame_count()}, {"features", db->dims()},      {"sample_rate_hz", d.sample_rate_hz},
                          {"root", d.root_joint},         {"skeleton_joints", d.skeleton_joint_count},
                          {"tags", d.tag_names},          {"clips", clips},             {"channels", channels_json(*db)}};
    std::cout << dump_json(doc, 2) << "\n";
    return 0;
  }
  std::printf("%s: %u frames, %u features, %zu clips, %.6g Hz, root '%s', skeleton of %u joints\n", file.c_str(), db->frame_count(), db->dims(),
              d.clips.size(), static_cast<double>(d.sample_rate_hz), d.root_joint.c_str(), d.skeleton_joint_count);
  for (const MotionChannel& ch : d.channels) {
    std::printf("  %-28s %-20s dims %u..%u weight %.6g group %s%s%s\n", ch.name.c_str(), motion_channel_kind_name(ch.kind), ch.first_dim,
                ch.first_dim + ch.dims - 1, static_cast<double>(ch.weight), ch.group.c_str(), ch.joint.empty() ? "" : " joint ", ch.joint.c_str());
  }
  return 0;
}

int run_features(const std::string& file, const std::string& frames_text, bool json) {
  Result<MotionDatabase> db = read_motion_database(file);
  if (!db) return fail("mm features", db.error().message);
  Result<std::vector<double>> frames = parse_time_list("--frames", frames_text, db->frame_count());
  if (!frames) return fail("mm features", frames.error().message);
  nlohmann::json out = nlohmann::json::array();
  for (const double f : *frames) {
    if (f < 0 || f != static_cast<double>(static_cast<std::uint32_t>(f)) || f >= db->frame_count()) {
      return fail("mm features", "--frames: " + std::to_string(f) + " is not a frame index below " + std::to_string(db->frame_count()));
    }
    const auto frame = static_cast<std::uint32_t>(f);
    const MotionFrame& fr = db->frames()[frame];
    const auto raw = db->raw_features(frame);
    const auto normalised = db->features(frame);
    out.push_back({{"frame", frame},
                   {"clip", db->desc().clips[fr.clip].name},
                   {"key", fr.key},
                   {"time_s", fr.key / static_cast<double>(db->desc().sample_rate_hz)},
                   {"tags", fr.tags},
                   {"raw", std::vector<float>(raw.begin(), raw.end())},
                   {"normalised", std::vector<float>(normalised.begin(), normalised.end())}});
  }
  if (json) {
    std::cout << dump_json(out, 2) << "\n";
  } else {
    for (const auto& f : out) std::cout << dump_json(f) << "\n";
  }
  return 0;
}

}  // namespace

void register_mm(CLI::App& app, int& exit_code) {
  CLI::App* mm = app.add_subcommand("mm", "motion matching: build and inspect databases, run the controller on scripted paths (docs/motion-matching.md)");
  mm->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  CLI::App* b = mm->add_subcommand("build", "build a motion-matching database from clip files under a schema");
  b->add_option("schema", build->schema, "the schema (JSON: channels, weights, tags, excluded ranges)")->required();
  b->add_option("--clips-from", build->clip_files, "clip files (the first gives the skeleton; the others' clips are matched to it by joint name)")
      ->required();
  b->add_option("--out", build->out, "the database file to write (a .sinew container)")->required();
  b->add_flag("--json", build->json, "print the summary as JSON");
  b->footer("Example:\n  sinew mm build examples/motion-matching-schema.json --clips-from ../shared/mocap/o3de/*.fbx --out o3de.mmdb");
  b->callback([build, &exit_code] { exit_code = run_build(*build); });

  auto info_file = std::make_shared<std::string>();
  auto info_json = std::make_shared<bool>(false);
  CLI::App* i = mm->add_subcommand("info", "what a motion-matching database holds: clips, channels, their means and scales");
  i->add_option("database", *info_file, "the database file")->required();
  i->add_flag("--json", *info_json, "as JSON");
  i->callback([info_file, info_json, &exit_code] { exit_code = run_info(*info_file, *info_json); });

  auto feat_file = std::make_shared<std::string>();
  auto feat_frames = std::make_shared<std::string>();
  auto feat_json = std::make_shared<bool>(false);
  CLI::App* f = mm->add_subcommand("features", "frames' clip, key, tags and raw and normalised feature vectors");
  f->add_option("database", *feat_file, "the database file")->required();
  f->add_option("--frames", *feat_frames, "database frame indices, comma-separated")->required();
  f->add_flag("--json", *feat_json, "as one JSON array");
  f->callback([feat_file, feat_frames, feat_json, &exit_code] { exit_code = run_features(*feat_file, *feat_frames, *feat_json); });

  register_mm_run(*mm, exit_code);
}

}  // namespace sinew::cli
