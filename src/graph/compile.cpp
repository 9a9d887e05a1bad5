// GraphDesc -> Definition: validation, then expansion of the named entries into a tree. The
// checks every kind shares are here (counts, parameters, the "clips" settings and events, motion
// references, cycles and nesting); each kind's own checks and expansion are its row's functions
// (nodes/kind_table.hpp), called in table order.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "compiler.hpp"
#include "nodes/kind_table.hpp"
#include "number_text.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/definition.hpp"

namespace sinew::graph {
using detail::CompileError;
using detail::fail;
using detail::KindRow;
using detail::kind_row;
using detail::kind_rows;
using detail::quoted;
using detail::check_clip_settings;
using detail::check_events;

Compiler::Compiler(const GraphDesc& desc) : desc_(desc), mask_names_(desc.masks) {
  for (const KindRow* row : kind_rows()) {
    if (row->item_count == nullptr) continue;
    detail::NameIndex& names = names_[static_cast<std::size_t>(row->kind)];
    const std::size_t count = row->item_count(desc);
    for (std::size_t i = 0; i < count; ++i) names.add(row->item_name(desc, i), static_cast<std::uint32_t>(i));
  }
}

std::optional<std::uint32_t> Compiler::find(NodeKind kind, std::string_view name) const {
  return names_[static_cast<std::size_t>(kind)].find(name);
}

Definition Compiler::run(std::string source) {
  detail::DefinitionParts& d = def_.p_;
  d.source_ = std::move(source);
  d.asset_ = desc_.asset;
  if (desc_.clip_files.size() > kMaxClipFiles) fail("/clips_from", "more than " + std::to_string(kMaxClipFiles) + " files");
  for (std::size_t i = 0; i < desc_.clip_files.size(); ++i) {  // a GraphDesc built in C++
    if (desc_.clip_files[i].path.empty()) fail("/clips_from/" + std::to_string(i), "expected a file path (a non-empty string)");
  }
  d.clip_files_ = desc_.clip_files;
  d.clip_settings_ = desc_.clip_settings;
  d.root_motion_joint_ = desc_.root_motion_joint;
  d.meters_per_unit_ = desc_.meters_per_unit;
  check_counts();
  d.parameters_ = desc_.parameters;
  d.parameter_names_ = ParamNames(d.parameters_);
  check_parameters();
  check_clip_settings(desc_);
  for (const std::string& foot : detail::check_contacts(desc_)) curve(foot, "/contacts/feet", true);
  check_clip_curves();
  d.contacts_ = desc_.contacts;
  d.event_names_ = check_events(desc_);
  d.event_min_weight_ = desc_.event_min_weight;
  detail::check_named_masks(*this);
  for (const KindRow* row : kind_rows()) {
    if (row->check_items != nullptr) row->check_items(*this);
  }
  // Cycles are errors even in entries the root does not use.
  for (const KindRow* row : kind_rows()) {
    if (row->inputs == nullptr) continue;
    const std::size_t count = row->item_count(desc_);
    for (std::size_t i = 0; i < count; ++i) {
      MotionDesc m;
      m.kind = row->kind;
      m.name = row->item_name(desc_, i);
      check_acyclic(m, "/" + std::string(row->items_key) + "/" + std::to_string(i));
    }
  }
  expand(desc_.root, "/root");
  return std::move(def_);
}

// The declared counts (limits.hpp), before any work proportional to them.
void Compiler::check_counts() {
  const auto too_many = [](std::size_t limit, const char* what) {
    return "the graph declares more than " + std::to_string(limit) + " " + what;
  };
  if (desc_.parameters.size() > kMaxParameters) fail("/parameters", too_many(kMaxParameters, "parameters"));
  if (desc_.clip_settings.size() > kMaxClipSettings) fail("/clips", too_many(kMaxClipSettings, "clip settings"));
  if (desc_.masks.size() > kMaxMasks) fail("/masks", too_many(kMaxMasks, "masks"));
  for (const KindRow* row : kind_rows()) {
    if (row->check_counts != nullptr) row->check_counts(desc_);
  }
}

void Compiler::check_parameters() {
  detail::DefinitionParts& d = def_.p_;
  const auto& params = desc_.parameters;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string path = "/parameters/" + std::to_string(i);
    const ParamDesc& p = params[i];
    if (p.name.empty()) fail(path + "/name", "empty parameter name");
    if (is_fact_name(p.name)) fail(path + "/name", "parameter name " + quoted(p.name) + " is reserved");
    if (d.parameter_names_.find(p.name) != i) fail(path + "/name", "duplicate parameter " + quoted(p.name));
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
  // vec3 parameters: their defaults, and their slots among the vec3 values.
  d.vec3_slots_.assign(params.size(), kNoParameter);
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (params[p].type != ParamType::kVec3) continue;
    for (const double c : params[p].default_vec3) {
      if (!std::isfinite(c)) fail("/parameters/" + std::to_string(p) + "/default", "default must be three finite numbers");
    }
    d.vec3_slots_[p] = static_cast<std::uint16_t>(d.vec3_count_++);
  }
}

