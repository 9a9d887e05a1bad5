// sinew mm run DB --clips-from FILES... --path straight|turns|stop|strafe: the runtime controller
// (sinew/runtime/motion_matcher.hpp) driven along a scripted path, and how well it follows
// (docs/motion-matching.md, "Scripted paths and quality"): the root's position and facing against
// the trajectory predicted 1 s earlier, transitions per second, the longest run with no valid
// match, foot skate; --trace prints every search.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <tuple>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/import/motion_database_file.hpp"
#include "sinew/runtime/motion_matcher.hpp"
#include "sinew/runtime/pose_ops.hpp"
#ifdef SINEW_HAVE_GRAPH
#include "foot_skate.hpp"
#endif

namespace sinew::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct RunArgs {
  std::string database;
  std::vector<std::string> clip_files;
  std::string path = "straight";
  std::string script;
  double speed_m_s = 3.5;
  double meters_per_unit = 0.01;
  double fps = 60.0;
  float search_interval_s = 0.1f;
  float transition_cost = 0.5f;
  std::string foot_skate;
  bool json = false;
  bool trace = false;
};

// A scripted goal from time t_s on (until the next): a speed in m/s along a heading in degrees
// (0 = +Z, 90 = +X) and a facing in degrees.
struct PathGoal {
  double t_s = 0.0;
  double speed_m_s = 0.0;
  double heading_deg = 0.0;
  double facing_deg = 0.0;
};

struct Path {
  std::string name;
  double duration_s = 0.0;
  std::vector<PathGoal> goals;  // t_s increasing, the first at 0
};

std::optional<Path> builtin_path(const std::string& name, double s) {
  if (name == "straight") return Path{name, 8.0, {{0.0, s, 0.0, 0.0}}};
  if (name == "turns") return Path{name, 12.0, {{0.0, s, 0.0, 0.0}, {2.5, s, 90.0, 90.0}, {5.0, s, 0.0, 0.0}, {7.5, s, -90.0, -90.0}, {10.0, s, 0.0, 0.0}}};
  if (name == "stop") return Path{name, 9.0, {{0.0, s, 0.0, 0.0}, {3.0, 0.0, 0.0, 0.0}, {6.0, s, 0.0, 0.0}}};
  if (name == "strafe") return Path{name, 8.0, {{0.0, 0.5 * s, 90.0, 0.0}, {4.0, 0.5 * s, -90.0, 0.0}}};
  return std::nullopt;
}

// {"duration_s": D, "goals": [{"t": T, "speed_m_s": S, "heading_deg": H, "facing_deg": F}, ...]}
// (facing_deg defaults to heading_deg); errors name the file and the JSON pointer.
Result<Path> read_path_script(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file + ": cannot open"};
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return Error{file + ": not a JSON object"};
  const auto number = [&](const nlohmann::json& o, const std::string& key, const std::string& at, double lo, double hi,
                          std::optional<double> fallback) -> Result<double> {
    if (!o.contains(key)) {
      if (fallback) return *fallback;
      return Error{file + ": " + at + "/" + key + ": missing"};
    }
    const nlohmann::json& v = o.at(key);
    if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
      char range[64];
      std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
      return Error{file + ": " + at + "/" + key + ": not a number in " + range};
    }
    return v.get<double>();
  };
  for (const auto& [key, value] : doc.items()) {
    if (key != "duration_s" && key != "goals") return Error{file + ": /" + key + ": unknown field (expected duration_s, goals)"};
  }
  Path path{file, 0.0, {}};
  Result<double> duration = number(doc, "duration_s", "", 0.01, 3600.0, std::nullopt);
  if (!duration) return duration.error();
  path.duration_s = *duration;
  if (!doc.contains("goals") || !doc.at("goals").is_array() || doc.at("goals").empty() || doc.at("goals").size() > 100000) {
    return Error{file + ": /goals: an array of 1 to 100000 goals is required"};
  }
  for (std::size_t i = 0; i < doc.at("goals").size(); ++i) {
    const nlohmann::json& g = doc.at("goals")[i];
    const std::string at = "/goals/" + std::to_string(i);
    if (!g.is_object()) return Error{file + ": " + at + ": not an object"};
    for (const auto& [key, value] : g.items()) {
      if (key != "t" && key != "speed_m_s" && key != "heading_deg" && key != "facing_deg") {
        return Error{file + ": " + at + "/" + key + ": unknown field (expected t, speed_m_s, heading_deg, facing_deg)"};
      }
    }
    PathGoal goal;
    for (auto [field, lo, hi, out] : {std::tuple{"t", 0.0, 3600.0, &goal.t_s}, std::tuple{"speed_m_s", 0.0, 100.0, &goal.speed_m_s},
                                      std::tuple{"heading_deg", -3600.0, 3600.0, &goal.heading_deg}}) {
      Result<double> v = number(g, field, at, lo, hi, std::nullopt);
      if (!v) return v.error();
      *out = *v;
    }
    Result<double> facing = number(g, "facing_deg", at, -3600.0, 3600.0, goal.heading_deg);
    if (!facing) return facing.error();
    goal.facing_deg = *facing;
    if (i == 0 && goal.t_s != 0.0) return Error{file + ": " + at + "/t: the first goal starts at 0"};
    if (i > 0 && !(goal.t_s > path.goals.back().t_s)) return Error{file + ": " + at + "/t: not after the goal before it"};
    path.goals.push_back(goal);
  }
  return path;
}

