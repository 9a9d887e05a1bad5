// Motion-matching search per query, box search beside plain brute force in the same run, on a
// database file (`sinew mm build`, bench/README.md "Motion matching"). A small program rather than
// Google Benchmark: each query is timed alone (steady_clock around one search), the two searches
// alternate query by query, and the medians and 99th percentiles over all queries are printed.
//
//   motion_search_bench DB [--queries N] [--transition-cost C] [--seed S] [--json]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include "sinew/import/motion_database_file.hpp"
#include "sinew/runtime/motion_search.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// This thread's CPU time in microseconds: on a shared machine, the time a query ran, without the
// time the scheduler gave others (wall-clock times are printed too).
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: motion_search_bench DB [--queries N] [--transition-cost C] [--seed S] [--json]\n");
    return 2;
  }
  const std::string file = argv[1];
  int queries = 2000;
  float transition_cost = 0.0f;
  unsigned seed = 1;
  bool json = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--queries" && i + 1 < argc) queries = std::atoi(argv[++i]);
    else if (a == "--transition-cost" && i + 1 < argc) transition_cost = std::strtof(argv[++i], nullptr);
    else if (a == "--seed" && i + 1 < argc) seed = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (a == "--json") json = true;
    else {
      std::fprintf(stderr, "motion_search_bench: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  sinew::Result<sinew::MotionDatabase> loaded = sinew::read_motion_database(file);
  if (!loaded) {
    std::fprintf(stderr, "motion_search_bench: %s\n", loaded.error().message.c_str());
    return 1;
  }
  const sinew::MotionDatabase& db = *loaded;
  const std::uint32_t dims = db.dims();
  // The trajectory channels' dims: what a controller replaces in the query.
  std::vector<bool> trajectory(dims, false);
  for (const sinew::MotionChannel& ch : db.channels()) {
    if (ch.kind == sinew::MotionChannelKind::kTrajectoryPosition || ch.kind == sinew::MotionChannelKind::kTrajectoryDirection) {
      for (std::uint32_t d = ch.first_dim; d < ch.first_dim + ch.dims; ++d) trajectory[d] = true;
    }
  }
  // Query kinds, in turn: "playing": the pose and trajectory of the next frame (what a search while
  // playing on sees); "steering": the pose of a frame and the trajectory of another frame (a new
  // desired path); each continuing from the frame after the pose's frame.
  std::mt19937 rng(seed);
  std::vector<float> q(dims);
  std::vector<double> brute_us[2], boxes_us[2], brute_cpu_us, boxes_cpu_us;
  std::uint64_t mismatches = 0, costed = 0, blocks = 0;
  for (int i = 0; i < queries; ++i) {
    const int kind = i % 2;
    const auto pose = static_cast<std::uint32_t>(rng() % db.frame_count());
    const auto other = static_cast<std::uint32_t>(rng() % db.frame_count());
    const std::uint32_t next = db.next_frame(pose);
    const std::uint32_t traj_frame = kind == 0 ? (next != sinew::kNoMotionFrame ? next : pose) : other;
    for (std::uint32_t d = 0; d < dims; ++d) q[d] = trajectory[d] ? db.features(traj_frame)[d] : db.features(pose)[d];
    sinew::MotionSearchOptions o;
    o.continuing_frame = next;
    o.transition_cost = transition_cost;
    sinew::MotionSearchStats stats;
    sinew::MotionMatch a, b;
    // Alternate which search goes first.
    for (int pass = 0; pass < 2; ++pass) {
      const bool brute = (pass == 0) == (i % 4 < 2);
      const double cpu_start = thread_cpu_us();
      const auto start = Clock::now();
      if (brute) a = sinew::search_brute_force(db, q, o);
      else b = sinew::search_boxes(db, q, o, &stats);
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
      const double cpu_us = thread_cpu_us() - cpu_start;
      (brute ? brute_us : boxes_us)[kind].push_back(us);
      (brute ? brute_cpu_us : boxes_cpu_us).push_back(cpu_us);
    }
    mismatches += a.frame != b.frame || a.cost != b.cost;
    costed += stats.blocks_costed;
    blocks += db.block_count();
  }
  std::vector<double> all_brute = brute_us[0], all_boxes = boxes_us[0];
  all_brute.insert(all_brute.end(), brute_us[1].begin(), brute_us[1].end());
  all_boxes.insert(all_boxes.end(), boxes_us[1].begin(), boxes_us[1].end());
  const double costed_share = static_cast<double>(costed) / static_cast<double>(blocks);
  if (json) {
    std::printf("{\"database\": \"%s\", \"frames\": %u, \"dims\": %u, \"queries\": %d, \"transition_cost\": %g, "
                "\"brute_force_us\": {\"median\": %.2f, \"p99\": %.2f}, \"boxes_us\": {\"median\": %.2f, \"p99\": %.2f}, "
                "\"playing_boxes_us\": {\"median\": %.2f, \"p99\": %.2f}, \"steering_boxes_us\": {\"median\": %.2f, \"p99\": %.2f}, "
                "\"brute_force_cpu_us\": {\"median\": %.2f, \"p99\": %.2f}, \"boxes_cpu_us\": {\"median\": %.2f, \"p99\": %.2f}, "
                "\"blocks_costed_share\": %.4f, \"mismatches\": %llu}\n",
                file.c_str(), db.frame_count(), dims, queries, static_cast<double>(transition_cost), percentile(all_brute, 0.5),
                percentile(all_brute, 0.99), percentile(all_boxes, 0.5), percentile(all_boxes, 0.99), percentile(boxes_us[0], 0.5),
                percentile(boxes_us[0], 0.99), percentile(boxes_us[1], 0.5), percentile(boxes_us[1], 0.99), percentile(brute_cpu_us, 0.5),
                percentile(brute_cpu_us, 0.99), percentile(boxes_cpu_us, 0.5), percentile(boxes_cpu_us, 0.99), costed_share,
                static_cast<unsigned long long>(mismatches));
  } else {
    std::printf("%s: %u frames x %u dims, %d queries (half playing on, half steering), transition cost %g\n", file.c_str(), db.frame_count(),
                dims, queries, static_cast<double>(transition_cost));
    std::printf("  brute force   median %8.2f us   p99 %8.2f us\n", percentile(all_brute, 0.5), percentile(all_brute, 0.99));
    std::printf("  boxes         median %8.2f us   p99 %8.2f us   (playing %.2f / %.2f, steering %.2f / %.2f)\n", percentile(all_boxes, 0.5),
                percentile(all_boxes, 0.99), percentile(boxes_us[0], 0.5), percentile(boxes_us[0], 0.99), percentile(boxes_us[1], 0.5),
                percentile(boxes_us[1], 0.99));
    std::printf("  thread CPU time: brute force median %.2f us p99 %.2f us; boxes median %.2f us p99 %.2f us\n", percentile(brute_cpu_us, 0.5),
                percentile(brute_cpu_us, 0.99), percentile(boxes_cpu_us, 0.5), percentile(boxes_cpu_us, 0.99));
    std::printf("  blocks costed %.2f%%, different picks %llu\n", 100.0 * costed_share, static_cast<unsigned long long>(mismatches));
  }
  return mismatches == 0 ? 0 : 1;
}
