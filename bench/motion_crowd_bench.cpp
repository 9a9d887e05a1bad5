// A crowd of motion-matching characters against the same crowd on blend spaces (bench/README.md,
// "Motion matching: crowds"). K characters, each a sinew::MotionMatcher on one shared database
// (searching every `interval` seconds and on goal changes, playing with root motion and
// inertialization), updated frame by frame through sinew::parallel on 1 thread and on T. Each
// character's goal (a heading and a speed between walking and running) changes every 2 s,
// staggered; the characters' searches are staggered over the interval. The blend-space crowd:
// K graph instances of a 1D blend space over the database's Walk1, Jog1 and Run1 clips by root
// speed (extracted root motion, the speed parameter following the same goals), update + evaluate.
// Prints per-frame wall time (median and p99 over the frames) of each crowd on 1 and T threads,
// their ratio, and the searches per frame.
//
//   motion_crowd_bench DB --clips-from FILES... [--characters 1000] [--threads 2] [--seconds 10]
//                      [--fps 60] [--interval 0.1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/import/motion_database_file.hpp"
#include "sinew/parallel/pool.hpp"
#include "sinew/runtime/motion_matcher.hpp"
#ifdef SINEW_HAVE_GRAPH
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/nodes/motion_matchers.hpp"
#endif

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void die(const std::string& message) {
  std::fprintf(stderr, "motion_crowd_bench: %s\n", message.c_str());
  std::exit(1);
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

std::uint32_t next_random(std::uint32_t& state) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}

// Character i's goal during its n-th 2 s period: a heading in [0, 360) degrees and a speed in
// [1, 4] m/s, from a fixed-seed generator.
struct Goal {
  double heading_rad = 0.0;
  double speed_m_s = 0.0;
};
Goal goal_of(std::size_t character, long period) {
  std::uint32_t s = static_cast<std::uint32_t>(character * 2654435761u + static_cast<std::uint32_t>(period) * 40503u + 1u);
  next_random(s);
  const double heading = 2.0 * kPi * (next_random(s) % 3600) / 3600.0;
  const double speed = 1.0 + 3.0 * (next_random(s) % 1000) / 1000.0;
  return {heading, speed};
}

struct Timing {
  std::vector<double> frame_ms;
  std::uint64_t searches = 0;
};

struct Options {
  std::size_t characters = 1000, threads = 2;
  double seconds = 10.0, fps = 60.0, interval = 0.1;
};

// One frame of characters [begin, end), as named functions for callgrind's --toggle-collect.
[[gnu::noinline]] void step_matchers(std::vector<sinew::MotionMatcher>& crowd, std::size_t begin, std::size_t end, int frame, double dt) {
  for (std::size_t i = begin; i < end; ++i) {
    const double t = frame * dt + 2.0 * static_cast<double>(i) / static_cast<double>(crowd.size());
    const Goal g = goal_of(i, static_cast<long>(t / 2.0));
    sinew::TrajectoryGoal goal;
    goal.velocity = glm::vec2(static_cast<float>(std::sin(g.heading_rad) * g.speed_m_s * 100.0),
                              static_cast<float>(std::cos(g.heading_rad) * g.speed_m_s * 100.0));  // cm/s
    goal.facing_rad = static_cast<float>(g.heading_rad);
    (void)crowd[i].set_goal(goal);
    (void)crowd[i].update(static_cast<float>(dt));
  }
}

