// Internal to compile*.cpp: the compiler that turns a GraphDesc into a Definition, checking the
// description and expanding its named blends, machines, spaces, layers and IK nodes into one tree.
// Its members live by node family: the run, the checks every kind shares, clips and blends in
// compile.cpp; machines in compile_machines.cpp; blend spaces in compile_locomotion.cpp; layers
// and additives in compile_layers.cpp; the IK kinds in compile_ik.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "compile_ik.hpp"
#include "compile_support.hpp"
#include "sinew/graph/definition.hpp"

namespace sinew::graph {
namespace detail {

// A machine's transitions with state names resolved and conditions parsed, shared by every
// copy the expansion makes of it.
struct PreparedMachine {
  std::vector<TransitionNode> transitions;
  std::vector<std::vector<std::uint32_t>> candidates;  // per state, into `transitions`
  std::uint32_t initial = 0;                           // state index
  std::size_t candidate_count = 0;                     // sum of candidates[s].size()
};

}  // namespace detail

class Compiler {
 public:
  explicit Compiler(const GraphDesc& desc);
  Definition run(std::string source);

 private:
  // compile.cpp: the declared counts (limits.hpp), parameters, a motion reference of any kind,
  // the nesting and cycle guards, and the expansion's dispatch with the clip and blend kinds.
  void check_counts();
  void check_parameters();
  void check_motion(const MotionDesc& m, const std::string& base);
  void check_blend(std::size_t b);
  NodeIndex add_node(NodeKind kind, std::uint32_t index, const std::string& path);
  void enter(const MotionDesc& m, const std::string& path);
  std::size_t check_acyclic(const MotionDesc& m, const std::string& base);
  NodeIndex expand(const MotionDesc& m, const std::string& base);
  NodeIndex expand_blend(const MotionDesc& m, const std::string& path);

  // compile_machines.cpp: states, transitions and their check order; the machine's expansion.
  detail::PreparedMachine prepare_machine(std::size_t m);
  void build_candidates(const MachineDesc& machine, const std::string& path, detail::PreparedMachine& out);
  void prepare_transition(const MachineDesc& machine, const detail::NameIndex& state_names, std::size_t t,
                          const std::string& path, detail::PreparedMachine& out);
  static void check_reachable(const MachineDesc& machine, const std::string& path, std::uint32_t initial,
                              const detail::PreparedMachine& prepared);
  NodeIndex expand_machine(const MotionDesc& m, const std::string& path);

  // compile_locomotion.cpp.
  NodeIndex expand_blend_space(const MotionDesc& m, const std::string& path);

  // compile_layers.cpp: the motions layers and additives name, and their expansion.
  void check_layer_motions();
  NodeIndex expand_layer(const MotionDesc& m, const std::string& path);
  NodeIndex expand_additive(const MotionDesc& m, const std::string& path);

  // compile_ik.cpp.
  NodeIndex expand_ik(const MotionDesc& m, const std::string& path);

  const GraphDesc& desc_;
  const detail::NameIndex blend_names_;
  const detail::NameIndex machine_names_;
  const detail::NameIndex space_names_;
  const detail::NameIndex layer_names_;
  const detail::NameIndex additive_names_;
  detail::LayerPlan layer_plan_;
  const detail::IkNames ik_names_;
  Definition def_;
  std::vector<detail::PreparedMachine> prepared_;
  std::size_t declared_candidates_ = 0;          // over prepared_
  std::vector<const MotionDesc*> open_;          // blends/machines being walked, outermost first
  // "blend:name" / "machine:name" known free of cycles -> height (check_acyclic).
  std::unordered_map<std::string, std::size_t> heights_;
  std::unordered_map<std::string, std::uint32_t> sync_group_index_;  // name -> Definition::sync_groups()
};

}  // namespace sinew::graph
