// GraphDesc -> Definition: validation, then expansion of named blends/machines into a tree.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "compile_ik.hpp"
#include "compile_support.hpp"
#include "number_text.hpp"
#include "sinew/graph/definition.hpp"

namespace sinew::graph {
using detail::CompileError;
using detail::fail;
using detail::NameIndex;
using detail::quoted;
using detail::check_blend_space;
using detail::check_clip_playback;
using detail::check_clip_settings;
using detail::check_events;
using detail::check_number_parameter;
namespace {

const char* motion_key(MotionDesc::Kind kind) {
  switch (kind) {
    case MotionDesc::Kind::kClip: return "clip";
    case MotionDesc::Kind::kBlend: return "blend";
    case MotionDesc::Kind::kMachine: return "machine";
    case MotionDesc::Kind::kBlendSpace: return "blend_space";
    case MotionDesc::Kind::kLayer: return "layer";
    case MotionDesc::Kind::kAdditive: return "additive";
    case MotionDesc::Kind::kTwoBoneIk: return "two_bone_ik";
    case MotionDesc::Kind::kAim: return "aim";
    case MotionDesc::Kind::kFootPlacement: return "foot_placement";
  }
  return "clip";
}

// A machine's transitions with state names resolved and conditions parsed, shared by every
// copy the expansion makes of it.
struct PreparedMachine {
  std::vector<TransitionNode> transitions;
  std::vector<std::vector<std::uint32_t>> candidates;  // per state, into `transitions`
  std::uint32_t initial = 0;                           // state index
  std::size_t candidate_count = 0;                     // sum of candidates[s].size()
};

}  // namespace

class Compiler {
 public:
  explicit Compiler(const GraphDesc& desc)
      : desc_(desc), blend_names_(desc.blends), machine_names_(desc.machines), space_names_(desc.blend_spaces),
        layer_names_(desc.layers), additive_names_(desc.additives), ik_names_(desc) {}

  Definition run(std::string source) {
    def_.source_ = std::move(source);
    def_.asset_ = desc_.asset;
    def_.clip_files_ = desc_.clip_files;
    def_.clip_settings_ = desc_.clip_settings;
    def_.root_motion_joint_ = desc_.root_motion_joint;
    def_.meters_per_unit_ = desc_.meters_per_unit;
    check_counts();
    def_.parameters_ = desc_.parameters;
    def_.parameter_names_ = ParamNames(def_.parameters_);
    check_parameters();
    for (std::size_t b = 0; b < desc_.blends.size(); ++b) check_blend(b);
    for (std::size_t b = 0; b < desc_.blend_spaces.size(); ++b) {
      check_blend_space(desc_, def_.parameter_names_, space_names_, b);
    }
    check_clip_settings(desc_);
    check_layer_motions();
    def_.event_names_ = check_events(desc_);
    def_.event_min_weight_ = desc_.event_min_weight;
    IkCompiler::check(desc_, def_, ik_names_);
    for (std::size_t m = 0; m < desc_.machines.size(); ++m) prepared_.push_back(prepare_machine(m));
    // Cycles are errors even in blends and machines the root does not use.
    for (std::size_t m = 0; m < desc_.machines.size(); ++m) {
      check_acyclic(machine_motion(desc_.machines[m].name), "/machines/" + std::to_string(m));
    }
    for (std::size_t b = 0; b < desc_.blends.size(); ++b) {
      check_acyclic(blend_motion(desc_.blends[b].name), "/blends/" + std::to_string(b));
    }
    for (std::size_t l = 0; l < desc_.layers.size(); ++l) {
      check_acyclic(layer_motion(desc_.layers[l].name), "/layers/" + std::to_string(l));
    }
    for (std::size_t a = 0; a < desc_.additives.size(); ++a) {
      check_acyclic(additive_motion(desc_.additives[a].name), "/additives/" + std::to_string(a));
    }
    def_.masks_ = layer_plan_.masks;
    for (const detail::IkMotion& ik : detail::ik_motions(desc_)) check_acyclic(ik.motion, ik.path);
    expand(desc_.root, "/root");
    return std::move(def_);
  }

