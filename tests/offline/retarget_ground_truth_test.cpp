// Retargeting checked against ground truth by construction (docs/retargeting.md, "Measured
// quality"): the PAB biped's walk, jog and run onto a copy of the biped whose chains' bones are
// scaled by 0.8 to 1.25. The copy has the same rest rotations, so one_to_one FK must give the
// source's local rotations exactly; the IK pass must put the feet and hands on the scaled goals;
// planted feet must stay put; the pelvis height must follow the hip height ratio.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <glm/gtc/quaternion.hpp>

#include "sinew/import/asset.hpp"
#include "sinew/offline/retarget_profile.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/retarget.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

const std::filesystem::path kAssets = SINEW_ASSETS_DIR;

const Asset& pab() {
  static const Asset asset = [] {
    auto a = import_asset(kAssets / "PabLocomotion" / "locomotions.fbx");
    if (!a) throw std::runtime_error(a.error().message);
    return std::move(a.value());
  }();
  return asset;
}

// The angle of a^-1 b in radians, by atan2 (acos of a float dot cannot resolve angles below 7e-4).
float angle_between(const glm::quat& a, const glm::quat& b) {
  const glm::dquat d = glm::inverse(glm::dquat(a)) * glm::dquat(b);
  return static_cast<float>(2.0 * std::atan2(glm::length(glm::dvec3(d.x, d.y, d.z)), std::abs(d.w)));
}

glm::vec3 pos(const glm::mat4& m) { return glm::vec3(m[3]); }

// Scale factor per chain of the copy.
const std::map<std::string, float> kChainScale = {{"spine", 1.2f},       {"neck", 1.1f},       {"shoulder_left", 0.8f},
                                                 {"shoulder_right", 1.05f}, {"arm_left", 0.85f}, {"arm_right", 1.25f},
                                                 {"leg_left", 1.2f},     {"leg_right", 1.2f}};

struct ScaledCopy {
  Skeleton target;
  offline::ResolvedProfile source_profile, target_profile;
  std::vector<Transform> source_base;  // the source's rest
  float leg_length = 0;  // target's, model units
};

// The copy: every joint of a chain has its rest translation (its bone from the parent; the start's,
// from the joint it hangs off) scaled by the chain's factor. The spine and the legs share theirs
// (the biped's thighs hang off its first spine joint), so the whole lower body is 1.2 times as
// tall and every scaled goal of the source is within the target's reach; arms, shoulders and neck
// differ from it and from each other.
ScaledCopy make_setup() {
  const Skeleton& s = pab().skeleton;
  auto map = offline::map_humanoid(s, "locomotions.fbx");
  EXPECT_TRUE(map.ok()) << (map ? "" : map.error().message);
  auto sp = offline::resolve_profile(map->profile, s, s.rest_local(), "locomotions.fbx");
  EXPECT_TRUE(sp.ok());
  // The clips key every joint's translation, and the thighs' move (up to 3.7 cm in the jog): the
  // retarget carries such offsets from the reference over, scaled by the chain's factor.
  std::vector<Transform> rest(s.rest_local().begin(), s.rest_local().end());
  const std::vector<Transform> source_base = rest;
  for (const offline::ResolvedChain& c : sp->chains) {
    const float k = kChainScale.at(c.name);
    for (JointIndex j : c.joints) rest[static_cast<std::size_t>(j)].translation *= k;
  }
  std::vector<JointIndex> parents(s.parents().begin(), s.parents().end());
  std::vector<std::string> names(s.names().begin(), s.names().end());
  ScaledCopy out{std::move(Skeleton::create(parents, names, rest).value()), *sp, {}, source_base, 0};
  out.target_profile = offline::resolve_profile(map->profile, out.target, out.target.rest_local(), "copy").value();
  std::vector<glm::mat4> model(out.target.joint_count());
  local_to_model(out.target.parents(), out.target.rest_local(), model);
  for (const auto& c : out.target_profile.chains)
    if (c.name == "leg_left")
      for (std::size_t i = 1; i < c.joints.size(); ++i)
        out.leg_length += glm::length(pos(model[static_cast<std::size_t>(c.joints[i])]) - pos(model[static_cast<std::size_t>(c.joints[i - 1])]));
  return out;
}

