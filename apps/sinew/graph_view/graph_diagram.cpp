#include "graph_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sinew::cli {
namespace {

using graph::kAnyStateIndex;
using graph::kNoIndex;

constexpr ImU32 kBorder = IM_COL32(150, 155, 165, 255);
constexpr ImU32 kText = IM_COL32(235, 235, 235, 255);
constexpr ImU32 kTextDim = IM_COL32(165, 170, 180, 255);
constexpr ImU32 kArrow = IM_COL32(170, 175, 185, 255);
constexpr ImU32 kAnyArrow = IM_COL32(110, 160, 235, 255);
constexpr ImU32 kActiveArrow = IM_COL32(245, 200, 70, 255);
constexpr ImU32 kHoverArrow = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kWeightBar = IM_COL32(130, 235, 130, 255);
constexpr ImU32 kFadeBar = IM_COL32(245, 200, 70, 255);
constexpr ImU32 kChildFill = IM_COL32(40, 44, 54, 255);
constexpr ImU32 kPlotLine = IM_COL32(90, 100, 120, 255);

ImVec2 to_screen(DiagramPoint origin, DiagramPoint p) { return {origin.x + p.x, origin.y + p.y}; }

float distance_to_segment(ImVec2 p, ImVec2 a, ImVec2 b) {
  const float dx = b.x - a.x;
  const float dy = b.y - a.y;
  const float length2 = dx * dx + dy * dy;
  float t = length2 > 0.0f ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  const float ex = a.x + t * dx - p.x;
  const float ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

ImVec2 quadratic(ImVec2 a, ImVec2 c, ImVec2 b, float t) {
  const float u = 1.0f - t;
  return {u * u * a.x + 2.0f * u * t * c.x + t * t * b.x, u * u * a.y + 2.0f * u * t * c.y + t * t * b.y};
}

void arrow_head(ImDrawList* list, ImVec2 tip, ImVec2 from, ImU32 colour, float size) {
  float dx = tip.x - from.x;
  float dy = tip.y - from.y;
  const float length = std::max(std::sqrt(dx * dx + dy * dy), 1e-6f);
  dx /= length;
  dy /= length;
  const ImVec2 base{tip.x - dx * size, tip.y - dy * size};
  list->AddTriangleFilled(tip, ImVec2(base.x - dy * size * 0.5f, base.y + dx * size * 0.5f),
                          ImVec2(base.x + dy * size * 0.5f, base.y - dx * size * 0.5f), colour);
}

void dashed_line(ImDrawList* list, ImVec2 a, ImVec2 b, ImU32 colour, float thickness) {
  const float dx = b.x - a.x;
  const float dy = b.y - a.y;
  const float length = std::sqrt(dx * dx + dy * dy);
  const int dashes = std::max(1, static_cast<int>(length / 8.0f));
  for (int i = 0; i < dashes; i += 2) {
    const float t0 = static_cast<float>(i) / static_cast<float>(dashes);
    const float t1 = std::min(1.0f, static_cast<float>(i + 1) / static_cast<float>(dashes));
    list->AddLine(ImVec2(a.x + dx * t0, a.y + dy * t0), ImVec2(a.x + dx * t1, a.y + dy * t1), colour, thickness);
  }
}

// Text clipped to a box, left-aligned with a small inset.
void box_text(ImDrawList* list, ImVec2 at, float width, ImU32 colour, const char* text) {
  const ImVec4 clip(at.x, at.y, at.x + width - 4.0f, at.y + ImGui::GetFontSize() + 2.0f);
  list->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(at.x + 4.0f, at.y), colour, text, nullptr, 0.0f, &clip);
}

}  // namespace

GraphDiagram::GraphDiagram(const graph::Binding& binding, const DiagramStyle& style)
    : binding_(&binding), layout_(layout_diagram(binding.definition(), style)) {
  const graph::Definition& def = binding.definition();
  const std::size_t machines = def.machines().size();
  shares_.assign(machines, 1.0f);
  parent_machine_.assign(machines, kNoIndex);
  parent_state_.assign(machines, kNoIndex);
  for (std::uint32_t m = 0; m < machines; ++m) {
    const graph::MachineNode& machine = def.machines()[m];
    for (std::uint32_t s = 0; s < machine.state_count; ++s) {
      const graph::Node& node = def.nodes()[def.state(machine, s).node];
      if (node.kind == graph::NodeKind::kMachine) {
        parent_machine_[node.index] = m;
        parent_state_[node.index] = s;
      }
    }
  }
}

