// Internal: the parts of Binding::bind beyond clip names (bind_root_motion.cpp, bind_events.cpp,
// and the kinds' bind code under nodes/). Each returns the first error, naming the graph file and JSON pointer.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "quoted.hpp"
#include "sinew/graph/binding.hpp"

namespace sinew::graph {

struct BindSteps {
  static std::optional<Error> root_motion(Binding& b);
  static std::optional<Error> resolve_markers(Binding& b, std::size_t clip_node, const ClipSettingsDesc& settings,
                                              const std::string& path);
  static std::optional<Error> blend_spaces(Binding& b);
  static std::optional<Error> events(Binding& b);
  // contact_setup.cpp: every clip node's contact ranges, derived or authored.
  static std::optional<Error> contacts(Binding& b);
  // The contact ranges (clip seconds) of asset clip `asset_index` for each contact foot, as a clip
  // node playing it gets them (authored in its settings, else derived): the motion matchers' clips.
  static std::optional<Error> asset_clip_contacts(const Binding& b, std::size_t asset_index,
                                                  std::vector<std::vector<std::array<float, 2>>>& per_foot);
  // bind_curves.cpp: the curve names, defaults, every clip node's sources, additive references,
  // mask curve weights, mirrored curves and morph targets' curves. After layers().
  static std::optional<Error> curves(Binding& b);
  static std::optional<Error> sync_markers(Binding& b, std::size_t space);
  // bind_layers.cpp: mask weights, the layer root joint, additive references and baked clips.
  static std::optional<Error> layers(Binding& b);
  // The kinds' bound entries, for their bind code (nodes/<kind>/kind.cpp): the generic store,
  // and the fields of the kinds that have their own.
  static std::any& kind_bound(Binding& b, NodeKind kind) { return b.kind_bound_[static_cast<std::size_t>(kind)]; }
  static bool& extracts_root_motion(Binding& b) { return b.extracts_root_motion_; }
  static std::span<const Clip> asset_clips(const Binding& b) { return *b.asset_clips_; }
  static std::span<const NamedMotionDatabase> motion_databases(const Binding& b) { return b.motion_databases_; }
  static std::vector<BoundTwoBoneIk>& two_bone_iks(Binding& b) { return b.two_bone_iks_; }
  static std::vector<BoundAim>& aims(Binding& b) { return b.aims_; }
  static std::vector<BoundFootPlacement>& foot_placements(Binding& b) { return b.foot_placements_; }
};

namespace detail {

// Thrown by a kind's bind code; its bind function turns it into an Error naming the graph file.
struct BindError {
  std::string path;
  std::string message;
};

// bind_joints.cpp: joint `name` (at `path`), else a BindError "unknown joint 'x'".
JointIndex joint(const Skeleton& skeleton, const std::string& name, const std::string& path);
bool is_below(const Skeleton& skeleton, JointIndex descendant, JointIndex ancestor);
// A BindError "<what>: joint 'a' is not below 'b'" unless `lower` is below `upper`.
void require_below(const Skeleton& skeleton, JointIndex lower, JointIndex upper, const std::string& path,
                   const char* what);
// root -> mid -> end, each below the one before (keys: the joints' keys under `path`).
TwoBoneChain two_bone_chain(const Skeleton& skeleton, const std::string& root, const std::string& mid,
                            const std::string& end, const std::string& path, const char* root_key,
                            const char* mid_key, const char* end_key, const char* what);

}  // namespace detail
}  // namespace sinew::graph