 private:
  // The declared counts (limits.hpp), before any work proportional to them.
  void check_counts() {
    const auto too_many = [](std::size_t limit, const char* what) {
      return "the graph declares more than " + std::to_string(limit) + " " + what;
    };
    if (desc_.parameters.size() > kMaxParameters) fail("/parameters", too_many(kMaxParameters, "parameters"));
    if (desc_.blends.size() > kMaxBlends) fail("/blends", too_many(kMaxBlends, "blends"));
    if (desc_.machines.size() > kMaxMachines) fail("/machines", too_many(kMaxMachines, "machines"));
    if (desc_.blend_spaces.size() > kMaxBlendSpaces) fail("/blend_spaces", too_many(kMaxBlendSpaces, "blend spaces"));
    if (desc_.clip_settings.size() > kMaxClipSettings) fail("/clips", too_many(kMaxClipSettings, "clip settings"));
    if (desc_.masks.size() > kMaxMasks) fail("/masks", too_many(kMaxMasks, "masks"));
    if (desc_.layers.size() > kMaxLayerNodes) fail("/layers", too_many(kMaxLayerNodes, "layer nodes"));
    if (desc_.additives.size() > kMaxAdditives) fail("/additives", too_many(kMaxAdditives, "additives"));
    std::size_t states = 0;
    std::size_t transitions = 0;
    for (std::size_t m = 0; m < desc_.machines.size(); ++m) {
      const MachineDesc& machine = desc_.machines[m];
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

  void check_parameters() {
    const auto& params = desc_.parameters;
    for (std::size_t i = 0; i < params.size(); ++i) {
      const std::string path = "/parameters/" + std::to_string(i);
      const ParamDesc& p = params[i];
      if (p.name.empty()) fail(path + "/name", "empty parameter name");
      if (is_fact_name(p.name)) fail(path + "/name", "parameter name " + quoted(p.name) + " is reserved");
      if (def_.parameter_names_.find(p.name) != i) fail(path + "/name", "duplicate parameter " + quoted(p.name));
      const double v = p.default_value;
      if (!std::isfinite(v)) fail(path + "/default", "default must be finite");
      if (p.type == ParamType::kInt && v != std::floor(v)) {
        fail(path + "/default", "type mismatch: int parameter " + quoted(p.name) + " needs a whole number");
      }
      if (p.type == ParamType::kInt && !detail::is_int32(v)) fail(path + "/default", detail::not_int32(v));
      if ((p.type == ParamType::kBool || p.type == ParamType::kTrigger) && v != 0.0 && v != 1.0) {
        fail(path + "/default", "type mismatch: parameter " + quoted(p.name) + " needs true/false");
      }
    }
  }

  void check_motion(const MotionDesc& m, const std::string& base) {
    const std::string path = base + "/" + motion_key(m.kind);
    if (m.name.empty()) fail(path, "empty name");
    switch (m.kind) {
      case MotionDesc::Kind::kClip: check_clip_playback(m, base); break;
      case MotionDesc::Kind::kBlend:
        if (!blend_names_.find(m.name)) fail(path, "unknown blend " + quoted(m.name));
        break;
      case MotionDesc::Kind::kMachine:
        if (!machine_names_.find(m.name)) fail(path, "unknown machine " + quoted(m.name));
        break;
      case MotionDesc::Kind::kBlendSpace:
        if (!space_names_.find(m.name)) fail(path, "unknown blend space " + quoted(m.name));
        break;
      case MotionDesc::Kind::kLayer:
        if (!layer_names_.find(m.name)) fail(path, "unknown layer " + quoted(m.name));
        break;
      case MotionDesc::Kind::kAdditive:
        if (!additive_names_.find(m.name)) fail(path, "unknown additive " + quoted(m.name));
        break;
      case MotionDesc::Kind::kTwoBoneIk:
      case MotionDesc::Kind::kAim:
      case MotionDesc::Kind::kFootPlacement:
        if (!ik_names_.find(m.kind, m.name)) fail(path, "unknown " + std::string(motion_key(m.kind)) + " " + quoted(m.name));
        break;
    }
  }

  // Layers and additives: their own fields (compile_layers.cpp), then the motions they name.
  void check_layer_motions() {
    layer_plan_ = detail::check_layers(desc_, def_.parameter_names_);
    for (std::size_t l = 0; l < desc_.layers.size(); ++l) {
      const std::string path = "/layers/" + std::to_string(l);
      check_motion(desc_.layers[l].base, path + "/base");
      for (std::size_t e = 0; e < desc_.layers[l].layers.size(); ++e) {
        check_motion(desc_.layers[l].layers[e].motion, path + "/layers/" + std::to_string(e) + "/motion");
      }
    }
    for (std::size_t a = 0; a < desc_.additives.size(); ++a) {
      check_motion(desc_.additives[a].base, "/additives/" + std::to_string(a) + "/base");
    }
  }

  void check_blend(std::size_t b) {
    const BlendDesc& blend = desc_.blends[b];
    const std::string path = "/blends/" + std::to_string(b);
    if (blend.name.empty()) fail(path + "/name", "empty blend name");
    if (blend_names_.find(blend.name) != b) fail(path + "/name", "duplicate blend " + quoted(blend.name));
    check_number_parameter(desc_, def_.parameter_names_, blend.parameter, path + "/parameter", "blend");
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
  void build_candidates(const MachineDesc& machine, const std::string& path, PreparedMachine& out) {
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

  void prepare_transition(const MachineDesc& machine, const NameIndex& state_names, std::size_t t,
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

  // Guards against a blend or machine that (through its states or inputs) contains itself, and
  // bounds the nesting (so the walks here and the Instance's recursion stay shallow).
  void enter(const MotionDesc& m, const std::string& path) {
    for (const MotionDesc* open : open_) {
      if (open->kind != m.kind || open->name != m.name) continue;
      std::string chain;
      for (const MotionDesc* o : open_) chain += quoted(o->name) + " -> ";
      fail(path, "sub-graph cycle: " + std::string(motion_key(m.kind)) + " " + quoted(m.name) +
                     " contains itself (" + chain + quoted(m.name) + ")");
    }
    if (open_.size() >= kMaxNestingDepth) {
      fail(path, "blends and machines nest deeper than " + std::to_string(kMaxNestingDepth) + " levels");
    }
    open_.push_back(&m);
  }

  // Walks the blends/machines reachable from `m` by name, each once (`heights_`), and returns
  // m's height: 0 for a clip, else 1 + the greatest height of its inputs' or states' motions.
  // A reference nests too deep when the blends/machines open in this walk plus its height
  // exceed kMaxNestingDepth; enter() catches the same for references not yet walked.
  std::size_t check_acyclic(const MotionDesc& m, const std::string& base) {
    if (m.kind == MotionDesc::Kind::kClip) return 0;
    const std::string key = std::string(motion_key(m.kind)) + ":" + m.name;
    if (const auto known = heights_.find(key); known != heights_.end()) return known->second;
    enter(m, base + "/" + motion_key(m.kind));
    std::size_t height = 0;
    const auto inner = [&](const MotionDesc& child, const std::string& child_base) {
      const std::size_t h = check_acyclic(child, child_base);
      if (open_.size() + h > kMaxNestingDepth) {
        fail(child_base + "/" + motion_key(child.kind),
             "blends and machines nest deeper than " + std::to_string(kMaxNestingDepth) + " levels");
      }
      height = std::max(height, h);
    };
    if (m.kind == MotionDesc::Kind::kBlendSpace) {
      // Samples are clips (check_blend_space).
    } else if (m.kind == MotionDesc::Kind::kLayer) {
      const std::uint32_t l = *layer_names_.find(m.name);
      const std::string path = "/layers/" + std::to_string(l);
      inner(desc_.layers[l].base, path + "/base");
      for (std::size_t e = 0; e < desc_.layers[l].layers.size(); ++e) {
        inner(desc_.layers[l].layers[e].motion, path + "/layers/" + std::to_string(e) + "/motion");
      }
    } else if (m.kind == MotionDesc::Kind::kAdditive) {
      const std::uint32_t a = *additive_names_.find(m.name);
      inner(desc_.additives[a].base, "/additives/" + std::to_string(a) + "/base");
    } else if (detail::is_ik_kind(m.kind)) {
      const std::uint32_t i = *ik_names_.find(m.kind, m.name);
      inner(detail::ik_input(desc_, m.kind, i), detail::ik_path(m.kind, i) + "/input");
    } else if (m.kind == MotionDesc::Kind::kBlend) {
      const std::uint32_t b = *blend_names_.find(m.name);
      const std::string path = "/blends/" + std::to_string(b);
      inner(desc_.blends[b].from, path + "/from");
      inner(desc_.blends[b].to, path + "/to");
    } else {
      const std::uint32_t mi = *machine_names_.find(m.name);
      const auto& states = desc_.machines[mi].states;
      for (std::size_t s = 0; s < states.size(); ++s) {
        inner(states[s].motion, "/machines/" + std::to_string(mi) + "/states/" + std::to_string(s));
      }
    }
    open_.pop_back();
    heights_.emplace(key, height + 1);
    return height + 1;
  }

  NodeIndex expand(const MotionDesc& m, const std::string& base) {
    const std::string path = base + "/" + motion_key(m.kind);
    check_motion(m, base);
    switch (m.kind) {
      case MotionDesc::Kind::kClip: {
        def_.clips_.push_back({m.name, path, m.mode, m.speed, m.start_time_s});
        if (!m.sync_group.empty()) {
          const auto [at, added] = sync_group_index_.try_emplace(m.sync_group, def_.sync_groups_.size());
          if (added) def_.sync_groups_.push_back(m.sync_group);
          def_.clips_.back().sync_group = at->second;
        }
        return add_node(NodeKind::kClip, static_cast<std::uint32_t>(def_.clips_.size() - 1), path);
      }
      case MotionDesc::Kind::kBlend: return expand_blend(m, path);
      case MotionDesc::Kind::kMachine: return expand_machine(m, path);
      case MotionDesc::Kind::kBlendSpace: return expand_blend_space(m, path);
      case MotionDesc::Kind::kLayer: return expand_layer(m, path);
      case MotionDesc::Kind::kAdditive: return expand_additive(m, path);
      case MotionDesc::Kind::kTwoBoneIk:
      case MotionDesc::Kind::kAim:
      case MotionDesc::Kind::kFootPlacement: return expand_ik(m, path);
    }
    return 0;
  }

  NodeIndex expand_layer(const MotionDesc& m, const std::string& path) {
    enter(m, path);
    const std::uint32_t l = *layer_names_.find(m.name);
    const LayerDesc& desc = desc_.layers[l];
    const std::string base = "/layers/" + std::to_string(l);
    LayerNode layer;
    layer.name = desc.name;
    layer.json_path = base;
    layer.first_entry = static_cast<std::uint32_t>(def_.layer_entries_.size());
    layer.entry_count = static_cast<std::uint32_t>(desc.layers.size());
    const auto index = static_cast<std::uint32_t>(def_.layers_.size());
    def_.layers_.push_back(std::move(layer));
    const NodeIndex node = add_node(NodeKind::kLayer, index, path);
    def_.layer_entries_.resize(def_.layer_entries_.size() + desc.layers.size());
    const NodeIndex base_node = expand(desc.base, base + "/base");
    def_.layers_[index].base = base_node;
    for (std::size_t e = 0; e < desc.layers.size(); ++e) {
      LayerEntryNode entry;
      entry.weight = layer_plan_.entry_weights[l][e];
      entry.mask = layer_plan_.entry_masks[l][e];
      entry.rotation_space = desc.layers[e].rotation_space;
      entry.root_motion = desc.layers[e].root_motion;
      entry.motion = expand(desc.layers[e].motion, base + "/layers/" + std::to_string(e) + "/motion");
      def_.layer_entries_[def_.layers_[index].first_entry + e] = entry;
    }
    open_.pop_back();
    return node;
  }

  NodeIndex expand_additive(const MotionDesc& m, const std::string& path) {
    enter(m, path);
    const std::uint32_t a = *additive_names_.find(m.name);
    const AdditiveDesc& desc = desc_.additives[a];
    const std::string base = "/additives/" + std::to_string(a);
    AdditiveNode add;
    add.name = desc.name;
    add.json_path = base;
    add.reference = desc.reference;
    add.rotation_space = desc.rotation_space;
    add.weight = layer_plan_.additive_weights[a];
    add.mask = layer_plan_.additive_masks[a];
    const auto index = static_cast<std::uint32_t>(def_.additives_.size());
    def_.additives_.push_back(std::move(add));
    const NodeIndex node = add_node(NodeKind::kAdditive, index, path);
    const NodeIndex base_node = expand(desc.base, base + "/base");
    const NodeIndex clip_node = expand(desc.clip, base);
    def_.additives_[index].base = base_node;
    def_.additives_[index].clip_node = clip_node;
    open_.pop_back();
    return node;
  }

  // An IK node (compile_ik.cpp): its compiled struct, then its one input below it.
  NodeIndex expand_ik(const MotionDesc& m, const std::string& path) {
    enter(m, path);
    const std::uint32_t i = *ik_names_.find(m.kind, m.name);
    const std::uint32_t index = IkCompiler::add(desc_, def_, m.kind, i);
    const NodeIndex node = add_node(IkCompiler::node_kind(m.kind), index, path);
    IkCompiler::set_input(def_, m.kind, index, expand(detail::ik_input(desc_, m.kind, i), detail::ik_path(m.kind, i) + "/input"));
    open_.pop_back();
    return node;
  }

  NodeIndex expand_blend_space(const MotionDesc& m, const std::string& path) {
    enter(m, path);
    const std::uint32_t b = *space_names_.find(m.name);
    const BlendSpaceDesc& desc = desc_.blend_spaces[b];
    const std::string base = "/blend_spaces/" + std::to_string(b);
    BlendSpaceNode space;
    space.name = desc.name;
    space.json_path = base;
    space.axis_count = static_cast<std::uint32_t>(desc.parameters.size());
    for (std::size_t a = 0; a < desc.parameters.size(); ++a) space.parameters[a] = *def_.find_parameter(desc.parameters[a]);
    space.first_sample = static_cast<std::uint32_t>(def_.blend_space_samples_.size());
    space.sample_count = static_cast<std::uint32_t>(desc.samples.size());
    space.sync = desc.sync;
    space.smoothing_s = desc.smoothing_s;
    space.speed = desc.speed;
    const auto space_index = static_cast<std::uint32_t>(def_.blend_spaces_.size());
    def_.blend_spaces_.push_back(std::move(space));
    const NodeIndex node = add_node(NodeKind::kBlendSpace, space_index, path);
    def_.blend_space_samples_.resize(def_.blend_space_samples_.size() + desc.samples.size());
    for (std::size_t s = 0; s < desc.samples.size(); ++s) {
      const std::string spath = base + "/samples/" + std::to_string(s);
      BlendSampleNode sample;
      sample.clip_node = expand(desc.samples[s].motion, spath);
      sample.position = desc.samples[s].position;
      sample.json_path = spath;
      def_.blend_space_samples_[def_.blend_spaces_[space_index].first_sample + s] = std::move(sample);
    }
    open_.pop_back();
    return node;
  }

  NodeIndex expand_blend(const MotionDesc& m, const std::string& path) {
    enter(m, path);
    const std::uint32_t b = *blend_names_.find(m.name);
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

  const GraphDesc& desc_;
  const NameIndex blend_names_;
  const NameIndex machine_names_;
  const NameIndex space_names_;
  const NameIndex layer_names_;
  const NameIndex additive_names_;
  detail::LayerPlan layer_plan_;
  const detail::IkNames ik_names_;
  Definition def_;
  std::vector<PreparedMachine> prepared_;
  std::size_t declared_candidates_ = 0;          // over prepared_
  std::vector<const MotionDesc*> open_;          // blends/machines being walked, outermost first
  // "blend:name" / "machine:name" known free of cycles -> height (check_acyclic).
  std::unordered_map<std::string, std::size_t> heights_;
  std::unordered_map<std::string, std::uint32_t> sync_group_index_;  // name -> Definition::sync_groups()
};

Result<Definition> compile(const GraphDesc& desc, std::string source) {
  try {
    return Compiler(desc).run(source);
  } catch (const CompileError& e) {
    return Error{source + ": " + e.path + ": " + e.message};
  }
}

}  // namespace sinew::graph