float GraphDiagram::state_weight(const graph::MachineRuntime& rt, std::uint32_t state) {
  float weight = state == rt.current ? rt.weight : 0.0f;
  const bool fading = rt.transition != kNoIndex;
  if (fading && (rt.play_source == state || (rt.snapshot_is_from_state && rt.from == state))) weight += 1.0f - rt.weight;
  return weight;
}

// A machine under a state has that state's share of its parent's share; a machine the diagram
// cannot place (under a blend, say) counts as fully weighted.
void GraphDiagram::compute_shares(const graph::Instance& instance) {
  for (std::uint32_t m = 0; m < shares_.size(); ++m) {
    float share = 1.0f;
    std::uint32_t at = m;
    for (int depth = 0; depth < 16 && parent_machine_[at] != kNoIndex; ++depth) {
      share *= state_weight(instance.machine(parent_machine_[at]), parent_state_[at]);
      at = parent_machine_[at];
    }
    shares_[m] = share;
  }
}

void GraphDiagram::draw(const graph::Instance& instance, float height_px) {
  compute_shares(instance);
  ImGui::BeginChild("diagram", ImVec2(0.0f, height_px), true, ImGuiWindowFlags_HorizontalScrollbar);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  origin_ = {origin.x, origin.y};
  draw_list_ = ImGui::GetWindowDrawList();
  for (const MachineLayout& machine : layout_.machines) draw_machine(machine, instance);
  if (layout_.root_space.present) {
    const RootSpaceLayout& space = layout_.root_space;
    draw_blend_space(space.index, space.shape, space.box, instance, space.label.c_str());
  }
  ImGui::Dummy(ImVec2(layout_.bounds.width, layout_.bounds.height));
  ImGui::EndChild();
}

