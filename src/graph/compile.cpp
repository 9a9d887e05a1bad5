// GraphDesc -> Definition: validation, then expansion of named blends/machines into a tree.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "sinew/graph/definition.hpp"

namespace sinew::graph {
namespace {

// Thrown inside this file only; compile() turns it into an Error.
struct CompileError {
  std::string path;
  std::string message;
};

[[noreturn]] void fail(std::string path, std::string message) {
  throw CompileError{std::move(path), std::move(message)};
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

const char* motion_key(MotionDesc::Kind kind) {
  switch (kind) {
    case MotionDesc::Kind::kClip: return "clip";
    case MotionDesc::Kind::kBlend: return "blend";
    case MotionDesc::Kind::kMachine: return "machine";
  }
  return "clip";
}

template <typename T>
std::optional<std::uint32_t> find_named(const std::vector<T>& items, std::string_view name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<std::uint32_t>(i);
  }
  return std::nullopt;
}

// A machine's transitions with state names resolved and conditions parsed, shared by every
// copy the expansion makes of it.
struct PreparedMachine {
  std::vector<TransitionNode> transitions;
  std::vector<std::vector<std::uint32_t>> candidates;  // per state, into `transitions`
};

}  // namespace

std::optional<ParamIndex> Definition::find_parameter(std::string_view name) const {
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    if (parameters_[i].name == name) return static_cast<ParamIndex>(i);
  }
  return std::nullopt;
}

class Compiler {
 public:
  explicit Compiler(const GraphDesc& desc) : desc_(desc) {}

  Definition run(std::string source) {
    def_.source_ = std::move(source);
    def_.asset_ = desc_.asset;
    check_parameters();
    def_.parameters_ = desc_.parameters;
    for (std::size_t b = 0; b < desc_.blends.size(); ++b) check_blend(b);
    for (std::size_t m = 0; m < desc_.machines.size(); ++m) prepared_.push_back(prepare_machine(m));
    // Cycles are errors even in blends and machines the root does not use.
    for (std::size_t m = 0; m < desc_.machines.size(); ++m) {
      check_acyclic(machine_motion(desc_.machines[m].name), "/machines/" + std::to_string(m));
    }
    for (std::size_t b = 0; b < desc_.blends.size(); ++b) {
      check_acyclic(blend_motion(desc_.blends[b].name), "/blends/" + std::to_string(b));
    }
    expand(desc_.root, "/root");
    return std::move(def_);
  }

 private:
  void check_parameters() {
    const auto& params = desc_.parameters;
    if (params.size() > 0xFFFF) fail("/parameters", "too many parameters");
    for (std::size_t i = 0; i < params.size(); ++i) {
      const std::string path = "/parameters/" + std::to_string(i);
      const ParamDesc& p = params[i];
      if (p.name.empty()) fail(path + "/name", "empty parameter name");
      if (is_fact_name(p.name)) fail(path + "/name", "parameter name " + quoted(p.name) + " is reserved");
      if (find_named(params, p.name) != i) fail(path + "/name", "duplicate parameter " + quoted(p.name));
      const double v = p.default_value;
      if (!std::isfinite(v)) fail(path + "/default", "default must be finite");
      if (p.type == ParamType::kInt && v != std::floor(v)) {
        fail(path + "/default", "type mismatch: int parameter " + quoted(p.name) + " needs a whole number");
      }
      if ((p.type == ParamType::kBool || p.type == ParamType::kTrigger) && v != 0.0 && v != 1.0) {
        fail(path + "/default", "type mismatch: parameter " + quoted(p.name) + " needs true/false");
      }
    }
  }

  void check_motion(const MotionDesc& m, const std::string& base) {
    const std::string path = base + "/" + motion_key(m.kind);
    if (m.name.empty()) fail(path, "empty name");
    switch (m.kind) {
      case MotionDesc::Kind::kClip:
        if (!std::isfinite(m.speed)) fail(base + "/speed", "speed must be finite");
        if (!std::isfinite(m.start_time_s) || m.start_time_s < 0.0) {
          fail(base + "/start_time", "start time must be a number >= 0 (seconds)");
        }
        break;
      case MotionDesc::Kind::kBlend:
        if (!find_named(desc_.blends, m.name)) fail(path, "unknown blend " + quoted(m.name));
        break;
      case MotionDesc::Kind::kMachine:
        if (!find_named(desc_.machines, m.name)) fail(path, "unknown machine " + quoted(m.name));
        break;
    }
  }

