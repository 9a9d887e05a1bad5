// Parameter scripts for headless runs: {"events":[{"t":1.0,"set":{"speed":1.5}},{"t":4.2,"fire":"jump"}]}.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::graph {

struct ScriptEvent {
  double t_s = 0.0;        // graph seconds since the run started
  ParamIndex param = 0;
  double value = 0.0;      // the value to set (1 for "fire")
  std::array<double, 3> vec3{0.0, 0.0, 0.0};  // vec3 parameters: the value to set
};

// Events in time order (file order among equal times).
struct Script {
  std::vector<ScriptEvent> events;
};

// Checks parameter names and value types against `definition`; errors read
// "<source>: <json pointer>: <what>".
Result<Script> parse_script(std::string_view text, const std::string& source, const Definition& definition);

// Applies the events of `script` from index `next` on whose time is <= t_s; returns the index of
// the first event not applied.
std::size_t apply_script(const Script& script, std::size_t next, double t_s, Instance& instance);

}  // namespace sinew::graph