void GraphDiagram::draw_machine(const MachineLayout& layout, const graph::Instance& instance) {
  ImDrawList* list = draw_list_;
  const graph::MachineRuntime& rt = instance.machine(layout.machine);
  const float share = shares_[layout.machine];
  const bool fading = rt.transition != kNoIndex;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const bool hovering_window = ImGui::IsWindowHovered();

  char text[96];
  std::snprintf(text, sizeof(text), "%s  %s  (share %.2f)", layout.title.c_str(), graph::status_name(rt.status),
                static_cast<double>(share));
  list->AddText(to_screen(origin_, {layout.bounds.x + 12.0f, layout.bounds.y}), kText, text);

  // Arrows under the boxes; the hovered one gets the tooltip.
  const TransitionArrow* hovered = nullptr;
  for (const TransitionArrow& arrow : layout.arrows) {
    const ImVec2 a = to_screen(origin_, arrow.start);
    const ImVec2 c = to_screen(origin_, arrow.control);
    const ImVec2 b = to_screen(origin_, arrow.end);
    bool near = false;
    if (hovering_window) {
      if (arrow.shape == ArrowShape::kSelfLoop) {
        ImVec2 previous = a;
        for (int i = 1; i <= 12 && !near; ++i) {
          const ImVec2 next = quadratic(a, c, b, static_cast<float>(i) / 12.0f);
          near = distance_to_segment(mouse, previous, next) < 5.0f;
          previous = next;
        }
      } else {
        near = distance_to_segment(mouse, a, b) < 5.0f;
      }
    }
    if (near && hovered == nullptr) hovered = &arrow;
    const bool active = fading && rt.transition == arrow.transition &&
                        (arrow.from == kAnyStateIndex || arrow.from == rt.from);
    ImU32 colour = arrow.shape == ArrowShape::kFromAnyState ? kAnyArrow : kArrow;
    float thickness = 1.5f;
    if (active) {
      colour = kActiveArrow;
      thickness = 2.0f + 4.0f * rt.weight;  // grows as the target fades in
    }
    if (near) colour = kHoverArrow;
    if (arrow.shape == ArrowShape::kSelfLoop) {
      list->AddBezierQuadratic(a, c, b, colour, thickness, 16);
      arrow_head(list, b, quadratic(a, c, b, 0.8f), colour, 8.0f);
    } else {
      if (arrow.shape == ArrowShape::kFromAnyState) {
        dashed_line(list, a, b, colour, thickness);
      } else {
        list->AddLine(a, b, colour, thickness);
      }
      arrow_head(list, b, a, colour, 8.0f + thickness);
    }
  }
  if (hovered != nullptr) ImGui::SetTooltip("%s", hovered->tooltip.c_str());

  if (layout.has_any_state) {
    const DiagramBox& box = layout.any_state;
    const ImVec2 p0 = to_screen(origin_, {box.x, box.y});
    const ImVec2 p1 = to_screen(origin_, {box.x + box.width, box.y + box.height});
    list->AddRectFilled(p0, p1, kChildFill, 4.0f);
    list->AddRect(p0, p1, kAnyArrow, 4.0f);
    box_text(list, ImVec2(p0.x, p0.y + 4.0f), box.width, kAnyArrow, "* any state");
  }

  for (const StateBox& state : layout.states) {
    const float weight = state_weight(rt, state.state) * share;
    const bool current = state.state == rt.current && share > 0.0f;
    const bool source = !current && weight > 0.0f;
    const ImVec2 p0 = to_screen(origin_, {state.box.x, state.box.y});
    const ImVec2 p1 = to_screen(origin_, {state.box.x + state.box.width, state.box.y + state.box.height});
    list->AddRectFilled(p0, p1, current ? kActiveStateFill : (source ? kFadingStateFill : kIdleStateFill), 4.0f);
    list->AddRect(p0, p1, current ? kWeightBar : kBorder, 4.0f, 0, current ? 2.0f : 1.0f);
    // The weight as a bar along the bottom edge.
    if (weight > 0.0f) {
      list->AddRectFilled(ImVec2(p0.x + 2.0f, p1.y - 5.0f), ImVec2(p0.x + 2.0f + (state.box.width - 4.0f) * weight, p1.y - 2.0f),
                          current ? kWeightBar : kFadeBar);
    }
    box_text(list, ImVec2(p0.x, p0.y + 2.0f), state.box.width, kText, state.label.c_str());
    box_text(list, ImVec2(p0.x, p0.y + 2.0f + ImGui::GetFontSize()), state.box.width, kTextDim, state.sublabel.c_str());
  }
  for (const ChildBox& child : layout.children) {
    draw_child(child, instance, state_weight(rt, child.state) * share);
  }
}

void GraphDiagram::draw_child(const ChildBox& child, const graph::Instance& instance, float share) {
  ImDrawList* list = draw_list_;
  if (child.shape == ChildKind::kBlendSpace1D || child.shape == ChildKind::kBlendSpace2D) {
    draw_blend_space(child.index, child.shape, child.box, instance, child.label.c_str());
    return;
  }
  const ImVec2 p0 = to_screen(origin_, {child.box.x, child.box.y});
  const ImVec2 p1 = to_screen(origin_, {child.box.x + child.box.width, child.box.y + child.box.height});
  list->AddRectFilled(p0, p1, kChildFill, 2.0f);
  list->AddRect(p0, p1, share > 0.0f ? kWeightBar : kBorder, 2.0f);
  box_text(list, ImVec2(p0.x, p0.y + 1.0f), child.box.width, kText, child.label.c_str());
  // The node's live line and bar, from its kind (graph::live_node).
  const graph::NodeLive live = graph::live_node(instance, child.node, share);
  if (live.bar >= 0.0f) {
    list->AddRectFilled(ImVec2(p0.x + 2.0f, p1.y - 5.0f), ImVec2(p0.x + 2.0f + (child.box.width - 4.0f) * live.bar, p1.y - 2.0f),
                        kWeightBar);
  }
  const char* text = live.text.c_str();
  box_text(list, ImVec2(p0.x, p0.y + 1.0f + ImGui::GetFontSize()), child.box.width, kTextDim, text);
}

