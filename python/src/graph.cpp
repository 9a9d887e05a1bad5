// sinew.Graph: an animation graph file bound to its asset, with one playing instance: set
// parameters, fire triggers, update(dt), read the pose and what `sinew graph run --trace` prints.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "common.hpp"
#include "graph_asset.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/motion_matchers_state.hpp"
#include "sinew/graph/trace.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::python {
namespace {

struct PyGraph {
  std::shared_ptr<const Asset> asset;  // outlives the binding, which points into it
  std::shared_ptr<const graph::Binding> binding;
  graph::Instance instance;
  double time_s = 0.0;  // graph seconds since creation or reset (the sum of update steps)
  graph::ActorMotion actor;  // moved by each update's root motion (docs/graph-format.md, "Root motion")

  PyGraph(std::shared_ptr<const Asset> a, std::shared_ptr<const graph::Binding> b)
      : asset(std::move(a)), binding(std::move(b)), instance(binding) {}

  const graph::Definition& definition() const { return binding->definition(); }

  graph::ParamIndex param(const std::string& name) const {
    const auto index = definition().find_parameter(name);
    if (!index) {
      std::string known;
      for (const graph::ParamDesc& p : definition().parameters()) known += (known.empty() ? "" : ", ") + p.name;
      throw SinewError(definition().source() + ": no parameter named '" + name + "' (parameters: " +
                       (known.empty() ? "none" : known) + ")");
    }
    return *index;
  }

  py::object value(graph::ParamIndex p) const {
    const double v = instance.param(p);
    switch (definition().parameters()[p].type) {
      case graph::ParamType::kFloat: return py::float_(v);
      case graph::ParamType::kInt: return py::int_(static_cast<long long>(v));
      case graph::ParamType::kBool:
      case graph::ParamType::kTrigger: return py::bool_(v != 0.0);
      case graph::ParamType::kVec3: {
        const glm::dvec3& x = instance.vec3(p);
        return py::make_tuple(x.x, x.y, x.z);
      }
    }
    return py::none();
  }

