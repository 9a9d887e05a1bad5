// Definition: a validated, immutable animation graph, shareable by any number of characters
// (wrap it in a shared_ptr). Named blends and machines of the GraphDesc are expanded into a tree
// of nodes, so every node has exactly one parent and owns its runtime state in an Instance.
#pragma once

#include <any>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/graph/desc.hpp"
#include "sinew/graph/expression.hpp"
#include "sinew/graph/ik_definition.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/node_kinds.hpp"
#include "sinew/graph/param_names.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::graph {

using NodeIndex = std::uint32_t;
using ParamIndex = std::uint16_t;
inline constexpr std::uint32_t kAnyStateIndex = 0xFFFFFFFFu;


// A node of the expanded tree: its kind and its index into that kind's array.
struct Node {
  NodeKind kind = NodeKind::kClip;
  std::uint32_t index = 0;
};

struct ClipNode {
  std::string clip;       // clip name (or "#N"), resolved against an asset by bind()
  std::string json_path;  // where the clip was named, for errors
  PlayMode mode = PlayMode::kLoop;
  double speed = 1.0;         // clip seconds per graph second
  double start_time_s = 0.0;  // clip time on entry
  std::uint32_t sync_group = 0xFFFFFFFFu;  // into Definition::sync_groups(), or none
};

struct BlendNode {
  std::string name;
  ParamIndex parameter = 0;  // a float or int parameter
  double min = 0.0;          // parameter value where `to` has weight 0
  double max = 1.0;          // parameter value where `to` has weight 1
  NodeIndex from = 0;
  NodeIndex to = 0;
};

struct BlendSampleNode {
  NodeIndex clip_node = 0;                 // a node of kind kClip
  std::vector<AxisValueDesc> position;     // per axis; derived values are resolved by bind()
  std::string json_path;                   // "/blend_spaces/0/samples/2", for errors
};

struct BlendSpaceNode {
  std::string name;
  std::string json_path;                   // "/blend_spaces/N"
  std::uint32_t axis_count = 1;            // 1 or 2
  ParamIndex parameters[2] = {0, 0};
  std::uint32_t first_sample = 0;          // into Definition::blend_space_samples()
  std::uint32_t sample_count = 0;
  bool sync = true;
  double smoothing_s = 0.0;
  double speed = 1.0;
};

struct StateNode {
  std::string name;
  NodeIndex node = 0;
  // Transitions to check from this state, in check order: indices into Definition::transitions().
  std::uint32_t first_candidate = 0;  // into Definition::candidates()
  std::uint32_t candidate_count = 0;
};

struct TransitionNode {
  std::uint32_t from = kAnyStateIndex;  // state index within the machine, or kAnyStateIndex
  std::uint32_t to = 0;                 // state index within the machine
  Expression condition;
  double duration_s = 0.0;
  Curve curve = Curve::kLinear;
  double exit_time = -1.0;  // normalized time gate; < 0 = none
  int priority = 0;
  bool allow_self = false;
  bool interruptible = true;
  FadeSource source = FadeSource::kFreeze;
  bool sync = false;
  TransitionBlend blend = TransitionBlend::kCrossfade;
};

inline constexpr std::uint32_t kNoInertialSlot = 0xFFFFFFFFu;

struct MachineNode {
  std::string name;
  std::uint32_t first_state = 0;  // into Definition::states()
  std::uint32_t state_count = 0;
  std::uint32_t initial = 0;      // state index within the machine
  // Machines with an inertialized transition (of non-zero duration) keep their last output pose
  // and a per-joint decay state in the Instance: their slot among those, else kNoInertialSlot.
  std::uint32_t inertial_slot = kNoInertialSlot;
};

// Layers, masks and additives (docs/graph-format.md, "Layers", "Bone masks", "Additive").
inline constexpr std::uint32_t kNoMask = 0xFFFFFFFFu;  // every joint weight 1
inline constexpr ParamIndex kNoParam = 0xFFFF;          // a constant weight (kMaxParameters < 0xFFFF + 1)

// A weight read each frame: parameter `parameter` (float/int) or, with kNoParam, `value`.
struct NodeWeight {
  ParamIndex parameter = kNoParam;
  double value = 1.0;
};

// A bone mask as authored; its per-joint weights are computed by bind() (Binding::mask_weights).
struct MaskNode {
  std::string json_path;  // "/masks/N", or the inline mask's pointer ("/layers/0/layers/1/mask")
  MaskDesc desc;
};

