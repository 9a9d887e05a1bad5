// Exact motion-matching search: brute force, and blocks of 16 frames costed eight lanes at a time
// behind two levels of bounding boxes whose bounds are computed eight boxes at a time
// (docs/motion-matching.md, "Search"). Compiled with -ffp-contract=off: every product is rounded
// before its add, in both searches, so a lane of the vector kernel computes bit for bit what the
// scalar loop computes for the same frame.
#include "sinew/runtime/motion_search.hpp"

#include <cmath>
#include <cstring>
#include <limits>

// The 8-lane vectors are 32 bytes: below x86-64 v3 (no AVX) GCC lowers them to SSE halves and warns
// (-Wpsabi, an error under -Werror) that passing one by value has another ABI there. These helpers
// are internal to this file and inlined, so no call crosses an ABI boundary.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace sinew {
namespace {

using f8 = float __attribute__((vector_size(32)));
using i8 = int __attribute__((vector_size(32)));

inline f8 load8(const float* p) {
  f8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline f8 splat8(float x) { return f8{x, x, x, x, x, x, x, x}; }
inline f8 min8(f8 a, f8 b) { return a < b ? a : b; }
inline f8 max8(f8 a, f8 b) { return a > b ? a : b; }
// Large boxes whose bounds are computed before any is visited (a stack array): 2048 x 128 frames.
constexpr std::uint32_t kLargeBoxChunk = 2048;
// Large boxes visited first in order of increasing bound, before the rest in index order.
constexpr std::uint32_t kBestFirstBoxes = 1;

inline bool any8(i8 m) {
  const i8 folded = m | __builtin_shufflevector(m, m, 4, 5, 6, 7, 0, 1, 2, 3);
  return (folded[0] | folded[1] | folded[2] | folded[3]) != 0;
}

// Box bounds sum the dims in MotionDatabase::bound_order(), not in the distance's order, so a bound
// could exceed a frame's distance by the rounding of two sums of up to 1024 non-negative terms
// (relative 2 x 1023 x 2^-24 < 1.3e-4): bounds are lowered by this factor before they are compared.
constexpr float kBoundSafety = 1.0f - 1.0f / 2048.0f;

// Lower bounds of the distance from the query (in bound order) to the eight boxes in the lanes of
// `lo` / `hi`, already lowered by kBoundSafety and raised by the transition cost: per lane the sum
// of (q - clamp(q, lo, hi))^2, each term at most the term of any frame in the box (rounding is
// monotonic). Stops early, with partial sums (lower bounds still), once every lane exceeds `best`.
inline f8 box_bounds(const float* query, const float* lo, const float* hi, std::uint32_t dims, float bias, float best) {
  f8 acc = splat8(0.0f);
  const f8 safety = splat8(kBoundSafety), bias8 = splat8(bias), best8 = splat8(best);
  std::uint32_t d = 0;
  for (; d + 4 <= dims; d += 4) {
    for (std::uint32_t k = d; k < d + 4; ++k) {
      const f8 q = splat8(query[k]);
      const f8 diff = q - max8(load8(lo + k * 8), min8(q, load8(hi + k * 8)));
      acc += diff * diff;
    }
    if (!any8(acc * safety + bias8 <= best8)) return acc * safety + bias8;
  }
  for (; d < dims; ++d) {
    const f8 q = splat8(query[d]);
    const f8 diff = q - max8(load8(lo + d * 8), min8(q, load8(hi + d * 8)));
    acc += diff * diff;
  }
  return acc * safety + bias8;
}

bool passes(std::uint32_t tags, const MotionSearchOptions& o) {
  return (tags & o.required_tags) == o.required_tags && (tags & o.forbidden_tags) == 0;
}

bool valid_query(std::span<const float> query, const MotionSearchOptions& o) {
  if (!(o.transition_cost >= 0.0f) || !std::isfinite(o.transition_cost)) return false;
  for (const float q : query) {
    if (!std::isfinite(q)) return false;
  }
  return true;
}

struct Best {
  std::uint32_t frame = kNoMotionFrame;
  float cost = std::numeric_limits<float>::infinity();
  void offer(std::uint32_t f, float c) {
    if (frame == kNoMotionFrame || c < cost || (c == cost && f < frame)) {
      frame = f;
      cost = c;
    }
  }
};

// Seeds the best with the continuing frame at its distance (no transition cost).
void seed(const MotionDatabase& db, std::span<const float> query, const MotionSearchOptions& o, Best& best) {
  if (o.continuing_frame < db.frame_count() && passes(db.frames()[o.continuing_frame].tags, o)) {
    best.offer(o.continuing_frame, motion_distance(db, query, o.continuing_frame));
  }
}

}  // namespace

float motion_distance(const MotionDatabase& db, std::span<const float> query, std::uint32_t frame) {
  const float* f = db.features(frame).data();
  float sum = 0.0f;
  for (std::uint32_t d = 0; d < db.dims(); ++d) {
    const float diff = f[d] - query[d];
    sum += diff * diff;
  }
  return sum;
}

void motion_channel_costs(const MotionDatabase& db, std::span<const float> query, std::uint32_t frame, std::span<float> out_costs) {
  const float* f = db.features(frame).data();
  for (std::size_t c = 0; c < db.channels().size(); ++c) {
    const MotionChannel& ch = db.channels()[c];
    float sum = 0.0f;
    for (std::uint32_t d = ch.first_dim; d < ch.first_dim + ch.dims; ++d) {
      const float diff = f[d] - query[d];
      sum += diff * diff;
    }
    out_costs[c] = sum;
  }
}

MotionMatch search_brute_force(const MotionDatabase& db, std::span<const float> query, const MotionSearchOptions& options) {
  if (!valid_query(query, options)) return {};
  Best best;
  seed(db, query, options, best);
  for (std::uint32_t f = 0; f < db.frame_count(); ++f) {
    if (f == options.continuing_frame || !passes(db.frames()[f].tags, options)) continue;
    best.offer(f, motion_distance(db, query, f) + options.transition_cost);
  }
  return {best.frame, best.cost};
}

MotionMatch search_boxes(const MotionDatabase& db, std::span<const float> query, const MotionSearchOptions& options,
                         MotionSearchStats* stats) {
  if (!valid_query(query, options)) return {};
  MotionSearchStats local;
  MotionSearchStats& st = stats != nullptr ? *stats : local;
  st = {};
  const std::uint32_t dims = db.dims();
  const float* q = query.data();
  alignas(32) float q_bound[kMotionMaxDims];  // the query in bound order
  for (std::uint32_t k = 0; k < dims; ++k) q_bound[k] = q[db.bound_order()[k]];
  const float bias = options.transition_cost;
  const bool filtered = options.required_tags != 0 || options.forbidden_tags != 0;
  Best best;
  seed(db, query, options, best);
  const std::uint32_t blocks = db.block_count();
  // Every frame but the continuing one (already offered) pays the transition cost; the
  // continuing frame offered again costs at least as much, so it changes nothing.
  auto cost_block = [&](std::uint32_t b) {
    ++st.blocks_costed;
    const float* block = db.block_features(b);
    f8 acc0 = splat8(0.0f), acc1 = splat8(0.0f);
    for (std::uint32_t d = 0; d < dims; ++d) {
      const f8 qd = splat8(q[d]);
      const f8 d0 = load8(block + d * kMotionBlockFrames) - qd;
      const f8 d1 = load8(block + d * kMotionBlockFrames + 8) - qd;
      acc0 += d0 * d0;
      acc1 += d1 * d1;
    }
    acc0 += splat8(bias);
    acc1 += splat8(bias);
    const f8 limit = splat8(best.cost);
    if (!any8((acc0 <= limit) | (acc1 <= limit))) return;  // none better nor tied
    alignas(32) float costs[kMotionBlockFrames];
    std::memcpy(costs, &acc0, sizeof acc0);
    std::memcpy(costs + 8, &acc1, sizeof acc1);
    const std::uint32_t first = b * kMotionBlockFrames;
    const std::uint32_t count = db.frame_count() - first < kMotionBlockFrames ? db.frame_count() - first : kMotionBlockFrames;
    for (std::uint32_t i = 0; i < count; ++i) {
      if (costs[i] > best.cost || (filtered && !passes(db.frames()[first + i].tags, options))) continue;
      best.offer(first + i, costs[i]);
    }
  };
  // A box is skipped when its bound plus the transition cost is strictly above the best cost: no
  // frame in it can beat the best or tie it.
  auto cost_large = [&](std::uint32_t l) {
    alignas(32) float bounds[kMotionBoxLanes];
    const f8 b8 = box_bounds(q_bound, db.small_box_lanes_min(l), db.small_box_lanes_max(l), dims, bias, best.cost);
    std::memcpy(bounds, &b8, sizeof b8);
    const std::uint32_t end = (l + 1) * kMotionBoxBlocks < blocks ? (l + 1) * kMotionBoxBlocks : blocks;
    for (std::uint32_t b = l * kMotionBoxBlocks; b < end; ++b) {
      if (bounds[b - l * kMotionBoxBlocks] > best.cost ||
          (filtered && ((db.block_tags_any(b) & options.required_tags) != options.required_tags ||
                        (db.block_tags_all(b) & options.forbidden_tags) != 0))) {
        ++st.blocks_skipped;
        continue;
      }
      cost_block(b);
    }
  };
  // Large boxes in chunks: the bounds of a chunk's boxes first, then the box of the least bound
  // (usually holding a frame close to the best, so that the rest are mostly skipped), then the
  // others in order. The order changes no result: skipping needs a bound strictly above the best,
  // and equal costs go to the lower frame wherever they are found.
  const std::uint32_t large = db.large_box_count();
  for (std::uint32_t chunk = 0; chunk < large; chunk += kLargeBoxChunk) {
    const std::uint32_t n = large - chunk < kLargeBoxChunk ? large - chunk : kLargeBoxChunk;
    alignas(32) float bounds[kLargeBoxChunk];
    for (std::uint32_t g = 0; g < (n + kMotionBoxLanes - 1) / kMotionBoxLanes; ++g) {
      const std::uint32_t group = chunk / kMotionBoxLanes + g;
      const f8 b8 = box_bounds(q_bound, db.large_box_lanes_min(group), db.large_box_lanes_max(group), dims, bias, best.cost);
      std::memcpy(bounds + g * kMotionBoxLanes, &b8, sizeof b8);
    }
    for (std::uint32_t round = 0; round < kBestFirstBoxes; ++round) {
      std::uint32_t least = 0;
      for (std::uint32_t i = 1; i < n; ++i) least = bounds[i] < bounds[least] ? i : least;
      if (bounds[least] > best.cost) break;
      cost_large(chunk + least);
      bounds[least] = std::numeric_limits<float>::infinity();  // visited
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      if (bounds[i] > best.cost) {
        ++st.large_boxes_skipped;
        continue;
      }
      cost_large(chunk + i);
    }
  }
  return {best.frame, best.cost};
}

}  // namespace sinew
