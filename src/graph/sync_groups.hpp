// Internal: named sync groups (docs/graph-format.md, "Sync groups"). Clip nodes of a group record
// themselves during the tree's update instead of advancing; after it, the group advances one
// shared phase and places every member.
#pragma once

#include "nodes/node_ops.hpp"

namespace sinew::graph::detail {

// From a clip node's update: plays in its group this update with ctx's weight and accumulator.
void record_sync_member(InstanceState& s, std::uint32_t clip, const UpdateContext& ctx);

// After the tree's update: every group with members advances by dt_s.
void advance_sync_groups(InstanceState& s, double dt_s);

}  // namespace sinew::graph::detail
