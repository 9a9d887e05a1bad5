#include "sinew/runtime/aim.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "rotation_math.hpp"

namespace sinew {
namespace {

using rotation::angle_between;
using rotation::from_axis_angle;

// Unit `from` turned toward unit `to` by `angle` (radians) in their common plane.
glm::vec3 turn_toward(const glm::vec3& from, const glm::vec3& to, float angle) {
  const glm::vec3 c = glm::cross(from, to);
  const float len = glm::length(c);
  if (!(len > 1e-7f)) return angle > 0.0f && glm::dot(from, to) < 0.0f ? to : from;
  return from_axis_angle(c / len, angle) * from;
}

}  // namespace

Result<std::vector<JointIndex>> make_aim_chain(const Skeleton& skeleton, std::span<const std::string> names) {
  if (names.empty() || names.size() > kMaxAimChainJoints)
    return Error{"aim: a chain has 1 to " + std::to_string(kMaxAimChainJoints) + " joints, not " +
                 std::to_string(names.size())};
  std::vector<JointIndex> joints;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const JointIndex j = skeleton.find(names[k]);
    if (j == kNoJoint) return Error{"aim: joint '" + names[k] + "' not found in the skeleton"};
    if (k > 0) {
      bool below = false;
      for (JointIndex p = skeleton.parents()[static_cast<std::size_t>(j)]; p != kNoJoint && !below;
           p = skeleton.parents()[static_cast<std::size_t>(p)])
        below = p == joints.back();
      if (!below) return Error{"aim: joint '" + names[k] + "' is not below '" + names[k - 1] + "'"};
    }
    joints.push_back(j);
  }
  return joints;
}

AimResult solve_aim(const AimChain& chain, const glm::vec3& target_model, const AimSettings& settings,
                    std::span<const glm::mat4> model, std::span<Transform> local) {
  const std::size_t count = chain.joints.size();
  assert(count >= 1 && count <= kMaxAimChainJoints);
  assert(chain.shares.empty() || chain.shares.size() == count);
  assert(model.size() == local.size());

  // The chain's model-space positions and rotations, updated as each joint turns.
  std::array<glm::vec3, kMaxAimChainJoints> pos;
  std::array<glm::quat, kMaxAimChainJoints> rot;
  for (std::size_t k = 0; k < count; ++k) {
    const auto j = static_cast<std::size_t>(chain.joints[k]);
    assert(j < model.size() && (k == 0 || chain.joints[k] > chain.joints[k - 1]));
    pos[k] = rotation::position(model[j]);
    rot[k] = rotation::from_matrix(model[j]);
  }
  const std::size_t last = count - 1;
  const glm::vec3 input_dir = glm::normalize(rot[last] * settings.aim_axis_local);

  AimResult result;
  result.aim_direction_model = input_dir;
  const float weight = std::clamp(settings.weight, 0.0f, 1.0f);

  // Shares left from joint k to the end (the last joint's fraction is always 1).
  float remaining = 0.0f;
  for (std::size_t k = 0; k < count; ++k) remaining += chain.shares.empty() ? (k == last ? 1.0f : 0.0f) : chain.shares[k];

  for (std::size_t k = 0; k < count; ++k) {
    const float share = chain.shares.empty() ? (k == last ? 1.0f : 0.0f) : chain.shares[k];
    const float fraction = k == last ? 1.0f : (remaining > 0.0f ? share / remaining : 0.0f);
    remaining -= share;
    if (!(fraction > 0.0f)) continue;

    // The wanted final direction from where the aiming joint is now: toward the target, clamped to
    // the cone around the input direction, then scaled by the weight.
    const glm::vec3 to_target = target_model - pos[last];
    const float to_target_len = glm::length(to_target);
    if (!(to_target_len > 1e-6f) || !std::isfinite(to_target_len)) break;  // on it, or not a number
    glm::vec3 wanted = glm::normalize(to_target);
    const float off = angle_between(input_dir, wanted);
    float allowed = off;
    if (off > settings.max_angle_rad) {
      allowed = std::max(0.0f, settings.max_angle_rad);
      result.limited = true;
    }
    wanted = turn_toward(input_dir, wanted, allowed * weight);

    // Joint k turns by `fraction` of the shortest arc from the current aim direction to it.
    const glm::vec3 current = glm::normalize(rot[last] * settings.aim_axis_local);
    const glm::vec3 axis_raw = glm::cross(current, wanted);
    const float axis_len = glm::length(axis_raw);
    const float arc = angle_between(current, wanted);
    if (!(arc > 0.0f)) continue;
    const glm::vec3 axis = axis_len > 1e-7f ? axis_raw / axis_len : glm::vec3(0, 0, 0);
    if (axis_len <= 1e-7f) continue;  // opposite: turn_toward never asks for this within a cone < pi
    const glm::quat delta = from_axis_angle(axis, arc * fraction);

    const auto j = static_cast<std::size_t>(chain.joints[k]);
    local[j].rotation = rotation::local_after_model_delta(local[j].rotation, rot[k], delta);
    // Joint k and everything below it in the chain turn about joint k's position.
    for (std::size_t i = k; i < count; ++i) {
      rot[i] = rotation::normalized(delta * rot[i]);
      pos[i] = pos[k] + delta * (pos[i] - pos[k]);
    }
  }
  result.aim_direction_model = glm::normalize(rot[last] * settings.aim_axis_local);
  result.angle_from_input_rad = angle_between(input_dir, result.aim_direction_model);
  return result;
}

}  // namespace sinew
