// The table of node kinds: one row per kind, defined in its folder (nodes/<kind>/kind.cpp). The
// order here is the order the kinds' entries are read, checked, bound and traced.
#include "nodes/kind_table.hpp"

#include <array>

#include "nodes/node_ops.hpp"

namespace sinew::graph::detail {

extern const KindRow kClipKind;
extern const KindRow kMachineKind;
extern const KindRow kBlendKind;
extern const KindRow kBlendSpaceKind;
extern const KindRow kLayerKind;
extern const KindRow kAdditiveKind;
extern const KindRow kTwoBoneIkKind;
extern const KindRow kAimKind;
extern const KindRow kFootPlacementKind;

namespace {

const KindRow* const kRows[] = {
    &kClipKind, &kMachineKind, &kBlendKind, &kBlendSpaceKind, &kLayerKind, &kAdditiveKind,
    &kTwoBoneIkKind, &kAimKind, &kFootPlacementKind,
};
static_assert(std::size(kRows) == kNodeKindCount, "one row per NodeKind");

// Rows by NodeKind, and the ops alone (the per-frame dispatch reads only those).
struct ByKind {
  std::array<const KindRow*, kNodeKindCount> rows{};
  std::array<const NodeOps*, kNodeKindCount> ops{};
  ByKind() {
    for (const KindRow* row : kRows) {
      rows[static_cast<std::size_t>(row->kind)] = row;
      ops[static_cast<std::size_t>(row->kind)] = row->ops;
    }
  }
};
// Filled during static initialization, before main (nothing looks a kind up before then), so
// the per-frame lookup has no guard.
const ByKind kByKind;

}  // namespace

std::span<const KindRow* const> kind_rows() { return kRows; }
const KindRow& kind_row(NodeKind kind) { return *kByKind.rows[static_cast<std::size_t>(kind)]; }
const NodeOps& ops_of(NodeKind kind) { return *kByKind.ops[static_cast<std::size_t>(kind)]; }

}  // namespace sinew::graph::detail

namespace sinew::graph {

const char* node_kind_key(NodeKind kind) {
  return static_cast<std::size_t>(kind) < kNodeKindCount ? detail::kind_row(kind).key : "kind ?";
}
const char* node_kind_label(NodeKind kind) {
  return static_cast<std::size_t>(kind) < kNodeKindCount ? detail::kind_row(kind).label : "kind ?";
}

}  // namespace sinew::graph
