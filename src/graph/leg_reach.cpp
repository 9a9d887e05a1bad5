// A leg's reach, the pelvis drop and the leg IK shared by foot locks and stride warps
// (leg_reach.hpp; docs/graph-format.md, "Foot locks", steps 5-6).
#include "leg_reach.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "sinew/runtime/pose_ops.hpp"

namespace sinew::graph::detail {

glm::quat model_rotation(const glm::mat4& m) {
  const glm::mat3 r(glm::normalize(glm::vec3(m[0])), glm::normalize(glm::vec3(m[1])), glm::normalize(glm::vec3(m[2])));
  return glm::normalize(glm::quat_cast(r));
}

LegGoal read_leg(const TwoBoneChain& chain, float max_extension, std::span<const glm::mat4> model) {
  const glm::vec3 hip(model[chain.root][3]), knee(model[chain.mid][3]), ankle(model[chain.end][3]);
  LegGoal g;
  g.target = ankle;
  g.animated_rotation = model_rotation(model[chain.end]);
  g.length = glm::length(knee - hip) + glm::length(ankle - knee);
  g.reach = max_extension * g.length;
  return g;
}

float pelvis_drop_needed(const glm::vec3& hip, const LegGoal& goal) {
  const glm::vec3 v = goal.target - hip;
  const float horizontal2 = v.x * v.x + v.z * v.z;
  const float r2 = goal.reach * goal.reach;
  return horizontal2 < r2 ? -v.y - std::sqrt(r2 - horizontal2) : -v.y;
}

void lower_pelvis(std::span<const JointIndex> parents, JointIndex pelvis, float drop, std::span<Transform> local,
                  std::span<glm::mat4> model) {
  const JointIndex parent = parents[pelvis];
  const glm::vec3 down = -drop * kModelUp;
  local[pelvis].translation += parent == kNoJoint ? down : glm::inverse(glm::mat3(model[parent])) * down;
  local_to_model(parents, local, model);
}

float clamp_to_reach(const glm::vec3& hip, LegGoal& goal) {
  const glm::vec3 v = goal.target - hip;
  const float distance = glm::length(v);
  if (distance > goal.reach) goal.target = hip + v * (goal.reach / distance);
  return distance;
}

void reach_ankle(const TwoBoneChain& chain, const LegGoal& goal, std::span<const glm::mat4> model,
                 std::span<Transform> local) {
  TwoBoneIkSettings settings;
  settings.bend = TwoBoneBend::kPlane;
  const TwoBoneIkResult solved = solve_two_bone_ik(chain, goal.target, settings, model, local);
  Transform& ankle = local[chain.end];
  ankle.rotation = glm::normalize(ankle.rotation * glm::conjugate(solved.end_rotation_model) * goal.animated_rotation);
}

}  // namespace sinew::graph::detail
