// The motion-matching nodes' state for tools (Python's Graph.motion_matchers; docs/python.md):
// per node what the controller plays and chose, as JSON.
#pragma once

#include <nlohmann/json.hpp>

#include "sinew/graph/instance.hpp"

namespace sinew::graph {

// {"<node name>": {"clip", "clip_time_s", "frame", "placement", "goal", "predicted_1s" (as the
// trace, docs/graph-format.md "Motion matchers"), "rejected_goals", "time_s" (the controller's
// clock, s), "searches", "transitions" (counts since the node was entered), "searched" (in the
// last update), "updates_since_search" (updates with dt > 0 since the last that searched: 0 on
// it), "since_search_s" (time_s minus the last search's; null before one), "last_search":
// {"reason", "frame", "clip", "clip_time_s", "cost", "channel_costs", "continuing_frame",
// "continuing_cost", "switched", "search_us", "time_s"} or null}}. Empty without such nodes.
nlohmann::ordered_json motion_matchers_state_json(const Instance& instance);

}  // namespace sinew::graph
