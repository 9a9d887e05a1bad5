// GraphDesc: a graph as authored, before validation. The JSON loader fills one from a file and
// GraphBuilder fills one from code; `compile` (definition.hpp) turns either into the same
// immutable Definition. Field for field this mirrors docs/graph-format.md, so error paths of
// code-built graphs read like JSON pointers into the equivalent file.
#pragma once

#include <any>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sinew/graph/contacts.hpp"
#include "sinew/graph/curves.hpp"
#include "sinew/graph/ik_desc.hpp"
#include "sinew/graph/node_kinds.hpp"
#include "sinew/graph/nodes/aim.hpp"
#include "sinew/graph/nodes/foot_placement.hpp"
#include "sinew/graph/nodes/two_bone_ik.hpp"
#include "sinew/graph/player.hpp"

namespace sinew::graph {

enum class ParamType : std::uint8_t { kFloat, kInt, kBool, kTrigger, kVec3 };
// "float", "int", "bool", "trigger" or "vec3": the spelling of the graph file format.
const char* param_type_name(ParamType type);

struct ParamDesc {
  std::string name;
  ParamType type = ParamType::kFloat;
  // Initial value: the number for float/int (int: whole numbers only), 0 or 1 for bool/trigger.
  double default_value = 0.0;
  // vec3 (version 2) only: the initial value; default_value stays 0.
  std::array<double, 3> default_vec3{0.0, 0.0, 0.0};
};

// What a state or a blend input plays: a clip, a named blend or a named state machine.
struct MotionDesc {
  using Kind = NodeKind;  // one enum for authored references and compiled nodes
  Kind kind = Kind::kClip;
  std::string name;  // clip name in the asset, or the blend's / machine's / blend space's / layer's / additive's name
  // Clip only:
  PlayMode mode = PlayMode::kLoop;
  double speed = 1.0;         // clip seconds per graph second; negative plays backwards
  double start_time_s = 0.0;  // clip time when the motion is entered
  // Version 2: the named sync group the clip plays in (empty: none). The clips of a group that
  // play in an update share one normalized phase (docs/graph-format.md, "Sync groups").
  std::string sync_group;
};

// Blend of two motions by a float/int parameter: weight of `to` =
// clamp((param - min) / (max - min), 0, 1); `from` gets 1 - weight.
struct BlendDesc {
  std::string name;
  std::string parameter;
  double min = 0.0;
  double max = 1.0;
  MotionDesc from;
  MotionDesc to;
};

// A blend space axis value of a sample: a number, or derived from the sample clip's root motion
// over one cycle (docs/graph-format.md, "Blend spaces").
struct AxisValueDesc {
  enum class Source : std::uint8_t { kValue, kSpeed, kVelocityX, kVelocityZ, kTurnRate };
  Source source = Source::kValue;
  double value = 0.0;
};

struct BlendSampleDesc {
  MotionDesc motion;  // a clip
  std::vector<AxisValueDesc> position;  // one value per axis of the blend space
};

// N samples over one parameter (1D) or two (2D): weights by interpolation on a line or by
// barycentric coordinates in a Delaunay triangulation of the sample positions.
struct BlendSpaceDesc {
  std::string name;
  std::vector<std::string> parameters;  // one or two float/int parameters
  std::vector<BlendSampleDesc> samples;
  bool sync = true;          // samples share one phase (markers when every sample has them)
  double smoothing_s = 0.0;  // damping time of the inputs; 0 = none
  double speed = 1.0;        // playback rate of the shared phase (synced spaces); negative = backwards
};

// Root motion of a clip (docs/graph-format.md, "Root motion").
enum class RootMotionMode : std::uint8_t {
  kNone,     // the root joint moves in the pose as authored
  kInPlace,  // its horizontal motion (and yaw, unless extract_yaw is false) is removed from the pose
  kExtract,  // removed from the pose and returned as each update's delta
};

struct MarkerDesc {
  std::string name;
  double time_s = 0.0;
};

// A marker placed once per cycle at the lowest point of a joint (e.g. a foot down).
struct MarkerFromJointDesc {
  std::string name;
  std::string joint;
};

// A named event (a notify) at a clip time, fired when a clip node's playhead crosses it
// (docs/graph-format.md, "Events").
struct EventDesc {
  std::string name;
  double time_s = 0.0;                // clip seconds, in [0, duration] (checked by bind)
  std::optional<double> min_weight;   // none: the graph's event_min_weight
};

// Settings of one asset clip, shared by every clip node that plays it.
struct ClipSettingsDesc {
  std::string clip;  // asset clip name (or "#N")
  RootMotionMode root_motion = RootMotionMode::kNone;
  std::string root_joint;  // empty = the graph's root_motion_joint, else the default rule
  bool extract_yaw = true;
  bool extract_vertical = false;
  std::vector<MarkerDesc> markers;
  std::vector<MarkerFromJointDesc> markers_from_joints;
  std::vector<EventDesc> events;
  std::vector<ClipContactDesc> contacts;  // authored contact ranges, per foot ("Contacts")
  std::vector<CurveKeysDesc> curves;      // authored curves ("Curves")
};

// Layers, bone masks and additives (docs/graph-format.md, "Layers", "Bone masks", "Additive").

// One explicit entry of a mask: a joint by name and its weight in [0, 1].
struct MaskJointDesc {
  std::string joint;
  double weight = 1.0;
};

// A bone mask: a branch from a joint (with an optional blend-depth falloff), explicit joint
// weights, or both (the listed joints override the branch's weights). Joints resolve at bind.
struct MaskDesc {
  std::string name;    // named masks ("masks"); empty for a mask given inline
  std::string branch;  // root joint of the branch; empty = no branch (every joint 0)
  int blend_depth = 0;  // joints below the branch root over which the weight ramps to 1
  std::vector<MaskJointDesc> joints;
  // Curves the mask lets through, with their weights; every other curve has weight 0
  // (docs/graph-format.md, "Curves").
  std::vector<MaskCurveDesc> curves;
};

// A weight: a float/int parameter by name, or a constant when `parameter` is empty.
struct WeightDesc {
  std::string parameter;
  double value = 1.0;
};

// How a layer's mask is given: by name, inline, or not at all (every joint 1).
struct MaskRefDesc {
  enum class Kind : std::uint8_t { kNone, kNamed, kInline };
  Kind kind = Kind::kNone;
  std::string name;  // kNamed
  MaskDesc mask;     // kInline
};

enum class LayerSpace : std::uint8_t { kLocal, kModel };

struct LayerEntryDesc {
  MotionDesc motion;
  WeightDesc weight;
  MaskRefDesc mask;
  LayerSpace rotation_space = LayerSpace::kLocal;
  bool root_motion = false;  // this layer's root motion replaces what lies under it, by its root weight
};

// A base motion with layers over it, applied in order.
struct LayerDesc {
  std::string name;
  MotionDesc base;
  std::vector<LayerEntryDesc> layers;
};

// The pose an additive clip is measured from.
struct AdditiveReferenceDesc {
  enum class Kind : std::uint8_t { kFirstFrame, kRest, kClipFrame };
  Kind kind = Kind::kFirstFrame;
  std::string clip;    // kClipFrame: an asset clip
  double time_s = 0.0;  // kClipFrame: its time, seconds in [0, duration]
};

// An additive clip (the clip minus a reference pose) applied over a base motion with a weight.
struct AdditiveDesc {
  std::string name;
  MotionDesc base;
  MotionDesc clip;  // a clip motion: the asset clip and how it plays (mode, speed, start_time)
  AdditiveReferenceDesc reference;
  LayerSpace rotation_space = LayerSpace::kLocal;  // rotation deltas in local or model space
  WeightDesc weight;                      // any finite number: 0 none, 1 the clip, 2 twice, < 0 opposite
  MaskRefDesc mask;
};

struct StateDesc {
  std::string name;
  MotionDesc motion;
};

enum class Curve : std::uint8_t { kLinear, kSmoothstep };

// Where a crossfade takes the outgoing pose from.
enum class FadeSource : std::uint8_t {
  kFreeze,  // the pose at the moment of the switch, held still (the thesis's crossfade)
  kPlay,    // the source state keeps playing during the fade
};

// How a transition moves from the source pose to the target's.
enum class TransitionBlend : std::uint8_t {
  kCrossfade,    // a weighted blend of the source (snapshot or playing) and the target over the duration
  kInertialize,  // the target at once, plus the source's offset and velocity decaying to zero (Bollo)
};

inline constexpr const char* kAnyState = "*";

struct TransitionDesc {
  std::vector<std::string> from;  // state names; "*" = any state
  std::string to;
  std::string condition;          // expression (docs/graph-format.md); empty = always true
  double duration_s = 0.0;        // crossfade length in graph seconds; 0 = cut
  Curve curve = Curve::kLinear;
  std::optional<double> exit_time;  // normalized time of the source state that gates it
  int priority = 0;                 // lower is checked first; ties keep file order
  bool allow_self = false;          // "*" only: may re-enter the state it leaves
  bool interruptible = true;        // other transitions may cut in while this one fades
  FadeSource source = FadeSource::kFreeze;
  bool sync = false;  // the target starts at the source's phase (markers when both have them)
  TransitionBlend blend = TransitionBlend::kCrossfade;  // version 2: "blend"
};

struct MachineDesc {
  std::string name;
  std::string initial;  // state name; empty = the first state
  std::vector<StateDesc> states;
  std::vector<TransitionDesc> transitions;
};

// One "clips_from" entry: a file whose clips are added to the asset's, matched to the asset's
// skeleton by joint name, or retargeted onto it (docs/graph-format.md, "Clips from other files").
struct ClipFileDesc {
  std::string path;      // relative to the graph file
  std::string retarget;  // empty: by joint name; "humanoid": the auto map; else a profile file
                         // of the asset's skeleton, relative to the graph file
  std::string source_profile;  // with retarget: a profile file of the clip file's skeleton (relative
                               // to the graph file); empty: its auto map
};

struct GraphDesc {
  std::string asset;  // path of the asset file, relative to the graph file (may be empty)
  // Files whose clips are added to the asset's, in order ("clips_from"; relative to the graph file).
  std::vector<ClipFileDesc> clip_files;
  std::vector<ParamDesc> parameters;
  std::vector<BlendDesc> blends;
  std::vector<MachineDesc> machines;
  std::vector<BlendSpaceDesc> blend_spaces;  // version 2
  std::vector<ClipSettingsDesc> clip_settings;  // version 2: "clips"
  std::string root_motion_joint;  // version 2: default root joint of every clip; empty = the rule
  double meters_per_unit = 1.0;   // version 2: asset length unit, for derived positions in m/s
  std::vector<MaskDesc> masks;          // version 2: named bone masks
  std::vector<LayerDesc> layers;        // version 2
  std::vector<AdditiveDesc> additives;  // version 2
  // Version 2: the weight an event's clip node needs in the output for the event to fire, unless
  // the event gives its own min_weight (docs/graph-format.md, "Events").
  double event_min_weight = 0.5;
  std::vector<TwoBoneIkDesc> two_bone_iks;          // version 2: "two_bone_iks"
  std::vector<AimDesc> aims;                        // version 2: "aims"
  std::vector<FootPlacementDesc> foot_placements;   // version 2: "foot_placements"
  ContactsDesc contacts;  // version 2: "contacts", the feet whose contact curves the clips get
  MotionDesc root;  // what the graph outputs; usually a machine
  // The entries of kinds that keep them here rather than in a field above, as the kind's own
  // type (its public header under sinew/graph/nodes/ reads and adds them).
  std::array<std::any, kNodeKindCount> kind_items;
};

// Motion references, for code that builds graphs.
MotionDesc clip_motion(std::string clip, PlayMode mode = PlayMode::kLoop, double speed = 1.0,
                       double start_time_s = 0.0);
MotionDesc blend_motion(std::string blend);
MotionDesc machine_motion(std::string machine);
MotionDesc blend_space_motion(std::string blend_space);
MotionDesc layer_motion(std::string layer);
MotionDesc additive_motion(std::string additive);
MotionDesc ik_motion(MotionDesc::Kind kind, std::string name);  // kTwoBoneIk, kAim or kFootPlacement

// Fluent helpers over GraphDesc. References returned stay valid until the next add of the
// same kind.
class GraphBuilder {
 public:
  GraphBuilder& parameter(std::string name, ParamType type, double default_value = 0.0);
  GraphBuilder& asset(std::string path);
  // Appends to clip_files; `retarget` as in ClipFileDesc.
  GraphBuilder& clips_from(std::string path, std::string retarget = {});
  GraphBuilder& root(MotionDesc motion);
  BlendDesc& blend(std::string name, std::string parameter, double min, double max, MotionDesc from,
                   MotionDesc to);
  MachineDesc& machine(std::string name);
  BlendSpaceDesc& blend_space(std::string name, std::vector<std::string> parameters);
  ClipSettingsDesc& clip_settings(std::string clip);
  MaskDesc& mask(std::string name, std::string branch = {}, int blend_depth = 0);
  LayerDesc& layer(std::string name, MotionDesc base);
  AdditiveDesc& additive(std::string name, MotionDesc base, MotionDesc clip, WeightDesc weight = {});
  GraphBuilder& vec3_parameter(std::string name, std::array<double, 3> default_value);
  TwoBoneIkDesc& two_bone_ik(std::string name, MotionDesc input);
  AimDesc& aim(std::string name, MotionDesc input);
  FootPlacementDesc& foot_placement(std::string name, MotionDesc input);

  const GraphDesc& desc() const { return desc_; }
  GraphDesc take() && { return std::move(desc_); }

 private:
  GraphDesc desc_;
};

// Adds a state / transition to a machine being built.
StateDesc& add_state(MachineDesc& machine, std::string name, MotionDesc motion);
// Adds a sample at `position` (one value per axis) to a blend space being built.
BlendSampleDesc& add_sample(BlendSpaceDesc& space, MotionDesc clip, std::vector<double> position);
// Adds a layer over a layer node's base; the mask is set on the returned entry.
LayerEntryDesc& add_layer(LayerDesc& layer, MotionDesc motion, WeightDesc weight = {},
                          LayerSpace rotation_space = LayerSpace::kLocal);
// Mask references for layers and additives.
MaskRefDesc named_mask(std::string name);
MaskRefDesc inline_mask(MaskDesc mask);
// Weights: a parameter by name, or a constant.
WeightDesc weight_parameter(std::string parameter);
WeightDesc weight_value(double value);
TransitionDesc& add_transition(MachineDesc& machine, std::string from, std::string to,
                               std::string condition, double duration_s = 0.0);

}  // namespace sinew::graph
