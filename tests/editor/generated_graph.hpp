// The 500-node graph of issue 23's speed goals (100 machines, 400 blends), generated in code: the
// editor model's test (large_graph_test.cpp) and the canvas's (tests/apps/edit_canvas_test.cpp).
// tools/editor_large_graph.py writes the same graph to a file for `sinew edit --frames`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace sinew::editor::test {

inline std::string generated_graph() {
  using nlohmann::json;
  json blends = json::array(), machines = json::array();
  auto blend_name = [](int i) { return "blend_" + std::to_string(i); };
  for (int i = 0; i < 400; ++i) {
    blends.push_back({{"name", blend_name(i)}, {"parameter", "speed"}, {"range", {1.0, 3.0}},
                      {"from", {{"clip", "Walking"}}}, {"to", {{"clip", "Running"}}}});
  }
  json top_states = json::array(), top_transitions = json::array();
  int next_blend = 0;
  for (int m = 1; m < 100; ++m) {
    json states = json::array(), transitions = json::array();
    for (int s = 0; s < 4; ++s) {
      states.push_back({{"name", "s" + std::to_string(s)}, {"blend", blend_name(next_blend++)}});
      transitions.push_back({{"from", "s" + std::to_string(s)}, {"to", "s" + std::to_string((s + 1) % 4)},
                             {"when", "speed > " + std::to_string(s)}, {"duration", 0.2}});
    }
    machines.push_back({{"name", "m" + std::to_string(m)}, {"states", states}, {"transitions", transitions}});
    top_states.push_back({{"name", "t" + std::to_string(m)}, {"machine", "m" + std::to_string(m)}});
    top_transitions.push_back({{"from", "*"}, {"to", "t" + std::to_string(m)}, {"when", "choice == " + std::to_string(m)}});
  }
  for (int s = 0; s < 4; ++s) {
    top_states.push_back({{"name", "b" + std::to_string(s)}, {"blend", blend_name(next_blend++)}});
    top_transitions.push_back({{"from", "*"}, {"to", "b" + std::to_string(s)}, {"when", "choice == " + std::to_string(200 + s)}});
  }
  const json top = {{"name", "top"}, {"states", top_states}, {"transitions", top_transitions}};
  machines.insert(machines.begin(), top);
  const json doc = {{"format", "sinew-graph"}, {"version", 1},
                    {"parameters", {{{"name", "speed"}, {"type", "float"}}, {{"name", "choice"}, {"type", "int"}}}},
                    {"blends", blends}, {"machines", machines}, {"root", {{"machine", "top"}}}};
  return doc.dump();
}

}  // namespace sinew::editor::test
