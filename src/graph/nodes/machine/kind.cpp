// The state machine kind: "machines" entries with their states and transitions
// (docs/graph-format.md, "State machines"): reading, the checks (states, transitions resolved and
// parsed, each state's check order of its own and the any-state transitions, reachability), and
// the expansion that copies a machine's states and transitions into the Definition at each use;
// the diagram's section.
#include <algorithm>
#include <any>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "compiler.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph {

// The C++ builder's functions for the kind (sinew/graph/desc.hpp).
MotionDesc machine_motion(std::string machine) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kMachine;
  m.name = std::move(machine);
  return m;
}

MachineDesc& GraphBuilder::machine(std::string name) {
  MachineDesc& m = desc_.machines.emplace_back();
  m.name = std::move(name);
  return m;
}

StateDesc& add_state(MachineDesc& machine, std::string name, MotionDesc motion) {
  machine.states.push_back({std::move(name), std::move(motion)});
  return machine.states.back();
}

TransitionDesc& add_transition(MachineDesc& machine, std::string from, std::string to,
                               std::string condition, double duration_s) {
  TransitionDesc& t = machine.transitions.emplace_back();
  t.from.push_back(std::move(from));
  t.to = std::move(to);
  t.condition = std::move(condition);
  t.duration_s = duration_s;
  return t;
}

namespace load_detail {
namespace {

StateDesc read_state(const json& j, const std::string& path) {
  static const std::vector<const char*> keys = motion_keys({"name"});
  const Object o(j, path, keys);
  return {o.string("name"), read_motion(o)};
}

TransitionDesc read_transition(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"from", "to", "when", "duration", "curve", "exit_time", "priority", "allow_self",
                  "interruptible", "fade_source", "sync", "blend"});
  TransitionDesc t;
  const json& from = o.get("from");
  if (from.is_string()) {
    t.from.push_back(from.get<std::string>());
  } else if (from.is_array()) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      if (!from[i].is_string()) fail(o.at("from") + "/" + std::to_string(i), "expected a state name");
      t.from.push_back(from[i].get<std::string>());
    }
  } else {
    fail(o.at("from"), std::string("expected a state name, \"*\" or an array of names, got ") + json_type(from));
  }
  t.to = o.string("to");
  t.condition = o.string_or("when", "");
  t.duration_s = o.number_or("duration", 0.0);
  t.curve = o.choice<Curve>("curve", {{"linear", Curve::kLinear}, {"smoothstep", Curve::kSmoothstep}},
                            Curve::kLinear);
  if (o.has("exit_time")) t.exit_time = o.number("exit_time");
  t.priority = o.integer_or("priority", 0);
  t.allow_self = o.boolean_or("allow_self", false);
  t.interruptible = o.boolean_or("interruptible", true);
  t.source = o.choice<FadeSource>("fade_source", {{"freeze", FadeSource::kFreeze}, {"play", FadeSource::kPlay}},
                                  FadeSource::kFreeze);
  if (o.has("sync") && t_version < 2) fail(o.at("sync"), "'sync' needs \"version\": 2");
  t.sync = o.boolean_or("sync", false);
  if (o.has("blend") && t_version < 2) fail(o.at("blend"), "'blend' needs \"version\": 2");
  t.blend = o.choice<TransitionBlend>(
      "blend", {{"crossfade", TransitionBlend::kCrossfade}, {"inertialize", TransitionBlend::kInertialize}},
      TransitionBlend::kCrossfade);
  if (t.blend == TransitionBlend::kInertialize) {
    // Neither applies: the target has the whole weight at once and the source is not evaluated.
    if (o.has("curve")) fail(o.at("curve"), "'curve' shapes a crossfade; an inertialized transition has none");
    if (o.has("fade_source")) fail(o.at("fade_source"), "'fade_source' is a crossfade's; an inertialized transition does not play its source");
  }
  return t;
}

MachineDesc read_machine(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "initial", "states", "transitions"});
  MachineDesc m;
  m.name = o.string("name");
  m.initial = o.string_or("initial", "");
  const json& states = o.array_or_empty("states");
  for (std::size_t i = 0; i < states.size(); ++i) {
    m.states.push_back(read_state(states[i], o.at("states") + "/" + std::to_string(i)));
  }
  const json& transitions = o.array_or_empty("transitions");
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    m.transitions.push_back(read_transition(transitions[i], o.at("transitions") + "/" + std::to_string(i)));
  }
  return m;
}

}  // namespace

