// Read-only views of a running Instance for tools (viewer panels, debuggers): names resolved,
// weights per state. Building a view allocates (vectors of state entries); call it from UI code,
// not from the per-character hot loop.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/graph/instance.hpp"

namespace sinew::graph {

struct StateView {
  std::string_view name;
  float weight = 0.0f;      // share of the machine's output pose, 0..1
  bool current = false;     // the state the machine is in (the target while fading)
};

struct TransitionView {
  std::string_view from;
  std::string_view to;
  float weight = 0.0f;          // of `to`, after the curve
  double elapsed_s = 0.0;
  double duration_s = 0.0;
  bool from_snapshot = false;   // fading from a held pose (freeze or interruption)
};

struct MachineView {
  std::string_view name;
  MachineStatus status = MachineStatus::kNormal;
  double state_time_s = 0.0;     // seconds in the current state
  std::vector<StateView> states;  // in definition order
  bool transitioning = false;
  TransitionView transition;      // valid when `transitioning`
};

// The machine `machine_index` (into Definition::machines()). While fading from a snapshot of
// a plain state, that state is shown with the outgoing weight; after an interruption the
// outgoing weight belongs to a blended snapshot and no state shows it.
MachineView machine_view(const Instance& instance, std::size_t machine_index);

struct ParamView {
  std::string_view name;
  ParamType type = ParamType::kFloat;
  double value = 0.0;  // bools and triggers as 0/1
};
std::vector<ParamView> param_views(const Instance& instance);

// What the debugger's node diagram shows of a node, GL-free (apps/sinew's graph_diagram_layout.cpp
// draws it); each kind describes its own nodes (its row in src/graph/nodes/kinds.cpp).
struct NodeSketch {
  enum class Shape : std::uint8_t {
    kNone,       // no box of its own: the state shows `sublabel` (a clip's name)
    kBox,        // a box with `label` and a line of live text
    kWeightBar,  // a box with a weight bar along its bottom edge (NodeLive::bar)
    kPlot1D,     // a plot of sample positions on a line (index into the blend spaces)
    kPlot2D,     // a plot of sample positions in a plane, with triangles
    kStates,     // a state machine, laid out as its own section below
  };
  Shape shape = Shape::kBox;
  std::string label;     // "blend 'locomotion' (speed)", "layer #0"
  std::string sublabel;  // what a state box that plays the node shows under the state's name
};
NodeSketch sketch_node(const Definition& definition, NodeIndex node);

// The node's live line in the diagram: "to 0.40", "-> walk (below)", "layers 0.50 1.00".
struct NodeLive {
  std::string text;
  float bar = -1.0f;  // kWeightBar: the bar's fill in [0, 1]
};
// `share`: the node's weight in its machine's output.
NodeLive live_node(const Instance& instance, NodeIndex node, float share);

}  // namespace sinew::graph
