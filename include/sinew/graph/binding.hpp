// Binding: a Definition tied to one asset's skeleton and clips (clip names resolved once).
// Immutable and shareable by every character that uses this graph with this asset.
#pragma once

#include <any>
#include <array>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "sinew/graph/curves.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/motion_database.hpp"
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

// An event of a clip node's clip, resolved by bind (bind_events.cpp).
struct BoundEvent {
  std::uint32_t event = 0;     // index into Definition::event_names()
  double time_s = 0.0;         // clip seconds, in [0, duration]
  double min_weight = 0.5;     // the event's own threshold, else the graph's event_min_weight
  std::uint32_t authored = 0;  // index in its "clips" entry's "events" array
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

// Where one clip gets one curve's value (docs/graph-format.md, "Curves"): a contact foot's ranges,
// or a key series (a morph weights track of the clip, or keys authored in the graph file).
struct BoundCurveSource {
  std::uint32_t curve = 0;  // into Binding::curve_names()
  std::uint32_t foot = kNoCurve;  // a contact foot (Definition::contacts()), else kNoCurve: `keys`
  ScalarKeys keys;
};

class Binding {
 public:
  // Resolves every clip node's name against `clips`: the first clip with that name, else "#N"
  // for clip index N. Errors read "<graph source>: <json pointer>: unknown clip 'Wlk'".
  // `skeleton` and `clips` are referenced, not copied: they must outlive the Binding and every
  // Instance made from it.
  // `meshes` (optional) give the morph targets whose weights become curves; they must outlive
  // the Binding too.
  static Result<Binding> bind(std::shared_ptr<const Definition> definition, const Skeleton& skeleton,
                              std::span<const Clip> clips, std::span<const Mesh> meshes = {},
                              std::span<const NamedMotionDatabase> motion_databases = {});
  // meshes: their morph targets become curves (docs/graph-format.md, "Curves"). motion_databases:
  // the databases the graph's "motion_matchers" entries name (matched by their source string;
  // shared with the Binding, which keeps them alive).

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
  // Weights of bone mask `mask` (index into Definition::masks()), one per joint in [0, 1].
  std::span<const float> mask_weights(std::size_t mask) const {
    return std::span<const float>(mask_weights_).subspan(mask * skeleton_->joint_count(), skeleton_->joint_count());
  }
  // The joint whose mask weight scales a layer's root motion: the graph's root_motion_joint, else
  // the skeleton's first joint (docs/graph-format.md, "Layers").
  JointIndex layer_root_joint() const { return layer_root_joint_; }
  // The reference pose of additive `additive` (local, parent space; index into Definition::additives()).
  std::span<const Transform> additive_reference(std::size_t additive) const {
    return std::span<const Transform>(additive_references_)
        .subspan(additive * skeleton_->joint_count(), skeleton_->joint_count());
  }
  // identity_delta() for every joint: the rest pose to sample baked additive clips with.
  std::span<const Transform> identity_pose() const { return identity_pose_; }
  // Events of clip node `clip_node`, by time (ties in authored order); may be empty.
  std::span<const BoundEvent> events(std::size_t clip_node) const { return events_[clip_node]; }
  // The sum over clip nodes of their events (sizes the Instance's event buffer).
  std::size_t bound_event_count() const { return bound_event_count_; }
  // Joints of IK node `i` (indices into Definition::two_bone_iks() / aims() / foot_placements()).
  const BoundTwoBoneIk& two_bone_ik(std::size_t i) const { return two_bone_iks_[i]; }
  const BoundAim& aim(std::size_t i) const { return aims_[i]; }
  const BoundFootPlacement& foot_placement(std::size_t i) const { return foot_placements_[i]; }
  // Contact ranges of clip node `clip_node` for contact foot `foot` (Definition::contacts()),
  // clip seconds, sorted and disjoint (docs/graph-format.md, "Contacts").
  std::span<const std::array<float, 2>> contact_ranges(std::size_t clip_node, std::size_t foot) const {
    return contact_ranges_[clip_node * definition_->contacts().feet.size() + foot];
  }
  // Curves (docs/graph-format.md, "Curves"): Definition::curve_names(), then the meshes' morph
  // targets the file does not name, in mesh and target order. Instance::curves() has one value per name.
  std::span<const std::string> curve_names() const { return curve_names_; }
  std::uint32_t find_curve(std::string_view name) const;  // kNoCurve when none
  // The value of each curve in a clip that does not give it (a morph target's default weight, else 0).
  std::span<const float> curve_defaults() const { return curve_defaults_; }
  // What clip node `clip_node` gives (one source per curve it has; the others take their defaults).
  std::span<const BoundCurveSource> curve_sources(std::size_t clip_node) const { return curve_sources_[clip_node]; }
  // Additive `additive`'s reference curve values (one per curve).
  std::span<const float> additive_reference_curves(std::size_t additive) const {
    return std::span<const float>(additive_reference_curves_).subspan(additive * curve_names_.size(), curve_names_.size());
  }
  // Mask `mask`'s weight per curve (0 for the curves it does not name).
  std::span<const float> mask_curve_weights(std::size_t mask) const {
    return std::span<const float>(mask_curve_weights_).subspan(mask * curve_names_.size(), curve_names_.size());
  }
  // False when mask `mask` gives every joint weight 0 (a mask of curves only): layers and
  // additives over it then leave the joints exactly as they are.
  bool mask_moves_joints(std::size_t mask) const { return mask_moves_joints_[mask] != 0; }
  // Per curve, the curve a mirror node moves its value to (itself when its name has no mirror).
  std::span<const std::uint32_t> mirrored_curves() const { return mirrored_curves_; }
  // Per target of mesh `mesh` (the `meshes` given to bind), the curve that drives its weight;
  // empty for a mesh without morph targets.
  std::span<const std::uint32_t> morph_curves(std::size_t mesh) const {
    return mesh < morph_curves_.size() ? std::span<const std::uint32_t>(morph_curves_[mesh]) : std::span<const std::uint32_t>{};
  }
  // The morph weights of mesh `mesh` from a pose's curves (`curves`: one per curve_names()), one
  // per target into `out`. No allocation.
  void morph_weights(std::size_t mesh, std::span<const float> curves, std::span<float> out) const;
  // True when some clip node extracts root motion, or the graph has a motion-matching node (whose
  // clips' ground motion is root motion): tools then report it and move the actor by it.
  bool extracts_root_motion() const { return extracts_root_motion_; }
  // What a kind that keeps its bound data in the generic store bound, as the kind's type T
  // (each kind's header under sinew/graph/nodes/ names it); nullptr when it bound nothing.
  template <typename T>
  const T* kind_bound(NodeKind kind) const {
    return std::any_cast<T>(&kind_bound_[static_cast<std::size_t>(kind)]);
  }

