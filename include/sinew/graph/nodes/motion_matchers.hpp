// The motion-matching node kind (docs/graph-format.md, "Motion matchers"): a leaf that plays a
// motion-matching database's clips by the runtime controller (sinew/runtime/motion_matcher.hpp),
// driven by a desired ground velocity and facing from parameters through the spring-damper
// prediction, switching clips by inertialization and moving the actor by the clips' root motion.
// Authored as top-level "motion_matchers" entries of a version 2 file, referenced as
// {"motion_matchers": "name"}. The database comes from the application (a ".mmdb" file or a
// schema built on the graph's clips at load: apps/sinew/graph_asset.hpp), handed to
// Binding::bind.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/graph/ik_definition.hpp"
#include "sinew/graph/ik_desc.hpp"
#include "sinew/runtime/motion_matcher.hpp"

namespace sinew::graph {

inline constexpr std::size_t kMaxMotionMatchers = 64;  // "motion_matchers" entries

// The controller's settings in the file's units: seconds, metres (converted with the graph's
// meters_per_unit), degrees.
struct MotionMatcherFileSettings {
  double search_interval_s = 0.1;
  double input_change_speed_m_s = 0.5;
  double input_change_facing_deg = 28.6478897565;  // 0.5 rad
  double transition_cost = 0.5;
  double same_clip_window_s = 0.2;
  double blend_time_s = 0.2;
  double max_simulation_lead_m = 0.5;
  double velocity_halflife_s = 0.27;
  double facing_halflife_s = 0.27;
  double facing_min_speed_m_s = 0.05;  // no "facing": along the velocity above this speed
};

struct MotionMatchersDesc {
  std::string name;
  std::string database;  // a .mmdb file, relative to the graph file; or
  std::string schema;    // a schema file (relative to the graph file) built on the graph's clips at load
  Vec3InputDesc velocity;  // desired ground velocity: (x, z) in m/s in the node's ground frame; y unused
  bool has_facing = false;
  NumberInputDesc facing;  // desired facing in degrees (0 = +Z, 90 = +X); absent: along the velocity
  NumberInputDesc strafe;  // without "facing": above 0.5 the facing holds (the velocity does not turn it)
  MotionMatcherFileSettings settings;
};

// One use in the expanded tree.
struct MotionMatchersNode {
  std::string name;
  std::string json_path;  // "/motion_matchers/N"
  NodeIndex node = 0;     // its own node (its per-character state)
  std::string source;     // the database's source string: `database`, else `schema`
  bool from_database = false;  // source is a .mmdb ("database"), else a schema
  Vec3Input velocity;
  bool has_facing = false;
  NumberInput facing;
  NumberInput strafe;
  MotionMatcherFileSettings settings;
};

// Bound: the rig over the database and the asset's clips in the database's order, and those
// clips' contact ranges (docs/graph-format.md, "Motion matchers", "Curves").
struct BoundMotionMatchers {
  std::shared_ptr<const MotionDatabase> database;
  std::shared_ptr<const MotionMatcherRig> rig;
  double units_per_meter = 1.0;
  std::size_t contact_feet = 0;  // the graph's contact feet (Definition::contacts())
  // [clip * contact_feet + foot]: clip seconds, sorted and disjoint, as a clip node playing the
  // database's clip `clip` gets them (authored in the clip's settings, else derived by the rule).
  std::vector<std::vector<std::array<float, 2>>> contact_ranges;
};

// Per character, after the controller's block (the node's slot holds both): what the node adds.
struct MotionMatchersExtra {
  std::uint64_t rejected_goals = 0;  // goals the controller refused (non-finite, beyond 1e6 units/s)
  bool stepped = false;              // the last update advanced the controller
  // Updates with dt > 0 since the last one that searched (0 on a searching update); before the
  // first search, since the node was entered.
  std::uint64_t updates_since_search = 0;
};

std::span<const MotionMatchersDesc> motion_matchers(const GraphDesc& desc);
MotionMatchersDesc& add_motion_matchers(GraphDesc& desc, std::string name);
MotionDesc motion_matchers_motion(std::string name);
std::span<const MotionMatchersNode> motion_matchers_nodes(const Definition& definition);
std::span<const BoundMotionMatchers> motion_matchers_bound(const Binding& binding);

// Tools: the controller state of motion-matching node `index` (into motion_matchers_nodes) of an
// instance's node-state bytes (Instance::node_state of its node), and its rig.
struct MotionMatcherView {
  const MotionMatcherRig* rig = nullptr;
  std::span<const std::byte> state;  // the controller's block
  const MotionMatchersExtra* extra = nullptr;
};
// The bytes a node keeps per character: MotionMatchersExtra, then the controller's block (at an
// alignof(std::max_align_t) boundary).
std::size_t motion_matcher_state_bytes(const BoundMotionMatchers& bound);
// The view of a node's state bytes (empty when the bytes are too few).
MotionMatcherView motion_matcher_view(const BoundMotionMatchers& bound, std::span<const std::byte> node_state);

}  // namespace sinew::graph
