// The mirror node kind (docs/graph-format.md, "Mirror"): its input pose reflected across a plane
// of the model, left and right joints swapped (runtime mirror.hpp does the pose math). Authored
// as top-level "mirrors" entries of a version 2 file, referenced as {"mirror": "name"}.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/runtime/mirror.hpp"

namespace sinew::graph {

// Bounds of a graph file's mirrors (docs/graph-format.md, "Limits").
inline constexpr std::size_t kMaxMirrors = 4096;       // "mirrors" entries
inline constexpr std::size_t kMaxMirrorPairs = 32768;  // "pairs" of one mirror (no more than joints)

struct MirrorDesc {
  std::string name;
  std::vector<MotionDesc> input;  // exactly one
  MirrorAxis axis = MirrorAxis::kX;  // the plane's normal: "x" (the YZ plane), "y" or "z"
  // Explicit left/right pairs by joint name, over the ones derived from the names.
  std::vector<std::pair<std::string, std::string>> pairs;
};

// One use of a mirror in the expanded tree.
struct MirrorNode {
  std::string name;
  std::string json_path;  // "/mirrors/N"
  NodeIndex input = 0;
  MirrorAxis axis = MirrorAxis::kX;
  std::vector<std::pair<std::string, std::string>> pairs;
};

// The GraphDesc's mirrors (kept in GraphDesc::kind_items), and adding one to a graph being built.
std::span<const MirrorDesc> mirrors(const GraphDesc& desc);
MirrorDesc& add_mirror(GraphDesc& desc, std::string name, MotionDesc input);
MotionDesc mirror_motion(std::string name);

// The compiled mirror nodes of a Definition, and their bound rigs (counterparts and rest
// corrections), by the node's index.
std::span<const MirrorNode> mirror_nodes(const Definition& definition);
std::span<const MirrorRig> mirror_rigs(const Binding& binding);

}  // namespace sinew::graph
