// The table of node kinds: one row per kind, defined in its folder (nodes/<kind>/kind.cpp), in the
// order of the list in sinew/graph/node_kinds.hpp (the order the kinds' entries are read, checked,
// bound and traced).
#include "nodes/kind_table.hpp"

#include "nodes/node_ops.hpp"
#include "sinew/graph/node_editing.hpp"

namespace sinew::graph::detail {

#define SINEW_GRAPH_DECLARE_ROW(name) extern const KindRow k##name##Kind;
SINEW_GRAPH_NODE_KINDS(SINEW_GRAPH_DECLARE_ROW)
#undef SINEW_GRAPH_DECLARE_ROW
// Each kind's editing description (nodes/<kind>/editing.cpp, sinew/graph/node_editing.hpp).
#define SINEW_GRAPH_DECLARE_EDITING(name) extern const NodeEditing k##name##Editing;
SINEW_GRAPH_NODE_KINDS(SINEW_GRAPH_DECLARE_EDITING)
#undef SINEW_GRAPH_DECLARE_EDITING

namespace {

#define SINEW_GRAPH_ROW(name) &k##name##Kind,
const KindRow* const kRows[] = {SINEW_GRAPH_NODE_KINDS(SINEW_GRAPH_ROW)};
#undef SINEW_GRAPH_ROW
static_assert(std::size(kRows) == kNodeKindCount, "one row per NodeKind");
#define SINEW_GRAPH_EDITING(name) &k##name##Editing,
const NodeEditing* const kEditing[] = {SINEW_GRAPH_NODE_KINDS(SINEW_GRAPH_EDITING)};
#undef SINEW_GRAPH_EDITING
// The rows are constant-initialized (addresses only), so a lookup needs no guard at any time. A
// row's `kind` is its place in the list (the enum is made from the same list).

}  // namespace

std::span<const KindRow* const> kind_rows() { return kRows; }
const KindRow& kind_row(NodeKind kind) { return *kRows[static_cast<std::size_t>(kind)]; }
const NodeOps& ops_of(NodeKind kind) { return *kRows[static_cast<std::size_t>(kind)]->ops; }

}  // namespace sinew::graph::detail

namespace sinew::graph {

const char* node_kind_key(NodeKind kind) {
  return static_cast<std::size_t>(kind) < kNodeKindCount ? detail::kind_row(kind).key : "kind ?";
}
const char* node_kind_label(NodeKind kind) {
  return static_cast<std::size_t>(kind) < kNodeKindCount ? detail::kind_row(kind).label : "kind ?";
}
const char* node_kind_items_key(NodeKind kind) {
  return static_cast<std::size_t>(kind) < kNodeKindCount ? detail::kind_row(kind).items_key : nullptr;
}
const NodeEditing& node_editing(NodeKind kind) {
  static const NodeEditing kNone{};
  return static_cast<std::size_t>(kind) < kNodeKindCount ? *detail::kEditing[static_cast<std::size_t>(kind)] : kNone;
}
int node_kind_version(NodeKind kind) {
  return static_cast<std::size_t>(kind) < kNodeKindCount ? detail::kind_row(kind).version : 0;
}

}  // namespace sinew::graph
