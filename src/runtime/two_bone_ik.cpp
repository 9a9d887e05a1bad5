#include "sinew/runtime/two_bone_ik.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "rotation_math.hpp"

namespace sinew {
namespace {

using rotation::from_axis_angle;
using rotation::from_to;

constexpr float kTiny = 1e-9f;

// Any unit vector perpendicular to unit `v`.
glm::vec3 any_perpendicular(const glm::vec3& v) {
  const glm::vec3 a = std::abs(v.x) < 0.57f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(v, a));
}

// Component of `v` perpendicular to unit `axis`, normalised; false when (nearly) parallel.
bool perpendicular_part(const glm::vec3& v, const glm::vec3& axis, glm::vec3& out) {
  const glm::vec3 p = v - axis * glm::dot(v, axis);
  const float len = glm::length(p);
  if (!(len > 1e-6f * std::max(1.0f, glm::length(v)))) return false;
  out = p / len;
  return true;
}

}  // namespace

static bool is_descendant(std::span<const JointIndex> parents, JointIndex joint, JointIndex ancestor) {
  for (JointIndex j = parents[static_cast<std::size_t>(joint)]; j != kNoJoint; j = parents[static_cast<std::size_t>(j)])
    if (j == ancestor) return true;
  return false;
}

Result<TwoBoneChain> make_two_bone_chain(const Skeleton& skeleton, std::string_view root, std::string_view mid,
                                         std::string_view end) {
  TwoBoneChain chain;
  const std::string_view names[] = {root, mid, end};
  JointIndex* joints[] = {&chain.root, &chain.mid, &chain.end};
  for (int i = 0; i < 3; ++i) {
    *joints[i] = skeleton.find(names[i]);
    if (*joints[i] == kNoJoint)
      return Error{"two-bone IK: joint '" + std::string(names[i]) + "' not found in the skeleton"};
  }
  for (int i = 1; i < 3; ++i) {
    if (!is_descendant(skeleton.parents(), *joints[i], *joints[i - 1]))
      return Error{"two-bone IK: joint '" + std::string(names[i]) + "' is not below '" + std::string(names[i - 1]) + "'"};
  }
  return chain;
}

float two_bone_reach(float distance, float upper_length, float lower_length, float soft_start) {
  const float full = upper_length + lower_length;
  const float least = std::abs(upper_length - lower_length);
  const float start = std::clamp(soft_start, 0.0f, 1.0f) * full;
  float d = distance;
  if (d > start) {
    const float span = full - start;
    d = span > kTiny ? start + span * (1.0f - std::exp(-(d - start) / span)) : full;
  }
  return std::max(d, least);
}

