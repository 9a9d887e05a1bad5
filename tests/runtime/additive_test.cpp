#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sinew/runtime/additive.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;
using test::kFloatTol;
using test::rotation_between;

constexpr float kDeg = static_cast<float>(test::kPi / 180.0);

void expect_vec3_near(const glm::vec3& a, const glm::vec3& b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

struct OneJoint {
  std::vector<JointIndex> parents = {kNoJoint};
  std::vector<Transform> ref = std::vector<Transform>(1), pose = std::vector<Transform>(1),
                         base = std::vector<Transform>(1);
  OneJoint() {
    ref[0] = {{1, 2, 3}, axis_angle(10 * kDeg, 0, 1, 0), {2, 2, 2}};
    pose[0] = {{1.5f, 2, 3}, axis_angle(40 * kDeg, 0, 1, 0), {3, 2, 1}};
    base[0] = {{0, 0, 0}, axis_angle(20 * kDeg, 1, 0, 0), {1, 1, 1}};
  }
};

TEST(Additive, LocalDeltaIsDifferenceRatioAndInverseRefTimesQ) {
  OneJoint j;
  std::vector<Transform> add(1);
  make_additive(j.parents, j.pose, j.ref, AdditiveSpace::kLocal, add);
  expect_vec3_near(add[0].translation, {0.5f, 0, 0}, kFloatTol);
  expect_vec3_near(add[0].scale, {1.5f, 1.0f, 0.5f}, kFloatTol);
  EXPECT_NEAR(rotation_between(add[0].rotation, axis_angle(30 * kDeg, 0, 1, 0)), 0.0, 1e-6);
  EXPECT_GE(add[0].rotation.w, 0.0f);
}

TEST(Additive, LocalApplyWithWeightsZeroHalfOneAndTwo) {
  OneJoint j;
  std::vector<Transform> add(1), out(1);
  make_additive(j.parents, j.pose, j.ref, AdditiveSpace::kLocal, add);
  struct Case {
    float w;
    float tx;
    float angle_deg;
    glm::vec3 scale;
  };
  // t = w * 0.5; q = base * (30 deg y)^w; s = 1 + w (r - 1) with r = (1.5, 1, 0.5).
  for (const Case c : {Case{0, 0, 0, {1, 1, 1}}, Case{0.5f, 0.25f, 15, {1.25f, 1, 0.75f}},
                       Case{1, 0.5f, 30, {1.5f, 1, 0.5f}}, Case{2, 1.0f, 60, {2, 1, 0}}}) {
    apply_additive(j.parents, j.base, add, c.w, AdditiveSpace::kLocal, out);
    expect_vec3_near(out[0].translation, {c.tx, 0, 0}, kFloatTol);
    expect_vec3_near(out[0].scale, c.scale, kFloatTol);
    const glm::quat expected = j.base[0].rotation * axis_angle(c.angle_deg * kDeg, 0, 1, 0);
    EXPECT_NEAR(rotation_between(out[0].rotation, expected), 0.0, 2e-6) << "weight " << c.w;
  }
}

TEST(Additive, JointWeightsScaleTheWeightPerJoint) {
  const std::vector<JointIndex> parents = {kNoJoint, 0};
  std::vector<Transform> add(2), base(2), out(2);
  add[0].translation = add[1].translation = {1, 0, 0};
  const std::vector<float> mask = {0.0f, 0.5f};
  apply_additive(parents, base, add, 1.0f, AdditiveSpace::kLocal, out, mask);
  EXPECT_EQ(out[0].translation.x, 0.0f);
  EXPECT_NEAR(out[1].translation.x, 0.5f, kFloatTol);
}

std::vector<Transform> random_pose(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), s(0.5f, 2.0f);
  std::vector<Transform> pose(n);
  for (Transform& t : pose) {
    t.translation = {u(rng), u(rng), u(rng)};
    t.rotation = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
    t.scale = {s(rng), s(rng), s(rng)};
  }
  return pose;
}

