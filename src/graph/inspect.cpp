#include "sinew/graph/inspect.hpp"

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