TwoBoneIkResult solve_two_bone_ik(const TwoBoneChain& chain, const glm::vec3& target_model,
                                  const TwoBoneIkSettings& settings, std::span<const glm::mat4> model,
                                  std::span<Transform> local) {
  assert(chain.root >= 0 && chain.root < chain.mid && chain.mid < chain.end);
  assert(static_cast<std::size_t>(chain.end) < model.size() && model.size() == local.size());
  const auto r = static_cast<std::size_t>(chain.root), m = static_cast<std::size_t>(chain.mid),
             e = static_cast<std::size_t>(chain.end);
  const glm::vec3 a = rotation::position(model[r]), b = rotation::position(model[m]),
                  c = rotation::position(model[e]);
  const glm::quat root_rot = rotation::from_matrix(model[r]), mid_rot = rotation::from_matrix(model[m]),
                  end_rot = rotation::from_matrix(model[e]);
  const glm::vec3 upper = b - a, lower = c - b;
  const float upper_len = glm::length(upper), lower_len = glm::length(lower);

  TwoBoneIkResult result;
  result.end_model = c;
  result.end_rotation_model = end_rot;
  result.end_rotation_input = end_rot;
  const glm::vec3 to_target = target_model - a;
  result.target_distance = glm::length(to_target);
  // A zero-length bone cannot bend; a non-finite target (or pose) leaves the pose as it is.
  if (!(upper_len > kTiny && lower_len > kTiny) || !std::isfinite(result.target_distance)) return result;

  // 1. The distance to span, and the direction from the root to the (limited) target.
  const float d = two_bone_reach(result.target_distance, upper_len, lower_len, settings.soft_start);
  result.solved_distance = d;
  const glm::vec3 current_dir_raw = c - a;
  glm::vec3 dir = result.target_distance > kTiny ? to_target / result.target_distance
                  : glm::length(current_dir_raw) > kTiny ? glm::normalize(current_dir_raw)
                                                          : upper / upper_len;

  // 2. The bend axis n (model space): the hinge, or the normal of the current chain's plane; for a
  // straight chain the plane through the pole (or any plane).
  const glm::vec3 u = upper / upper_len, l = lower / lower_len;
  glm::vec3 n;
  if (settings.bend == TwoBoneBend::kHinge) {
    n = glm::normalize(mid_rot * settings.hinge_axis_mid);
  } else {
    const glm::vec3 cr = glm::cross(u, l);
    const float cr_len = glm::length(cr);
    if (cr_len > 1e-5f) {
      n = cr / cr_len;
      // The mid joint's side of the line root -> end, against the one asked for (kPlane).
      if (settings.bend == TwoBoneBend::kPlane && glm::dot(settings.bend_side_model, settings.bend_side_model) > 0.0f) {
        const glm::vec3 line = glm::normalize(current_dir_raw);
        const glm::vec3 mid_offset = upper - line * glm::dot(upper, line);
        if (glm::dot(mid_offset, settings.bend_side_model) < 0.0f) n = -n;
      }
    } else {
      glm::vec3 pole_dir;
      n = perpendicular_part(settings.pole_model - a, u, pole_dir) ? glm::cross(pole_dir, u) : any_perpendicular(u);
    }
  }

  // 3. Mid joint: turn the lower bone about n so that |end - root| = d. The signed angle from the
  // upper bone's direction to the lower bone's, about n, becomes pi - interior, where the interior
  // angle at the mid joint is acos((a^2 + b^2 - d^2) / (2ab)).
  const float cos_interior =
      std::clamp((upper_len * upper_len + lower_len * lower_len - d * d) / (2.0f * upper_len * lower_len), -1.0f, 1.0f);
  const float bend_wanted = 3.14159265358979f - std::acos(cos_interior);
  const float bend_now = std::atan2(glm::dot(glm::cross(u, l), n), glm::dot(u, l));
  const glm::quat mid_delta = from_axis_angle(n, bend_wanted - bend_now);
  const glm::vec3 c1 = b + mid_delta * lower;

  // 4. Root: the shortest turn taking (end - root) onto the target direction.
  glm::quat root_delta = glm::length(c1 - a) > kTiny ? from_to(glm::normalize(c1 - a), dir) : rotation::kIdentity;

  // 5. Pole (kPole only): twist about the target direction so that the mid joint lies on the pole's side of the
  // line root -> target, in the plane through the pole.
  if (settings.bend == TwoBoneBend::kPole) {
    const glm::vec3 b2 = a + root_delta * upper;
    glm::vec3 mid_side, pole_side;
    if (perpendicular_part(b2 - a, dir, mid_side) && perpendicular_part(settings.pole_model - a, dir, pole_side)) {
      const float twist = std::atan2(glm::dot(glm::cross(mid_side, pole_side), dir), glm::dot(mid_side, pole_side));
      root_delta = from_axis_angle(dir, twist) * root_delta;
    }
  }

  // 6. Weight, and the local rotations written back (rotation_math.hpp: local_after_model_delta).
  glm::quat root_w = root_delta, mid_w = mid_delta;
  if (settings.weight != 1.0f) {
    const float w = std::clamp(settings.weight, 0.0f, 1.0f);
    root_w = rotation::power(root_delta, w);
    mid_w = rotation::power(mid_delta, w);
  }
  local[r].rotation = rotation::local_after_model_delta(local[r].rotation, root_rot, root_w);
  local[m].rotation = rotation::local_after_model_delta(local[m].rotation, mid_rot, mid_w);

  const glm::vec3 b_new = a + root_w * upper;
  result.end_model = b_new + root_w * (mid_w * lower);
  result.end_rotation_model = rotation::normalized(root_w * mid_w * end_rot);
  result.reached = settings.weight >= 1.0f && d == result.target_distance;
  return result;
}

}  // namespace sinew
