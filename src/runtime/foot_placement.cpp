#include "sinew/runtime/foot_placement.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "rotation_math.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew {

FootPlacementResult place_feet(std::span<const JointIndex> parents, JointIndex pelvis,
                               std::span<const FootLeg> legs, std::span<const FootGround> ground,
                               const FootPlacementSettings& settings, std::span<Transform> local,
                               std::span<glm::mat4> model, const glm::mat4& model_from_root) {
  assert(legs.size() == ground.size() && legs.size() <= kMaxFeet);
  assert(pelvis >= 0 && static_cast<std::size_t>(pelvis) < local.size());
  const glm::vec3 up = settings.up;
  const float weight = std::clamp(settings.weight, 0.0f, 1.0f);
  FootPlacementResult result;
  std::array<glm::quat, kMaxFeet> sole_delta{};
  std::array<float, kMaxFeet> align{};
  std::array<glm::quat, kMaxFeet> foot_rotation_input{};

  // 1. Per foot: the ground normal limited to the slope cone, the animated lift, the ankle target
  // straight above the ground point, and how far the ankle must move along `up`.
  float lowest = 0.0f;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const FootLeg& leg = legs[i];
    const glm::vec3 ankle = rotation::position(model[static_cast<std::size_t>(leg.chain.end)]);
    foot_rotation_input[i] = rotation::from_matrix(model[static_cast<std::size_t>(leg.chain.end)]);
    glm::vec3 normal = glm::normalize(ground[i].normal);
    const float slope = rotation::angle_between(up, normal);
    if (slope > settings.max_slope_rad) {
      const glm::vec3 axis = glm::cross(up, normal);
      normal = glm::length(axis) > 1e-7f ? rotation::from_axis_angle(glm::normalize(axis), settings.max_slope_rad) * up : up;
    }
    const float ankle_height_now = glm::dot(ankle, up);
    const float lift = std::max(0.0f, ankle_height_now - (settings.animation_ground_height + leg.ankle_height));
    const float target_height = ground[i].height + lift + leg.ankle_height / glm::dot(normal, up);
    result.ankle_target_model[i] = ankle + up * (target_height - ankle_height_now);
    lowest = std::min(lowest, target_height - ankle_height_now);
    align[i] = settings.align_release_height > 0.0f ? std::clamp(1.0f - lift / settings.align_release_height, 0.0f, 1.0f)
                                                    : 1.0f;
    sole_delta[i] = rotation::power(rotation::from_to(up, normal), align[i]);
  }

  // 2. The pelvis goes down by the largest drop a foot needs (never up), limited and weighted.
  const float drop = std::max(lowest, -std::max(0.0f, settings.max_pelvis_drop)) * weight;
  result.pelvis_offset_model = up * drop;
  const auto p = static_cast<std::size_t>(pelvis);
  const JointIndex pelvis_parent = parents[p];
  const glm::mat3 parent_linear =
      pelvis_parent == kNoJoint ? glm::mat3(model_from_root) : glm::mat3(model[static_cast<std::size_t>(pelvis_parent)]);
  local[p].translation += glm::inverse(parent_linear) * result.pelvis_offset_model;
  local_to_model(parents, local, model, model_from_root);

  // 3. Each leg's IK onto its target. The foot then takes the model-space orientation the input
  // pose gave it, turned from `up` to the normal: R_foot = S * R_foot_input (the leg's IK turns
  // do not turn the foot).
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const FootLeg& leg = legs[i];
    TwoBoneIkSettings ik = leg.ik;
    ik.weight = weight;
    result.ik[i] = solve_two_bone_ik(leg.chain, result.ankle_target_model[i], ik, model, local);
    const auto e = static_cast<std::size_t>(leg.chain.end);
    const glm::quat after_ik = result.ik[i].end_rotation_model;
    const glm::quat wanted = rotation::nlerp_short(after_ik, sole_delta[i] * foot_rotation_input[i], weight);
    local[e].rotation =
        rotation::local_after_model_delta(local[e].rotation, after_ik, rotation::normalized(wanted * rotation::inverse(after_ik)));
  }
  local_to_model(parents, local, model, model_from_root);
  return result;
}

}  // namespace sinew