Retargeter make_retargeter(const ScaledCopy& st, float ik_weight, bool contacts) {
  const Skeleton& s = pab().skeleton;
  // Both references T-pose aligned: the biped's rest in locomotions.fbx is a stride, not a stand.
  auto sref = offline::reference_pose(s, st.source_profile, st.source_base, offline::ReferencePose::kTPose);
  auto tref = offline::reference_pose(st.target, st.target_profile, st.target.rest_local(), offline::ReferencePose::kTPose);
  EXPECT_TRUE(sref.ok() && tref.ok());
  offline::PairedDesc paired = offline::pair_profiles(s, st.source_profile, *sref, st.target, st.target_profile, *tref);
  EXPECT_TRUE(paired.unpaired.empty());
  for (RetargetChainPair& c : paired.desc.chains) {
    EXPECT_EQ(c.fk, RetargetFk::kOneToOne) << c.name;
    c.ik_weight = ik_weight;
    c.contacts = c.contacts && contacts;
  }
  auto r = Retargeter::create(std::move(paired.desc));
  EXPECT_TRUE(r.ok()) << (r ? "" : r.error().message);
  return std::move(r.value());
}

constexpr float kFps = 120.0f;

class GroundTruth : public ::testing::TestWithParam<const char*> {};

TEST_P(GroundTruth, OneToOneRotationsEqualTheSource) {
  const Clip& clip = pab().clips[pab().find_clip(GetParam()).value()];
  const ScaledCopy st = make_setup();
  Retargeter r = make_retargeter(st, 0.0f, false);
  const Skeleton& s = pab().skeleton;
  std::vector<Transform> src(s.joint_count()), tgt(st.target.joint_count());
  std::vector<glm::mat4> src_model(s.joint_count()), tgt_model(st.target.joint_count());
  SamplingCache cache;
  float worst = 0;
  for (int f = 0; f <= static_cast<int>(clip.duration_s() * kFps); ++f) {
    sample_clip(clip, s.rest_local(), static_cast<float>(f) / kFps, cache, src);
    r.retarget(src, f == 0 ? 0.0f : 1.0f / kFps, tgt);
    for (const auto& c : st.target_profile.chains)
      for (JointIndex j : c.joints) {
        const float a = angle_between(src[static_cast<std::size_t>(j)].rotation, tgt[static_cast<std::size_t>(j)].rotation);
        worst = std::max(worst, a);
      }
    // The pelvis's parent (a "Hips" null) carries the source's root motion but keeps its rest on the
    // target: the pelvis agrees in model space.
    local_to_model(s.parents(), src, src_model);
    local_to_model(st.target.parents(), tgt, tgt_model);
    worst = std::max(worst, angle_between(glm::quat_cast(glm::mat3(src_model[static_cast<std::size_t>(st.source_profile.root)])),
                                          glm::quat_cast(glm::mat3(tgt_model[static_cast<std::size_t>(st.target_profile.root)]))));
  }
  EXPECT_LE(worst, 1e-5f) << GetParam();
}

