#include "graph_diagram_layout.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <set>
#include <utility>

namespace sinew::cli {
namespace {

using graph::Definition;
using graph::kAnyStateIndex;
using graph::NodeKind;
using graph::OpCode;

// Binding strength of an expression's top operator: || 1, && 2, == != 3, < <= > >= 4, unary 5,
// operand 6 (the parser's levels, loosest first).
int precedence(OpCode op) {
  switch (op) {
    case OpCode::kOr: return 1;
    case OpCode::kAnd: return 2;
    case OpCode::kEqual:
    case OpCode::kNotEqual: return 3;
    case OpCode::kLess:
    case OpCode::kLessEqual:
    case OpCode::kGreater:
    case OpCode::kGreaterEqual: return 4;
    case OpCode::kNot:
    case OpCode::kNegate: return 5;
    default: return 6;
  }
}

const char* spelling(OpCode op) {
  switch (op) {
    case OpCode::kOr: return " || ";
    case OpCode::kAnd: return " && ";
    case OpCode::kEqual: return " == ";
    case OpCode::kNotEqual: return " != ";
    case OpCode::kLess: return " < ";
    case OpCode::kLessEqual: return " <= ";
    case OpCode::kGreater: return " > ";
    case OpCode::kGreaterEqual: return " >= ";
    case OpCode::kNot: return "!";
    case OpCode::kNegate: return "-";
    default: return "";
  }
}

// Shortest text that reads back to the same double.
std::string number_text(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g s", seconds);
  return text;
}

DiagramPoint add(DiagramPoint a, DiagramPoint b) { return {a.x + b.x, a.y + b.y}; }

// Where the ray from `from` (inside the box) toward `toward` leaves the box.
DiagramPoint border_point(const DiagramBox& box, DiagramPoint from, DiagramPoint toward) {
  const float dx = toward.x - from.x;
  const float dy = toward.y - from.y;
  float t = 1.0f;
  if (dx > 1e-6f) t = std::min(t, (box.x + box.width - from.x) / dx);
  if (dx < -1e-6f) t = std::min(t, (box.x - from.x) / dx);
  if (dy > 1e-6f) t = std::min(t, (box.y + box.height - from.y) / dy);
  if (dy < -1e-6f) t = std::min(t, (box.y - from.y) / dy);
  return {from.x + dx * t, from.y + dy * t};
}

// The straight arrow from box a to box b, shifted sideways by `offset` (perpendicular to a->b).
void straight_arrow(TransitionArrow& arrow, const DiagramBox& a, const DiagramBox& b, float offset) {
  const DiagramPoint ca = a.center();
  const DiagramPoint cb = b.center();
  const float dx = cb.x - ca.x;
  const float dy = cb.y - ca.y;
  const float length = std::max(std::sqrt(dx * dx + dy * dy), 1e-6f);
  const DiagramPoint shift{-dy / length * offset, dx / length * offset};
  const DiagramPoint sa = add(ca, shift);
  const DiagramPoint sb = add(cb, shift);
  arrow.start = border_point(a, sa, sb);
  arrow.end = border_point(b, sb, sa);
  arrow.control = {(arrow.start.x + arrow.end.x) * 0.5f, (arrow.start.y + arrow.end.y) * 0.5f};
}

std::string transition_tooltip(const Definition& def, const graph::MachineNode& machine,
                               const graph::TransitionNode& tr, std::uint32_t from) {
  std::string text = from == kAnyStateIndex ? std::string("*") : def.state(machine, from).name;
  text += " -> " + def.state(machine, tr.to).name;
  text += "\nwhen " + condition_text(tr.condition, def);
  text += "\n" + seconds_text(tr.duration_s) + (tr.curve == graph::Curve::kLinear ? " linear" : " smoothstep");
  text += ", priority " + std::to_string(tr.priority);
  if (tr.exit_time >= 0.0) text += ", exit time " + number_text(tr.exit_time);
  if (!tr.interruptible) text += ", not interruptible";
  if (tr.source == graph::FadeSource::kPlay) text += ", source plays";
  if (tr.sync) text += ", synced";
  return text;
}

// The child box's shape and label for a state's node, from the node's own sketch (its kind's row
// in src/graph/nodes/kinds.cpp); false when it has no box of its own (a clip).
bool describe_child(const Definition& def, graph::NodeIndex node, ChildKind& shape, std::string& label) {
  const graph::NodeSketch sketch = graph::sketch_node(def, node);
  switch (sketch.shape) {
    case graph::NodeSketch::Shape::kNone: return false;
    case graph::NodeSketch::Shape::kWeightBar: shape = ChildKind::kBlend; break;
    case graph::NodeSketch::Shape::kPlot1D: shape = ChildKind::kBlendSpace1D; break;
    case graph::NodeSketch::Shape::kPlot2D: shape = ChildKind::kBlendSpace2D; break;
    case graph::NodeSketch::Shape::kStates: shape = ChildKind::kMachine; break;
    case graph::NodeSketch::Shape::kBox: shape = ChildKind::kOther; break;
  }
  label = sketch.label;
  return true;
}

float child_height(ChildKind shape, const DiagramStyle& style) {
  return shape == ChildKind::kBlendSpace2D ? style.plot_size : style.child_height;
}

MachineLayout layout_machine(const Definition& def, std::uint32_t machine_index, float top, const DiagramStyle& style) {
  const graph::MachineNode& machine = def.machines()[machine_index];
  const std::uint32_t count = machine.state_count;
  MachineLayout out;
  out.machine = machine_index;
  out.title = "machine '" + machine.name + "'";

  // The machine's transitions: every candidate of its states, once, in index order.
  std::set<std::uint32_t> transitions;
  for (std::uint32_t s = 0; s < count; ++s) {
    const graph::StateNode& state = def.state(machine, s);
    for (std::uint32_t c = 0; c < state.candidate_count; ++c) transitions.insert(def.candidates()[state.first_candidate + c]);
  }
  std::vector<std::vector<std::uint32_t>> successors(count);
  std::vector<std::uint32_t> any_targets;
  for (const std::uint32_t t : transitions) {
    const graph::TransitionNode& tr = def.transitions()[t];
    if (tr.from == kAnyStateIndex) {
      any_targets.push_back(tr.to);
      out.has_any_state = true;
    } else {
      successors[tr.from].push_back(tr.to);
    }
  }

  // Columns by BFS depth from the initial state (an any-state transition leaves every state).
  constexpr std::uint32_t kUnreached = 0xFFFFFFFFu;
  std::vector<std::uint32_t> depth(count, kUnreached);
  std::deque<std::uint32_t> queue;
  depth[machine.initial] = 0;
  queue.push_back(machine.initial);
  while (!queue.empty()) {
    const std::uint32_t s = queue.front();
    queue.pop_front();
    auto visit = [&](std::uint32_t to) {
      if (depth[to] == kUnreached) {
        depth[to] = depth[s] + 1;
        queue.push_back(to);
      }
    };
    for (const std::uint32_t to : successors[s]) visit(to);
    for (const std::uint32_t to : any_targets) visit(to);
  }
  std::uint32_t columns = 0;
  for (const std::uint32_t d : depth) {
    if (d != kUnreached) columns = std::max(columns, d + 1);
  }
  for (std::uint32_t& d : depth) {
    if (d == kUnreached) d = columns;  // cannot happen for compiled graphs; laid out anyway
  }

  const float row_gap = std::max(style.row_gap, style.loop_height + 6.0f);  // room for a self-loop
  const float left = style.margin + (out.has_any_state ? style.state_width + style.column_gap : 0.0f);
  const float first_row = top + style.title_height + style.loop_height + 6.0f;
  std::vector<float> column_y(static_cast<std::size_t>(columns) + 1, first_row);
  float bottom = first_row;
  out.states.resize(count);
  for (std::uint32_t s = 0; s < count; ++s) {
    StateBox& box = out.states[s];
    const graph::StateNode& state = def.state(machine, s);
    const graph::Node& node = def.nodes()[state.node];
    box.state = s;
    box.column = depth[s];
    box.label = state.name;
    box.sublabel = graph::sketch_node(def, state.node).sublabel;
    float& y = column_y[box.column];
    box.box = {left + static_cast<float>(box.column) * (style.state_width + style.column_gap), y, style.state_width,
               style.state_height};
    y += style.state_height;
    ChildBox child;
    if (describe_child(def, state.node, child.shape, child.label)) {
      child.state = s;
      child.kind = node.kind;
      child.index = node.index;
      child.node = state.node;
      y += style.child_gap;
      child.box = {box.box.x, y, style.state_width, child_height(child.shape, style)};
      y += child.box.height;
      out.children.push_back(std::move(child));
    }
    bottom = std::max(bottom, y);
    y += row_gap;
  }
  if (out.has_any_state) {
    out.any_state = {style.margin, first_row, style.state_width, style.state_height};
    bottom = std::max(bottom, first_row + style.state_height);
  }

  // Arrows: one per (transition, from). Arrows between the same two states are spread sideways
  // around the line between their centres, measured from the lower state index's side.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> between;
  std::vector<std::uint32_t> loops(count, 0);
  for (const std::uint32_t t : transitions) {
    const graph::TransitionNode& tr = def.transitions()[t];
    TransitionArrow arrow;
    arrow.transition = t;
    arrow.from = tr.from;
    arrow.to = tr.to;
    arrow.tooltip = transition_tooltip(def, machine, tr, tr.from);
    const DiagramBox& target = out.states[tr.to].box;
    if (tr.from == kAnyStateIndex) {
      arrow.shape = ArrowShape::kFromAnyState;
      straight_arrow(arrow, out.any_state, target, 0.0f);
    } else if (tr.from == tr.to) {
      arrow.shape = ArrowShape::kSelfLoop;
      const float rise = style.loop_height * (1.0f + 0.3f * static_cast<float>(loops[tr.to]++));
      const DiagramPoint c = target.center();
      arrow.start = {c.x - 14.0f, target.y};
      arrow.end = {c.x + 14.0f, target.y};
      arrow.control = {c.x, target.y - rise};
    } else {
      between[{std::min(tr.from, tr.to), std::max(tr.from, tr.to)}].push_back(out.arrows.size());
    }
    out.arrows.push_back(std::move(arrow));
  }
  for (const auto& [pair, indices] : between) {
    const auto n = static_cast<float>(indices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) {
      TransitionArrow& arrow = out.arrows[indices[i]];
      float offset = (static_cast<float>(i) - (n - 1.0f) * 0.5f) * 2.0f * style.parallel_offset;
      // The sideways direction is that of the lower-to-higher arrow; flip it for the other way.
      if (arrow.from != pair.first) offset = -offset;
      straight_arrow(arrow, out.states[arrow.from].box, out.states[arrow.to].box, offset);
    }
  }

  float right = out.has_any_state ? out.any_state.x + out.any_state.width : 0.0f;
  for (const StateBox& box : out.states) right = std::max(right, box.box.x + box.box.width);
  out.bounds = {0.0f, top, right + style.margin, bottom - top + style.margin};
  return out;
}

}  // namespace

const char* node_kind_name(NodeKind kind) { return graph::node_kind_label(kind); }

std::string condition_text(const graph::Expression& condition, const Definition& definition) {
  if (condition.code.empty()) return "true";
  struct Operand {
    std::string text;
    int precedence;
  };
  static constexpr const char* kFacts[] = {"state_time", "normalized_time", "finished"};
  std::vector<Operand> stack;
  for (const graph::Instruction& in : condition.code) {
    switch (in.op) {
      case OpCode::kNumber: stack.push_back({number_text(in.number), 6}); break;
      case OpCode::kParam: stack.push_back({definition.parameters()[in.index].name, 6}); break;
      case OpCode::kFact: stack.push_back({in.index < 3 ? kFacts[in.index] : "?", 6}); break;
      case OpCode::kNot:
      case OpCode::kNegate: {
        if (stack.empty()) return "?";
        Operand& a = stack.back();
        a.text = std::string(spelling(in.op)) + (a.precedence < 5 ? "(" + a.text + ")" : a.text);
        a.precedence = 5;
        break;
      }
      default: {
        if (stack.size() < 2) return "?";
        Operand b = std::move(stack.back());
        stack.pop_back();
        Operand& a = stack.back();
        const int p = precedence(in.op);
        // Left-associative: the left operand needs parentheses when looser, the right when not tighter.
        std::string left = a.precedence < p ? "(" + a.text + ")" : a.text;
        std::string right = b.precedence <= p ? "(" + b.text + ")" : b.text;
        a.text = left + spelling(in.op) + right;
        a.precedence = p;
        break;
      }
    }
  }
  return stack.size() == 1 ? stack.back().text : "?";
}

DiagramLayout layout_diagram(const Definition& definition, const DiagramStyle& style) {
  DiagramLayout layout;
  float top = style.margin;
  float right = 0.0f;
  for (std::uint32_t m = 0; m < definition.machines().size(); ++m) {
    layout.machines.push_back(layout_machine(definition, m, top, style));
    const DiagramBox& b = layout.machines.back().bounds;
    top = b.y + b.height + style.section_gap;
    right = std::max(right, b.x + b.width);
  }
  const graph::Node& root = definition.nodes()[0];
  if (const graph::NodeSketch sketch = graph::sketch_node(definition, 0);
      sketch.shape == graph::NodeSketch::Shape::kPlot1D || sketch.shape == graph::NodeSketch::Shape::kPlot2D) {
    RootSpaceLayout& space = layout.root_space;
    space.present = true;
    space.index = root.index;
    describe_child(definition, 0, space.shape, space.label);
    const float size = space.shape == ChildKind::kBlendSpace2D ? 2.0f * style.plot_size : style.child_height;
    space.box = {style.margin, top + style.title_height, 2.0f * style.plot_size, size};
    top = space.box.y + space.box.height + style.section_gap;
    right = std::max(right, space.box.x + space.box.width + style.margin);
  }
  layout.bounds = {0.0f, 0.0f, right, top};
  return layout;
}

}  // namespace sinew::cli
