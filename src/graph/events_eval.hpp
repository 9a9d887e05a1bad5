// Internal: firing clip events (docs/graph-format.md, "Events"). A clip node's playhead moves, in
// one update, along an unfolded clip-time line (loops repeat the clip every duration, ping-pong
// every two durations, once-clips not at all); every image of an event on that line that the move
// crosses fires it once, in the order crossed, into the Instance's event buffer.
#pragma once

#include <cstdint>

#include "sinew/graph/instance_state.hpp"

namespace sinew::graph::detail {

struct PlayheadSweep {
  double from_s = 0.0;    // unfolded clip time at the start of the update
  double to_s = 0.0;      // at its end (< from_s: playing backwards)
  double period_s = 0.0;  // loops: the duration; ping-pong: twice the duration; once: 0 (no repeat)
  double duration_s = 0.0;
  bool ping_pong = false;      // images at t + 2nd and 2d - t + 2nd (one image at a bounce)
  bool include_start = false;  // first update after entry: an image exactly at from_s fires too
  double dt_s = 0.0;           // graph seconds of the update
  double graph_s_per_clip_s = 0.0;  // for FiredEvent::offset_s (0: the playhead does not move)
};

// Fires the events of clip node `clip_node` that `sweep` crosses, if `weight` (the node's weight
// in the output) is > 0 and >= each event's threshold. Past the buffer's capacity, counts drops.
void fire_clip_events(InstanceState& s, std::uint32_t clip_node, float weight, const PlayheadSweep& sweep);

// The sweep of a Player's advance: `before_s` and `was_reflected` as they were before it, the
// player as it is after it.
PlayheadSweep player_sweep(const Player& after, double dt_s, double before_s, bool was_reflected, bool include_start);

}  // namespace sinew::graph::detail
