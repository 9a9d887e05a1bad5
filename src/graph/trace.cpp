#include "sinew/graph/trace.hpp"

#include <charconv>
#include <cstdlib>
#include <vector>

#include "nodes/kind_table.hpp"

namespace sinew::graph {

double shortest_double(float value) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof(text) - 1, value);
  if (ec != std::errc()) return static_cast<double>(value);
  *end = '\0';
  return std::strtod(text, nullptr);
}

NodeIndex through_pose_operations(const Definition& def, NodeIndex node) {
  for (;;) {
    const Node& n = def.nodes()[node];
    const auto input = detail::kind_row(n.kind).pose_input;
    if (input == nullptr) return node;
    node = input(def, n.index);
  }
}

namespace {
// Layer, additive and IK nodes speak through their base or input (its state, its facts).
NodeIndex through_bases(const Definition& def, NodeIndex node) { return through_pose_operations(def, node); }
}  // namespace

std::string state_path(const Instance& instance) {
  const Definition& def = instance.definition();
  std::string path;
  NodeIndex node = through_bases(def, 0);
  while (def.nodes()[node].kind == NodeKind::kMachine) {
    const std::uint32_t m = def.nodes()[node].index;
    const StateNode& state = def.state(def.machines()[m], instance.machine(m).current);
    if (!path.empty()) path += '/';
    path += state.name;
    node = through_bases(def, state.node);
  }
  return path;
}

namespace {

nlohmann::ordered_json vec3_json(double x, double y, double z) {
  return nlohmann::ordered_json::array({x, y, z});
}

constexpr double kDegreesPerRadian = 57.295779513082320876798154814105;

}  // namespace

nlohmann::ordered_json root_motion_json(const RootMotion& delta) {
  nlohmann::ordered_json out;
  out["translation"] = vec3_json(shortest_double(delta.translation.x), shortest_double(delta.translation.y),
                                 shortest_double(delta.translation.z));
  out["yaw_deg"] = static_cast<double>(delta.yaw_rad) * kDegreesPerRadian;
  return out;
}

nlohmann::ordered_json actor_json(const ActorMotion& actor) {
  nlohmann::ordered_json out;
  out["position"] = vec3_json(actor.position.x, actor.position.y, actor.position.z);
  out["yaw_deg"] = actor.yaw_rad * kDegreesPerRadian;
  return out;
}

nlohmann::ordered_json events_json(const Definition& def, std::span<const FiredEvent> events) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const FiredEvent& e : events) {
    nlohmann::ordered_json entry;
    entry["name"] = def.event_names()[e.event];
    entry["clip"] = def.clips()[e.clip_node].clip;
    entry["time"] = e.clip_time_s;
    entry["weight"] = shortest_double(e.weight);
    entry["offset"] = e.offset_s;
    out.push_back(std::move(entry));
  }
  return out;
}

nlohmann::ordered_json trace_json(double t_s, const Instance& instance, const ActorMotion* actor) {
  const Definition& def = instance.definition();
  nlohmann::ordered_json line;
  line["t"] = t_s;
  line["state"] = state_path(instance);
  const Node& root = def.nodes()[through_bases(def, 0)];
  if (root.kind == NodeKind::kMachine) {
    const MachineNode& machine = def.machines()[root.index];
    const MachineRuntime& rt = instance.machine(root.index);
    line["status"] = status_name(rt.status);
    if (rt.transition != kNoIndex) {
      nlohmann::ordered_json transition;
      transition["from"] = def.state(machine, rt.from).name;
      transition["to"] = def.state(machine, rt.current).name;
      transition["weight"] = shortest_double(rt.weight);
      if (rt.inertializing) {
        transition["blend"] = "inertialize";
        transition["elapsed"] = rt.fade_elapsed_s;
      }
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
      case ParamType::kVec3: {
        const glm::dvec3& p = instance.vec3(static_cast<ParamIndex>(i));
        entries.emplace_back(descs[i].name, vec3_json(p.x, p.y, p.z));
        break;
      }
    }
  }
  line["params"] = std::move(params);
  const auto curve_names = instance.binding().curve_names();
  if (!curve_names.empty()) {
    // The output's curves now (docs/graph-format.md, "Curves"): the contact feet under
    // "contacts", every other curve under "curves".
    std::vector<float> values(curve_names.size());
    instance.curves_now(values);
    const std::size_t feet = def.contacts().feet.size();
    if (feet > 0) {
      nlohmann::ordered_json contacts = nlohmann::ordered_json::object();
      for (std::size_t f = 0; f < feet; ++f) contacts[curve_names[f]] = shortest_double(values[f]);
      line["contacts"] = std::move(contacts);
    }
    if (values.size() > feet) {
      nlohmann::ordered_json curves = nlohmann::ordered_json::object();
      for (std::size_t k = feet; k < values.size(); ++k) curves[curve_names[k]] = shortest_double(values[k]);
      line["curves"] = std::move(curves);
    }
  }
  // Each kind's fields (its row's trace), in table order.
  for (const detail::KindRow* row : detail::kind_rows()) {
    if (row->trace != nullptr) row->trace(instance, line);
  }
  if (!def.sync_groups().empty()) {
    // A group with no member in the last update prints a null leader (its phase is where it stopped).
    nlohmann::ordered_json groups = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < def.sync_groups().size(); ++i) {
      const SyncGroupRuntime& g = instance.sync_group(i);
      nlohmann::ordered_json entry;
      entry["name"] = def.sync_groups()[i];
      entry["phase"] = g.phase;
      entry["cycle"] = g.cycle_s;
      if (g.leader != kNoIndex && g.active_update == instance.update_count() && instance.update_count() > 0) {
        entry["leader"] = def.clips()[g.leader].clip;
      } else {
        entry["leader"] = nullptr;
      }
      groups.push_back(std::move(entry));
    }
    line["sync_groups"] = std::move(groups);
  }
  if (instance.binding().extracts_root_motion()) {
    line["root_motion"] = root_motion_json(instance.root_motion());
    if (actor != nullptr) line["actor"] = actor_json(*actor);
  }
  line["events"] = events_json(def, instance.events());
  if (instance.dropped_events() > 0) line["events_dropped"] = instance.dropped_events();
  return line;
}

}  // namespace sinew::graph
