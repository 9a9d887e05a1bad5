// The search cost of a motion-matching crowd (bench/README.md, "Motion matching"): K characters on
// one database, each playing on frame by frame and searching every `interval` seconds (staggered,
// so that about K * dt / interval search in each frame), on T threads through sinew::parallel.
// Each character's desired trajectory is another frame's, changed every 2 s; its query is its
// current frame's pose with that trajectory, continuing from its next frame. Prints the median
// and 99th percentile of the frame's wall time over the frames, for 1 thread and for T.
//
//   motion_crowd_bench DB [--characters 1000] [--threads 2] [--seconds 10] [--fps 60] [--interval 0.1]
//                         [--transition-cost 0.5] [--json]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sinew/import/motion_database_file.hpp"
#include "sinew/parallel/pool.hpp"
#include "sinew/runtime/motion_search.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Character {
  std::uint32_t frame = 0;
  std::uint32_t desired = 0;     // the frame whose trajectory is the desired one
  double search_clock_s = 0.0;   // seconds since the last search
  double desire_clock_s = 0.0;   // seconds since the desired trajectory changed
  std::uint32_t rng = 1;
  std::uint32_t searches = 0;
};

std::uint32_t next_random(std::uint32_t& state) {
  state = state * 1664525u + 1013904223u;
  return state >> 8;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

struct Run {
  std::vector<double> frame_ms;
  std::uint64_t searches = 0;
};

Run run_crowd(const sinew::MotionDatabase& db, std::size_t characters, std::size_t threads, int frames, double dt, double interval,
              float transition_cost) {
  std::vector<Character> crowd(characters);
  for (std::size_t i = 0; i < characters; ++i) {
    Character& c = crowd[i];
    c.rng = static_cast<std::uint32_t>(i * 2654435761u + 1);
    c.frame = next_random(c.rng) % db.frame_count();
    c.desired = next_random(c.rng) % db.frame_count();
    c.search_clock_s = interval * static_cast<double>(i) / static_cast<double>(characters);  // staggered
    c.desire_clock_s = 2.0 * static_cast<double>(i) / static_cast<double>(characters);
  }
  // Per-thread query buffers, sized once.
  sinew::parallel::Pool pool(threads);
  std::vector<std::vector<float>> queries(pool.threads(), std::vector<float>(db.dims()));
  std::vector<bool> trajectory(db.dims(), false);
  for (const sinew::MotionChannel& ch : db.channels()) {
    if (ch.kind == sinew::MotionChannelKind::kTrajectoryPosition || ch.kind == sinew::MotionChannelKind::kTrajectoryDirection) {
      for (std::uint32_t d = ch.first_dim; d < ch.first_dim + ch.dims; ++d) trajectory[d] = true;
    }
  }
  Run out;
  auto body = [&](std::size_t begin, std::size_t end) {
    std::vector<float>& q = queries[sinew::parallel::Pool::thread_index()];
    for (std::size_t i = begin; i < end; ++i) {
      Character& c = crowd[i];
      c.desire_clock_s += dt;
      if (c.desire_clock_s >= 2.0) {
        c.desire_clock_s -= 2.0;
        c.desired = next_random(c.rng) % db.frame_count();
      }
      const std::uint32_t next = db.next_frame(c.frame);
      c.search_clock_s += dt;
      if (c.search_clock_s < interval && next != sinew::kNoMotionFrame) {
        c.frame = next;
        continue;
      }
      c.search_clock_s = 0.0;
      for (std::uint32_t d = 0; d < db.dims(); ++d) q[d] = trajectory[d] ? db.features(c.desired)[d] : db.features(c.frame)[d];
      sinew::MotionSearchOptions o;
      o.continuing_frame = next;
      o.transition_cost = transition_cost;
      const sinew::MotionMatch m = sinew::search_boxes(db, q, o);
      c.frame = m.frame != sinew::kNoMotionFrame ? m.frame : c.frame;
      ++c.searches;
    }
  };
  for (int f = 0; f < frames; ++f) {
    const auto start = Clock::now();
    pool.for_ranges(characters, 8, body);
    out.frame_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  for (const Character& c : crowd) out.searches += c.searches;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: motion_crowd_bench DB [--characters K] [--threads T] [--seconds S] [--fps F] [--interval I] [--transition-cost C] [--json]\n");
    return 2;
  }
  std::size_t characters = 1000, threads = 2;
  double seconds = 10.0, fps = 60.0, interval = 0.1;
  float transition_cost = 0.5f;
  bool json = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--characters" && more) characters = static_cast<std::size_t>(std::atol(argv[++i]));
    else if (a == "--threads" && more) threads = static_cast<std::size_t>(std::atol(argv[++i]));
    else if (a == "--seconds" && more) seconds = std::atof(argv[++i]);
    else if (a == "--fps" && more) fps = std::atof(argv[++i]);
    else if (a == "--interval" && more) interval = std::atof(argv[++i]);
    else if (a == "--transition-cost" && more) transition_cost = std::strtof(argv[++i], nullptr);
    else if (a == "--json") json = true;
    else {
      std::fprintf(stderr, "motion_crowd_bench: unknown or incomplete argument '%s'\n", a.c_str());
      return 2;
    }
  }
  if (characters == 0 || !(fps > 0) || !(interval > 0) || !(seconds > 0)) {
    std::fprintf(stderr, "motion_crowd_bench: --characters, --fps, --interval and --seconds must be positive\n");
    return 2;
  }
  sinew::Result<sinew::MotionDatabase> db = sinew::read_motion_database(argv[1]);
  if (!db) {
    std::fprintf(stderr, "motion_crowd_bench: %s\n", db.error().message.c_str());
    return 1;
  }
  const int frames = static_cast<int>(seconds * fps + 0.5);
  const Run one = run_crowd(*db, characters, 1, frames, 1.0 / fps, interval, transition_cost);
  const Run many = run_crowd(*db, characters, threads, frames, 1.0 / fps, interval, transition_cost);
  const double per_frame = static_cast<double>(one.searches) / frames;
  if (json) {
    std::printf("{\"characters\": %zu, \"frames\": %d, \"fps\": %g, \"interval_s\": %g, \"searches_per_frame\": %.1f, "
                "\"one_thread_ms\": {\"median\": %.3f, \"p99\": %.3f}, \"threads\": %zu, \"threads_ms\": {\"median\": %.3f, \"p99\": %.3f}}\n",
                characters, frames, fps, interval, per_frame, percentile(one.frame_ms, 0.5), percentile(one.frame_ms, 0.99), threads,
                percentile(many.frame_ms, 0.5), percentile(many.frame_ms, 0.99));
  } else {
    std::printf("%zu characters, %d frames at %g fps, a search every %g s each: %.1f searches per frame (%.1f us of frame per search at 1 thread)\n",
                characters, frames, fps, interval, per_frame, 1000.0 * percentile(one.frame_ms, 0.5) / per_frame);
    std::printf("  1 thread:  frame median %.3f ms, p99 %.3f ms\n", percentile(one.frame_ms, 0.5), percentile(one.frame_ms, 0.99));
    std::printf("  %zu threads: frame median %.3f ms, p99 %.3f ms\n", threads, percentile(many.frame_ms, 0.5), percentile(many.frame_ms, 0.99));
  }
  return 0;
}