Timing run_matchers(const sinew::MotionDatabase& db, const sinew::Asset& asset, const Options& o, std::size_t threads) {
  sinew::MotionMatcherSettings settings;
  settings.search_interval_s = static_cast<float>(o.interval);
  std::vector<sinew::MotionMatcher> crowd;
  crowd.reserve(o.characters);
  std::uint32_t rng = 12345;
  for (std::size_t i = 0; i < o.characters; ++i) {
    auto m = sinew::MotionMatcher::create(db, asset.skeleton, asset.clips, settings, {}, next_random(rng) % db.frame_count());
    if (!m) die(m.error().message);
    crowd.push_back(std::move(m).value());
  }
  const double dt = 1.0 / o.fps;
  const int frames = static_cast<int>(std::lround(o.seconds * o.fps));
  const int stagger = std::max(1, static_cast<int>(std::lround(o.interval * o.fps)));
  // Stagger the searches: character i first runs i % stagger updates.
  for (std::size_t i = 0; i < o.characters; ++i) {
    for (int k = 0; k < static_cast<int>(i % static_cast<std::size_t>(stagger)); ++k) (void)crowd[i].update(static_cast<float>(dt));
  }
  std::vector<std::uint64_t> before(o.characters);
  for (std::size_t i = 0; i < o.characters; ++i) before[i] = crowd[i].search_count();
  sinew::parallel::Pool pool(threads);
  Timing out;
  int frame = 0;
  auto body = [&](std::size_t begin, std::size_t end) { step_matchers(crowd, begin, end, frame, dt); };
  for (frame = 0; frame < frames; ++frame) {
    const auto start = Clock::now();
    pool.for_ranges(o.characters, 8, body);
    out.frame_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  for (std::size_t i = 0; i < o.characters; ++i) out.searches += crowd[i].search_count() - before[i];
  return out;
}

#ifdef SINEW_HAVE_GRAPH
std::shared_ptr<const sinew::graph::Binding> blend_space_binding(const sinew::Asset& asset) {
  using namespace sinew::graph;
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat, 1.0);
  BlendSpaceDesc& space = g.blend_space("move", {"speed"});
  for (const char* clip : {"Walk1", "Jog1", "Run1"}) {
    add_sample(space, clip_motion(clip), {0.0}).position[0].source = AxisValueDesc::Source::kSpeed;
    ClipSettingsDesc& settings = g.clip_settings(clip);
    settings.root_motion = RootMotionMode::kExtract;
    settings.root_joint = "root";
  }
  GraphDesc desc = std::move(g).take();
  desc.meters_per_unit = 0.01;
  desc.root = blend_space_motion("move");
  auto def = compile(desc, "motion_crowd_bench");
  if (!def) die(def.error().message);
  auto binding = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset.skeleton, asset.clips);
  if (!binding) die(binding.error().message);
  return std::make_shared<const Binding>(std::move(binding).value());
}

[[gnu::noinline]] void step_blend_spaces(std::vector<sinew::graph::Instance>& crowd, std::size_t begin, std::size_t end, int frame,
                                         double dt, std::vector<sinew::Transform>& local) {
  for (std::size_t i = begin; i < end; ++i) {
    const double t = frame * dt + 2.0 * static_cast<double>(i) / static_cast<double>(crowd.size());
    crowd[i].set_number(0, goal_of(i, static_cast<long>(t / 2.0)).speed_m_s);
    crowd[i].update(dt);
    crowd[i].evaluate(local);
  }
}

Timing run_blend_spaces(const sinew::Asset& asset, const Options& o, std::size_t threads) {
  const auto binding = blend_space_binding(asset);
  std::vector<sinew::graph::Instance> crowd;
  crowd.reserve(o.characters);
  for (std::size_t i = 0; i < o.characters; ++i) crowd.emplace_back(binding);
  sinew::parallel::Pool pool(threads);
  std::vector<std::vector<sinew::Transform>> poses(pool.threads(), std::vector<sinew::Transform>(asset.skeleton.joint_count()));
  const double dt = 1.0 / o.fps;
  const int frames = static_cast<int>(std::lround(o.seconds * o.fps));
  Timing out;
  int frame = 0;
  auto body = [&](std::size_t begin, std::size_t end) {
    step_blend_spaces(crowd, begin, end, frame, dt, poses[sinew::parallel::Pool::thread_index()]);
  };
  for (frame = 0; frame < frames; ++frame) {
    const auto start = Clock::now();
    pool.for_ranges(o.characters, 8, body);
    out.frame_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return out;
}

// The same motion-matching crowd as graph instances of one "motion_matchers" node (the controller
// in the node's state slot; the goal from a vec3 parameter in m/s, the facing along it), update +
// evaluate.
std::shared_ptr<const sinew::graph::Binding> matcher_node_binding(const sinew::MotionDatabase& db, const sinew::Asset& asset,
                                                                  const Options& o) {
  using namespace sinew::graph;
  GraphBuilder g;
  g.vec3_parameter("velocity", {0.0, 0.0, 0.0});
  GraphDesc desc = std::move(g).take();
  desc.meters_per_unit = 0.01;
  MotionMatchersDesc& m = add_motion_matchers(desc, "mm");
  m.database = "db";
  m.velocity.parameter = "velocity";
  m.settings.search_interval_s = o.interval;
  desc.root = motion_matchers_motion("mm");
  auto def = compile(desc, "motion_crowd_bench");
  if (!def) die(def.error().message);
  static std::vector<sinew::NamedMotionDatabase> dbs;
  dbs = {{"db", std::make_shared<const sinew::MotionDatabase>(db)}};
  auto binding = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset.skeleton, asset.clips, asset.meshes, dbs);
  if (!binding) die(binding.error().message);
  return std::make_shared<const Binding>(std::move(binding).value());
}

