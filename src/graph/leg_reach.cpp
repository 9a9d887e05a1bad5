// A leg's reach, the pelvis drop and the leg IK shared by foot locks and stride warps
// (leg_reach.hpp; docs/graph-format.md, "Foot locks", steps 5-6).
#include "leg_reach.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>


namespace sinew::graph::detail {

std::vector<JointIndex> with_ancestors(std::span<const JointIndex> parents, std::span<const JointIndex> joints) {
  std::vector<bool> wanted(parents.size(), false);
  for (JointIndex joint : joints) {
    for (JointIndex j = joint; j != kNoJoint && !wanted[static_cast<std::size_t>(j)]; j = parents[static_cast<std::size_t>(j)]) {
      wanted[static_cast<std::size_t>(j)] = true;
    }
  }
  std::vector<JointIndex> list;
  for (std::size_t j = 0; j < wanted.size(); ++j) {
    if (wanted[j]) list.push_back(static_cast<JointIndex>(j));
  }
  return list;
}

std::vector<JointIndex> at_or_below(std::span<const JointIndex> parents, std::span<const JointIndex> list, JointIndex top) {
  std::vector<JointIndex> below;
  for (JointIndex joint : list) {
    JointIndex j = joint;
    while (j != kNoJoint && j != top) j = parents[static_cast<std::size_t>(j)];
    if (j == top) below.push_back(joint);
  }
  return below;
}

void list_leg_joints(std::span<const JointIndex> parents, JointIndex pelvis, std::span<const TwoBoneChain> legs,
                     std::span<const JointIndex> feet, std::vector<JointIndex>& model_joints,
                     std::vector<JointIndex>& below_pelvis) {
  std::vector<JointIndex> read{parents[static_cast<std::size_t>(pelvis)], pelvis};
  for (std::size_t l = 0; l < legs.size(); ++l) read.insert(read.end(), {legs[l].root, legs[l].mid, legs[l].end, feet[l]});
  model_joints = with_ancestors(parents, read);
  below_pelvis = at_or_below(parents, model_joints, pelvis);
}

glm::quat model_rotation(const glm::mat4& m) {
  const glm::mat3 r(glm::normalize(glm::vec3(m[0])), glm::normalize(glm::vec3(m[1])), glm::normalize(glm::vec3(m[2])));
  return glm::normalize(glm::quat_cast(r));
}

LegGoal read_leg(const TwoBoneChain& chain, float max_extension, std::span<const glm::mat4> model) {
  const glm::vec3 hip(model[chain.root][3]), knee(model[chain.mid][3]), ankle(model[chain.end][3]);
  LegGoal g;
  g.target = ankle;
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

void lower_pelvis(std::span<const JointIndex> parents, JointIndex pelvis, float drop, std::span<const JointIndex> moved,
                  std::span<Transform> local, std::span<glm::mat4> model) {
  const JointIndex parent = parents[pelvis];
  const glm::vec3 down = -drop * kModelUp;
  local[pelvis].translation += parent == kNoJoint ? down : glm::inverse(glm::mat3(model[parent])) * down;
  // A change of the pelvis's local translation alone turns nothing: the pelvis and every joint
  // below it move by `down` in model space, which is what recomputing their matrices gives (to
  // float rounding) at a fraction of the cost.
  const glm::vec4 by(down, 0.0f);
  for (JointIndex j : moved) model[static_cast<std::size_t>(j)][3] += by;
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
  ankle.rotation = glm::normalize(ankle.rotation * glm::conjugate(solved.end_rotation_model) * solved.end_rotation_input);
}

}  // namespace sinew::graph::detail
