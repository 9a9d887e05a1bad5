// What tools print about a running instance: the trace line of `sinew graph run --trace`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sinew/graph/instance.hpp"

namespace sinew::graph {

// The current state of the root machine, with nested machines' states appended after '/'
// ("ground/walk"); "" when the root is not a machine.
std::string state_path(const Instance& instance);

// {"t":..,"state":"..","status":"normal|transitioning|finished",
//  "transition":{"from":"..","to":"..","weight":..}|null,"params":{name: value, ...}}
// for the root machine; keys in that order, parameters in declaration order. `weight` is the
// weight of the target state ("to") after the blend curve.
nlohmann::ordered_json trace_json(double t_s, const Instance& instance);

// A float printed as its shortest decimal form, widened (0.4f -> 0.4, not 0.4000000059604645).
double shortest_double(float value);

}  // namespace sinew::graph
