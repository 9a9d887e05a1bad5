// The graph debugger's node diagram drawn with Dear ImGui draw lists (the layout is
// graph_diagram_layout.hpp, computed once). Live each frame from an Instance: the active state
// filled green with a bar of its weight, a fading source filled amber with its (1 - weight) bar,
// the active transition's arrow thick and amber (thickness grows with the fade weight), any-state
// arrows dashed blue, self-loops as arcs; a hovered arrow shows its condition as a tooltip. Under
// their states: blends with their weight, blend spaces as plots (2D: samples, triangulation and
// the input point; 1D: a line), nested machines with their current state, other node kinds as
// generic boxes with their kind's name.
#pragma once

#include <cstdint>
#include <vector>

#include <imgui.h>

#include "graph_diagram_layout.hpp"
#include "sinew/graph/instance.hpp"

namespace sinew::cli {

// Fill colours, also what the screenshot test looks for (RGB).
inline constexpr ImU32 kActiveStateFill = IM_COL32(36, 150, 64, 255);
inline constexpr ImU32 kFadingStateFill = IM_COL32(160, 118, 30, 255);
inline constexpr ImU32 kIdleStateFill = IM_COL32(52, 56, 66, 255);

class GraphDiagram {
 public:
  explicit GraphDiagram(const graph::Binding& binding, const DiagramStyle& style = {});

  const DiagramLayout& layout() const { return layout_; }
  // Draws the diagram into the current window (a scrolling child region `height_px` tall).
  // Allocates nothing.
  void draw(const graph::Instance& instance, float height_px);
  // Screen position of the diagram's origin in the last draw (for the debugger's JSON dump).
  DiagramPoint screen_origin() const { return origin_; }
  // Share of the graph's output of each machine (1 for the root machine), as of the last draw.
  float machine_share(std::uint32_t machine) const { return shares_[machine]; }
  // Weight of state `state` of machine `machine` in that machine's output.
  static float state_weight(const graph::MachineRuntime& rt, std::uint32_t state);

  // Recomputes machine_share() from the instance (draw() does it too).
  void compute_shares(const graph::Instance& instance);

 private:
  void draw_machine(const MachineLayout& machine, const graph::Instance& instance);
  void draw_child(const ChildBox& child, const graph::Instance& instance, float share);
  void draw_blend_space(std::uint32_t space, ChildKind shape, const DiagramBox& box, const graph::Instance& instance,
                        const char* label);

  const graph::Binding* binding_;
  DiagramLayout layout_;
  std::vector<float> shares_;                 // per machine
  std::vector<std::uint32_t> parent_machine_;  // per machine: the machine whose state plays it, or kNoIndex
  std::vector<std::uint32_t> parent_state_;
  DiagramPoint origin_;
  ImDrawList* draw_list_ = nullptr;
};

}  // namespace sinew::cli