const PathGoal& goal_at(const Path& path, double t) {
  std::size_t i = 0;
  while (i + 1 < path.goals.size() && path.goals[i + 1].t_s <= t) ++i;
  return path.goals[i];
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

int run_path(const RunArgs& args) {
  if (!(args.speed_m_s >= 0.0 && args.speed_m_s <= 100.0)) return fail("mm run", "--speed: not in [0, 100] m/s");
  Path path;
  if (!args.script.empty()) {
    Result<Path> read = read_path_script(args.script);
    if (!read) return fail("mm run", "--script: " + read.error().message);
    path = std::move(read).value();
  } else if (std::optional<Path> builtin = builtin_path(args.path, args.speed_m_s)) {
    path = std::move(*builtin);
  } else {
    return fail("mm run", "--path: '" + args.path + "' is not one of straight, turns, stop, strafe");
  }
  const double duration = path.duration_s;
  if (!(args.meters_per_unit > 0.0 && args.meters_per_unit <= 1e3)) return fail("mm run", "--meters-per-unit: not in (0, 1000]");
  if (!(args.fps >= 1.0 && args.fps <= 1000.0)) return fail("mm run", "--fps: not in [1, 1000]");
  if (args.clip_files.empty()) return fail("mm run", "--clips-from: give the clip files the database was built from");
  Result<Asset> asset = import_with_clips(args.clip_files[0], {},
                                          std::vector<std::string>(args.clip_files.begin() + 1, args.clip_files.end()));
  if (!asset) return fail("mm run", "--clips-from: " + asset.error().message);
  Result<MotionDatabase> db = read_motion_database(args.database, &asset->skeleton);
  if (!db) return fail("mm run", db.error().message);
  const double units_per_m = 1.0 / args.meters_per_unit;
  MotionMatcherSettings settings;
  settings.search_interval_s = args.search_interval_s;
  settings.transition_cost = args.transition_cost;
  settings.input_change_speed = static_cast<float>(0.5 * units_per_m);
  settings.max_simulation_lead = static_cast<float>(0.5 * units_per_m);
  Result<MotionMatcher> made = MotionMatcher::create(*db, asset->skeleton, asset->clips, settings);
  if (!made) return fail("mm run", args.database + ": " + made.error().message);
  MotionMatcher& m = *made;
#ifdef SINEW_HAVE_GRAPH
  std::optional<FootSkateMeter> skate;
  if (!args.foot_skate.empty()) {
    Result<FootSkateMeter> meter = FootSkateMeter::create(asset->skeleton, args.foot_skate, args.meters_per_unit);
    if (!meter) return fail("mm run", "--foot-skate: " + meter.error().message);
    skate = std::move(meter).value();
  }
  std::vector<glm::mat4> model(asset->skeleton.joint_count());
#else
  if (!args.foot_skate.empty()) return fail("mm run", "--foot-skate: this build has no graph module (the meter lives with it)");
#endif

  const double dt = 1.0 / args.fps;
  const int updates = static_cast<int>(std::lround(duration * args.fps));
  const int ahead = static_cast<int>(std::lround(args.fps));  // 1 s
  std::vector<GroundPlacement> predicted(static_cast<std::size_t>(updates) + 1), actual(static_cast<std::size_t>(updates) + 1);
  std::vector<int> goal_change(static_cast<std::size_t>(updates) + 1, 0);  // goal changes up to update i
  TrajectoryGoal last_goal;
  double longest_invalid = 0.0, invalid = 0.0;
  const auto& clips = db->desc().clips;
  for (int i = 0; i <= updates; ++i) {
    const double t = i * dt;
    const PathGoal& g = goal_at(path, t);
    TrajectoryGoal goal;
    const double h = g.heading_deg * kPi / 180.0;
    goal.velocity = glm::vec2(static_cast<float>(std::sin(h) * g.speed_m_s * units_per_m), static_cast<float>(std::cos(h) * g.speed_m_s * units_per_m));
    goal.facing_rad = static_cast<float>(g.facing_deg * kPi / 180.0);
    if (auto e = m.set_goal(goal)) return fail("mm run", e->message);
    const bool changed = i == 0 || goal.velocity != last_goal.velocity || goal.facing_rad != last_goal.facing_rad;
    goal_change[static_cast<std::size_t>(i)] = (i > 0 ? goal_change[static_cast<std::size_t>(i - 1)] : 0) + (changed && i > 0 ? 1 : 0);
    last_goal = goal;
    if (i > 0) {
      if (auto e = m.update(static_cast<float>(dt))) return fail("mm run", e->message);
    }
    predicted[static_cast<std::size_t>(i)] = m.trajectory_at(1.0f);
    actual[static_cast<std::size_t>(i)] = m.placement();
    invalid = m.playing_frame() == kNoMotionFrame ? invalid + dt : 0.0;
    longest_invalid = std::max(longest_invalid, invalid);
#ifdef SINEW_HAVE_GRAPH
    if (skate) {
      local_to_model(asset->skeleton.parents(), m.pose(), model);
      graph::ActorMotion actor;
      actor.position = glm::dvec3(m.placement().position.x, 0.0, m.placement().position.y);
      actor.yaw_rad = m.placement().facing_rad;
      skate->frame(t, model, actor);
    }
#endif
    if (args.trace && m.searched()) {
      const MotionSearchRecord r = m.last_search();
      nlohmann::ordered_json parts;
      for (std::size_t c = 0; c < r.channel_costs.size(); ++c) parts[db->channels()[c].name] = r.channel_costs[c];
      nlohmann::ordered_json line = {{"t", r.time_s}, {"reason", motion_search_reason_name(r.reason)}};
      if (r.frame != kNoMotionFrame) {
        line["frame"] = r.frame;
        line["clip"] = clips[r.clip].name;
        line["clip_time_s"] = r.clip_time_s;
        line["cost"] = r.cost;
        line["channel_costs"] = parts;
      } else {
        line["frame"] = nullptr;
      }
      line["continuing_frame"] = r.continuing_frame == kNoMotionFrame ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.continuing_frame);
      line["continuing_cost"] = r.continuing_cost < 0.0f ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.continuing_cost);
      line["switched"] = r.switched;
      line["search_us"] = r.search_us;
      std::cout << dump_json(line) << "\n";
    }
  }
  // Errors 1 s ahead: the placement at t + 1 s against the trajectory predicted at t, over the
  // windows [t, t + 1 s] in which the goal stays the same (the prediction is then the desired path).
  std::vector<double> position_cm, facing_deg;
  for (int i = 0; i + ahead <= updates; ++i) {
    if (goal_change[static_cast<std::size_t>(i + ahead)] != goal_change[static_cast<std::size_t>(i)]) continue;
    const GroundPlacement& p = predicted[static_cast<std::size_t>(i)];
    const GroundPlacement& a = actual[static_cast<std::size_t>(i + ahead)];
    const double dx = static_cast<double>(a.position.x - p.position.x), dz = static_cast<double>(a.position.y - p.position.y);
    position_cm.push_back(std::sqrt(dx * dx + dz * dz) * args.meters_per_unit * 100.0);
    facing_deg.push_back(std::abs(wrap_angle_rad(static_cast<double>(a.facing_rad) - static_cast<double>(p.facing_rad))) * 180.0 / kPi);
  }
  const double transitions_per_s = static_cast<double>(m.transition_count()) / duration;
  nlohmann::ordered_json doc = {{"path", path.name},
                                {"duration_s", duration},
                                {"fps", args.fps},
                                {"speed_m_s", args.script.empty() ? nlohmann::ordered_json(args.speed_m_s) : nlohmann::ordered_json(nullptr)},
                                {"windows", position_cm.size()},
                                {"position_error_cm", {{"mean", mean(position_cm)}, {"p95", percentile(position_cm, 0.95)}}},
                                {"facing_error_deg", {{"mean", mean(facing_deg)}, {"p95", percentile(facing_deg, 0.95)}}},
                                {"searches", m.search_count()},
                                {"transitions", m.transition_count()},
                                {"transitions_per_s", transitions_per_s},
                                {"longest_without_valid_match_s", longest_invalid}};