  void check_blend(std::size_t b) {
    const BlendDesc& blend = desc_.blends[b];
    const std::string path = "/blends/" + std::to_string(b);
    if (blend.name.empty()) fail(path + "/name", "empty blend name");
    if (find_named(desc_.blends, blend.name) != b) fail(path + "/name", "duplicate blend " + quoted(blend.name));
    const auto param = find_named(desc_.parameters, blend.parameter);
    if (!param) fail(path + "/parameter", "unknown parameter " + quoted(blend.parameter));
    const ParamType type = desc_.parameters[*param].type;
    if (type != ParamType::kFloat && type != ParamType::kInt) {
      fail(path + "/parameter", "type mismatch: blend parameter " + quoted(blend.parameter) +
                                    " must be float or int");
    }
    if (!std::isfinite(blend.min) || !std::isfinite(blend.max) || !(blend.min < blend.max)) {
      fail(path + "/range", "range needs finite min < max");
    }
    check_motion(blend.from, path + "/from");
    check_motion(blend.to, path + "/to");
  }

  PreparedMachine prepare_machine(std::size_t m) {
    const MachineDesc& machine = desc_.machines[m];
    const std::string path = "/machines/" + std::to_string(m);
    if (machine.name.empty()) fail(path + "/name", "empty machine name");
    if (find_named(desc_.machines, machine.name) != m) {
      fail(path + "/name", "duplicate machine " + quoted(machine.name));
    }
    if (machine.states.empty()) fail(path + "/states", "a machine needs at least one state");
    for (std::size_t s = 0; s < machine.states.size(); ++s) {
      const StateDesc& state = machine.states[s];
      const std::string spath = path + "/states/" + std::to_string(s);
      if (state.name.empty() || state.name == kAnyState) {
        fail(spath + "/name", "invalid state name " + quoted(state.name));
      }
      if (find_named(machine.states, state.name) != s) fail(spath + "/name", "duplicate state " + quoted(state.name));
      check_motion(state.motion, spath);
    }
    std::uint32_t initial = 0;
    if (!machine.initial.empty()) {
      const auto found = find_named(machine.states, machine.initial);
      if (!found) fail(path + "/initial", "unknown state " + quoted(machine.initial));
      initial = *found;
    }

    PreparedMachine out;
    for (std::size_t t = 0; t < machine.transitions.size(); ++t) {
      prepare_transition(machine, t, path + "/transitions/" + std::to_string(t), out);
    }
    // Check order per state: its own and the any-state transitions, by priority then file order.
    out.candidates.resize(machine.states.size());
    for (std::uint32_t s = 0; s < machine.states.size(); ++s) {
      auto& list = out.candidates[s];
      for (std::uint32_t t = 0; t < out.transitions.size(); ++t) {
        const TransitionNode& tr = out.transitions[t];
        if (tr.from == s) list.push_back(t);
        if (tr.from == kAnyStateIndex && (tr.to != s || tr.allow_self)) list.push_back(t);
      }
      std::stable_sort(list.begin(), list.end(), [&](std::uint32_t a, std::uint32_t b) {
        return out.transitions[a].priority < out.transitions[b].priority;
      });
    }
    check_reachable(machine, path, initial, out);
    return out;
  }

