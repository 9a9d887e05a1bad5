// `sinew view GRAPH.json`: the viewer on a character actor driven by an animation graph. The
// keyboard fills the actor's InputState (scene::InputComponent turns it into the graph's speed and
// triggers and the actor's motion), the world ticks each frame, and the panel shows the graph's
// machines and parameters live (parameters editable).
#pragma once

#include <string>

#include "sinew/render/viewer.hpp"

namespace sinew::cli {

struct GraphViewArgs {
  std::string graph;  // the graph file (.json); it names its asset
  // Keys held by script, for headless runs: "T:KEY" presses KEY at T seconds of viewer time,
  // "T:-KEY" releases it; comma-separated. Keys: W A S D UP DOWN LEFT RIGHT SHIFT SPACE 1 2.
  std::string keys;
  double travel_per_speed = 1.0;  // scene::InputMap::travel_per_speed
  std::string fallback_out;       // without a display: render the run headless to this file
  double walk_speed_mps = 1.5;    // scene::InputMap: the speed W asks for
  double run_speed_mps = 3.0;     // and W with Shift
  std::string debugger_json;      // when set: the graph debugger's state as JSON, written at exit
  std::string ground;             // a ground file (docs/scene.md, "Terrain") the character walks on
};

// Loads, spawns and runs the viewer with `options`; prints the final state and the states
// entered on stdout when it returns. Returns the exit code.
int run_graph_view(const GraphViewArgs& args, const render::ViewerOptions& options);

}  // namespace sinew::cli
