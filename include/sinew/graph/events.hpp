// FiredEvent: one crossing of a clip event by a clip node's playhead during an update
// (docs/graph-format.md, "Events"). Instance::events() returns those of the last update.
#pragma once

#include <cstdint>

namespace sinew::graph {

struct FiredEvent {
  std::uint32_t event = 0;      // index into Definition::event_names()
  std::uint32_t clip_node = 0;  // index into Definition::clips()
  float weight = 0.0f;          // the clip node's weight in the output pose in that update
  double clip_time_s = 0.0;     // the event's time in the clip (seconds since clip start)
  // Graph seconds from the start of the update to the crossing, in [0, dt]: sub-steps of an
  // update fire the crossings with offset_s <= their own step.
  double offset_s = 0.0;
};

}  // namespace sinew::graph