 private:
  friend struct BindSteps;
  std::shared_ptr<const Definition> definition_;
  const Skeleton* skeleton_ = nullptr;
  std::vector<const Clip*> clips_;
  std::vector<std::size_t> clip_indices_;
  std::vector<BoundRootMotion> root_motion_;
  std::vector<std::vector<BoundMarker>> markers_;
  std::vector<BlendSpaceLayout> layouts_;
  std::vector<std::vector<BoundEvent>> events_;
  std::size_t bound_event_count_ = 0;
  bool extracts_root_motion_ = false;
  std::vector<float> mask_weights_;              // masks x joints
  JointIndex layer_root_joint_ = 0;
  std::vector<Transform> additive_references_;   // additives x joints
  std::vector<Transform> identity_pose_;
  // Baked local-space additives, played by their clip nodes (shared: copies of a Binding point at them).
  std::vector<std::shared_ptr<const Clip>> additive_clips_;
  std::vector<BoundTwoBoneIk> two_bone_iks_;
  std::vector<BoundAim> aims_;
  std::vector<BoundFootPlacement> foot_placements_;
  std::vector<std::vector<std::array<float, 2>>> contact_ranges_;  // clip nodes x contact feet
  std::array<std::any, kNodeKindCount> kind_bound_;
  std::vector<std::string> curve_names_;
  std::vector<float> curve_defaults_;
  std::vector<std::vector<BoundCurveSource>> curve_sources_;  // per clip node
  std::vector<float> additive_reference_curves_;              // additives x curves
  std::vector<float> mask_curve_weights_;                     // masks x curves
  std::vector<char> mask_moves_joints_;                       // per mask
  std::vector<std::uint32_t> mirrored_curves_;
  std::vector<std::vector<std::uint32_t>> morph_curves_;      // per mesh, per target
  std::span<const Clip> const* asset_clips_ = nullptr;  // during bind only
  std::span<const Mesh> meshes_;                        // during bind only
  std::span<const NamedMotionDatabase> motion_databases_;  // during bind only
};

// The clip `name` names in `clips`: an exact name match (first one), else "#N". -1 when none.
long find_clip_index(std::span<const Clip> clips, std::string_view name);

}  // namespace sinew::graph