// A plot of the space's sample positions (dots sized by weight, named by clip), its Delaunay
// triangles for 2D, and the input after smoothing as a cross.
void GraphDiagram::draw_blend_space(std::uint32_t space_index, ChildKind shape, const DiagramBox& box,
                                    const graph::Instance& instance, const char* label) {
  ImDrawList* list = draw_list_;
  const graph::Definition& def = instance.definition();
  const graph::BlendSpaceLayout& space = binding_->blend_space_layout(space_index);
  const graph::BlendSpaceRuntime& rt = instance.blend_space(space_index);
  const auto weights = instance.blend_space_weights(space_index);
  const auto samples = def.samples(def.blend_spaces()[space_index]);
  const ImVec2 p0 = to_screen(origin_, {box.x, box.y});
  const ImVec2 p1 = to_screen(origin_, {box.x + box.width, box.y + box.height});
  list->AddRectFilled(p0, p1, kChildFill, 2.0f);
  list->AddRect(p0, p1, kBorder, 2.0f);
  char text[96];
  if (shape == ChildKind::kBlendSpace2D) {
    std::snprintf(text, sizeof(text), "%s (%.2f, %.2f)", label, rt.input[0], rt.input[1]);
  } else {
    std::snprintf(text, sizeof(text), "%s %.2f", label, rt.input[0]);
  }
  box_text(list, ImVec2(p0.x, p0.y + 1.0f), box.width, kText, text);

  // Data range with a margin, and the plot area under the title.
  double lo[2] = {rt.input[0], rt.input[1]};
  double hi[2] = {rt.input[0], rt.input[1]};
  for (const auto& p : space.positions) {
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], p[static_cast<std::size_t>(a)]);
      hi[a] = std::max(hi[a], p[static_cast<std::size_t>(a)]);
    }
  }
  const float top = p0.y + ImGui::GetFontSize() + 6.0f;
  const ImVec2 area0{p0.x + 10.0f, top + 6.0f};
  const ImVec2 area1{p1.x - 10.0f, p1.y - 10.0f};
  auto map = [&](double x, double y) {
    const double fx = hi[0] > lo[0] ? (x - lo[0]) / (hi[0] - lo[0]) : 0.5;
    const double fy = hi[1] > lo[1] ? (y - lo[1]) / (hi[1] - lo[1]) : 0.5;
    const float sy = shape == ChildKind::kBlendSpace2D ? static_cast<float>(fy) : 0.5f;
    return ImVec2(area0.x + static_cast<float>(fx) * (area1.x - area0.x), area1.y - sy * (area1.y - area0.y));
  };
  if (shape == ChildKind::kBlendSpace2D) {
    for (const auto& t : space.triangles) {
      const auto& a = space.positions[t[0]];
      const auto& b = space.positions[t[1]];
      const auto& c = space.positions[t[2]];
      list->AddTriangle(map(a[0], a[1]), map(b[0], b[1]), map(c[0], c[1]), kPlotLine, 1.0f);
    }
  } else {
    list->AddLine(map(lo[0], 0.0), map(hi[0], 0.0), kPlotLine, 1.0f);
  }
  for (std::size_t k = 0; k < space.positions.size() && k < weights.size(); ++k) {
    const ImVec2 at = map(space.positions[k][0], space.positions[k][1]);
    const float w = weights[k];
    list->AddCircleFilled(at, 2.5f + 5.0f * w, w > 0.0f ? kWeightBar : kBorder);
    if (shape == ChildKind::kBlendSpace2D && k < samples.size()) {
      const std::uint32_t clip = def.nodes()[samples[k].clip_node].index;
      list->AddText(ImVec2(at.x + 5.0f, at.y - ImGui::GetFontSize()), kTextDim, def.clips()[clip].clip.c_str());
    }
  }
  const ImVec2 input = map(rt.input[0], rt.input[1]);
  list->AddLine(ImVec2(input.x - 6.0f, input.y), ImVec2(input.x + 6.0f, input.y), kActiveArrow, 2.0f);
  list->AddLine(ImVec2(input.x, input.y - 6.0f), ImVec2(input.x, input.y + 6.0f), kActiveArrow, 2.0f);
}

}  // namespace sinew::cli
