// A six-joint body for layer and additive tests:
//   0 hips (root) -> 1 spine -> 2 chest -> 3 head
//                                       -> 4 arm
//                 -> 5 leg
// Every joint rests at (0, 1, 0) from its parent (hips at the origin), unrotated. The clips turn
// joints by known angles, so expected poses can be written down from docs/graph-format.md.
#pragma once

#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "test_rig.hpp"

namespace sinew::graph::test {

inline constexpr JointIndex kHips = 0, kSpine = 1, kChest = 2, kHead = 3, kArm = 4, kLeg = 5;
inline constexpr std::size_t kBodyJoints = 6;

inline glm::quat about_x(float deg) { return glm::angleAxis(glm::radians(deg), glm::vec3(1, 0, 0)); }
inline glm::quat about_y(float deg) { return glm::angleAxis(glm::radians(deg), glm::vec3(0, 1, 0)); }
inline glm::quat about_z(float deg) { return glm::angleAxis(glm::radians(deg), glm::vec3(0, 0, 1)); }

// A rotation track from `from` to `to` over [0, duration_s] (LINEAR, 2 keys).
inline void turn(ClipBuilder& b, JointIndex joint, glm::quat from, glm::quat to, float duration_s = 1.0f) {
  const float times[] = {0.0f, duration_s};
  const glm::quat values[] = {from, to};
  b.add_rotation(joint, Interpolation::kLinear, times, values);
}
inline void move(ClipBuilder& b, JointIndex joint, glm::vec3 from, glm::vec3 to, float duration_s = 1.0f) {
  const float times[] = {0.0f, duration_s};
  const glm::vec3 values[] = {from, to};
  b.add_translation(joint, Interpolation::kLinear, times, values);
}
inline void grow(ClipBuilder& b, JointIndex joint, glm::vec3 from, glm::vec3 to, float duration_s = 1.0f) {
  const float times[] = {0.0f, duration_s};
  const glm::vec3 values[] = {from, to};
  b.add_scale(joint, Interpolation::kLinear, times, values);
}

inline Clip built(ClipBuilder&& b) {
  Result<Clip> clip = std::move(b).build(kBodyJoints);
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().message);
  return std::move(clip).value();
}

// Clips (each 1 s):
// - Walk: hips move (0,0,0) -> (0,0,1); spine 30 deg about x; leg 0 -> 40 deg about x.
// - Wave: spine -20 deg z; chest 10 deg z; head 15 deg y; arm 0 -> 90 deg z; leg 50 deg x.
// - Nod: head 0 -> 30 deg x; chest translation (0,1,0) -> (0,1.2,0); arm scale 1 -> 2 (x).
// - Ref: head 10 deg x; chest translation (0,1.1,0) (a reference for Nod).
inline Rig make_body_rig() {
  Rig rig;
  const std::vector<JointIndex> parents = {kNoJoint, kHips, kSpine, kChest, kChest, kHips};
  std::vector<Transform> rest(kBodyJoints);
  for (std::size_t j = 1; j < kBodyJoints; ++j) rest[j].translation = {0.0f, 1.0f, 0.0f};
  rig.skeleton = std::move(Skeleton::create(parents, {"hips", "spine", "chest", "head", "arm", "leg"}, rest)).value();
  {
    ClipBuilder b("Walk");
    move(b, kHips, {0, 0, 0}, {0, 0, 1});
    turn(b, kSpine, about_x(30), about_x(30));
    turn(b, kLeg, about_x(0), about_x(40));
    rig.clips.push_back(built(std::move(b)));
  }
  {
    ClipBuilder b("Wave");
    turn(b, kSpine, about_z(-20), about_z(-20));
    turn(b, kChest, about_z(10), about_z(10));
    turn(b, kHead, about_y(15), about_y(15));
    turn(b, kArm, about_z(0), about_z(90));
    turn(b, kLeg, about_x(50), about_x(50));
    rig.clips.push_back(built(std::move(b)));
  }
  {
    ClipBuilder b("Nod");
    turn(b, kHead, about_x(0), about_x(30));
    move(b, kChest, {0, 1, 0}, {0, 1.2f, 0});
    grow(b, kArm, {1, 1, 1}, {2, 1, 1});
    rig.clips.push_back(built(std::move(b)));
  }
  {
    ClipBuilder b("Ref");
    turn(b, kHead, about_x(10), about_x(10));
    move(b, kChest, {0, 1.1f, 0}, {0, 1.1f, 0});
    rig.clips.push_back(built(std::move(b)));
  }
  return rig;
}

// Clip `name` of the rig sampled at `time_s` (local pose, the skeleton's rest for unanimated joints).
inline std::vector<Transform> clip_pose(const Rig& rig, const std::string& name, float time_s) {
  const long index = find_clip_index(rig.clips, name);
  EXPECT_GE(index, 0) << name;
  const Clip& clip = rig.clips[static_cast<std::size_t>(index)];
  std::vector<Transform> pose(rig.skeleton.joint_count());
  SamplingCache cache(clip);
  sample_clip(clip, rig.skeleton.rest_local(), time_s, cache, pose);
  return pose;
}

inline std::vector<glm::quat> model_rotations(const Rig& rig, const std::vector<Transform>& local) {
  std::vector<glm::quat> model(local.size());
  for (std::size_t j = 0; j < local.size(); ++j) {
    const JointIndex p = rig.skeleton.parents()[j];
    model[j] = p == kNoJoint ? local[j].rotation : model[p] * local[j].rotation;
  }
  return model;
}

// A fresh Instance of `binding` updated once by `dt_s`, then evaluated: its local pose.
inline std::vector<Transform> pose_after(const std::shared_ptr<const Binding>& binding, double dt_s) {
  Instance instance(binding);
  instance.update(dt_s);
  std::vector<Transform> pose(binding->skeleton().joint_count());
  instance.evaluate(pose);
  return pose;
}

// Same rotation (q or -q) within `tolerance` per component.
inline bool same_rotation(glm::quat a, glm::quat b, float tolerance) {
  if (glm::dot(a, b) < 0.0f) b = -b;
  return std::abs(a.w - b.w) <= tolerance && std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance &&
         std::abs(a.z - b.z) <= tolerance;
}

}  // namespace sinew::graph::test