  void set(const std::string& name, const py::object& value) {
    const graph::ParamIndex p = param(name);
    if (definition().parameters()[p].type == graph::ParamType::kVec3) {
      const std::string what = definition().source() + ": parameter '" + name + "' is a vec3: set it to three finite numbers";
      if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value)) {
        throw py::type_error(what + ", got " + type_name(value));
      }
      const auto items = value.cast<py::sequence>();
      if (items.size() != 3) throw py::value_error(what + " (got " + std::to_string(items.size()) + " items)");
      double xyz[3];
      for (std::size_t k = 0; k < 3; ++k) xyz[k] = finite_number(items[k], what + ": item " + std::to_string(k));
      instance.set_vec3(p, glm::dvec3(xyz[0], xyz[1], xyz[2]));
      return;
    }
    if (py::isinstance<py::bool_>(value)) {
      instance.set_bool(p, value.cast<bool>());
      return;
    }
    const double v = finite_number(value, definition().source() + ": parameter '" + name + "'");
    instance.set_number(p, v);
  }

  py::dict params() const {
    py::dict out;
    const auto descs = definition().parameters();
    for (std::size_t i = 0; i < descs.size(); ++i) out[py::str(descs[i].name)] = value(static_cast<graph::ParamIndex>(i));
    return out;
  }

  // {"from", "to", "weight"} of the root machine's active transition, or None (trace_json).
  py::object transition() const {
    const graph::Node& root = definition().nodes()[graph::through_pose_operations(definition(), 0)];
    if (root.kind != graph::NodeKind::kMachine) return py::none();
    const graph::MachineRuntime& rt = instance.machine(root.index);
    if (rt.transition == graph::kNoIndex) return py::none();
    const graph::MachineNode& machine = definition().machines()[root.index];
    py::dict out;
    out["from"] = definition().state(machine, rt.from).name;
    out["to"] = definition().state(machine, rt.current).name;
    out["weight"] = graph::shortest_double(rt.weight);
    return out;
  }

  std::string status() const {
    const graph::Node& root = definition().nodes()[graph::through_pose_operations(definition(), 0)];
    if (root.kind != graph::NodeKind::kMachine) return graph::status_name(graph::MachineStatus::kNormal);
    return graph::status_name(instance.machine(root.index).status);
  }

  // Every state machine node: its current state, status, fade weight and times.
  py::list machines() const {
    py::list out;
    const auto defs = definition().machines();
    for (std::size_t m = 0; m < defs.size(); ++m) {
      const graph::MachineRuntime& rt = instance.machine(m);
      py::dict d;
      d["name"] = defs[m].name;
      d["state"] = definition().state(defs[m], rt.current).name;
      d["from"] = rt.from == graph::kNoIndex ? py::object(py::none()) : py::object(py::str(definition().state(defs[m], rt.from).name));
      d["status"] = graph::status_name(rt.status);
      d["weight"] = graph::shortest_double(rt.weight);
      d["state_time"] = rt.state_time_s;
      d["fade_elapsed"] = rt.fade_elapsed_s;
      d["fade_duration"] = rt.fade_duration_s;
      out.append(std::move(d));
    }
    return out;
  }

  // Per clip node, its weight in the current output pose (and the weight of blended snapshots).
  std::pair<std::vector<float>, float> weights() const {
    std::vector<float> w(definition().clips().size());
    const float frozen = instance.clip_weights(w);
    return {std::move(w), frozen};
  }

  // The clip nodes that contribute to the pose: {"clip", "time", "weight"} as the "clips" of
  // `sinew graph run --pose-times`.
  py::list clips() const {
    const auto [w, frozen] = weights();
    py::list out;
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (w[i] <= 0.0f) continue;
      py::dict d;
      d["clip"] = asset->clip_label(binding->asset_clip_index(i));
      d["time"] = instance.clip(i).player.time_s();
      d["weight"] = graph::shortest_double(w[i]);
      out.append(std::move(d));
    }
    return out;
  }

  // The trace line of `sinew graph run --trace` at graph time `t_s`.
  py::dict trace(double t_s) const {
    py::dict out;
    out["t"] = t_s;
    out["state"] = graph::state_path(instance);
    out["status"] = status();
    out["transition"] = transition();
    out["params"] = params();
    return out;
  }

  py::array pose() {
    const Skeleton& s = asset->skeleton;
    std::vector<Transform> local(s.joint_count());
    instance.evaluate(local);
    MatrixArray out = new_matrix_array({ssize(s.joint_count())});
    local_to_model(s.parents(), local, {reinterpret_cast<glm::mat4*>(out.data()), s.joint_count()});
    return out.view;
  }

  py::tuple local_pose() {
    const std::size_t n = asset->skeleton.joint_count();
    std::vector<Transform> local(n);
    instance.evaluate(local);
    py::array_t<float> t({ssize(n), py::ssize_t{3}}), r({ssize(n), py::ssize_t{4}}), s({ssize(n), py::ssize_t{3}});
    for (std::size_t j = 0; j < n; ++j) {
      for (int k = 0; k < 3; ++k) {
        t.mutable_at(ssize(j), k) = local[j].translation[k];
        s.mutable_at(ssize(j), k) = local[j].scale[k];
      }
      for (int k = 0; k < 4; ++k) r.mutable_at(ssize(j), k) = local[j].rotation[k];  // x, y, z, w
    }
    return py::make_tuple(t, r, s);
  }
};

// Loads `graph_file`, imports the asset it names (relative to the graph file) unless `asset` is
// given, and binds the two: the steps and messages of `sinew graph run`.
std::unique_ptr<PyGraph> open_graph(const std::filesystem::path& graph_file, const py::object& asset_arg) {
  std::shared_ptr<const Asset> asset;
  if (!asset_arg.is_none()) {
    if (!py::isinstance<PyAsset>(asset_arg)) {
      throw py::type_error("Graph: asset must be a sinew.Asset or None, got " + type_name(asset_arg));
    }
    asset = asset_arg.cast<const PyAsset&>().asset;
  }
  Result<std::shared_ptr<const graph::Binding>> bound = Error{};
  {
    py::gil_scoped_release release;
    bound = [&]() -> Result<std::shared_ptr<const graph::Binding>> {
      auto definition = graph::load_definition(graph_file);
      if (!definition) return definition.error();
      auto shared = std::make_shared<const graph::Definition>(std::move(definition).value());
      if (!asset) {  // the asset and "clips_from", as `sinew graph run` imports them
        auto imported = cli::import_graph_asset(graph_file, *shared);
        if (!imported) return imported.error();
        asset = std::make_shared<const Asset>(std::move(imported).value());
      }
      auto binding = graph::Binding::bind(shared, asset->skeleton, asset->clips, asset->meshes, asset->motion_databases);
      if (!binding) return binding.error();
      return std::make_shared<const graph::Binding>(std::move(binding).value());
    }();
  }
  return std::make_unique<PyGraph>(std::move(asset), take(std::move(bound)));
}

}  // namespace

