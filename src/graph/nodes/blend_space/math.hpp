// Internal: the numbers of blend spaces (docs/graph-format.md, "Blend spaces"): Delaunay
// triangulation at bind, weights per update, and the shared phase over marker intervals.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"

namespace sinew::graph::detail {

// Bowyer-Watson in sample order; false (with `problem`) for fewer than 3 samples or collinear ones.
bool triangulate(std::span<const std::array<double, 2>> points, std::vector<std::array<std::uint32_t, 3>>& triangles,
                 std::vector<std::array<std::uint32_t, 2>>& hull, std::string& problem);

// Weights of every sample (out has one entry per sample) at input (x, y).
void weights_1d(const BlendSpaceLayout& layout, double x, std::span<float> out);
void weights_2d(const BlendSpaceLayout& layout, double x, double y, std::span<float> out);

// The shared phase P in [0, M) of a synced space (M = layout.marker_count intervals per cycle).
struct PhaseStep {
  double phase = 0.0;
  std::int64_t cycles = 0;  // whole cycles crossed (signed)
};
// Advances phase by `dt_s` graph seconds at `rate` (the space's speed) with interval lengths
// blended by `weights`; `speeds` are the samples' clip speeds (> 0).
PhaseStep advance_phase(const BlendSpaceLayout& layout, std::span<const float> weights, std::span<const double> speeds,
                        double phase, double dt_s, double rate);
// Unfolded clip time of sample s at phase P (in [a_s(0), a_s(0) + duration)); cycle c adds c * duration.
double sample_time_at(const BlendSpaceLayout& layout, std::size_t sample, double phase);
// The phase at which sample s is at clip time t (in [0, duration)).
double phase_at_time(const BlendSpaceLayout& layout, std::size_t sample, double time_s, double duration_s);

}  // namespace sinew::graph::detail
