// The editor's model of one graph file: the file's JSON as editable data, a stable id for each
// named node, operations for every node kind, and undo/redo as a command log. No UI: the viewer's
// editor (apps/sinew/graph_edit/) and the tests drive it alike (docs/editor.md).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinew/graph/node_kinds.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::editor {

using json = nlohmann::json;

// A node's id: given when the node is loaded, created or pasted, kept through renames, moves and
// undo, never reused in one document. 0 names the graph itself (its top-level keys).
using NodeId = std::uint32_t;
inline constexpr NodeId kGraph = 0;

// The first error of an operation, or nothing.
using Status = std::optional<Error>;

// Where a motion goes: inside node `node`'s entry at JSON pointer `pointer` ("/from",
// "/states/2", "/layers/0/motion", "" for the entry itself), or, for kGraph, "/root".
struct Slot {
  NodeId node = kGraph;
  std::string pointer = "/root";
};

// What a slot plays: a kind and a name (a clip's name in the asset, or a node's name).
struct Motion {
  graph::NodeKind kind = graph::NodeKind::kClip;
  std::string name;
};

// Where a node's box is drawn: its top-left corner in canvas units (pixels at zoom 1, y down).
struct Position {
  double x = 0.0, y = 0.0;
};

// Copied nodes: [{"kind": "blend", "entry": {...}}, ...].
struct Clipboard {
  json nodes = json::array();
};

// One undo step: the top-level values it changed (or, for `index` other than kWhole, the one entry
// of an array), before and after, and the node ids of the arrays among them.
struct Change {
  static constexpr std::size_t kWhole = static_cast<std::size_t>(-1);
  std::string key;
  std::size_t index = kWhole;
  std::optional<json> before, after;
  std::optional<std::vector<NodeId>> ids_before, ids_after;
};
struct Command {
  std::string label;
  std::vector<Change> changes;
};

class Document {
 public:
  // The JSON text of a graph file; only its syntax (and a top-level object) is required: shape
  // and meaning errors are for validate() to show. Errors read "<source>: ...".
  static Result<Document> from_text(std::string_view text, const std::string& source);
  // An empty version-1 graph playing nothing yet.
  static Document empty(const std::string& asset);

  // The canonical text (canonical_json.hpp).
  std::string text() const;
  const json& data() const { return doc_; }

  // Every node, kinds in table order, entries in file order.
  std::vector<NodeId> nodes() const;
  bool exists(NodeId id) const;
  graph::NodeKind kind(NodeId id) const;
  // The node's place in its kind's array, its entry, its name ("" when it has none).
  std::size_t index(NodeId id) const;
  const json& entry(NodeId id) const;
  std::string name(NodeId id) const;
  // The node of `kind` named `name`, or kGraph.
  NodeId find(graph::NodeKind kind, std::string_view name) const;
  // The node whose entry is /<items_key>/<index>, or kGraph.
  NodeId at(const std::string& items_key, std::size_t index) const;

  // The slots of a node (kGraph: the root), in entry order.
  std::vector<Slot> slots(NodeId id) const;
  // What a slot plays (nothing when it is empty or malformed) and the node that is (kGraph for a
  // clip, an empty slot or an unknown name).
  std::optional<Motion> motion(const Slot& slot) const;
  NodeId target(const Slot& slot) const;

  // Operations. Each is one undo step; one that fails changes nothing and says why.
  Result<NodeId> create_node(graph::NodeKind kind, const std::string& name);
  Status delete_nodes(const std::vector<NodeId>& ids);
  Result<NodeId> duplicate_node(NodeId id);
  Clipboard copy(const std::vector<NodeId>& ids) const;
  Result<std::vector<NodeId>> paste(const Clipboard& clipboard);
  Status connect(const Slot& slot, const Motion& motion);
  Status disconnect(const Slot& slot);
  // Renames the node and every reference to it.
  Status rename_node(NodeId id, const std::string& name);
  // Sets or removes the value at `pointer` inside the node's entry (kGraph: the document's
  // top-level keys other than the node arrays). "/name" renames; a state's "/states/N/name"
  // renames the state.
  Status set_property(NodeId id, const std::string& pointer, const json& value);
  Status remove_property(NodeId id, const std::string& pointer);

  Status add_state(NodeId machine, const std::string& name, const std::optional<Motion>& motion);
  // Removes the state, the transitions to it, its name from the transitions from it.
  Status remove_state(NodeId machine, const std::string& name);
  // Renames the state in the machine's initial and transitions too.
  Status rename_state(NodeId machine, const std::string& from, const std::string& to);
  Status add_transition(NodeId machine, const json& transition);
  Status remove_transition(NodeId machine, std::size_t index);
  Status add_parameter(const std::string& name, const std::string& type, const std::optional<json>& value);
  Status remove_parameter(const std::string& name);
  Status add_mask(const json& mask);
  Status remove_mask(const std::string& name);
  Status add_sample(NodeId space, const std::string& clip, const json& position);
  Status remove_sample(NodeId space, std::size_t index);
  Status add_layer(NodeId layer, const Motion& motion, const json& settings);
  Status remove_layer(NodeId layer, std::size_t index);

  // Box positions, kept in the file's "editor" object (docs/editor.md, "Box positions"); kGraph
  // is the output box. position(): the saved one, or nothing. set_positions() replaces every
  // saved position with these (rounded to whole units) as one step ("move"); an empty list
  // removes them. Renaming a node moves its position's key; deleting it drops it.
  std::optional<Position> position(NodeId id) const;
  Status set_positions(const std::vector<std::pair<NodeId, Position>>& positions);

  // The command log.
  bool can_undo() const { return done_ > 0; }
  bool can_redo() const { return done_ < log_.size(); }
  bool undo();
  bool redo();
  // The label of the step undo() would revert, or "".
  std::string undo_label() const;
  // Counts every change (operations, undo, redo): a UI rebuilds when it moves.
  std::uint64_t revision() const { return revision_; }

 private:
  friend class Edit;
  std::vector<NodeId>* ids_of(const std::string& items_key);
  const std::vector<NodeId>* ids_of(const std::string& items_key) const;
  // The kind and index of a node, or false.
  bool locate(NodeId id, graph::NodeKind& kind, std::size_t& index) const;
  void apply(const Command& command, bool forward);

  // id -> (kind, index), rebuilt on the first lookup after the ids changed.
  void invalidate_places() { places_valid_ = false; }

  json doc_ = json::object();
  std::map<std::string, std::vector<NodeId>> ids_;
  mutable std::map<NodeId, std::pair<graph::NodeKind, std::size_t>> places_;
  mutable bool places_valid_ = false;
  NodeId next_id_ = 1;
  std::vector<Command> log_;
  std::size_t done_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace sinew::editor
