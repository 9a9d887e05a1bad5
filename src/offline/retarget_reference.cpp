// Reference poses for retargeting: the rest, or the T-pose alignment (docs/retargeting.md,
// "Reference pose").
#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "sinew/offline/retarget_profile.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::offline {
namespace {

glm::quat from_to(const glm::vec3& from, const glm::vec3& to) {
  const float c = glm::dot(from, to);
  if (c < -1.0f + 1e-6f) {  // opposite: half a turn about an axis perpendicular to `from`
    const glm::vec3 a = std::abs(from.x) < 0.57f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 axis = glm::normalize(glm::cross(from, a));
    return glm::quat(0.0f, axis.x, axis.y, axis.z);
  }
  const glm::vec3 axis = glm::cross(from, to);
  return glm::normalize(glm::quat(1.0f + c, axis.x, axis.y, axis.z));
}

glm::quat rotation_of(const glm::mat4& m) {
  return glm::normalize(glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(m[0])), glm::normalize(glm::vec3(m[1])),
                                                 glm::normalize(glm::vec3(m[2])))));
}

}  // namespace

Result<std::vector<Transform>> reference_pose(const Skeleton& s, const ResolvedProfile& profile,
                                              std::span<const Transform> base_local, ReferencePose kind) {
  std::vector<Transform> local(base_local.begin(), base_local.end());
  if (kind == ReferencePose::kRest) return local;
  std::vector<glm::mat4> model(s.joint_count());
  local_to_model(s.parents(), local, model);
  const ResolvedChain* legs[2] = {nullptr, nullptr};
  for (const ResolvedChain& c : profile.chains) {
    if (c.role == RetargetChainRole::kLegLeft) legs[0] = &c;
    if (c.role == RetargetChainRole::kLegRight) legs[1] = &c;
  }
  if (legs[0] == nullptr || legs[1] == nullptr) return Error{"T-pose alignment needs both legs"};
  auto frame = retarget_frame(model, s, profile.root, legs[0]->joints.front(), legs[0]->joints.back(),
                              legs[1]->joints.front(), legs[1]->joints.back());
  if (!frame) return Error{frame.error().message};
  // Chains parents first (by their start joint), each bone in order.
  std::vector<const ResolvedChain*> order;
  for (const ResolvedChain& c : profile.chains) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(), [](const ResolvedChain* a, const ResolvedChain* b) { return a->joints.front() < b->joints.front(); });
  for (const ResolvedChain* c : order) {
    glm::vec3 dir(0.0f);
    switch (c->role) {
      case RetargetChainRole::kSpine:
      case RetargetChainRole::kNeck: dir = frame->up; break;
      case RetargetChainRole::kLegLeft:
      case RetargetChainRole::kLegRight: dir = -frame->up; break;
      case RetargetChainRole::kArmLeft: dir = frame->left; break;
      case RetargetChainRole::kArmRight: dir = -frame->left; break;
      case RetargetChainRole::kOther:
        if (c->name == "shoulder_left") dir = frame->left;
        if (c->name == "shoulder_right") dir = -frame->left;
        break;
    }
    if (dir == glm::vec3(0.0f)) continue;
    // A single-joint chain (a shoulder) turns its bone toward its first child on the way to the arm.
    std::vector<JointIndex> joints = c->joints;
    if (joints.size() == 1) {
      for (const ResolvedChain& other : profile.chains)
        if (other.joints.size() > 1 && s.parents()[static_cast<std::size_t>(other.joints.front())] == joints.front())
          joints.push_back(other.joints.front());
      if (joints.size() == 1) continue;
      joints.resize(2);
    }
    for (std::size_t i = 0; i + 1 < joints.size(); ++i) {
      local_to_model(s.parents(), local, model);
      const auto j = static_cast<std::size_t>(joints[i]);
      const glm::vec3 bone = glm::vec3(model[static_cast<std::size_t>(joints[i + 1])][3]) - glm::vec3(model[j][3]);
      if (!(glm::length(bone) > 1e-6f * frame->hip_height)) continue;
      const glm::quat turn = from_to(glm::normalize(bone), dir);
      const glm::quat r = rotation_of(model[j]);
      local[j].rotation = glm::normalize(local[j].rotation * (glm::inverse(r) * turn * r));
    }
  }
  // Stand the straightened legs where the base pose stood: the pelvis moves along up so that the
  // lower leg end is as high as the lower leg end of the base pose.
  auto lowest_end = [&](std::span<const glm::mat4> m) {
    const float a = glm::dot(glm::vec3(m[static_cast<std::size_t>(legs[0]->joints.back())][3]), frame->up);
    const float b = glm::dot(glm::vec3(m[static_cast<std::size_t>(legs[1]->joints.back())][3]), frame->up);
    return std::min(a, b);
  };
  std::vector<glm::mat4> base_model(s.joint_count());
  local_to_model(s.parents(), base_local, base_model);
  local_to_model(s.parents(), local, model);
  const float lift = lowest_end(base_model) - lowest_end(model);
  const JointIndex parent = s.parents()[static_cast<std::size_t>(profile.root)];
  const glm::mat3 parent_linear = parent == kNoJoint ? glm::mat3(1.0f) : glm::mat3(model[static_cast<std::size_t>(parent)]);
  local[static_cast<std::size_t>(profile.root)].translation += glm::inverse(parent_linear) * (lift * frame->up);
  return local;
}

}  // namespace sinew::offline

namespace sinew::offline {

Result<Retargeter> make_retargeter(const RetargetSide& source, const RetargetSide& target, ReferencePose reference,
                                   const RetargetSettings& settings, std::vector<std::string>* notes) {
  ResolvedProfile resolved[2];
  std::vector<Transform> refs[2];
  const RetargetSide* sides[2] = {&source, &target};
  for (int i = 0; i < 2; ++i) {
    const Skeleton& s = *sides[i]->skeleton;
    RetargetProfile profile;
    if (sides[i]->profile != nullptr) {
      profile = *sides[i]->profile;
    } else {
      auto map = map_humanoid(s, sides[i]->file);
      if (!map) return Error{map.error().message};
      profile = std::move(map->profile);
    }
    const std::string label = sides[i]->profile_file.empty() ? sides[i]->file : sides[i]->profile_file + " (profile of " + sides[i]->file + ")";
    auto r = resolve_profile(profile, s, s.rest_local(), label);
    if (!r) return Error{r.error().message};
    resolved[i] = std::move(*r);
    auto ref = reference_pose(s, resolved[i], s.rest_local(), reference);
    if (!ref) return Error{sides[i]->file + ": " + ref.error().message};
    refs[i] = std::move(*ref);
  }
  PairedDesc paired = pair_profiles(*source.skeleton, resolved[0], std::move(refs[0]), *target.skeleton, resolved[1],
                                    std::move(refs[1]), settings);
  if (notes != nullptr)
    for (const std::string& u : paired.unpaired) notes->push_back("chain " + u + " not retargeted");
  auto r = Retargeter::create(std::move(paired.desc));
  if (!r) return Error{source.file + " -> " + target.file + ": " + r.error().message};
  return r;
}

}  // namespace sinew::offline
