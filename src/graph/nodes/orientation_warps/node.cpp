// Orientation warp node (version 2): the input's pose with the pelvis turned by the smoothed travel
// angle about the model's up axis and the spine joints turned back by their shares of it, and the
// input's root motion turned by the same angle (docs/graph-format.md, "Orientation warps", which
// gives every step below in order).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ik_support.hpp"
#include "leg_reach.hpp"
#include "sinew/graph/nodes/orientation_warps.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {
namespace {

NodeIndex input(const Definition& def, std::uint32_t i) { return orientation_warps_nodes(def)[i].input; }
using Pass = PassThrough<input>;

constexpr double kRadiansPerDegree = 0.017453292519943295;

OrientationWarpsState& state_of(InstanceState& s, const OrientationWarpsNode& n) {
  return s.node_state<OrientationWarpsState>(n.node);
}

void enter(InstanceState& s, std::uint32_t i) {
  const OrientationWarpsNode& n = orientation_warps_nodes(*s.def)[i];
  static_assert(std::is_trivially_copyable_v<OrientationWarpsState>);
  std::memset(static_cast<void*>(&state_of(s, n)), 0, sizeof(OrientationWarpsState));
  enter_node(s, n.input);
}

// Steps 1-3: the input updated into a root motion of its own, the angle smoothed toward its
// clamped target, the root motion's translation turned by weight * angle and added to the total.
void update(InstanceState& s, std::uint32_t i, const UpdateContext& ctx) {
  const OrientationWarpsNode& n = orientation_warps_nodes(*s.def)[i];
  OrientationWarpsState& st = state_of(s, n);
  RootMotion own;
  UpdateContext sub = ctx;
  sub.root_motion = &own;
  update_node(s, n.input, sub);

  const double asked = number_of(s, n.angle);
  const double target = std::isfinite(asked) ? std::clamp(asked, -n.max_angle, n.max_angle) : 0.0;
  if (st.started == 0 || !(n.smoothing > 0.0)) {
    st.angle_deg = target;
  } else if (ctx.dt_s > 0.0) {
    st.angle_deg = target + (st.angle_deg - target) * std::exp2(-ctx.dt_s / n.smoothing);
  }
  st.started = 1;
  st.applied_rad = static_cast<float>(static_cast<double>(weight_of(s, n.weight)) * st.angle_deg * kRadiansPerDegree);
  if (ctx.root_motion == nullptr) return;
  // Reflections above turn the angle's sign when exactly one of x and z is negated.
  const bool reflected = ((ctx.root_motion_flips & 1u) != 0) != ((ctx.root_motion_flips & 4u) != 0);
  const glm::quat turn = glm::angleAxis(reflected ? -st.applied_rad : st.applied_rad, kModelUp);
  ctx.root_motion->translation += turn * own.translation;
  ctx.root_motion->yaw_rad += own.yaw_rad;
}

// Turns joint j by `turn` (a rotation about the model's up axis) about its own position: its local
// rotation becomes P^-1 * turn * P * local, P its parent's model rotation in the input pose (turns
// about one axis commute, so the input's P serves below joints already turned). P^-1 * turn * P is
// the same turn about P^-1 up = R^T up = (n0.y, n1.y, n2.y), the normalised columns' heights: so
// it is built from them, without converting the matrix to a quaternion, when the columns are
// orthogonal (a parent without shear, which is every rig this handles in practice; otherwise the
// quaternion path).
void turn_joint(std::span<const JointIndex> parents, std::span<const glm::mat4> model, JointIndex j, const glm::quat& turn,
                std::span<Transform> out) {
  const JointIndex parent = parents[j];
  if (parent == kNoJoint) {
    out[j].rotation = glm::normalize(turn * out[j].rotation);
    return;
  }
  const glm::mat4& m = model[parent];
  const glm::vec3 n0 = glm::normalize(glm::vec3(m[0])), n1 = glm::normalize(glm::vec3(m[1])),
                  n2 = glm::normalize(glm::vec3(m[2]));
  constexpr float kOrthogonal = 1e-4f;
  if (std::abs(glm::dot(n0, n1)) < kOrthogonal && std::abs(glm::dot(n0, n2)) < kOrthogonal &&
      std::abs(glm::dot(n1, n2)) < kOrthogonal) {
    const glm::quat local_turn(turn.w, turn.y * n0.y, turn.y * n1.y, turn.y * n2.y);  // turn = (w, 0, y, 0)
    out[j].rotation = glm::normalize(local_turn * out[j].rotation);
    return;
  }
  const glm::quat p = model_rotation(m);
  out[j].rotation = glm::normalize(glm::conjugate(p) * turn * p * out[j].rotation);
}

// Step 4: the pelvis turned by the applied angle, each spine joint back by its share.
void evaluate(InstanceState& s, std::uint32_t i, std::span<Transform> out, std::span<float> curves) {
  const OrientationWarpsNode& n = orientation_warps_nodes(*s.def)[i];
  evaluate_node(s, n.input, out, curves);
  const float angle = state_of(s, n).applied_rad;
  if (angle == 0.0f) return;
  const BoundOrientationWarps& bound = orientation_warps_bound(*s.binding)[i];
  const auto parents = s.binding->skeleton().parents();
  local_to_model_joints(parents, bound.model_joints, out, s.model);  // the turned joints' parents
  turn_joint(parents, s.model, bound.pelvis, glm::angleAxis(angle, kModelUp), out);
  glm::quat back{1.0f, 0.0f, 0.0f, 0.0f};
  for (std::size_t k = 0; k < bound.spine_count; ++k) {
    if (k == 0 || bound.share[k] != bound.share[k - 1]) back = glm::angleAxis(-angle * bound.share[k], kModelUp);
    turn_joint(parents, s.model, bound.spine[k], back, out);  // equal shares (the usual case): one turn
  }
}

}  // namespace

extern const NodeOps kOrientationWarpsOps = {enter,          update,         evaluate, Pass::facts, Pass::add_weights,
                                             Pass::get,      Pass::set,      Pass::need};

}  // namespace sinew::graph::detail