  void prepare_transition(const MachineDesc& machine, std::size_t t, const std::string& path,
                          PreparedMachine& out) {
    const TransitionDesc& desc = machine.transitions[t];
    const auto to = find_named(machine.states, desc.to);
    if (!to) fail(path + "/to", "unknown state " + quoted(desc.to));
    if (!std::isfinite(desc.duration_s) || desc.duration_s < 0.0) {
      fail(path + "/duration", "duration must be a number >= 0 (seconds)");
    }
    if (desc.exit_time && (!std::isfinite(*desc.exit_time) || *desc.exit_time < 0.0 || *desc.exit_time > 1.0)) {
      fail(path + "/exit_time", "exit time must be a normalized time in [0, 1]");
    }
    Result<Expression> condition = parse_expression(desc.condition, desc_.parameters);
    if (!condition) fail(path + "/when", condition.error().message);
    if (desc.from.empty()) fail(path + "/from", "no source state");
    for (std::size_t f = 0; f < desc.from.size(); ++f) {
      std::uint32_t from = kAnyStateIndex;
      if (desc.from[f] != kAnyState) {
        const auto found = find_named(machine.states, desc.from[f]);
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
      out.transitions.push_back(std::move(node));
    }
  }

  static void check_reachable(const MachineDesc& machine, const std::string& path,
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

  NodeIndex add_node(NodeKind kind, std::uint32_t index, const std::string& path) {
    if (def_.nodes_.size() >= kMaxNodes) {
      fail(path, "the graph expands to more than " + std::to_string(kMaxNodes) + " nodes");
    }
    def_.nodes_.push_back({kind, index});
    return static_cast<NodeIndex>(def_.nodes_.size() - 1);
  }

  // Guards against a blend or machine that (through its states or inputs) contains itself.
  void enter(const MotionDesc& m, const std::string& path) {
    for (const MotionDesc* open : open_) {
      if (open->kind != m.kind || open->name != m.name) continue;
      std::string chain;
      for (const MotionDesc* o : open_) chain += quoted(o->name) + " -> ";
      fail(path, "sub-graph cycle: " + std::string(motion_key(m.kind)) + " " + quoted(m.name) +
                     " contains itself (" + chain + quoted(m.name) + ")");
    }
    open_.push_back(&m);
  }

  // Walks the blends/machines reachable from `m` by name; each is walked once (`acyclic_`).
  void check_acyclic(const MotionDesc& m, const std::string& base) {
    if (m.kind == MotionDesc::Kind::kClip) return;
    const std::string key = std::string(motion_key(m.kind)) + ":" + m.name;
    if (std::find(acyclic_.begin(), acyclic_.end(), key) != acyclic_.end()) return;
    enter(m, base + "/" + motion_key(m.kind));
    if (m.kind == MotionDesc::Kind::kBlend) {
      const std::uint32_t b = *find_named(desc_.blends, m.name);
      const std::string path = "/blends/" + std::to_string(b);
      check_acyclic(desc_.blends[b].from, path + "/from");
      check_acyclic(desc_.blends[b].to, path + "/to");
    } else {
      const std::uint32_t mi = *find_named(desc_.machines, m.name);
      const auto& states = desc_.machines[mi].states;
      for (std::size_t s = 0; s < states.size(); ++s) {
        check_acyclic(states[s].motion, "/machines/" + std::to_string(mi) + "/states/" + std::to_string(s));
      }
    }
    open_.pop_back();
    acyclic_.push_back(key);
  }

  NodeIndex expand(const MotionDesc& m, const std::string& base) {
    const std::string path = base + "/" + motion_key(m.kind);
    check_motion(m, base);
    switch (m.kind) {
      case MotionDesc::Kind::kClip: {
        def_.clips_.push_back({m.name, path, m.mode, m.speed, m.start_time_s});
        return add_node(NodeKind::kClip, static_cast<std::uint32_t>(def_.clips_.size() - 1), path);
      }
      case MotionDesc::Kind::kBlend: return expand_blend(m, path);
      case MotionDesc::Kind::kMachine: return expand_machine(m, path);
    }
    return 0;
  }

  NodeIndex expand_blend(const MotionDesc& m, const std::string& path) {
    enter(m, path);
    const std::uint32_t b = *find_named(desc_.blends, m.name);
    const BlendDesc& desc = desc_.blends[b];
    const auto blend_index = static_cast<std::uint32_t>(def_.blends_.size());
    def_.blends_.push_back({desc.name, *def_.find_parameter(desc.parameter), desc.min, desc.max, 0, 0});
    const NodeIndex node = add_node(NodeKind::kBlend, blend_index, path);
    const std::string base = "/blends/" + std::to_string(b);
    const NodeIndex from = expand(desc.from, base + "/from");
    const NodeIndex to = expand(desc.to, base + "/to");
    def_.blends_[blend_index].from = from;
    def_.blends_[blend_index].to = to;
    open_.pop_back();
    return node;
  }

  NodeIndex expand_machine(const MotionDesc& m, const std::string& path) {
    enter(m, path);
    const std::uint32_t mi = *find_named(desc_.machines, m.name);
    const MachineDesc& desc = desc_.machines[mi];
    const PreparedMachine& prepared = prepared_[mi];
    const auto machine_index = static_cast<std::uint32_t>(def_.machines_.size());
    MachineNode machine;
    machine.name = desc.name;
    machine.first_state = static_cast<std::uint32_t>(def_.states_.size());
    machine.state_count = static_cast<std::uint32_t>(desc.states.size());
    machine.initial = desc.initial.empty() ? 0 : *find_named(desc.states, desc.initial);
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

  const GraphDesc& desc_;
  Definition def_;
  std::vector<PreparedMachine> prepared_;
  std::vector<const MotionDesc*> open_;  // blends/machines being walked, outermost first
  std::vector<std::string> acyclic_;     // "blend:name" / "machine:name" known free of cycles
};

Result<Definition> compile(const GraphDesc& desc, std::string source) {
  try {
    return Compiler(desc).run(source);
  } catch (const CompileError& e) {
    return Error{source + ": " + e.path + ": " + e.message};
  }
}

}  // namespace sinew::graph