void Compiler::check_motion(const MotionDesc& m, const std::string& base) {
  const KindRow& row = kind_row(m.kind);
  const std::string path = base + "/" + row.key;
  if (m.name.empty()) fail(path, "empty name");
  if (row.item_count != nullptr && !find(m.kind, m.name)) fail(path, "unknown " + std::string(row.noun) + " " + quoted(m.name));
  if (row.check_reference != nullptr) row.check_reference(*this, m, base);
}

NodeIndex Compiler::add_node(NodeKind kind, std::uint32_t index, const std::string& path) {
  if (def_.p_.nodes_.size() >= kMaxNodes) {
    fail(path, "the graph expands to more than " + std::to_string(kMaxNodes) + " nodes");
  }
  def_.p_.nodes_.push_back({kind, index});
  return static_cast<NodeIndex>(def_.p_.nodes_.size() - 1);
}

std::uint32_t Compiler::sync_group(const std::string& name) {
  detail::DefinitionParts& d = def_.p_;
  const auto [at, added] = sync_group_index_.try_emplace(name, static_cast<std::uint32_t>(d.sync_groups_.size()));
  if (added) d.sync_groups_.push_back(name);
  return at->second;
}

// Guards against an entry that (through its inputs) contains itself, and bounds the nesting (so
// the walks here and the Instance's recursion stay shallow).
void Compiler::enter(const MotionDesc& m, const std::string& path) {
  for (const MotionDesc* open : open_) {
    if (open->kind != m.kind || open->name != m.name) continue;
    std::string chain;
    for (const MotionDesc* o : open_) chain += quoted(o->name) + " -> ";
    fail(path, "sub-graph cycle: " + std::string(kind_row(m.kind).key) + " " + quoted(m.name) +
                   " contains itself (" + chain + quoted(m.name) + ")");
  }
  if (open_.size() >= kMaxNestingDepth) {
    fail(path, "blends and machines nest deeper than " + std::to_string(kMaxNestingDepth) + " levels");
  }
  open_.push_back(&m);
}

// Walks the entries reachable from `m` by name, each once (`heights_`), and returns m's height:
// 0 for a reference with no entry (a clip), else 1 + the greatest height of its inputs. A
// reference nests too deep when the entries open in this walk plus its height exceed
// kMaxNestingDepth; enter() catches the same for references not yet walked.
std::size_t Compiler::check_acyclic(const MotionDesc& m, const std::string& base) {
  const KindRow& row = kind_row(m.kind);
  if (row.item_count == nullptr) return 0;
  const std::string key = std::string(row.key) + ":" + m.name;
  if (const auto known = heights_.find(key); known != heights_.end()) return known->second;
  enter(m, base + "/" + row.key);
  std::size_t height = 0;
  if (row.inputs != nullptr) {
    row.inputs(*this, *find(m.kind, m.name), [&](const MotionDesc& child, const std::string& child_base) {
      const std::size_t h = check_acyclic(child, child_base);
      if (open_.size() + h > kMaxNestingDepth) {
        fail(child_base + "/" + kind_row(child.kind).key,
             "blends and machines nest deeper than " + std::to_string(kMaxNestingDepth) + " levels");
      }
      height = std::max(height, h);
    });
  }
  open_.pop_back();
  heights_.emplace(key, height + 1);
  return height + 1;
}

NodeIndex Compiler::expand(const MotionDesc& m, const std::string& base) {
  check_motion(m, base);
  return kind_row(m.kind).expand(*this, m, base + "/" + kind_row(m.kind).key);
}

Result<Definition> compile(const GraphDesc& desc, std::string source) {
  try {
    return Compiler(desc).run(source);
  } catch (const CompileError& e) {
    return Error{source + ": " + e.path + ": " + e.message};
  }
}

}  // namespace sinew::graph