void read_machines(const Object& graph, GraphDesc& out) {
  read_items(graph, "machines", static_cast<std::size_t>(-1), "machines", out.machines, read_machine);
}

}  // namespace load_detail

namespace detail {

extern const NodeOps kMachineOps;

namespace {

// A machine's transitions with state names resolved and conditions parsed, shared by every
// copy the expansion makes of it.
struct PreparedMachine {
  std::vector<TransitionNode> transitions;
  std::vector<std::vector<std::uint32_t>> candidates;  // per state, into `transitions`
  std::uint32_t initial = 0;                           // state index
  std::size_t candidate_count = 0;                     // sum of candidates[s].size()
};

struct MachineCompiler {
  Compiler& c;
  const GraphDesc& desc_;
  DefinitionParts& def_;
  std::size_t declared_candidates_ = 0;

  PreparedMachine prepare_machine(std::size_t m);
  void build_candidates(const MachineDesc& machine, const std::string& path, PreparedMachine& out);
  void prepare_transition(const MachineDesc& machine, const NameIndex& state_names, std::size_t t,
                          const std::string& path, PreparedMachine& out);
  static void check_reachable(const MachineDesc& machine, const std::string& path, std::uint32_t initial,
                              const PreparedMachine& prepared);
  NodeIndex expand_machine(const MotionDesc& m, const std::string& path);
};

PreparedMachine MachineCompiler::prepare_machine(std::size_t m) {
  const MachineDesc& machine = desc_.machines[m];
  const std::string path = "/machines/" + std::to_string(m);
  if (machine.name.empty()) fail(path + "/name", "empty machine name");
  if (c.find(NodeKind::kMachine, machine.name) != m) {
    fail(path + "/name", "duplicate machine " + quoted(machine.name));
  }
  if (machine.states.empty()) fail(path + "/states", "a machine needs at least one state");
  const NameIndex state_names(machine.states);
  for (std::size_t s = 0; s < machine.states.size(); ++s) {
    const StateDesc& state = machine.states[s];
    const std::string spath = path + "/states/" + std::to_string(s);
    if (state.name.empty() || state.name == kAnyState) {
      fail(spath + "/name", "invalid state name " + quoted(state.name));
    }
    if (state_names.find(state.name) != s) fail(spath + "/name", "duplicate state " + quoted(state.name));
    c.check_motion(state.motion, spath);
  }
  PreparedMachine out;
  if (!machine.initial.empty()) {
    const auto found = state_names.find(machine.initial);
    if (!found) fail(path + "/initial", "unknown state " + quoted(machine.initial));
    out.initial = *found;
  }

  for (std::size_t t = 0; t < machine.transitions.size(); ++t) {
    prepare_transition(machine, state_names, t, path + "/transitions/" + std::to_string(t), out);
  }
  build_candidates(machine, path, out);
  check_reachable(machine, path, out.initial, out);
  return out;
}

// Check order per state: its own and the any-state transitions, by priority then file order.
// Linear in the candidates made (own transitions bucketed by state, then merged with the
// any-state list), which are counted against kMaxCandidates before any is stored.
void MachineCompiler::build_candidates(const MachineDesc& machine, const std::string& path, PreparedMachine& out) {
  const std::size_t state_count = machine.states.size();
  std::vector<std::vector<std::uint32_t>> own(state_count);
  std::vector<std::uint32_t> any;
  std::vector<std::size_t> any_excluded(state_count, 0);  // any-state transitions that skip s
  for (std::uint32_t t = 0; t < out.transitions.size(); ++t) {
    const TransitionNode& tr = out.transitions[t];
    if (tr.from != kAnyStateIndex) {
      own[tr.from].push_back(t);
      continue;
    }
    any.push_back(t);
    if (!tr.allow_self) ++any_excluded[tr.to];
  }
  for (std::size_t s = 0; s < state_count; ++s) out.candidate_count += own[s].size() + any.size() - any_excluded[s];
  declared_candidates_ += out.candidate_count;
  if (declared_candidates_ > kMaxCandidates) {
    fail(path + "/transitions", "the graph's states check more than " + std::to_string(kMaxCandidates) +
                                    " transitions in all (an any-state transition counts once per state)");
  }
  out.candidates.resize(state_count);
  for (std::uint32_t s = 0; s < state_count; ++s) {
    auto& list = out.candidates[s];
    list.reserve(own[s].size() + any.size() - any_excluded[s]);
    std::size_t o = 0;
    for (const std::uint32_t t : any) {
      for (; o < own[s].size() && own[s][o] < t; ++o) list.push_back(own[s][o]);
      const TransitionNode& tr = out.transitions[t];
      if (tr.to != s || tr.allow_self) list.push_back(t);
    }
    list.insert(list.end(), own[s].begin() + static_cast<std::ptrdiff_t>(o), own[s].end());
    std::stable_sort(list.begin(), list.end(), [&](std::uint32_t a, std::uint32_t b) {
      return out.transitions[a].priority < out.transitions[b].priority;
    });
  }
}

void MachineCompiler::prepare_transition(const MachineDesc& machine, const NameIndex& state_names, std::size_t t,
                                  const std::string& path, PreparedMachine& out) {
  const TransitionDesc& desc = machine.transitions[t];
  const auto to = state_names.find(desc.to);
  if (!to) fail(path + "/to", "unknown state " + quoted(desc.to));
  if (!std::isfinite(desc.duration_s) || desc.duration_s < 0.0) {
    fail(path + "/duration", "duration must be a number >= 0 (seconds)");
  }
  if (desc.exit_time && (!std::isfinite(*desc.exit_time) || *desc.exit_time < 0.0 || *desc.exit_time > 1.0)) {
    fail(path + "/exit_time", "exit time must be a normalized time in [0, 1]");
  }
  Result<Expression> condition = parse_expression(desc.condition, desc_.parameters, c.params());
  if (!condition) fail(path + "/when", condition.error().message);
  c.map_expression_curves(*condition, path + "/when");
  if (desc.from.empty()) fail(path + "/from", "no source state");
  for (std::size_t f = 0; f < desc.from.size(); ++f) {
    std::uint32_t from = kAnyStateIndex;
    if (desc.from[f] != kAnyState) {
      const auto found = state_names.find(desc.from[f]);
      if (!found) {
        fail(desc.from.size() == 1 ? path + "/from" : path + "/from/" + std::to_string(f),
             "unknown state " + quoted(desc.from[f]));
      }
      from = *found;
    }
    TransitionNode node;
    node.from = from;
    node.to = *to;
    node.condition = *condition;
    node.duration_s = desc.duration_s;
    node.curve = desc.curve;
    node.exit_time = desc.exit_time.value_or(-1.0);
    node.priority = desc.priority;
    node.allow_self = desc.allow_self;
    node.interruptible = desc.interruptible;
    node.source = desc.source;
    node.sync = desc.sync;
    node.blend = desc.blend;
    out.transitions.push_back(std::move(node));
  }
}

void MachineCompiler::check_reachable(const MachineDesc& machine, const std::string& path,
                               std::uint32_t initial, const PreparedMachine& prepared) {
  std::vector<bool> reached(machine.states.size(), false);
  std::vector<std::uint32_t> todo{initial};
  reached[initial] = true;
  while (!todo.empty()) {
    const std::uint32_t s = todo.back();
    todo.pop_back();
    for (const std::uint32_t t : prepared.candidates[s]) {
      const std::uint32_t to = prepared.transitions[t].to;
      if (!reached[to]) {
        reached[to] = true;
        todo.push_back(to);
      }
    }
  }
  for (std::size_t s = 0; s < machine.states.size(); ++s) {
    if (!reached[s]) {
      fail(path + "/states/" + std::to_string(s), "state " + quoted(machine.states[s].name) +
                                                      " is unreachable from the initial state " +
                                                      quoted(machine.states[initial].name));
    }
  }
}

NodeIndex MachineCompiler::expand_machine(const MotionDesc& m, const std::string& path) {
  c.enter(m, path);
  const std::uint32_t mi = *c.find(NodeKind::kMachine, m.name);
  const MachineDesc& desc = desc_.machines[mi];
  const PreparedMachine& prepared = std::any_cast<std::vector<PreparedMachine>&>(c.kind_state(NodeKind::kMachine))[mi];
  const auto over = [&](std::size_t have, std::size_t add, std::size_t limit, const char* what) {
    if (have + add > limit) {
      fail(path, "the graph expands to more than " + std::to_string(limit) + " " + what +
                     " (each use of a machine copies its states and transitions)");
    }
  };
  over(def_.transitions_.size(), prepared.transitions.size(), kMaxExpandedTransitions, "transitions");
  over(def_.candidates_.size(), prepared.candidate_count, kMaxCandidates, "transition candidates");
  const auto machine_index = static_cast<std::uint32_t>(def_.machines_.size());
  MachineNode machine;
  machine.name = desc.name;
  machine.first_state = static_cast<std::uint32_t>(def_.states_.size());
  machine.state_count = static_cast<std::uint32_t>(desc.states.size());
  machine.initial = prepared.initial;
  const bool inertializes = std::any_of(prepared.transitions.begin(), prepared.transitions.end(), [](const TransitionNode& t) {
    return t.blend == TransitionBlend::kInertialize && t.duration_s > 0.0;
  });
  if (inertializes) machine.inertial_slot = def_.inertial_machine_count_++;
  def_.machines_.push_back(machine);
  const NodeIndex node = c.add_node(NodeKind::kMachine, machine_index, path);

  const auto first_transition = static_cast<std::uint32_t>(def_.transitions_.size());
  def_.transitions_.insert(def_.transitions_.end(), prepared.transitions.begin(), prepared.transitions.end());
  def_.states_.resize(def_.states_.size() + desc.states.size());
  for (std::uint32_t s = 0; s < desc.states.size(); ++s) {
    StateNode state;
    state.name = desc.states[s].name;
    state.first_candidate = static_cast<std::uint32_t>(def_.candidates_.size());
    state.candidate_count = static_cast<std::uint32_t>(prepared.candidates[s].size());
    for (const std::uint32_t t : prepared.candidates[s]) def_.candidates_.push_back(first_transition + t);
    const std::string spath = "/machines/" + std::to_string(mi) + "/states/" + std::to_string(s);
    state.node = c.expand(desc.states[s].motion, spath);
    def_.states_[machine.first_state + s] = std::move(state);
  }
  c.leave();
  return node;
}

void check_counts(const GraphDesc& desc) {
  const auto too_many = [](std::size_t limit, const char* what) {
    return "the graph declares more than " + std::to_string(limit) + " " + what;
  };
  if (desc.machines.size() > kMaxMachines) fail("/machines", too_many(kMaxMachines, "machines"));
  std::size_t states = 0;
  std::size_t transitions = 0;
  for (std::size_t m = 0; m < desc.machines.size(); ++m) {
    const MachineDesc& machine = desc.machines[m];
    const std::string path = "/machines/" + std::to_string(m);
    states += machine.states.size();
    if (states > kMaxStates) fail(path + "/states", too_many(kMaxStates, "states (all machines together)"));
    for (std::size_t t = 0; t < machine.transitions.size(); ++t) {
      transitions += std::max<std::size_t>(machine.transitions[t].from.size(), 1);
      if (transitions > kMaxTransitions) {
        fail(path + "/transitions/" + std::to_string(t),
             too_many(kMaxTransitions, "transitions (all machines together, one per 'from' state)"));
      }
    }
  }
}

std::size_t item_count(const GraphDesc& desc) { return desc.machines.size(); }
const std::string& item_name(const GraphDesc& desc, std::size_t i) { return desc.machines[i].name; }

void check_items(Compiler& c) {
  MachineCompiler mc{c, c.desc(), c.out()};
  std::vector<PreparedMachine> prepared;
  for (std::size_t m = 0; m < c.desc().machines.size(); ++m) prepared.push_back(mc.prepare_machine(m));
  c.kind_state(NodeKind::kMachine) = std::move(prepared);
}

void inputs(const Compiler& c, std::uint32_t mi, const InputVisitor& visit) {
  const auto& states = c.desc().machines[mi].states;
  for (std::size_t s = 0; s < states.size(); ++s) {
    visit(states[s].motion, "/machines/" + std::to_string(mi) + "/states/" + std::to_string(s));
  }
}

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  return MachineCompiler{c, c.desc(), c.out()}.expand_machine(m, path);
}

std::optional<Error> bind(Binding&) { return std::nullopt; }

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kStates;
  out.label = "machine '" + def.machines()[index].name + "'";
}

void live(const Instance& instance, std::uint32_t index, float, NodeLive& out) {
  const Definition& def = instance.definition();
  out.text = "-> " + def.state(def.machines()[index], instance.machine(index).current).name + " (below)";
}

}  // namespace

extern const KindRow kMachineKind = {
    NodeKind::kMachine, "machine", "machine", "machine", "machines", 1, "", false, &kMachineOps,
    load_detail::read_machines,
    check_counts, item_count, item_name, check_items, nullptr, inputs, expand,
    bind, nullptr, nullptr, sketch, live, nullptr};

}  // namespace detail
}  // namespace sinew::graph
