// GraphDesc -> Definition: validation, then expansion of named blends/machines into a tree. The
// Compiler (compiler.hpp) runs here with the checks every kind shares, clips and blends; the
// other node families' members are in compile_machines.cpp, compile_locomotion.cpp,
// compile_layers.cpp and compile_ik.cpp.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "compiler.hpp"
#include "number_text.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/definition.hpp"

namespace sinew::graph {
using detail::CompileError;
using detail::fail;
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

}  // namespace

Compiler::Compiler(const GraphDesc& desc)
    : desc_(desc), blend_names_(desc.blends), machine_names_(desc.machines), space_names_(desc.blend_spaces),
      layer_names_(desc.layers), additive_names_(desc.additives), ik_names_(desc) {}

Definition Compiler::run(std::string source) {
  def_.source_ = std::move(source);
  def_.asset_ = desc_.asset;
  if (desc_.clip_files.size() > kMaxClipFiles) fail("/clips_from", "more than " + std::to_string(kMaxClipFiles) + " files");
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

// The declared counts (limits.hpp), before any work proportional to them.
void Compiler::check_counts() {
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

void Compiler::check_parameters() {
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

void Compiler::check_motion(const MotionDesc& m, const std::string& base) {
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

void Compiler::check_blend(std::size_t b) {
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

NodeIndex Compiler::add_node(NodeKind kind, std::uint32_t index, const std::string& path) {
  if (def_.nodes_.size() >= kMaxNodes) {
    fail(path, "the graph expands to more than " + std::to_string(kMaxNodes) + " nodes");
  }
  def_.nodes_.push_back({kind, index});
  return static_cast<NodeIndex>(def_.nodes_.size() - 1);
}

// Guards against a blend or machine that (through its states or inputs) contains itself, and
// bounds the nesting (so the walks here and the Instance's recursion stay shallow).
void Compiler::enter(const MotionDesc& m, const std::string& path) {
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
std::size_t Compiler::check_acyclic(const MotionDesc& m, const std::string& base) {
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

NodeIndex Compiler::expand(const MotionDesc& m, const std::string& base) {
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

NodeIndex Compiler::expand_blend(const MotionDesc& m, const std::string& path) {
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

Result<Definition> compile(const GraphDesc& desc, std::string source) {
  try {
    return Compiler(desc).run(source);
  } catch (const CompileError& e) {
    return Error{source + ": " + e.path + ": " + e.message};
  }
}

}  // namespace sinew::graph