#ifdef SINEW_HAVE_GRAPH
  if (skate) doc["foot_skate"] = skate->report();
#endif
  if (args.json) {
    std::cout << dump_json(doc, 2) << "\n";
    return 0;
  }
  char speed[32] = "";
  if (args.script.empty()) std::snprintf(speed, sizeof speed, ", %.2f m/s", args.speed_m_s);
  std::printf("%s, %.1f s at %g fps%s: position error 1 s ahead mean %.1f cm, p95 %.1f cm; facing error mean %.1f deg, p95 %.1f deg; "
              "%llu searches, %.2f transitions/s; longest without a valid match %.3f s",
              path.name.c_str(), duration, args.fps, speed, mean(position_cm), percentile(position_cm, 0.95), mean(facing_deg),
              percentile(facing_deg, 0.95), static_cast<unsigned long long>(m.search_count()), transitions_per_s, longest_invalid);
#ifdef SINEW_HAVE_GRAPH
  if (skate) {
    std::printf("; foot skate %.2f cm/s over", doc["foot_skate"]["mean_cm_s"].get<double>());
    for (const auto& foot : doc["foot_skate"]["feet"]) std::printf(" %d", foot["planted_pairs"].get<int>());
    std::printf(" planted frame pairs");
  }
#endif
  std::printf("\n");
  return 0;
}

}  // namespace