[[gnu::noinline]] void step_matcher_nodes(std::vector<sinew::graph::Instance>& crowd, std::size_t begin, std::size_t end, int frame,
                                          double dt, std::vector<sinew::Transform>& local) {
  for (std::size_t i = begin; i < end; ++i) {
    const double t = frame * dt + 2.0 * static_cast<double>(i) / static_cast<double>(crowd.size());
    const Goal g = goal_of(i, static_cast<long>(t / 2.0));
    crowd[i].set_vec3(0, glm::dvec3(std::sin(g.heading_rad) * g.speed_m_s, 0.0, std::cos(g.heading_rad) * g.speed_m_s));
    crowd[i].update(dt);
    crowd[i].evaluate(local);
  }
}

Timing run_matcher_nodes(const sinew::MotionDatabase& db, const sinew::Asset& asset, const Options& o, std::size_t threads) {
  const auto binding = matcher_node_binding(db, asset, o);
  std::vector<sinew::graph::Instance> crowd;
  crowd.reserve(o.characters);
  for (std::size_t i = 0; i < o.characters; ++i) crowd.emplace_back(binding);
  sinew::parallel::Pool pool(threads);
  std::vector<std::vector<sinew::Transform>> poses(pool.threads(), std::vector<sinew::Transform>(asset.skeleton.joint_count()));
  const double dt = 1.0 / o.fps;
  const int frames = static_cast<int>(std::lround(o.seconds * o.fps));
  const int stagger = std::max(1, static_cast<int>(std::lround(o.interval * o.fps)));
  for (std::size_t i = 0; i < o.characters; ++i) {
    for (int k = 0; k < static_cast<int>(i % static_cast<std::size_t>(stagger)); ++k) crowd[i].update(dt);
  }
  Timing out;
  int frame = 0;
  auto body = [&](std::size_t begin, std::size_t end) {
    step_matcher_nodes(crowd, begin, end, frame, dt, poses[sinew::parallel::Pool::thread_index()]);
  };
  for (frame = 0; frame < frames; ++frame) {
    const auto start = Clock::now();
    pool.for_ranges(o.characters, 8, body);
    out.frame_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return out;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: motion_crowd_bench DB --clips-from FILES... [--characters K] [--threads T] [--seconds S] [--fps F] [--interval I]\n");
    return 2;
  }
  Options o;
  std::vector<std::string> clip_files;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--clips-from") {
      while (i + 1 < argc && argv[i + 1][0] != '-') clip_files.emplace_back(argv[++i]);
    } else if (a == "--characters" && more) o.characters = static_cast<std::size_t>(std::atol(argv[++i]));
    else if (a == "--threads" && more) o.threads = static_cast<std::size_t>(std::atol(argv[++i]));
    else if (a == "--seconds" && more) o.seconds = std::atof(argv[++i]);
    else if (a == "--fps" && more) o.fps = std::atof(argv[++i]);
    else if (a == "--interval" && more) o.interval = std::atof(argv[++i]);
    else die("unknown or incomplete argument '" + a + "'");
  }
  if (o.characters == 0 || !(o.fps > 0) || !(o.interval > 0) || !(o.seconds > 0)) die("--characters, --fps, --interval and --seconds must be positive");
  if (clip_files.empty()) die("--clips-from: give the clip files the database was built from");
  auto asset = sinew::import_asset(clip_files[0]);
  if (!asset) die(asset.error().message);
  for (std::size_t i = 1; i < clip_files.size(); ++i) {
    auto more = sinew::import_asset(clip_files[i]);
    if (!more) die(more.error().message);
    if (auto e = sinew::add_clips_from(*asset, *more)) die(e->message);
  }
  auto db = sinew::read_motion_database(argv[1], &asset->skeleton);
  if (!db) die(db.error().message);

  const Timing mm_one = run_matchers(*db, *asset, o, 1);
  const Timing mm_many = run_matchers(*db, *asset, o, o.threads);
  const double searches_per_frame = static_cast<double>(mm_one.searches) / static_cast<double>(mm_one.frame_ms.size());
  std::printf("%zu characters, %zu frames at %g fps, searches every %g s and on goal changes: %.1f searches per frame\n", o.characters,
              mm_one.frame_ms.size(), o.fps, o.interval, searches_per_frame);
  std::printf("  motion matching, 1 thread:  frame median %.3f ms, mean %.3f, p99 %.3f ms\n", percentile(mm_one.frame_ms, 0.5), mean_of(mm_one.frame_ms), percentile(mm_one.frame_ms, 0.99));
  std::printf("  motion matching, %zu threads: frame median %.3f ms, mean %.3f, p99 %.3f ms\n", o.threads, percentile(mm_many.frame_ms, 0.5), mean_of(mm_many.frame_ms),
              percentile(mm_many.frame_ms, 0.99));
