// The graph debugger of `sinew view GRAPH.json`: a Dear ImGui window at the right of the viewer
// with the node diagram (graph_diagram.hpp), the rewind controls and the event log.
//
// Live, after every world tick with dt > 0, the frame is recorded in the rewind ring (the last
// kRewindFrames frames: 10 s at 60 frames/s) and each machine's state changes are logged as
// transitions. Paused, the character shows a recorded frame: scrubbing (slider, the step buttons,
// or [ and ] held) copies that frame's Instance state into the live Instance and its transform
// into the actor; Play resumes live from it, discarding the recorded frames and the log entries
// after it. Nothing is allocated per frame once constructed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

#include "event_log.hpp"
#include "graph_diagram.hpp"
#include "rewind.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/scene/scene_component.hpp"

namespace sinew::cli {

class GraphDebugger {
 public:
  static constexpr std::size_t kRewindFrames = 600;

  GraphDebugger(std::shared_ptr<const graph::Binding> binding, std::size_t rewind_frames = kRewindFrames);

  // Call after each live world tick (dt_s > 0): advances the timeline, records, logs transitions.
  void after_live_tick(const graph::Instance& instance, const Transform& actor, double dt_s);

  bool paused() const { return paused_; }
  // Pauses on the newest recorded frame, or resumes live from the shown frame.
  void toggle_pause(graph::Instance& live, scene::SceneComponent& actor);
  // Paused: shows frame `frame` (clamped to the recorded ones).
  void show_frame(std::size_t frame, graph::Instance& live, scene::SceneComponent& actor);
  void step(int frames, graph::Instance& live, scene::SceneComponent& actor);
  // Resumes live from the shown frame; the later frames and log entries are dropped.
  void resume(graph::Instance& live, scene::SceneComponent& actor);

  // The debugger window (diagram, rewind, event log): a top-level Dear ImGui window.
  void window(graph::Instance& live, scene::SceneComponent& actor);
  // Its width on screen as of the last frame (the 3D view centres left of it).
  float window_width_px() const { return window_width_px_; }

  double time_s() const { return time_s_; }  // the timeline: graph time of the shown frame
  std::size_t shown_frame() const { return shown_; }
  const RewindRing& rewind() const { return ring_; }
  EventLog& events() { return log_; }
  const EventLog& events() const { return log_; }
  const GraphDiagram& diagram() const { return diagram_; }

  // The layout in screen pixels as last drawn, the live state, the rewind and the log, as JSON
  // (for tests and scripts: `sinew view --debugger-json`).
  void write_json(std::ostream& out, const graph::Instance& instance, const Transform& actor) const;

 private:
  void observe(const graph::Instance& instance);
  void sync_observed(const graph::Instance& instance);

  GraphDiagram diagram_;
  RewindRing ring_;
  EventLog log_;
  bool paused_ = false;
  std::size_t shown_ = 0;
  double time_s_ = 0.0;
  std::vector<std::uint32_t> seen_state_;  // per machine: the current state last frame
  std::vector<double> seen_state_time_;    // and its state time (a drop means re-entered)
  float window_width_px_ = 0.0f;
};

}  // namespace sinew::cli