void register_mm_run(CLI::App& mm, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* r = mm.add_subcommand("run", "drive the motion-matching controller along a scripted path and measure how it follows");
  r->add_option("database", args->database, "the database file")->required();
  r->add_option("--clips-from", args->clip_files, "the clip files the database was built from, in the same order")->required();
  r->add_option("--path", args->path, "straight, turns, stop or strafe (docs/motion-matching.md)");
  r->add_option("--script", args->script, "a path of your own (JSON: duration_s and goals; docs/motion-matching.md) instead of --path");
  r->add_option("--speed", args->speed_m_s, "the path's speed in m/s (default 3.5; strafe moves at half of it)");
  r->add_option("--meters-per-unit", args->meters_per_unit, "the clips' unit in metres (default 0.01: centimetres, as the O3DE clips)");
  r->add_option("--fps", args->fps, "updates per second (default 60)");
  r->add_option("--search-interval", args->search_interval_s, "seconds between searches (default 0.1)");
  r->add_option("--transition-cost", args->transition_cost, "the continuing-pose bias (default 0.5)");
  r->add_option("--foot-skate", args->foot_skate, "comma-separated foot joints: report their sliding while planted");
  r->add_flag("--json", args->json, "print the figures as JSON");
  r->add_flag("--trace", args->trace, "print every search as a JSON line: time, reason, clip and time, cost and its channel parts, search time");
  r->footer("Example:\n  sinew mm run o3de.mmdb --clips-from ../shared/mocap/o3de/*.fbx --path turns --foot-skate L_foot_JNT,R_foot_JNT");
  r->callback([args, &exit_code] { exit_code = run_path(*args); });
}

}  // namespace sinew::cli
