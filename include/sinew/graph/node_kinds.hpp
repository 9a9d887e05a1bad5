// The graph's node kinds: one enum, used by the authored MotionDesc and the compiled Node alike.
// Each kind lives in its own folder, src/graph/nodes/<kind>/, which defines the kind's row
// (`const KindRow k<Name>Kind`: its JSON key, its label, and the functions that load, compile,
// bind, run, trace and draw it; src/graph/nodes/kind_table.hpp). The list below is the one place
// that names every kind: each line makes the enumerator NodeKind::k<Name> and puts the row
// k<Name>Kind in the table (nodes/kinds.cpp). Adding a kind: its folder, and its line here.
#pragma once

#include <cstddef>
#include <cstdint>

// X(Name), one per kind, in table order: the order in which the kinds' entries are read,
// checked, bound and traced.
#define SINEW_GRAPH_NODE_KINDS(X) \
  X(Clip)                         \
  X(Machine)                      \
  X(Blend)                        \
  X(BlendSpace)                   \
  X(Layer)                        \
  X(Additive)                     \
  X(TwoBoneIk)                    \
  X(Aim)                          \
  X(FootPlacement)                \
  X(Mirror)                       \
  X(FootLocks)                    \
  X(StrideWarps)                  \
  X(OrientationWarps)             \
  X(ModifyCurves)                 \
  X(MotionMatchers)

namespace sinew::graph {

#define SINEW_GRAPH_NODE_KIND_ENUMERATOR(name) k##name,
enum class NodeKind : std::uint8_t { SINEW_GRAPH_NODE_KINDS(SINEW_GRAPH_NODE_KIND_ENUMERATOR) };
#undef SINEW_GRAPH_NODE_KIND_ENUMERATOR

#define SINEW_GRAPH_NODE_KIND_ONE(name) +1
inline constexpr std::size_t kNodeKindCount = 0 SINEW_GRAPH_NODE_KINDS(SINEW_GRAPH_NODE_KIND_ONE);
#undef SINEW_GRAPH_NODE_KIND_ONE

// The key that names the kind in a graph file's motion reference: "clip", "blend_space".
const char* node_kind_key(NodeKind kind);
// How tools name it: "clip", "blend space", "two-bone IK".
const char* node_kind_label(NodeKind kind);
// The top-level array of the kind's named entries ("blends"), or nullptr (clips have none).
const char* node_kind_items_key(NodeKind kind);
// The format version that introduced the kind (1 or 2).
int node_kind_version(NodeKind kind);

}  // namespace sinew::graph
