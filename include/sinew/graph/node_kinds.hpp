// The graph's node kinds: one enum, used by the authored MotionDesc and the compiled Node alike.
// Each kind lives in its own folder, src/graph/nodes/<kind>/; src/graph/nodes/kinds.cpp holds the
// one table (a row per kind: its JSON key, its label, and the functions that load, compile, bind,
// run, trace and draw it). Adding a kind: its folder, its enumerator here, its row there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sinew::graph {

enum class NodeKind : std::uint8_t {
  kClip,
  kBlend,
  kMachine,
  kBlendSpace,
  kLayer,
  kAdditive,
  kTwoBoneIk,
  kAim,
  kFootPlacement,
};
inline constexpr NodeKind kLastNodeKind = NodeKind::kFootPlacement;
inline constexpr std::size_t kNodeKindCount = static_cast<std::size_t>(kLastNodeKind) + 1;

// The key that names the kind in a graph file's motion reference: "clip", "blend_space".
const char* node_kind_key(NodeKind kind);
// How tools name it: "clip", "blend space", "two-bone IK".
const char* node_kind_label(NodeKind kind);

}  // namespace sinew::graph