struct LayerEntryNode {
  NodeIndex motion = 0;
  NodeWeight weight;
  std::uint32_t mask = kNoMask;  // into Definition::masks()
  LayerSpace rotation_space = LayerSpace::kLocal;
  bool root_motion = false;
};

struct LayerNode {
  std::string name;
  std::string json_path;  // "/layers/N"
  NodeIndex base = 0;
  std::uint32_t first_entry = 0;  // into Definition::layer_entries()
  std::uint32_t entry_count = 0;
};

struct AdditiveNode {
  std::string name;
  std::string json_path;  // "/additives/N"
  NodeIndex base = 0;
  NodeIndex clip_node = 0;  // a node of kind kClip: the additive clip's clock
  AdditiveReferenceDesc reference;
  LayerSpace rotation_space = LayerSpace::kLocal;
  NodeWeight weight;
  std::uint32_t mask = kNoMask;
};

namespace detail {
// What a Definition holds, written by the compiler (src/graph/compile*.cpp and each kind's
// compile code under src/graph/nodes/) and read through Definition's accessors.
struct DefinitionParts {
  std::string source_;
  std::string asset_;
  std::vector<ClipFileDesc> clip_files_;
  std::vector<ParamDesc> parameters_;
  ParamNames parameter_names_;
  std::vector<Node> nodes_;
  std::vector<ClipNode> clips_;
  std::vector<std::string> sync_groups_;
  std::vector<BlendNode> blends_;
  std::vector<MachineNode> machines_;
  std::uint32_t inertial_machine_count_ = 0;
  std::vector<StateNode> states_;
  std::vector<TransitionNode> transitions_;
  std::vector<std::uint32_t> candidates_;
  std::vector<BlendSpaceNode> blend_spaces_;
  std::vector<BlendSampleNode> blend_space_samples_;
  std::vector<ClipSettingsDesc> clip_settings_;
  std::string root_motion_joint_;
  double meters_per_unit_ = 1.0;
  std::vector<MaskNode> masks_;
  std::vector<LayerNode> layers_;
  std::vector<LayerEntryNode> layer_entries_;
  std::vector<AdditiveNode> additives_;
  std::vector<std::string> event_names_;
  double event_min_weight_ = 0.5;
  std::vector<TwoBoneIkNode> two_bone_iks_;
  std::vector<AimNode> aims_;
  std::vector<FootPlacementNode> foot_placements_;
  ContactsDesc contacts_;
  std::vector<std::string> curve_names_;
  std::vector<std::string> curve_paths_;      // per curve name: the JSON pointer that first named it
  std::vector<std::uint8_t> curve_produced_;  // per curve name: 1 when the file gives it values
  std::vector<std::uint16_t> vec3_slots_;  // per parameter; kNoParameter for non-vec3
  std::size_t vec3_count_ = 0;
  bool needs_model_ = false;  // a kind's node works on model-space matrices (Instance's model span)
  // The compiled entries of kinds that keep them here, as the kind's own type
  // (Definition::kind_entries).
  std::array<std::any, kNodeKindCount> kind_entries_;
};
}  // namespace detail

class Definition {
 public:
  // The file it was loaded from (or a name given to compile), for messages.
  const std::string& source() const { return p_.source_; }
  // The asset path as written in the graph (relative to the graph file).
  const std::string& asset() const { return p_.asset_; }
  // Files whose clips are added to the asset's ("clips_from"), as written (relative to the graph),
  // each with its retarget setting.
  std::span<const ClipFileDesc> clip_files() const { return p_.clip_files_; }

  std::span<const ParamDesc> parameters() const { return p_.parameters_; }
  // O(1): a hash of the names, built by compile.
  std::optional<ParamIndex> find_parameter(std::string_view name) const { return p_.parameter_names_.find(name); }

