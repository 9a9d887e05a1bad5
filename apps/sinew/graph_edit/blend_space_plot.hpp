// What the blend-space point editor draws (docs/editor.md, "Blend spaces"): the samples'
// positions and the triangulation the runtime built at bind (BlendSpaceLayout, the same Delaunay
// triangles and 1D order the weights come from, not a second computation), or, while the graph
// is in error, the positions written in the file alone.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sinew/editor/document.hpp"
#include "sinew/graph/binding.hpp"

namespace sinew::cli {

struct BlendSpacePlot {
  bool two_d = false;
  // True when points, triangles and order are the live binding's (the document is the graph
  // playing); false: points are the file's numbers (0 where a position is not a number).
  bool bound = false;
  std::vector<std::array<double, 2>> points;            // per sample, in the parameters' units
  std::vector<std::array<std::uint32_t, 3>> triangles;  // 2D: Delaunay, counter-clockwise
  std::vector<std::uint32_t> order;                     // 1D: samples by position
};

// The plot of blend space `space` of `doc`; `current` is the binding of the graph playing when it
// is the document's (null otherwise: an edit in error keeps an older graph playing).
BlendSpacePlot blend_space_plot(const editor::Document& doc, editor::NodeId space, const graph::Binding* current);

}  // namespace sinew::cli
