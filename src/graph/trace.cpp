#include "sinew/graph/trace.hpp"

#include <charconv>
#include <cstdlib>

namespace sinew::graph {

double shortest_double(float value) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof(text) - 1, value);
  if (ec != std::errc()) return static_cast<double>(value);
  *end = '\0';
  return std::strtod(text, nullptr);
}

std::string state_path(const Instance& instance) {
  const Definition& def = instance.definition();
  std::string path;
  NodeIndex node = 0;
  while (def.nodes()[node].kind == NodeKind::kMachine) {
    const std::uint32_t m = def.nodes()[node].index;
    const StateNode& state = def.state(def.machines()[m], instance.machine(m).current);
    if (!path.empty()) path += '/';
    path += state.name;
    node = state.node;
  }
  return path;
}

nlohmann::ordered_json trace_json(double t_s, const Instance& instance) {
  const Definition& def = instance.definition();
  nlohmann::ordered_json line;
  line["t"] = t_s;
  line["state"] = state_path(instance);
  const Node& root = def.nodes()[0];
  if (root.kind == NodeKind::kMachine) {
    const MachineNode& machine = def.machines()[root.index];
    const MachineRuntime& rt = instance.machine(root.index);
    line["status"] = status_name(rt.status);
    if (rt.transition != kNoIndex) {
      nlohmann::ordered_json transition;
      transition["from"] = def.state(machine, rt.from).name;
      transition["to"] = def.state(machine, rt.current).name;
      transition["weight"] = shortest_double(rt.weight);
      line["transition"] = std::move(transition);
    } else {
      line["transition"] = nullptr;
    }
  } else {
    line["status"] = status_name(MachineStatus::kNormal);
    line["transition"] = nullptr;
  }
  // Appended by index to the object's entry list: ordered_json's operator[] would search the
  // entries for the name first, O(parameters) per parameter. Names are unique (compile checks).
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  auto& entries = static_cast<nlohmann::ordered_json::object_t::Container&>(
      params.get_ref<nlohmann::ordered_json::object_t&>());
  const auto descs = def.parameters();
  entries.reserve(descs.size());
  for (std::size_t i = 0; i < descs.size(); ++i) {
    const double v = instance.params()[i];
    switch (descs[i].type) {
      case ParamType::kFloat: entries.emplace_back(descs[i].name, v); break;
      // int values are whole numbers in [-2^31, 2^31) (Instance::set_number).
      case ParamType::kInt: entries.emplace_back(descs[i].name, static_cast<long long>(v)); break;
      case ParamType::kBool:
      case ParamType::kTrigger: entries.emplace_back(descs[i].name, v != 0.0); break;
    }
  }
  line["params"] = std::move(params);
  return line;
}

}  // namespace sinew::graph
