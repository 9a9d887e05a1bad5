// Foot lock node (version 2): the input's pose with each locked ankle held where it planted in the
// world, the pelvis lowered when a locked leg would over-extend (docs/graph-format.md, "Foot
// locks", which gives every step below in order).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "ik_support.hpp"
#include "leg_reach.hpp"
#include "sinew/graph/contacts.hpp"
#include "sinew/graph/nodes/foot_locks.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew::graph::detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return foot_locks_nodes(def)[i].input; }
using Pass = PassThrough<input>;

constexpr float kReachTolerance = 1e-4f;    // of the reach: a pull this small does not release

FootLocksState& state_of(InstanceState& s, const FootLocksNode& n) { return s.node_state<FootLocksState>(n.node); }

void enter(InstanceState& s, std::uint32_t i) {
  const FootLocksNode& n = foot_locks_nodes(*s.def)[i];
  // Zero bytes, padding included, as Instance::reset leaves a slot (assigning FootLocksState{}
  // may leave the padding's old bytes: clang's copy does). Every field's zero is its start value.
  static_assert(std::is_trivially_copyable_v<FootLocksState> && FootLockPhase{} == FootLockPhase::kFree);
  std::memset(static_cast<void*>(&state_of(s, n)), 0, sizeof(FootLocksState));
  enter_node(s, n.input);
}

void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const FootLocksNode& n = foot_locks_nodes(*s.def)[i];
  state_of(s, n).pending_dt_s += ctx.dt_s;
  update_node(s, n.input, ctx);
}

// The actor's placement, its yaw's cosine and sine taken once per step and per evaluate.
struct Placement {
  glm::dvec3 position;
  double c, sn;
};
Placement placement_of(const FootLocksState& st) {
  return {st.actor_position, std::cos(st.actor_yaw_rad), std::sin(st.actor_yaw_rad)};
}

// World from the actor's model space: p -> position + R_y(yaw) p (graph/root_motion.hpp).
glm::dvec3 to_world(const Placement& at, const glm::vec3& p) {
  const double x = p.x, y = p.y, z = p.z;
  return at.position + glm::dvec3(at.c * x + at.sn * z, y, -at.sn * x + at.c * z);
}
glm::vec3 to_model(const Placement& at, const glm::dvec3& w) {
  const glm::dvec3 d = w - at.position;
  return glm::vec3(glm::dvec3(at.c * d.x - at.sn * d.z, d.y, at.sn * d.x + at.c * d.z));
}

void release(FootLockLegState& leg, std::uint8_t cause, double release_time_s) {
  leg.phase = FootLockPhase::kReleasing;
  leg.release_cause = cause;
  leg.release_from = leg.alpha;
  leg.release_elapsed_s = 0.0f;
  if (!(release_time_s > 0.0)) {
    leg.phase = FootLockPhase::kFree;
    leg.alpha = 0.0f;
  }
}

void plant(const Placement& at, FootLockLegState& leg, const glm::vec3& foot) {
  leg.phase = FootLockPhase::kLocked;
  leg.release_cause = 0;
  leg.planted_world = to_world(at, foot);
  leg.alpha = 1.0f;
}

