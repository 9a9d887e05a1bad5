// Motion-matching node (version 2): the runtime controller in the node's state slot, its goal from
// the node's inputs, its pose (root in place) as the node's pose and its placement's change as the
// node's root motion (docs/graph-format.md, "Motion matchers", which gives every step in order).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "ik_support.hpp"
#include "sinew/graph/contacts.hpp"
#include "sinew/graph/nodes/motion_matchers.hpp"

namespace sinew::graph::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kExtraBytes = (sizeof(MotionMatchersExtra) + alignof(std::max_align_t) - 1) / alignof(std::max_align_t) * alignof(std::max_align_t);
static_assert(std::is_trivially_copyable_v<MotionMatchersExtra> && std::is_trivially_copyable_v<MotionMatcherStatus>);

struct Slot {
  MotionMatchersExtra* extra;
  std::span<std::byte> block;
};

Slot slot_of(InstanceState& s, std::uint32_t i, const BoundMotionMatchers& bound) {
  const MotionMatchersNode& n = motion_matchers_nodes(*s.def)[i];
  std::byte* base = s.node_states.data() + s.node_state_offsets[n.node];
  return {reinterpret_cast<MotionMatchersExtra*>(base), std::span<std::byte>(base + kExtraBytes, bound.rig->state_bytes())};
}

void enter(InstanceState& s, std::uint32_t i) {
  const BoundMotionMatchers& bound = motion_matchers_bound(*s.binding)[i];
  const Slot slot = slot_of(s, i, bound);
  std::memset(static_cast<void*>(slot.extra), 0, sizeof(MotionMatchersExtra));
  // At the node's origin facing +Z, playing the database's first frame (it cannot fail: the rig
  // sized the block and the database has frames).
  (void)bound.rig->start(slot.block, GroundPlacement{}, 0);
}

// Step 1: the goal from the inputs, in model units per second and radians.
TrajectoryGoal goal_of(const InstanceState& s, const MotionMatchersNode& n, const BoundMotionMatchers& bound, const TrajectoryGoal& last) {
  const glm::vec3 v = vec3_of(s, n.velocity);
  TrajectoryGoal g;
  g.velocity = glm::vec2(static_cast<float>(static_cast<double>(v.x) * bound.units_per_meter),
                         static_cast<float>(static_cast<double>(v.z) * bound.units_per_meter));
  if (n.has_facing) {
    const double deg = n.facing.parameter == kNoParameter ? n.facing.value : s.params[n.facing.parameter];
    g.facing_rad = static_cast<float>(deg * kPi / 180.0);
  } else {
    const auto vx = static_cast<double>(v.x), vz = static_cast<double>(v.z);
    const double speed = std::sqrt(vx * vx + vz * vz);
    const double strafe = n.strafe.parameter == kNoParameter ? n.strafe.value : s.params[n.strafe.parameter];
    g.facing_rad = speed > n.settings.facing_min_speed_m_s && !(strafe > 0.5)
                       ? static_cast<float>(std::atan2(static_cast<double>(v.x), static_cast<double>(v.z)))
                       : last.facing_rad;
  }
  return g;
}

void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const MotionMatchersNode& n = motion_matchers_nodes(*s.def)[i];
  const BoundMotionMatchers& bound = motion_matchers_bound(*s.binding)[i];
  const Slot slot = slot_of(s, i, bound);
  slot.extra->stepped = false;
  if (!(ctx.dt_s > 0.0)) return;
  const MotionMatcherRig& rig = *bound.rig;
  const MotionMatcherStatus& st = rig.status(slot.block);
  if (rig.set_goal(slot.block, goal_of(s, n, bound, st.goal))) ++slot.extra->rejected_goals;  // the goal stays as it was
  const GroundPlacement before = st.placement;
  // Steps 2-3: the controller advances by dt in steps of at most 1 s (its limit).
  double left = ctx.dt_s;
  while (left > 0.0) {
    const double step = std::min(left, 1.0);
    left -= step;
    (void)rig.update(slot.block, static_cast<float>(step));
  }
  slot.extra->stepped = true;
  slot.extra->updates_since_search = st.searched ? 0 : slot.extra->updates_since_search + 1;
  // Step 4: the root motion, the placement's change in the frame it had before.
  const GroundPlacement& after = st.placement;
  const double f0 = static_cast<double>(before.facing_rad);
  const double dx = static_cast<double>(after.position.x) - static_cast<double>(before.position.x);
  const double dz = static_cast<double>(after.position.y) - static_cast<double>(before.position.y);
  RootMotion delta;
  delta.translation = glm::vec3(static_cast<float>(dx * std::cos(f0) - dz * std::sin(f0)), 0.0f,
                                static_cast<float>(dx * std::sin(f0) + dz * std::cos(f0)));
  delta.yaw_rad = static_cast<float>(wrap_angle_rad(static_cast<double>(after.facing_rad) - f0));
  add_weighted(ctx.root_motion, ctx.weight, delta, ctx.root_motion_flips);
}

// The controller's pose; its curves are the curves' defaults but the contact feet, read from the
// clip playing at its clip time (docs/graph-format.md, "Motion matchers", "Curves": during a
// transition the destination's, not inertialized).
void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const BoundMotionMatchers& bound = motion_matchers_bound(*s.binding)[i];
  const std::span<const std::byte> block = slot_of(s, i, bound).block;
  const std::span<const Transform> pose = bound.rig->pose(block);
  std::copy(pose.begin(), pose.end(), out.begin());
  const auto defaults = s.binding->curve_defaults();
  std::copy_n(defaults.begin(), std::min(defaults.size(), curves.size()), curves.begin());
  const MotionMatcherStatus& st = bound.rig->status(block);
  for (std::size_t f = 0; f < std::min(bound.contact_feet, curves.size()); ++f) {
    curves[f] = contact_at(bound.contact_ranges[std::size_t{st.clip} * bound.contact_feet + f], static_cast<double>(st.clip_time_s));
  }
}

StateFacts facts(const InstanceState&, std::uint32_t) { return {0.0, 0.0, false}; }
void add_weights(const InstanceState&, std::uint32_t, float, std::span<float>, float&) {}  // plays no clip node
bool get(const InstanceState&, std::uint32_t, SyncPhase&) { return false; }
void set(InstanceState&, std::uint32_t, const SyncPhase&) {}
std::size_t need(const Definition&, std::uint32_t) { return 0; }

}  // namespace

extern const NodeOps kMotionMatchersOps = {enter, update, evaluate, facts, add_weights, get, set, need};

}  // namespace sinew::graph::detail
