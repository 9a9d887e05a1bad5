// Compiling, state machines: states, transitions resolved and parsed, each state's check order
// (its own and the any-state transitions), reachability, and the expansion that copies a
// machine's states and transitions into the Definition at each use.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "compiler.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph {
using detail::fail;
using detail::NameIndex;
using detail::PreparedMachine;
using detail::quoted;

PreparedMachine Compiler::prepare_machine(std::size_t m) {
  const MachineDesc& machine = desc_.machines[m];
  const std::string path = "/machines/" + std::to_string(m);
  if (machine.name.empty()) fail(path + "/name", "empty machine name");
  if (machine_names_.find(machine.name) != m) {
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
    check_motion(state.motion, spath);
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
void Compiler::build_candidates(const MachineDesc& machine, const std::string& path, PreparedMachine& out) {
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

void Compiler::prepare_transition(const MachineDesc& machine, const NameIndex& state_names, std::size_t t,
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
  Result<Expression> condition = parse_expression(desc.condition, desc_.parameters, def_.parameter_names_);
  if (!condition) fail(path + "/when", condition.error().message);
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

void Compiler::check_reachable(const MachineDesc& machine, const std::string& path,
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

NodeIndex Compiler::expand_machine(const MotionDesc& m, const std::string& path) {
  enter(m, path);
  const std::uint32_t mi = *machine_names_.find(m.name);
  const MachineDesc& desc = desc_.machines[mi];
  const PreparedMachine& prepared = prepared_[mi];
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
  const NodeIndex node = add_node(NodeKind::kMachine, machine_index, path);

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
    state.node = expand(desc.states[s].motion, spath);
    def_.states_[machine.first_state + s] = std::move(state);
  }
  open_.pop_back();
  return node;
}

}  // namespace sinew::graph
