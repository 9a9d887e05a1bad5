// Exact nearest-neighbour search of a MotionDatabase under the weighted squared distance, with a
// bias for the frame that continues the current playback (docs/motion-matching.md, "Search"). The
// box search and plain brute force return the same frame for every query; neither allocates.
#pragma once

#include <cstdint>
#include <span>

#include "sinew/runtime/motion_database.hpp"

namespace sinew {

struct MotionSearchOptions {
  // The frame that continues the current playback (MotionDatabase::next_frame of the frame
  // playing), or kNoMotionFrame. Every other frame pays transition_cost on top of its distance.
  std::uint32_t continuing_frame = kNoMotionFrame;
  float transition_cost = 0.0f;  // >= 0 and finite (else no frame is found), in normalised squared distance
  // Frames are candidates when (tags & required_tags) == required_tags and (tags & forbidden_tags) == 0.
  std::uint32_t required_tags = 0;
  std::uint32_t forbidden_tags = 0;
};

struct MotionMatch {
  std::uint32_t frame = kNoMotionFrame;  // kNoMotionFrame: no candidate (every frame filtered out)
  float cost = 0.0f;                     // distance, plus transition_cost unless the continuing frame
};

// What a box search skipped (for benchmarks and tests).
struct MotionSearchStats {
  std::uint32_t large_boxes_skipped = 0;
  std::uint32_t blocks_skipped = 0;
  std::uint32_t blocks_costed = 0;
};

// The squared distance of frame `frame` to `query` (normalised, dims() floats): the sum over
// dimensions in order d = 0, 1, ... of (features[d] - query[d])^2, in float, each product rounded
// before the add (no fused multiply-add).
float motion_distance(const MotionDatabase& db, std::span<const float> query, std::uint32_t frame);

// The per-channel parts of that sum (one per channel, each summed in the same order).
void motion_channel_costs(const MotionDatabase& db, std::span<const float> query, std::uint32_t frame,
                          std::span<float> out_costs);

// The candidate of least cost; among equal costs, the lowest frame index. Every frame is costed.
// `query` must be finite (MotionDatabase::normalise checks raw queries); a non-finite query or
// transition_cost finds no frame.
MotionMatch search_brute_force(const MotionDatabase& db, std::span<const float> query,
                               const MotionSearchOptions& options = {});

// The same frame and cost as search_brute_force, skipping large boxes (128 frames) and blocks (16)
// whose lower bound cannot beat or tie the best found so far. `stats` may be null.
MotionMatch search_boxes(const MotionDatabase& db, std::span<const float> query, const MotionSearchOptions& options = {},
                         MotionSearchStats* stats = nullptr);

}  // namespace sinew
