// Stride warp node (version 2): the input on a clock scaled by a clamped play rate, its strides
// scaled along the travel direction about the character's ground origin, its root motion scaled
// with them, the pelvis lowered for longer strides (docs/graph-format.md, "Stride warps", which
// gives every step below in order).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include <glm/geometric.hpp>

#include "ik_support.hpp"
#include "leg_reach.hpp"
#include "sinew/graph/nodes/stride_warps.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return stride_warps_nodes(def)[i].input; }
using Pass = PassThrough<input>;

constexpr double kStandingSpeedMps = 0.001;  // below this root speed the input counts as standing
constexpr double kMaxRootScale = 100.0;      // the requested speed is at most this times the input's

StrideWarpsState& state_of(InstanceState& s, const StrideWarpsNode& n) { return s.node_state<StrideWarpsState>(n.node); }

void enter(InstanceState& s, std::uint32_t i) {
  const StrideWarpsNode& n = stride_warps_nodes(*s.def)[i];
  static_assert(std::is_trivially_copyable_v<StrideWarpsState>);
  StrideWarpsState& st = state_of(s, n);
  std::memset(static_cast<void*>(&st), 0, sizeof(StrideWarpsState));
  st.play_rate = st.root_scale = st.stride_scale = st.applied_root = st.applied_scale = 1.0f;
  enter_node(s, n.input);
}

// Steps 1-4: the rate from the last natural speed, the input updated on the scaled clock into a
// root motion of its own, the natural speed and direction measured from it, the stride scale, and
// the scaled root motion added to the total.
void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const StrideWarpsNode& n = stride_warps_nodes(*s.def)[i];
  StrideWarpsState& st = state_of(s, n);
  const double to_units = 1.0 / s.def->meters_per_unit();
  const double standing = kStandingSpeedMps * to_units;
  const double asked = number_of(s, n.speed);
  const double requested = std::isfinite(asked) ? std::max(asked, 0.0) * to_units : 0.0;

  double rate = 1.0;
  if (st.natural_speed > standing) rate = std::clamp(requested / st.natural_speed, n.play_rate[0], n.play_rate[1]);
  RootMotion own;
  UpdateContext sub = ctx;
  sub.dt_s = ctx.dt_s * rate;
  sub.root_motion = &own;
  update_node(s, n.input, sub);
  st.play_rate = static_cast<float>(rate);

  if (ctx.weight > 0.0f && sub.dt_s > 0.0) {
    // The input's own delta: the accumulated one holds weight * delta, reflected by the flips above.
    glm::vec3 d = own.translation / ctx.weight;
    if ((ctx.root_motion_flips & 1u) != 0) d.x = -d.x;
    if ((ctx.root_motion_flips & 4u) != 0) d.z = -d.z;
    const double horizontal = std::hypot(static_cast<double>(d.x), static_cast<double>(d.z));
    const double now = horizontal / sub.dt_s;
    // Both smoothed over the stride: a scale or a direction that follows the root's motion within
    // a cycle would move planted feet by its rate of change times their distance from the origin.
    const double keep = n.speed_smoothing > 0.0 ? std::exp2(-ctx.dt_s / n.speed_smoothing) : 0.0;
    if (now > standing) {
      const glm::vec3 toward = glm::vec3(d.x, 0.0f, d.z) / static_cast<float>(horizontal);
      const bool had = st.direction.x != 0.0f || st.direction.z != 0.0f;
      const glm::vec3 mixed = had ? toward + (st.direction - toward) * static_cast<float>(keep) : toward;
      const float length = glm::length(mixed);
      st.direction = length > 1e-6f ? mixed / length : toward;
    }
    st.natural_speed = st.natural_speed > 0.0 ? now + (st.natural_speed - now) * keep : now;
    const double moving = rate * st.natural_speed;
    st.root_scale = moving > standing ? static_cast<float>(std::min(requested / moving, kMaxRootScale)) : 1.0f;
    st.stride_scale = std::clamp(st.root_scale, static_cast<float>(n.stride_scale[0]), static_cast<float>(n.stride_scale[1]));
    if (!(moving > standing)) st.stride_scale = 1.0f;
  }
  const float weight = weight_of(s, n.weight);
  st.applied_root = 1.0f + weight * (st.root_scale - 1.0f);
  st.applied_scale = 1.0f + weight * (st.stride_scale - 1.0f);
  if (ctx.root_motion != nullptr) {
    ctx.root_motion->translation.x += own.translation.x * st.applied_root;
    ctx.root_motion->translation.y += own.translation.y;
    ctx.root_motion->translation.z += own.translation.z * st.applied_root;
    ctx.root_motion->yaw_rad += own.yaw_rad;
  }
}

// Steps 5-7: each ankle target moved so its foot's distance along the direction from the ground
// origin scales, the pelvis
// drop, the targets clamped to the reach, the legs' IK.
void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const StrideWarpsNode& n = stride_warps_nodes(*s.def)[i];
  evaluate_node(s, n.input, out, curves);
  const BoundStrideWarps& bound = stride_warps_bound(*s.binding)[i];
  StrideWarpsState& st = state_of(s, n);
  const float scale = st.applied_scale;
  if (scale == 1.0f) {  // the input's pose, untouched
    st.pelvis_drop = 0.0f;
    return;
  }
  const auto parents = s.binding->skeleton().parents();
  local_to_model_joints(parents, bound.model_joints, out, s.model);  // only the joints read below
  const glm::vec3 d = st.direction;
  std::array<LegGoal, kMaxStrideWarpLegs> goal{};
  float drop = 0.0f;
  for (std::size_t l = 0; l < bound.leg_count; ++l) {
    const TwoBoneChain& chain = bound.legs[l];
    goal[l] = read_leg(chain, static_cast<float>(n.max_extension), s.model);
    const glm::vec3 foot(s.model[bound.feet[l]][3]);
    const float along = foot.x * d.x + foot.z * d.z;
    goal[l].target += (scale - 1.0f) * along * d;
    drop = std::max(drop, pelvis_drop_needed(glm::vec3(s.model[chain.root][3]), goal[l]));
  }
  drop = std::min(drop, static_cast<float>(n.max_pelvis_drop));
  st.pelvis_drop = drop;
  if (drop > 0.0f) lower_pelvis(parents, bound.pelvis, drop, bound.below_pelvis, out, s.model);
  float extension = 0.0f;
  for (std::size_t l = 0; l < bound.leg_count; ++l) {
    const TwoBoneChain& chain = bound.legs[l];
    const glm::vec3 hip(s.model[chain.root][3]);
    clamp_to_reach(hip, goal[l]);
    if (goal[l].length > 0.0f) extension = std::max(extension, glm::length(goal[l].target - hip) / goal[l].length);
    reach_ankle(chain, goal[l], s.model, out);
  }
  st.max_extension = extension;
}

}  // namespace

extern const NodeOps kStrideWarpsOps = {enter, update, evaluate, Pass::facts, Pass::add_weights, Pass::get, Pass::set, Pass::need};

}  // namespace sinew::graph::detail