#ifdef SINEW_HAVE_GRAPH
  const Timing bs_one = run_blend_spaces(*asset, o, 1);
  const Timing bs_many = run_blend_spaces(*asset, o, o.threads);
  std::printf("  blend spaces,    1 thread:  frame median %.3f ms, mean %.3f, p99 %.3f ms\n", percentile(bs_one.frame_ms, 0.5), mean_of(bs_one.frame_ms), percentile(bs_one.frame_ms, 0.99));
  std::printf("  blend spaces,    %zu threads: frame median %.3f ms, mean %.3f, p99 %.3f ms\n", o.threads, percentile(bs_many.frame_ms, 0.5), mean_of(bs_many.frame_ms),
              percentile(bs_many.frame_ms, 0.99));
  const Timing node_one = run_matcher_nodes(*db, *asset, o, 1);
  const Timing node_many = run_matcher_nodes(*db, *asset, o, o.threads);
  std::printf("  graph node,      1 thread:  frame median %.3f ms, mean %.3f, p99 %.3f ms\n", percentile(node_one.frame_ms, 0.5), mean_of(node_one.frame_ms), percentile(node_one.frame_ms, 0.99));
  std::printf("  graph node,      %zu threads: frame median %.3f ms, mean %.3f, p99 %.3f ms\n", o.threads, percentile(node_many.frame_ms, 0.5), mean_of(node_many.frame_ms),
              percentile(node_many.frame_ms, 0.99));
  std::printf("  graph node / blend spaces (medians): %.2f at 1 thread, %.2f at %zu\n",
              percentile(node_one.frame_ms, 0.5) / percentile(bs_one.frame_ms, 0.5), percentile(node_many.frame_ms, 0.5) / percentile(bs_many.frame_ms, 0.5),
              o.threads);
  std::printf("  motion matching / blend spaces (medians): %.2f at 1 thread, %.2f at %zu\n",
              percentile(mm_one.frame_ms, 0.5) / percentile(bs_one.frame_ms, 0.5), percentile(mm_many.frame_ms, 0.5) / percentile(bs_many.frame_ms, 0.5),
              o.threads);
#else
  std::printf("  blend spaces: not measured (this build has no graph module)\n");
#endif
  return 0;
}
