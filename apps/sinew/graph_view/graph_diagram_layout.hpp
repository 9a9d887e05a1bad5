// The graph debugger's node diagram, laid out once per Definition (no Dear ImGui, no GL: the layout
// is unit-tested by graph_diagram_layout_test). graph_diagram.hpp draws it with live weights.
//
// Each state machine is a section: its states as boxes in columns by BFS depth from the initial
// state (column d holds the states first reached in d transitions, in state order; states the BFS
// cannot reach, which compile() rejects, go in a last column), an "any state" box ("*") left of
// column 0 when the machine has any-state transitions, and one arrow per (transition, from) pair:
// a straight arrow between box borders (a pair of opposite transitions is drawn as two parallel
// arrows a few pixels apart), a loop above the box for a self-transition, an arrow from "*" for an
// any-state one. The node a state plays, when it is not a clip, is a child box under the state
// box: a blend, a blend space (a plot for 2D, a line for 1D), a nested machine (drawn as its own
// section below, linked by name), or any other kind as a generic box with its kind's name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/inspect.hpp"

namespace sinew::cli {

// Diagram units are pixels at zoom 1, origin at the top left, y down.
struct DiagramPoint {
  float x = 0.0f;
  float y = 0.0f;
};

struct DiagramBox {
  float x = 0.0f;
  float y = 0.0f;
  float width = 0.0f;
  float height = 0.0f;

  DiagramPoint center() const { return {x + width * 0.5f, y + height * 0.5f}; }
  bool contains(DiagramPoint p) const { return p.x >= x && p.x <= x + width && p.y >= y && p.y <= y + height; }
  // Whether the boxes share interior area (touching edges do not count).
  bool overlaps(const DiagramBox& o) const {
    return x < o.x + o.width && o.x < x + width && y < o.y + o.height && o.y < y + height;
  }
};

enum class ArrowShape : std::uint8_t { kStraight, kSelfLoop, kFromAnyState };

struct TransitionArrow {
  std::uint32_t transition = 0;                  // into Definition::transitions()
  std::uint32_t from = graph::kAnyStateIndex;    // state index within the machine, or "*"
  std::uint32_t to = 0;
  ArrowShape shape = ArrowShape::kStraight;
  // The arrow's path: start (on the source box border), an optional control point (the top of a
  // self-loop; otherwise the midpoint) and end (on the target box border, where the head is).
  DiagramPoint start;
  DiagramPoint control;
  DiagramPoint end;
  std::string tooltip;  // "idle -> walk\nwhen speed > 0.1\n0.2 s linear, priority 0"
};

enum class ChildKind : std::uint8_t { kBlend, kBlendSpace1D, kBlendSpace2D, kMachine, kOther };

// The non-clip node a state plays, as a box under the state.
struct ChildBox {
  std::uint32_t state = 0;  // the state that plays it (within the machine)
  graph::NodeKind kind = graph::NodeKind::kClip;
  std::uint32_t index = 0;  // into that kind's array (Definition::blends(), blend_spaces(), ...)
  graph::NodeIndex node = 0;  // the node itself
  ChildKind shape = ChildKind::kOther;
  DiagramBox box;
  std::string label;  // "blend 'locomotion' (speed)", "blend space 'mood'", "layer #0"
};

struct StateBox {
  std::uint32_t state = 0;  // within the machine
  std::uint32_t column = 0;  // BFS depth from the initial state
  DiagramBox box;
  std::string label;     // the state's name
  std::string sublabel;  // its clip's name, or the kind of node it plays
};

struct MachineLayout {
  std::uint32_t machine = 0;  // into Definition::machines()
  std::string title;          // "machine 'locomotion'"
  DiagramBox bounds;          // everything below, the title included
  bool has_any_state = false;
  DiagramBox any_state;       // the "*" box (when has_any_state)
  std::vector<StateBox> states;  // in state order: states[s].state == s
  std::vector<TransitionArrow> arrows;
  std::vector<ChildBox> children;
};

// A blend space that is the graph's root (no machine to hang it under).
struct RootSpaceLayout {
  bool present = false;
  std::uint32_t index = 0;
  ChildKind shape = ChildKind::kBlendSpace1D;
  DiagramBox box;
  std::string label;
};

struct DiagramLayout {
  std::vector<MachineLayout> machines;  // in Definition::machines() order
  RootSpaceLayout root_space;
  DiagramBox bounds;                    // of the whole diagram
};

struct DiagramStyle {
  float state_width = 120.0f;
  float state_height = 40.0f;
  float column_gap = 70.0f;    // between a column's boxes and the next column's
  float row_gap = 24.0f;       // between a state's slot and the next one in the column
  float child_gap = 8.0f;      // between a state box and its child box
  float child_height = 34.0f;  // blends, 1D blend spaces, machines, other kinds
  float plot_size = 120.0f;    // a 2D blend space's plot (square)
  float title_height = 22.0f;
  float section_gap = 30.0f;   // between machine sections
  float margin = 12.0f;
  float parallel_offset = 5.0f;  // half the distance between two opposite arrows
  float loop_height = 22.0f;     // how far above its box a self-loop rises
};

// "clip", "blend", "machine", "blend space", or "kind N" for kinds this viewer does not know.
const char* node_kind_name(graph::NodeKind kind);

// The condition as infix text that parse_expression reads back to the same code, with only the
// parentheses precedence needs: "speed > 0.1 && !jump". An empty expression is "true".
std::string condition_text(const graph::Expression& condition, const graph::Definition& definition);

// The diagram of every machine of `definition` (and a root blend space). Sized by `style`.
DiagramLayout layout_diagram(const graph::Definition& definition, const DiagramStyle& style = {});

}  // namespace sinew::cli
