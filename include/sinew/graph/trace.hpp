// What tools print about a running instance: the trace line of `sinew graph run --trace`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sinew/graph/instance.hpp"

namespace sinew::graph {

// The node that a layer, additive or IK node (or a chain of them) shows the state of: their base
// or input, followed down; `node` itself for other kinds. The graph's "root machine" is
// through_pose_operations(def, 0) when that is a machine.
NodeIndex through_pose_operations(const Definition& def, NodeIndex node);

// The current state of the root machine, with nested machines' states appended after '/'
// ("ground/walk"); "" when the root is not a machine.
std::string state_path(const Instance& instance);

// {"t":..,"state":"..","status":"normal|transitioning|finished",
//  "transition":{"from":"..","to":"..","weight":..}|null,"params":{name: value, ...}}
// for the root machine; keys in that order, parameters in declaration order. `weight` is the
// weight of the target state ("to") after the blend curve.
// Version 2 graphs add, when present: "blend_spaces":[{"name","input":[..],"weights":[..],"phase"}]
// (phase for synced spaces), and when a clip extracts root motion
// "root_motion":{"translation":[x,y,z],"yaw_deg":a} (the last update's delta) and, given an actor,
// "actor":{"position":[x,y,z],"yaw_deg":a} (its accumulated placement).
// Every line ends with "events":[{"name","clip","time","weight","offset"}, ...]: the events the
// last update fired (docs/graph-format.md, "Events"), and "events_dropped":n when some did not fit.
nlohmann::ordered_json trace_json(double t_s, const Instance& instance, const ActorMotion* actor = nullptr);
// One entry of "events" per fired event: name, clip (the clip node's clip as the graph names it),
// time (clip seconds), weight, offset (graph seconds into the update that fired it).
nlohmann::ordered_json events_json(const Definition& def, std::span<const FiredEvent> events);
nlohmann::ordered_json root_motion_json(const RootMotion& delta);
nlohmann::ordered_json actor_json(const ActorMotion& actor);

// A float printed as its shortest decimal form, widened (0.4f -> 0.4, not 0.4000000059604645).
double shortest_double(float value);

}  // namespace sinew::graph