TEST(Additive, ApplyingPoseMinusReferenceToTheReferenceGivesThePoseBackInBothSpaces) {
  std::mt19937 rng(7);
  const std::vector<JointIndex> parents = {kNoJoint, 0, 1, 1, 3, 0};
  for (AdditiveSpace space : {AdditiveSpace::kLocal, AdditiveSpace::kModel}) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto pose = random_pose(rng, parents.size()), ref = random_pose(rng, parents.size());
      std::vector<Transform> add(parents.size()), out(parents.size());
      std::vector<glm::quat> scratch(additive_scratch_size(parents.size()));
      make_additive(parents, pose, ref, space, add, scratch);
      apply_additive(parents, ref, add, 1.0f, space, out, {}, scratch);
      for (std::size_t i = 0; i < parents.size(); ++i) {
        expect_vec3_near(out[i].translation, pose[i].translation, 1e-5f);
        expect_vec3_near(out[i].scale, pose[i].scale, 1e-5f);
        EXPECT_NEAR(rotation_between(out[i].rotation, pose[i].rotation), 0.0, 1e-5) << "joint " << i;
      }
    }
  }
}

TEST(Additive, ModelSpaceDeltaTurnsInModelSpace) {
  // Reference: identity; pose: joint 0 turned 30 deg about z, joint 1 20 deg about y (local).
  const std::vector<JointIndex> parents = {kNoJoint, 0};
  std::vector<Transform> ref(2), pose(2), base(2), add(2), out(2);
  pose[0].rotation = axis_angle(30 * kDeg, 0, 0, 1);
  pose[1].rotation = axis_angle(20 * kDeg, 0, 1, 0);
  base[0].rotation = axis_angle(90 * kDeg, 1, 0, 0);
  std::vector<glm::quat> scratch(additive_scratch_size(2));
  make_additive(parents, pose, ref, AdditiveSpace::kModel, add, scratch);
  // Model deltas: joint 0 30z, joint 1 30z * 20y.
  EXPECT_NEAR(rotation_between(add[1].rotation, pose[0].rotation * pose[1].rotation), 0.0, 1e-6);
  apply_additive(parents, base, add, 1.0f, AdditiveSpace::kModel, out, {}, scratch);
  // Joint 0: 30z * 90x. Joint 1: its model rotation 30z*20y*90x under a parent at 30z*90x, so its
  // local rotation is 90x^-1 * 20y * 90x = 20 deg about -z.
  EXPECT_NEAR(rotation_between(out[0].rotation, pose[0].rotation * base[0].rotation), 0.0, 1e-6);
  EXPECT_NEAR(rotation_between(out[1].rotation, axis_angle(-20 * kDeg, 0, 0, 1)), 0.0, 1e-6);
  // The local-space additive puts the same delta on the right instead: joint 1 turns about y.
  make_additive(parents, pose, ref, AdditiveSpace::kLocal, add);
  apply_additive(parents, base, add, 1.0f, AdditiveSpace::kLocal, out);
  EXPECT_NEAR(rotation_between(out[0].rotation, base[0].rotation * pose[0].rotation), 0.0, 1e-6);
  EXPECT_NEAR(rotation_between(out[1].rotation, axis_angle(20 * kDeg, 0, 1, 0)), 0.0, 1e-6);
}

TEST(Additive, ModelSpaceHalfWeightTurnsHalfTheModelAngle) {
  const std::vector<JointIndex> parents = {kNoJoint};
  std::vector<Transform> ref(1), pose(1), base(1), add(1), out(1);
  pose[0].rotation = axis_angle(80 * kDeg, 0, 0, 1);
  base[0].rotation = axis_angle(90 * kDeg, 1, 0, 0);
  std::vector<glm::quat> scratch(additive_scratch_size(1));
  make_additive(parents, pose, ref, AdditiveSpace::kModel, add, scratch);
  apply_additive(parents, base, add, 0.5f, AdditiveSpace::kModel, out, {}, scratch);
  EXPECT_NEAR(rotation_between(out[0].rotation, axis_angle(40 * kDeg, 0, 0, 1) * base[0].rotation), 0.0, 1e-6);
}

}  // namespace
}  // namespace sinew
