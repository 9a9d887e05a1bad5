// Internal to the compiler: the class that turns a GraphDesc into a Definition. compile.cpp runs
// the checks every kind shares (counts, parameters, the "clips" settings, events, references,
// cycles and nesting) and dispatches the rest through the kind table (nodes/kind_table.hpp);
// each kind's own checks and expansion live in its folder, nodes/<kind>/, and use the public
// members below.
#pragma once

#include <any>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compile_support.hpp"
#include "sinew/graph/definition.hpp"

namespace sinew::graph {

class Compiler {
 public:
  explicit Compiler(const GraphDesc& desc);
  Definition run(std::string source);

  // For the kinds' compile code.
  const GraphDesc& desc() const { return desc_; }
  detail::DefinitionParts& out() { return def_.p_; }
  const Definition& definition() const { return def_; }
  const ParamNames& params() const { return def_.p_.parameter_names_; }
  // The entry of `kind` named `name` (the first of that name), if any.
  std::optional<std::uint32_t> find(NodeKind kind, std::string_view name) const;
  // A motion reference under `base`: its name known, its own keys valid.
  void check_motion(const MotionDesc& m, const std::string& base);
  // Appends the nodes of one use of `m` (named under `base`) and returns its node.
  NodeIndex expand(const MotionDesc& m, const std::string& base);
  NodeIndex add_node(NodeKind kind, std::uint32_t index, const std::string& path);
  // The cycle and nesting guard around a kind's expansion of its inputs: enter(m), expand them,
  // leave().
  void enter(const MotionDesc& m, const std::string& path);
  void leave() { open_.pop_back(); }
  // A named mask's index in Definition::masks() (compile_masks.cpp).
  std::optional<std::uint32_t> find_mask(std::string_view name) const { return mask_names_.find(name); }
  // The index of sync group `name` in Definition::sync_groups(), added on first use.
  std::uint32_t sync_group(const std::string& name);
  // The index of curve `name` in Definition::curve_names(), added on first use (named at `path`;
  // `produced`: the file gives it values there). compile_curves.cpp.
  std::uint32_t curve(const std::string& name, const std::string& path, bool produced);
  // An expression's curve("x") reads mapped from Expression::curves to Definition::curve_names().
  void map_expression_curves(Expression& e, const std::string& path);
  // What a kind keeps between its checks and its expansions (e.g. prepared transitions).
  std::any& kind_state(NodeKind kind) { return kind_state_[static_cast<std::size_t>(kind)]; }

 private:
  void check_counts();
  void check_parameters();
  void check_clip_curves();  // compile_curves.cpp: the "clips" entries' "curves"
  std::size_t check_acyclic(const MotionDesc& m, const std::string& base);

  const GraphDesc& desc_;
  std::array<detail::NameIndex, kNodeKindCount> names_;
  detail::NameIndex mask_names_;
  std::array<std::any, kNodeKindCount> kind_state_;
  Definition def_;
  std::vector<const MotionDesc*> open_;  // motions being walked, outermost first
  // "kind:name" known free of cycles -> height (check_acyclic).
  std::unordered_map<std::string, std::size_t> heights_;
  std::unordered_map<std::string, std::uint32_t> sync_group_index_;  // name -> Definition::sync_groups()
};

}  // namespace sinew::graph
