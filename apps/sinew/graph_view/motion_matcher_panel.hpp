// The viewer's panel section for a graph's motion-matching nodes (docs/viewer-graph.md, "Motion
// matching"): the current match, the last search's cost per channel and the best candidates of
// its query. (The trajectories on the ground: add_motion_matcher_lines, graph_render.hpp.)
#pragma once

#include <cstdint>
#include <vector>

#include "sinew/graph/instance.hpp"

namespace sinew::cli {

// One candidate of a search: a database frame and its cost under the last query (the distance,
// plus the transition cost unless it is the continuing frame).
struct MotionCandidate {
  std::uint32_t frame = 0;
  float cost = 0.0f;
};

// The panel section. Keeps the best candidates of the last search per node, recomputed (brute
// force over the database, in the panel only) when a node searched; buffers sized at the first call.
class MotionMatcherPanel {
 public:
  static constexpr std::size_t kCandidates = 5;
  // The best kCandidates of node `node`'s last query, cheapest first (ties: lower frame).
  static void best_candidates(const graph::Instance& instance, std::size_t node, std::vector<float>& scratch,
                              std::vector<MotionCandidate>& out);
  void draw(const graph::Instance& instance);

 private:
  std::vector<std::vector<MotionCandidate>> candidates_;
  std::vector<std::uint64_t> searches_seen_;
  std::vector<float> scratch_;
};

}  // namespace sinew::cli