void bind_graph(py::module_& m) {
  py::class_<PyGraph> cls(m, "Graph",
      "An animation graph (docs/graph-format.md) bound to its asset, with one playing instance.");
  cls.def(py::init(&open_graph), py::arg("path"), py::arg("asset") = py::none(),
          "Loads the graph file and the asset it names (relative to the graph file), or binds it to `asset` "
          "(a sinew.Asset) instead. Raises SinewError naming the file and JSON path at fault.");
  cls.def("set", &PyGraph::set, py::arg("name"), py::arg("value"),
          "Sets a parameter: a number for float/int (int rounded), a bool for bool/trigger.");
  cls.def("__setitem__", &PyGraph::set);
  cls.def("__getitem__", [](const PyGraph& g, const std::string& name) { return g.value(g.param(name)); });
  cls.def("fire", [](PyGraph& g, const std::string& name) { g.instance.fire(g.param(name)); }, py::arg("name"),
          "Fires a trigger: it stays set until a transition whose condition reads it fires.");
  cls.def("update",
      [](PyGraph& g, double dt_s) {
        if (!(dt_s >= 0.0 && dt_s <= graph::kMaxUpdateStep_s)) {
          throw py::value_error("update: dt must be a number of seconds in [0, 86400], got " + std::to_string(dt_s));
        }
        g.instance.update(dt_s);
        g.actor.apply(g.instance.root_motion());
        g.time_s += dt_s;
      },
      py::arg("dt"), "Advances graph time by dt seconds (>= 0) and takes transitions.");
  cls.def("reset",
      [](PyGraph& g) {
        g.instance.reset();
        g.time_s = 0.0;
        g.actor = {};
      },
      "Initial states, clips at their start times, default parameters, time 0.");
  cls.def("copy",
      [](const PyGraph& g) {
        auto copy = std::make_unique<PyGraph>(g.asset, g.binding);
        copy->instance.copy_state_from(g.instance);
        copy->time_s = g.time_s;
        copy->actor = g.actor;
        return copy;
      },
      "An independent instance in the same state (to look ahead without changing this one).");
  cls.def("pose", &PyGraph::pose, "float32 (joints, 4, 4): the graph's model-space pose now (as Asset.pose).");
  cls.def("local_pose", &PyGraph::local_pose,
          "(translations (joints, 3), rotations (joints, 4) x, y, z, w, scales (joints, 3)), float32, parent space.");
  cls.def("trace", [](const PyGraph& g, const py::object& t) { return g.trace(t.is_none() ? g.time_s : finite_number(t, "trace: t")); },
          py::arg("t") = py::none(),
          "The `sinew graph run --trace` line as a dict: t (default: Graph.time), state, status, transition, params.");

  // Read-only state, one line each (root motion joins here when graph::Instance has it).
  cls.def_property_readonly("time", [](const PyGraph& g) { return g.time_s; }, "Graph seconds: the sum of update steps.");
  cls.def_property_readonly("root_motion", [](const PyGraph& g) { return py::module_::import("json").attr("loads")(graph::root_motion_json(g.instance.root_motion()).dump()); },
                            "The last update's root motion: {translation: [x, y, z], yaw_deg} (as `graph run --trace`).");
  cls.def_property_readonly("actor", [](const PyGraph& g) { return py::module_::import("json").attr("loads")(graph::actor_json(g.actor).dump()); },
                            "The actor moved by every update's root motion: {position: [x, y, z], yaw_deg}.");
  cls.def_property_readonly("events", [](const PyGraph& g) { return py::module_::import("json").attr("loads")(graph::events_json(g.definition(), g.instance.events()).dump()); },
                            "The last update's events: [{name, clip, time, weight, offset}] (as `graph run --trace`).");
  cls.def_property_readonly("motion_matchers", [](const PyGraph& g) { return py::module_::import("json").attr("loads")(graph::motion_matchers_state_json(g.instance).dump()); },
                            "Per motion-matching node: what it plays and chose (clip, clip_time_s, frame, placement, goal, predicted_1s, "
                            "searches, transitions, since_search_s, last_search with cost and channel_costs; docs/python.md).");
  cls.def_property_readonly("dropped_events", [](const PyGraph& g) { return g.instance.dropped_events(); },
                            "Crossings of the last update past the event buffer's capacity.");
  cls.def_property_readonly("state", [](const PyGraph& g) { return graph::state_path(g.instance); }, "Active state path, e.g. \"ground/walk\".");
  cls.def_property_readonly("status", &PyGraph::status, "Root machine: \"normal\", \"transitioning\" or \"finished\".");
  cls.def_property_readonly("transition", &PyGraph::transition, "Root machine's fade: {from, to, weight} or None.");
  cls.def_property_readonly("params", &PyGraph::params, "Parameter values by name (a dict, copy), declaration order.");
  cls.def_property_readonly("machines", &PyGraph::machines, "Per machine: name, state, from, status, weight, state_time, fade_elapsed, fade_duration.");
  cls.def_property_readonly("clips", &PyGraph::clips, "Clip nodes in the pose: {clip, time, weight} (as `graph run --pose-times`).");
  cls.def_property_readonly("clip_names", [](const PyGraph& g) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < g.definition().clips().size(); ++i) names.push_back(g.asset->clip_label(g.binding->asset_clip_index(i)));
    return names;
  }, "Per clip node: the asset clip it plays.");
  cls.def_property_readonly("clip_times", [](const PyGraph& g) {
    py::array_t<double> out(ssize(g.definition().clips().size()));
    for (py::ssize_t i = 0; i < out.size(); ++i) out.mutable_at(i) = g.instance.clip(static_cast<std::size_t>(i)).player.time_s();
    return out;
  }, "float64 (clip nodes,): each clip node's time, seconds since clip start.");
  cls.def_property_readonly("clip_weights", [](const PyGraph& g) {
    const std::vector<float> w = g.weights().first;
    return py::array_t<float>(ssize(w.size()), w.data());
  },
                            "float32 (clip nodes,): each clip node's weight in the pose now.");
  cls.def_property_readonly("curve_names", [](const PyGraph& g) {
    const auto names = g.binding->curve_names();
    return std::vector<std::string>(names.begin(), names.end());
  }, "The graph's curves (contact feet, authored curves, morph targets; docs/graph-format.md, \"Curves\").");
  cls.def_property_readonly("curves", [](const PyGraph& g) {
    std::vector<float> values(g.binding->curve_names().size());
    g.instance.curves_now(values);
    return py::array_t<float>(ssize(values.size()), values.data());
  }, "float32 (curves,): each curve's value in the pose now, in curve_names order (a copy).");
  cls.def("morph_weights", [](const PyGraph& g, std::size_t mesh) {
    if (mesh >= g.asset->meshes.size()) throw py::index_error("morph_weights: mesh " + std::to_string(mesh) + " out of range");
    std::vector<float> values(g.binding->curve_names().size());
    g.instance.curves_now(values);
    std::vector<float> w(g.asset->meshes[mesh].morph_targets.size());
    g.binding->morph_weights(mesh, values, w);
    return py::array_t<float>(ssize(w.size()), w.data());
  }, py::arg("mesh"), "float32 (targets,): mesh `mesh`'s morph weights from the curves now.");
  cls.def_property_readonly("frozen_weight", [](const PyGraph& g) { return graph::shortest_double(g.weights().second); },
                            "Weight of blended snapshots (after interruptions) not counted in clip_weights.");
  cls.def_property_readonly("parameters", [](const PyGraph& g) {
    py::list out;
    for (const graph::ParamDesc& p : g.definition().parameters()) out.append(py::make_tuple(p.name, graph::param_type_name(p.type)));
    return out;
  }, "(name, type) per parameter, type \"float\", \"int\", \"bool\" or \"trigger\".");
  cls.def_property_readonly("asset", [](const PyGraph& g) { return PyAsset{g.asset}; }, "The sinew.Asset the graph plays.");
  cls.def_property_readonly("source", [](const PyGraph& g) { return g.definition().source(); }, "The graph file.");
}

}  // namespace sinew::python