// Step 1-3 of the rule, once per update: the actor moves, the contacts are read, each leg's phase
// and lock weight advance.
void step(InstanceState& s, const FootLocksNode& n, const BoundFootLocks& bound, FootLocksState& st,
          std::span<const float> contacts) {
  if (st.stepped_update != 0 && s.update_count != st.stepped_update + 1) {
    for (FootLockLegState& leg : st.legs) leg = FootLockLegState{};  // updates went by unevaluated: let go
  }
  st.stepped_update = s.update_count;
  ActorMotion actor{st.actor_position, st.actor_yaw_rad};
  actor.apply(s.root_motion);
  st.actor_position = actor.position;
  st.actor_yaw_rad = actor.yaw_rad;
  const Placement at = placement_of(st);
  const double dt = st.pending_dt_s;
  st.pending_dt_s = 0.0;
  for (std::size_t l = 0; l < bound.leg_count; ++l) {
    FootLockLegState& leg = st.legs[l];
    const glm::vec3 foot(s.model[bound.feet[l]][3]);
    leg.contact = contacts[n.legs[l].contact];
    const bool on = leg.contact >= 0.5f;
    if (leg.phase == FootLockPhase::kReleasing && on && leg.release_cause == 1) {
      leg.phase = FootLockPhase::kLocked;  // the contact came back: grip the same point again
      leg.release_cause = 0;
    }
    if (leg.phase == FootLockPhase::kLocked) {
      if (leg.alpha < 1.0f) {
        leg.alpha = n.release_time_s > 0.0 ? std::min(1.0f, leg.alpha + static_cast<float>(dt / n.release_time_s)) : 1.0f;
      }
      if (!on) {
        release(leg, 1, n.release_time_s);
      } else if (static_cast<double>(glm::length(to_model(at, leg.planted_world) - foot)) > n.release_radius) {
        release(leg, 3, n.release_time_s);
      }
    } else if (leg.phase == FootLockPhase::kReleasing) {
      leg.release_elapsed_s += static_cast<float>(dt);
      if (static_cast<double>(leg.release_elapsed_s) >= n.release_time_s) {
        leg.phase = FootLockPhase::kFree;
        leg.alpha = 0.0f;
      } else {
        const float x = leg.release_elapsed_s / static_cast<float>(n.release_time_s);
        leg.alpha = leg.release_from * (1.0f - x * x * (3.0f - 2.0f * x));
      }
    }
    if (leg.phase == FootLockPhase::kFree && on) plant(at, leg, foot);
  }
}

void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const FootLocksNode& n = foot_locks_nodes(*s.def)[i];
  evaluate_node(s, n.input, out, curves);
  const BoundFootLocks& bound = foot_locks_bound(*s.binding)[i];
  FootLocksState& st = state_of(s, n);
  const auto parents = s.binding->skeleton().parents();
  local_to_model_joints(parents, bound.model_joints, out, s.model);  // only the joints read below
  const bool stepping = st.stepped_update != s.update_count;
  if (stepping) step(s, n, bound, st, curves);  // the input's curves: the contact feet first
  const float weight = weight_of(s, n.weight);
  const Placement at = placement_of(st);

  // Step 4: each leg's ankle target: the animated ankle moved by alpha * weight of the way from the
  // animated contact joint to its planted point (the foot keeps its animated model rotation).
  std::array<LegGoal, kMaxFootLockLegs> goal{};
  float drop = 0.0f;
  for (std::size_t l = 0; l < bound.leg_count; ++l) {
    const TwoBoneChain& chain = bound.legs[l];
    goal[l] = read_leg(chain, static_cast<float>(n.max_extension), s.model);
    const float a = st.legs[l].alpha * weight;
    if (a > 0.0f) {
      const glm::vec3 foot(s.model[bound.feet[l]][3]);
      goal[l].target += a * (to_model(at, st.legs[l].planted_world) - foot);
      // Step 5: the pelvis drop this leg needs to reach its target within its reach.
      drop = std::max(drop, pelvis_drop_needed(glm::vec3(s.model[chain.root][3]), goal[l]));
    }
  }
  drop = std::min(drop, static_cast<float>(n.max_pelvis_drop));
  if (stepping) st.pelvis_drop = drop;
  if (drop > 0.0f) lower_pelvis(parents, bound.pelvis, drop, bound.below_pelvis, out, s.model);
  // Step 6: targets clamped to reach (a locked leg that needs the clamp releases), then the IK.
  for (std::size_t l = 0; l < bound.leg_count; ++l) {
    const TwoBoneChain& chain = bound.legs[l];
    FootLockLegState& leg = st.legs[l];
    const glm::vec3 hip(s.model[chain.root][3]);
    const float distance = clamp_to_reach(hip, goal[l]);
    const bool clamp = distance > goal[l].reach;
    // A pull within float rounding of the reach (the drop solved for it exactly) keeps the lock.
    if (clamp && stepping && leg.phase == FootLockPhase::kLocked && distance > goal[l].reach * (1.0f + kReachTolerance)) {
      release(leg, 2, n.release_time_s);
    }
    if (stepping) leg.extension = goal[l].length > 0.0f ? glm::length(goal[l].target - hip) / goal[l].length : 0.0f;
    if (!clamp && leg.alpha * weight <= 0.0f && drop <= 0.0f) continue;  // the input's leg, untouched
    reach_ankle(chain, goal[l], s.model, out);
  }
}

}  // namespace

extern const NodeOps kFootLocksOps = {enter, update, evaluate, Pass::facts, Pass::add_weights, Pass::get, Pass::set, Pass::need};

}  // namespace sinew::graph::detail
