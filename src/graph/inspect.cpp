#include "sinew/graph/inspect.hpp"

#include <cstdio>
#include <string>

#include "nodes/kind_table.hpp"

namespace sinew::graph {

MachineView machine_view(const Instance& instance, std::size_t machine_index) {
  const Definition& def = instance.definition();
  const MachineNode& machine = def.machines()[machine_index];
  const MachineRuntime& rt = instance.machine(machine_index);
  MachineView view;
  view.name = machine.name;
  view.status = rt.status;
  view.state_time_s = rt.state_time_s;
  view.states.resize(machine.state_count);
  for (std::uint32_t s = 0; s < machine.state_count; ++s) view.states[s].name = def.state(machine, s).name;
  view.states[rt.current].current = true;
  view.states[rt.current].weight = rt.weight;
  if (rt.transition == kNoIndex) return view;

  view.transitioning = true;
  view.transition = {def.state(machine, rt.from).name, def.state(machine, rt.current).name, rt.weight,
                     rt.fade_elapsed_s, rt.fade_duration_s, rt.from_snapshot};
  const float outgoing = 1.0f - rt.weight;
  if (rt.play_source != kNoIndex) view.states[rt.play_source].weight += outgoing;
  if (rt.snapshot_is_from_state) view.states[rt.from].weight += outgoing;
  return view;
}

std::vector<ParamView> param_views(const Instance& instance) {
  const auto params = instance.definition().parameters();
  std::vector<ParamView> views;
  views.reserve(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    views.push_back({params[i].name, params[i].type, instance.params()[i]});
  }
  return views;
}

}  // namespace sinew::graph

namespace sinew::graph {

NodeSketch sketch_node(const Definition& definition, NodeIndex node) {
  const Node& n = definition.nodes()[node];
  const detail::KindRow& row = detail::kind_row(n.kind);
  NodeSketch out;
  out.sublabel = row.label;
  if (row.sketch != nullptr) {
    row.sketch(definition, n.index, out);
  } else {
    out.label = std::string(row.label) + " #" + std::to_string(n.index);
  }
  return out;
}

NodeLive live_node(const Instance& instance, NodeIndex node, float share) {
  const Node& n = instance.definition().nodes()[node];
  const detail::KindRow& row = detail::kind_row(n.kind);
  NodeLive out;
  if (row.live != nullptr) {
    row.live(instance, n.index, share, out);
  } else {
    char text[32];
    std::snprintf(text, sizeof(text), "share %.2f", static_cast<double>(share));
    out.text = text;
  }
  return out;
}

}  // namespace sinew::graph