TEST_P(GroundTruth, IkReachesTheScaledGoalsAndThePelvisFollowsTheHipRatio) {
  const Clip& clip = pab().clips[pab().find_clip(GetParam()).value()];
  const ScaledCopy st = make_setup();
  Retargeter r = make_retargeter(st, 1.0f, false);
  const Skeleton& s = pab().skeleton;
  const float ratio = r.target_frame().hip_height / r.source_frame().hip_height;
  EXPECT_NEAR(ratio, 1.2f, 1e-4f);  // both legs 1.2 times longer
  std::vector<Transform> src(s.joint_count()), tgt(st.target.joint_count());
  std::vector<glm::mat4> src_model(s.joint_count()), tgt_model(st.target.joint_count());
  SamplingCache cache;
  float worst_goal = 0, worst_pelvis = 0;
  const RetargetFrame& sf = r.source_frame();
  const RetargetFrame& tf = r.target_frame();
  for (int f = 0; f <= static_cast<int>(clip.duration_s() * kFps); ++f) {
    sample_clip(clip, s.rest_local(), static_cast<float>(f) / kFps, cache, src);
    r.retarget(src, f == 0 ? 0.0f : 1.0f / kFps, tgt);
    local_to_model(s.parents(), src, src_model);
    local_to_model(st.target.parents(), tgt, tgt_model);
    for (std::size_t ci = 0; ci < r.desc().chains.size(); ++ci) {
      const RetargetChainPair& c = r.desc().chains[ci];
      if (c.goal == RetargetGoal::kNone) continue;
      const glm::vec3 se = pos(src_model[static_cast<std::size_t>(c.source_joints.back())]);
      glm::vec3 goal;
      if (c.goal == RetargetGoal::kGround) {  // the source end from its ground point, times the ratio
        goal = tf.ground + ratio * (se - sf.ground);
      } else {  // the source end from its chain start, times the chain length ratio (the arm's factor)
        const glm::vec3 ss = pos(src_model[static_cast<std::size_t>(c.source_joints.front())]);
        goal = pos(tgt_model[static_cast<std::size_t>(c.target_joints.front())]) + kChainScale.at(c.name) * (se - ss);
      }
      const float err = glm::length(pos(tgt_model[static_cast<std::size_t>(c.target_joints.back())]) - goal);
      worst_goal = std::max(worst_goal, err);
    }
    const float hs = glm::dot(pos(src_model[static_cast<std::size_t>(st.source_profile.root)]) - sf.ground, sf.up);
    const float ht = glm::dot(pos(tgt_model[static_cast<std::size_t>(st.target_profile.root)]) - tf.ground, tf.up);
    worst_pelvis = std::max(worst_pelvis, std::abs(ht / (hs * ratio) - 1.0f));
  }
  EXPECT_LE(worst_goal, 0.01f * st.leg_length) << GetParam() << ": leg length " << st.leg_length;
  EXPECT_LE(worst_pelvis, 0.01f) << GetParam();
}

TEST_P(GroundTruth, PlantedFeetStayPut) {
  const Clip& clip = pab().clips[pab().find_clip(GetParam()).value()];
  const ScaledCopy st = make_setup();
  Retargeter r = make_retargeter(st, 1.0f, true);
  const Skeleton& s = pab().skeleton;
  std::vector<Transform> src(s.joint_count()), tgt(st.target.joint_count());
  std::vector<glm::mat4> tgt_model(st.target.joint_count());
  SamplingCache cache;
  const float cm = 1.0f;  // PAB's unit is the centimetre
  int plants = 0;
  float worst_drift = 0;
  std::vector<glm::vec3> plant_start(r.desc().chains.size());
  std::vector<bool> was_locked(r.desc().chains.size(), false);
  for (int f = 0; f <= static_cast<int>(clip.duration_s() * kFps); ++f) {
    sample_clip(clip, s.rest_local(), static_cast<float>(f) / kFps, cache, src);
    r.retarget(src, f == 0 ? 0.0f : 1.0f / kFps, tgt);
    local_to_model(st.target.parents(), tgt, tgt_model);
    for (std::size_t ci = 0; ci < r.desc().chains.size(); ++ci) {
      if (!r.desc().chains[ci].contacts) continue;
      const RetargetChainState& cs = r.chain_states()[ci];
      const glm::vec3 end = pos(tgt_model[static_cast<std::size_t>(r.desc().chains[ci].target_joints.back())]);
      if (cs.locked && !was_locked[ci]) {
        plant_start[ci] = end;
        ++plants;
      }
      if (cs.locked) worst_drift = std::max(worst_drift, glm::length(end - plant_start[ci]));
      was_locked[ci] = cs.locked;
    }
  }
  EXPECT_GE(plants, 2) << GetParam();
  EXPECT_LE(worst_drift, 1.0f * cm) << GetParam() << " over " << plants << " plants";
}

INSTANTIATE_TEST_SUITE_P(Pab, GroundTruth, ::testing::Values("walk", "jog", "run"));

}  // namespace
}  // namespace sinew
