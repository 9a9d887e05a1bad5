// Internal: the curve rules every node kind applies beside its joints (docs/graph-format.md,
// "Curves"). Each takes spans of one value per Binding::curve_names(); none allocates, and each
// costs nothing when the graph has no curves (empty spans).
#pragma once

#include <cstdint>
#include <span>

#include "sinew/graph/instance_state.hpp"

namespace sinew::graph::detail {

// Clip node `clip` at clip time `time_s`: its sources' values, every other curve's default.
void write_clip_curves(const InstanceState& s, std::uint32_t clip, double time_s, std::span<float> out);

// out = (1 - w) a + w b, per curve (`out` may alias either).
inline void blend_curves(std::span<const float> a, std::span<const float> b, float w, std::span<float> out) {
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = (1.0f - w) * a[k] + w * b[k];
}

// A layer over `io`: io = (1 - w m) io + w m layer, m the mask's curve weight (1 without a mask).
inline void layer_curves(std::span<float> io, std::span<const float> layer, float w, std::span<const float> mask) {
  for (std::size_t k = 0; k < io.size(); ++k) {
    const float wk = mask.empty() ? w : w * mask[k];
    io[k] = (1.0f - wk) * io[k] + wk * layer[k];
  }
}

// An additive over `io`: io = io + w m (clip - reference), m as for layers.
inline void add_curves(std::span<float> io, std::span<const float> clip, std::span<const float> reference, float w,
                       std::span<const float> mask) {
  for (std::size_t k = 0; k < io.size(); ++k) {
    const float wk = mask.empty() ? w : w * mask[k];
    io[k] += wk * (clip[k] - reference[k]);
  }
}

// A mirror: each curve's value moves to its mirrored curve (pairs swap, the rest stay).
inline void mirror_curves(std::span<float> io, std::span<const std::uint32_t> mirrored) {
  for (std::size_t k = 0; k < io.size(); ++k) {
    const std::uint32_t o = mirrored[k];
    if (o > k) {
      const float v = io[k];
      io[k] = io[o];
      io[o] = v;
    }
  }
}

}  // namespace sinew::graph::detail