  // Node 0 is the root.
  std::span<const Node> nodes() const { return p_.nodes_; }
  std::span<const ClipNode> clips() const { return p_.clips_; }
  // Names of the sync groups clip nodes play in, in order of first use.
  std::span<const std::string> sync_groups() const { return p_.sync_groups_; }
  std::span<const BlendNode> blends() const { return p_.blends_; }
  std::span<const MachineNode> machines() const { return p_.machines_; }
  // How many machines have an inertial_slot.
  std::uint32_t inertial_machine_count() const { return p_.inertial_machine_count_; }
  std::span<const StateNode> states() const { return p_.states_; }
  std::span<const TransitionNode> transitions() const { return p_.transitions_; }
  std::span<const std::uint32_t> candidates() const { return p_.candidates_; }
  std::span<const BlendSpaceNode> blend_spaces() const { return p_.blend_spaces_; }
  std::span<const BlendSampleNode> blend_space_samples() const { return p_.blend_space_samples_; }
  std::span<const BlendSampleNode> samples(const BlendSpaceNode& space) const {
    return std::span<const BlendSampleNode>(p_.blend_space_samples_).subspan(space.first_sample, space.sample_count);
  }
  // Version 2: per-clip settings ("clips"), the default root-motion joint, the length unit.
  std::span<const ClipSettingsDesc> clip_settings() const { return p_.clip_settings_; }
  const std::string& root_motion_joint() const { return p_.root_motion_joint_; }
  double meters_per_unit() const { return p_.meters_per_unit_; }
  // Events (docs/graph-format.md, "Events"): every event name of the "clips" settings, once, in
  // order of first appearance; FiredEvent::event indexes this table.
  std::span<const std::string> event_names() const { return p_.event_names_; }
  std::optional<std::uint32_t> find_event(std::string_view name) const;
  // The weight a clip node needs for its events to fire, unless an event gives its own.
  double event_min_weight() const { return p_.event_min_weight_; }

  // Version 2: bone masks (named ones first, in file order, then inline ones), layer nodes and
  // their entries, additive nodes.
  std::span<const MaskNode> masks() const { return p_.masks_; }
  std::span<const LayerNode> layers() const { return p_.layers_; }
  std::span<const LayerEntryNode> layer_entries() const { return p_.layer_entries_; }
  std::span<const LayerEntryNode> entries(const LayerNode& layer) const {
    return std::span<const LayerEntryNode>(p_.layer_entries_).subspan(layer.first_entry, layer.entry_count);
  }
  std::span<const AdditiveNode> additives() const { return p_.additives_; }

  // IK node kinds (ik_definition.hpp), one entry per use in the expanded tree.
  std::span<const TwoBoneIkNode> two_bone_iks() const { return p_.two_bone_iks_; }
  std::span<const AimNode> aims() const { return p_.aims_; }
  std::span<const FootPlacementNode> foot_placements() const { return p_.foot_placements_; }
  bool has_ik() const {
    return !p_.two_bone_iks_.empty() || !p_.aims_.empty() || !p_.foot_placements_.empty() || p_.needs_model_;
  }
  // Contacts (docs/graph-format.md, "Contacts"): the feet and the derivation rule.
  const ContactsDesc& contacts() const { return p_.contacts_; }
  // Curves the file names (docs/graph-format.md, "Curves"): the contact feet first (in order),
  // then the authored curves, then the names masks, conditions and modify_curves nodes give, in
  // order of first use. They are the first entries of Binding::curve_names(), which adds the
  // asset's morph targets.
  std::span<const std::string> curve_names() const { return p_.curve_names_; }
  // Where curve `k` was first named, and whether the file gives it values (a contact foot, an
  // authored curve, a modify_curves target) rather than only reading or masking it.
  const std::string& curve_path(std::size_t k) const { return p_.curve_paths_[k]; }
  bool curve_produced(std::size_t k) const { return p_.curve_produced_[k] != 0; }
  // vec3 parameters: their values live apart from the numbers, slot vec3_slot(p) of vec3_count().
  std::uint16_t vec3_slot(ParamIndex param) const { return p_.vec3_slots_[param]; }
  std::size_t vec3_count() const { return p_.vec3_count_; }

  // The compiled entries of a kind that keeps them in the generic store, as the kind's type T
  // (each kind's header under sinew/graph/nodes/ names it); nullptr when the graph has none.
  template <typename T>
  const T* kind_entries(NodeKind kind) const {
    return std::any_cast<T>(&p_.kind_entries_[static_cast<std::size_t>(kind)]);
  }

  const StateNode& state(const MachineNode& machine, std::uint32_t state_index) const {
    return p_.states_[machine.first_state + state_index];
  }

 private:
  friend class Compiler;
  detail::DefinitionParts p_;
};

// Validates `desc` and expands it. Errors read "<source>: <json pointer>: <what>", e.g.
// "robot.json: /machines/0/transitions/3/when: column 7: unknown parameter 'sped'".
// Checks: names unique and known (parameters, blends, machines, states), types (blend
// parameters are numbers, conditions are true/false), expressions parse, every state is
// reachable from the initial one, and no blend or machine contains itself.
Result<Definition> compile(const GraphDesc& desc, std::string source);

}  // namespace sinew::graph
