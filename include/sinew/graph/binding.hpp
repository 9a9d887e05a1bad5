// Binding: a Definition tied to one asset's skeleton and clips (clip names resolved once).
// Immutable and shareable by every character that uses this graph with this asset.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "sinew/graph/definition.hpp"
#include "sinew/graph/ik_binding.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::graph {

// Root motion of one clip node, resolved against the skeleton and the clip (bind_root_motion.cpp).
struct BoundRootMotion {
  RootMotionMode mode = RootMotionMode::kNone;
  JointIndex joint = kNoJoint;  // kNoJoint: the clip has no root motion to take
  bool extract_yaw = true;
  bool extract_vertical = false;
  const JointTrack* translation = nullptr;  // the joint's tracks in the clip (null: rest value)
  const JointTrack* rotation = nullptr;
  glm::mat4 ancestors{1.0f};          // model space of the joint's parent (ancestors at rest)
  glm::mat4 inverse_ancestors{1.0f};
  glm::quat ancestors_rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::dvec3 start_position{0.0};     // the joint's model-space position at clip time 0
  double start_yaw = 0.0;             // its yaw (twist about +Y) at clip time 0
  GroundFrame cycle;                  // F(duration): one loop cycle's motion
  double duration_s = 0.0;
};

// A named time in a clip, once per cycle.
struct BoundMarker {
  std::string name;
  double time_s = 0.0;
};

// What a blend space's weights and shared phase need, computed once at bind (bind_blend_space.cpp).
struct BlendSpaceLayout {
  std::vector<std::array<double, 2>> positions;   // per sample (y = 0 for 1D)
  std::vector<std::uint32_t> order;               // 1D: samples by position
  std::vector<std::array<std::uint32_t, 3>> triangles;  // 2D: Delaunay, counter-clockwise
  std::vector<std::array<std::uint32_t, 2>> hull;       // 2D: convex hull edges
  // Phase: `marker_count` intervals per cycle; per sample marker_count + 1 increasing clip times
  // (the last is the first plus the clip's duration). No markers: one interval from 0 to duration.
  std::uint32_t marker_count = 1;
  std::vector<std::string> marker_names;          // the interval starts, in phase order
  std::vector<double> marker_times_s;             // samples x (marker_count + 1)
  std::span<const double> sample_markers(std::size_t sample) const {
    return std::span<const double>(marker_times_s).subspan(sample * (marker_count + 1), marker_count + 1);
  }
};

class Binding {
 public:
  // Resolves every clip node's name against `clips`: the first clip with that name, else "#N"
  // for clip index N. Errors read "<graph source>: <json pointer>: unknown clip 'Wlk'".
  // `skeleton` and `clips` are referenced, not copied: they must outlive the Binding and every
  // Instance made from it.
  static Result<Binding> bind(std::shared_ptr<const Definition> definition, const Skeleton& skeleton,
                              std::span<const Clip> clips);

  const Definition& definition() const { return *definition_; }
  const Skeleton& skeleton() const { return *skeleton_; }
  // The clip played by clip node `clip_node` (index into Definition::clips()).
  const Clip& clip(std::size_t clip_node) const { return *clips_[clip_node]; }
  // Index into the asset's clips of clip node `clip_node`.
  std::size_t asset_clip_index(std::size_t clip_node) const { return clip_indices_[clip_node]; }
  const BoundRootMotion& root_motion(std::size_t clip_node) const { return root_motion_[clip_node]; }
  // Markers of clip node `clip_node`, sorted by time (may be empty).
  std::span<const BoundMarker> markers(std::size_t clip_node) const { return markers_[clip_node]; }
  const BlendSpaceLayout& blend_space_layout(std::size_t space) const { return layouts_[space]; }
  // Joints of IK node `i` (indices into Definition::two_bone_iks() / aims() / foot_placements()).
  const BoundTwoBoneIk& two_bone_ik(std::size_t i) const { return two_bone_iks_[i]; }
  const BoundAim& aim(std::size_t i) const { return aims_[i]; }
  const BoundFootPlacement& foot_placement(std::size_t i) const { return foot_placements_[i]; }
  // True when some clip node extracts root motion (tools then report it).
  bool extracts_root_motion() const { return extracts_root_motion_; }

 private:
  friend struct BindSteps;
  std::shared_ptr<const Definition> definition_;
  const Skeleton* skeleton_ = nullptr;
  std::vector<const Clip*> clips_;
  std::vector<std::size_t> clip_indices_;
  std::vector<BoundRootMotion> root_motion_;
  std::vector<std::vector<BoundMarker>> markers_;
  std::vector<BlendSpaceLayout> layouts_;
  bool extracts_root_motion_ = false;
  std::vector<BoundTwoBoneIk> two_bone_iks_;
  std::vector<BoundAim> aims_;
  std::vector<BoundFootPlacement> foot_placements_;
  std::span<const Clip> const* asset_clips_ = nullptr;  // during bind only
};

// The clip `name` names in `clips`: an exact name match (first one), else "#N". -1 when none.
long find_clip_index(std::span<const Clip> clips, std::string_view name);

}  // namespace sinew::graph
