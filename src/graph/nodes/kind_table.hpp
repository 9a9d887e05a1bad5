// The table of node kinds (kinds.cpp): one row per kind, each defined in the kind's own folder
// (src/graph/nodes/<kind>/kind.cpp). Loading, compiling, binding, evaluating, tracing and the
// debugger's diagram look a kind up here; the shared machinery names no kind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/inspect.hpp"
#include "sinew/graph/node_kinds.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::graph {
class Binding;
class Compiler;
class Instance;
namespace load_detail {
class Object;
}
}  // namespace sinew::graph

namespace sinew::graph::detail {

struct NodeOps;

// Called with each motion a kind's entry plays (its inputs), and the pointer of the object that
// names it, for the cycle and nesting checks.
using InputVisitor = std::function<void(const MotionDesc& input, const std::string& base)>;

struct KindRow {
  NodeKind kind;
  const char* key;        // the motion reference key: {"blend": "walk_run"}
  const char* label;      // for tools: "blend space"
  const char* noun;       // in compile messages: "unknown <noun> 'x'"
  const char* items_key;  // the top-level array of the kind's entries ("blends"); nullptr: none
  int version;            // the format version that introduced the kind
  const char* version_message;  // the error for a reference to it in an older file
  bool playback;          // references take "mode", "speed", "start_time" and "sync_group" (clips)
  const NodeOps* ops;     // update / evaluate (node_ops.hpp)

  // Loading (load_json.cpp): reads `items_key` of the graph object into `out`.
  void (*read_items)(const load_detail::Object& graph, GraphDesc& out);

  // Compiling (compile.cpp), in table order. check_counts: the declared counts (limits.hpp),
  // before any work proportional to them. item_count / item_name: the entries of `items_key`
  // (nullptr: the kind has none, and a reference is not a name, as for clips). check_items: the
  // entries on their own (names, fields). check_reference: a reference's own keys (a clip's
  // playback), nullptr: none. inputs: the motions entry `item` plays, for the cycle and nesting
  // checks (nullptr: none). expand: appends the nodes of one use of a reference, returns its node.
  void (*check_counts)(const GraphDesc& desc);
  std::size_t (*item_count)(const GraphDesc& desc);
  const std::string& (*item_name)(const GraphDesc& desc, std::size_t item);
  void (*check_items)(Compiler& c);
  void (*check_reference)(Compiler& c, const MotionDesc& m, const std::string& base);
  void (*inputs)(const Compiler& c, std::uint32_t item, const InputVisitor& visit);
  NodeIndex (*expand)(Compiler& c, const MotionDesc& m, const std::string& path);

  // Binding (binding.cpp), after the clip names: the first error, or nothing.
  std::optional<Error> (*bind)(Binding& b);

  // Tools. pose_input: the node a pose operation (layer, additive, IK) modifies, whose state and
  // facts it speaks with; nullptr: not one. trace: appends the kind's fields to a trace line
  // (trace.cpp), nullptr: none. sketch / live: what the debugger's diagram shows of a node.
  NodeIndex (*pose_input)(const Definition& def, std::uint32_t index);
  void (*trace)(const Instance& instance, nlohmann::ordered_json& line);
  void (*sketch)(const Definition& def, std::uint32_t index, NodeSketch& out);
  void (*live)(const Instance& instance, std::uint32_t index, float share, NodeLive& out);

  // Per-character state (docs/graph-format.md, "Node kinds, for implementers"): the bytes node
  // `index` of the kind keeps per Instance, nullptr: none. The Instance carves every node's state
  // from its one block when it is created (aligned to alignof(std::max_align_t), zero-filled),
  // copies it in copy_state_from, and never allocates for it again. The kind's enter() resets it:
  // enter runs on Instance::reset and whenever a state machine enters the state holding the node.
  // The state must be trivially copyable; the kind reads it with node_state<T>() (node_ops.hpp).
  std::size_t (*state_bytes)(const Binding& binding, std::uint32_t index);
};

// Every kind, in table order (the order their entries are read, checked and traced).
std::span<const KindRow* const> kind_rows();
// The row of `kind` (O(1)).
const KindRow& kind_row(NodeKind kind);

}  // namespace sinew::graph::detail
