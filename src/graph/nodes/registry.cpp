// The node kinds, by NodeKind.
#include "node_ops.hpp"

namespace sinew::graph::detail {

namespace {
constexpr const NodeOps* kOps[kNodeKindCount] = {&kClipOps,  &kBlendOps,    &kMachineOps, &kBlendSpaceOps,   &kLayerOps,
                                                  &kAdditiveOps, &kTwoBoneIkOps, &kAimOps,    &kFootPlacementOps};
}  // namespace

const NodeOps& ops_of(NodeKind kind) { return *kOps[static_cast<std::size_t>(kind)]; }

}  // namespace sinew::graph::detail
