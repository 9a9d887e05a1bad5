#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/two_bone_ik.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;

constexpr float kReachTol = 1e-4f;   // metres: end joint to target
constexpr float kLengthTol = 1e-5f;  // metres: bone lengths kept

glm::vec3 pos(const glm::mat4& m) { return glm::vec3(m[3]); }
glm::quat rotation_of(const glm::mat4& m) {
  return glm::quat_cast(glm::mat3(glm::normalize(glm::vec3(m[0])), glm::normalize(glm::vec3(m[1])), glm::normalize(glm::vec3(m[2]))));
}

// hip(0) at (0,1,0) -> knee(1) 0.5 below -> ankle(2) 0.5 below: a straight leg.
struct Leg {
  std::vector<JointIndex> parents = {kNoJoint, 0, 1};
  std::vector<Transform> local = std::vector<Transform>(3);
  std::vector<glm::mat4> model = std::vector<glm::mat4>(3);
  TwoBoneChain chain{0, 1, 2};
  Leg() {
    local[0].translation = {0, 1, 0};
    local[1].translation = {0, -0.5f, 0};
    local[2].translation = {0, -0.5f, 0};
    update();
  }
  void update() { local_to_model(parents, local, model); }
};

Skeleton named_leg() {
  // hip(0) -> knee(1) -> ankle(2); hip -> tail(3)
  auto s = Skeleton::create({kNoJoint, 0, 1, 0}, {"hip", "knee", "ankle", "tail"}, std::vector<Transform>(4));
  EXPECT_TRUE(s.ok());
  return std::move(s).value();
}

TEST(TwoBoneIk, ChainByNamesIsCheckedAndErrorsNameTheJoint) {
  const Skeleton s = named_leg();
  const auto ok = make_two_bone_chain(s, "hip", "knee", "ankle");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->root, 0);
  EXPECT_EQ(ok->mid, 1);
  EXPECT_EQ(ok->end, 2);
  auto bad = make_two_bone_chain(s, "hip", "kne", "ankle");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "two-bone IK: joint 'kne' not found in the skeleton");
  bad = make_two_bone_chain(s, "hip", "knee", "tail");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "two-bone IK: joint 'tail' is not below 'knee'");
  bad = make_two_bone_chain(s, "knee", "hip", "ankle");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "two-bone IK: joint 'hip' is not below 'knee'");
}

TEST(TwoBoneIk, StraightLegBendsTowardThePoleToTheHandComputedKnee) {
  Leg leg;
  TwoBoneIkSettings s;
  s.pole_model = {0, 0.5f, 1};
  const auto r = solve_two_bone_ik(leg.chain, {0, 0.4f, 0}, s, leg.model, leg.local);
  leg.update();
  // d = 0.6, a = b = 0.5: cos(root angle) = d / 2a = 0.6, so knee = hip + 0.5 (0.6 down + 0.8 forward).
  EXPECT_NEAR(glm::length(pos(leg.model[1]) - glm::vec3(0, 0.7f, 0.4f)), 0.0f, kReachTol);
  EXPECT_NEAR(glm::length(pos(leg.model[2]) - glm::vec3(0, 0.4f, 0)), 0.0f, kReachTol);
  EXPECT_NEAR(glm::length(r.end_model - glm::vec3(0, 0.4f, 0)), 0.0f, kReachTol);
  EXPECT_TRUE(r.reached);
  EXPECT_FLOAT_EQ(r.solved_distance, r.target_distance);
}

TEST(TwoBoneIk, WeightZeroLeavesThePoseAndHalfTurnsHalfway) {
  Leg leg;
  const std::vector<Transform> input = leg.local;
  TwoBoneIkSettings s;
  s.weight = 0.0f;
  solve_two_bone_ik(leg.chain, {0, 0.4f, 0.2f}, s, leg.model, leg.local);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(test::rotation_between(leg.local[j].rotation, input[j].rotation), 0.0, 1e-7);

  Leg full, half;
  s.weight = 1.0f;
  solve_two_bone_ik(full.chain, {0, 0.4f, 0.2f}, s, full.model, full.local);
  s.weight = 0.5f;
  solve_two_bone_ik(half.chain, {0, 0.4f, 0.2f}, s, half.model, half.local);
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR(test::rotation_between(half.local[j].rotation, glm::quat(1, 0, 0, 0)),
                0.5 * test::rotation_between(full.local[j].rotation, glm::quat(1, 0, 0, 0)), 1e-5);
}

TEST(TwoBoneIk, UnreachableTargetIsClampedToFullReachWithoutSoftLimit) {
  Leg leg;
  leg.local[1].rotation = axis_angle(0.5f, 1, 0, 0);  // start bent
  leg.update();
  const glm::vec3 target(0, -2, 1);
  const auto r = solve_two_bone_ik(leg.chain, target, {}, leg.model, leg.local);
  leg.update();
  const glm::vec3 dir = glm::normalize(target - glm::vec3(0, 1, 0));
  EXPECT_NEAR(glm::length(pos(leg.model[2]) - (glm::vec3(0, 1, 0) + dir * 1.0f)), 0.0f, kReachTol);
  EXPECT_FALSE(r.reached);
  EXPECT_FLOAT_EQ(r.solved_distance, 1.0f);
}

// d' = d_s + (L - d_s)(1 - exp(-(d - d_s)/(L - d_s))) above d_s = soft_start * L, computed in double.
double soft_reach(double d, double full, double soft_start) {
  const double ds = soft_start * full;
  return d <= ds ? d : ds + (full - ds) * (1.0 - std::exp(-(d - ds) / (full - ds)));
}

TEST(TwoBoneIk, SoftLimitFollowsItsCurveAndStaysShortOfFullReach) {
  for (const float d : {0.5f, 0.9f, 0.95f, 1.0f, 1.2f, 3.0f}) {
    const float got = two_bone_reach(d, 0.5f, 0.5f, 0.9f);
    EXPECT_NEAR(got, soft_reach(d, 1.0, 0.9), 1e-6) << "d = " << d;
    // Below full reach, short of float rounding (exp(-(d - d_s) / (L - d_s)) < 6e-8 from d = 2.7).
    if (d < 2.0f) {
      EXPECT_LT(got, 1.0f) << "d = " << d;
    }
    EXPECT_LE(got, 1.0f);
  }
  // C1 at the start of the curve: slope 1 on both sides.
  const float h = 1e-3f;
  EXPECT_NEAR((two_bone_reach(0.9f + h, 0.5f, 0.5f, 0.9f) - two_bone_reach(0.9f, 0.5f, 0.5f, 0.9f)) / h, 1.0f, 0.02f);
  // The whole chain with the soft limit: the ankle at the soft distance along the target direction.
  Leg leg;
  leg.local[1].rotation = axis_angle(0.5f, 1, 0, 0);
  leg.update();
  TwoBoneIkSettings s;
  s.soft_start = 0.9f;
  const glm::vec3 hip(0, 1, 0), target(0, 0.02f, 0.1f);
  const float d = glm::length(target - hip);
  solve_two_bone_ik(leg.chain, target, s, leg.model, leg.local);
  leg.update();
  EXPECT_NEAR(glm::length(pos(leg.model[2]) - (hip + glm::normalize(target - hip) * float(soft_reach(d, 1.0, 0.9)))),
              0.0f, kReachTol);
}

TEST(TwoBoneIk, TooCloseTargetIsClampedToTheShortestSpan) {
  // Upper 0.5, lower 0.3: the end can come no closer than 0.2 to the root.
  Leg leg;
  leg.local[2].translation = {0, -0.3f, 0};
  leg.local[1].rotation = axis_angle(0.3f, 1, 0, 0);
  leg.update();
  const auto r = solve_two_bone_ik(leg.chain, {0, 0.95f, 0}, {}, leg.model, leg.local);
  EXPECT_NEAR(r.solved_distance, 0.2f, 1e-6f);
  leg.update();
  EXPECT_NEAR(glm::length(pos(leg.model[2]) - glm::vec3(0, 0.8f, 0)), 0.0f, kReachTol);
}

TEST(TwoBoneIk, HingeModeTurnsTheMidJointOnlyAboutItsHinge) {
  Leg leg;
  leg.local[0].rotation = axis_angle(0.2f, 0, 1, 0);  // the leg turned a little about up
  leg.local[1].rotation = axis_angle(0.4f, 1, 0, 0);  // knee bent about its x
  leg.update();
  const glm::quat knee_before = leg.local[1].rotation;
  TwoBoneIkSettings s;
  s.bend = TwoBoneBend::kHinge;
  s.hinge_axis_mid = {1, 0, 0};
  const glm::vec3 target(0.1f, 0.3f, 0.15f);
  solve_two_bone_ik(leg.chain, target, s, leg.model, leg.local);
  leg.update();
  EXPECT_NEAR(glm::length(pos(leg.model[2]) - target), 0.0f, kReachTol);
  const glm::quat knee_turn = glm::inverse(knee_before) * leg.local[1].rotation;
  EXPECT_NEAR(std::abs(knee_turn.y), 0.0f, 1e-6f);
  EXPECT_NEAR(std::abs(knee_turn.z), 0.0f, 1e-6f);
  EXPECT_GT(std::abs(knee_turn.x), 0.01f);
}

TEST(TwoBoneIk, PlaneModeTurnsTheMidJointAboutTheInputPlaneNormal) {
  Leg leg;
  leg.local[1].rotation = axis_angle(0.4f, 1, 0, 0);  // bent in the y-z plane: normal +x
  leg.update();
  const glm::quat knee_before = leg.local[1].rotation;
  TwoBoneIkSettings s;
  s.bend = TwoBoneBend::kPlane;
  s.pole_model = {5, 0, 0};  // ignored by kPlane
  const glm::vec3 target(0.05f, 0.35f, -0.1f);
  solve_two_bone_ik(leg.chain, target, s, leg.model, leg.local);
  leg.update();
  EXPECT_NEAR(glm::length(pos(leg.model[2]) - target), 0.0f, kReachTol);
  const glm::quat knee_turn = glm::inverse(knee_before) * leg.local[1].rotation;
  EXPECT_NEAR(std::abs(knee_turn.y) + std::abs(knee_turn.z), 0.0f, 2e-6f);
  // The root swung the shortest way: the knee stays near the y-z plane (x small), not toward the pole.
  EXPECT_LT(std::abs(pos(leg.model[1]).x), 0.05f);
}

// kPlane with bend_side_model: the mid joint ends on that side of the line root -> target, in the
// input's plane, whichever side the input bent to; so a knee crossing straight does not flip.
TEST(TwoBoneIk, PlaneModeWithABendSideBendsAHyperextendedChainToThatSide) {
  const glm::vec3 target(0.0f, 0.25f, 0.0f);  // 0.75 below the hip: the leg must bend
  const auto knee_after = [&](float knee_rad, glm::vec3 side) {
    Leg leg;
    leg.local[1].rotation = axis_angle(knee_rad, 1, 0, 0);  // > 0: the knee ahead (+z) of hip -> ankle
    leg.update();
    TwoBoneIkSettings s;
    s.bend = TwoBoneBend::kPlane;
    s.bend_side_model = side;
    solve_two_bone_ik(leg.chain, target, s, leg.model, leg.local);
    leg.update();
    EXPECT_NEAR(glm::length(pos(leg.model[2]) - target), 0.0f, kReachTol) << knee_rad;
    return pos(leg.model[1]);
  };
  // The interior angle for 0.75 from bones of 0.5: the knee 0.5 sin(acos(0.75)) = 0.3307 off the line.
  const float offset = 0.5f * std::sin(std::acos(0.75f));
  for (const float knee_rad : {0.3f, 0.01f, -0.01f, -0.3f}) {
    const glm::vec3 forward = knee_after(knee_rad, {0, 0, 1});
    EXPECT_NEAR(forward.z, offset, 1e-5f) << knee_rad;
    EXPECT_NEAR(forward.x, 0.0f, 1e-6f) << knee_rad;  // in the input's plane (y-z)
    // Without a side, the input's side: a hyperextended knee bends backward.
    EXPECT_NEAR(knee_after(knee_rad, {0, 0, 0}).z, knee_rad > 0.0f ? offset : -offset, 1e-5f) << knee_rad;
  }
  // A side pointing backward bends backward.
  EXPECT_NEAR(knee_after(0.3f, {0, 0, -2}).z, -offset, 1e-5f);
}

TEST(TwoBoneIk, NonFiniteTargetLeavesThePose) {
  Leg leg;
  leg.local[1].rotation = axis_angle(0.4f, 1, 0, 0);
  leg.update();
  const std::vector<Transform> input = leg.local;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  solve_two_bone_ik(leg.chain, {nan, 0, 0}, {}, leg.model, leg.local);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(leg.local[j].rotation, input[j].rotation);
}

// Random chains: random bone directions and lengths, a twist joint between root and mid, random
// reachable targets and poles. The end reaches the target, the bones keep their lengths, the mid
// joint lies in the plane (root, target, pole) on the pole's side.
TEST(TwoBoneIk, RandomChainsReachReachableTargetsAndRespectThePole) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), len(0.1f, 1.0f), frac(0.05f, 0.95f);
  const std::vector<JointIndex> parents = {kNoJoint, 0, 1, 2, 3};  // base, root, twist, mid, end
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Transform> local(5);
    for (Transform& t : local) {
      t.rotation = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
      t.translation = glm::normalize(glm::vec3(u(rng), u(rng), u(rng))) * len(rng);
    }
    if (trial % 2 == 1) local[0].scale = glm::vec3(0.5f + 1.5f * frac(rng));  // a uniformly scaled ancestor
    std::vector<glm::mat4> model(5);
    local_to_model(parents, local, model);
    const glm::vec3 a = pos(model[1]), b = pos(model[3]), c = pos(model[4]);
    const float la = glm::length(b - a), lb = glm::length(c - b);
    const float lo = std::abs(la - lb), hi = la + lb;
    const float d = lo + (hi - lo) * frac(rng);
    const glm::vec3 target = a + glm::normalize(glm::vec3(u(rng), u(rng), u(rng))) * d;
    const glm::vec3 pole = a + glm::vec3(u(rng), u(rng), u(rng)) * 2.0f;
    const glm::vec3 dir = glm::normalize(target - a);
    const glm::vec3 pole_perp = (pole - a) - dir * glm::dot(pole - a, dir);
    if (glm::length(pole_perp) < 0.05f) continue;  // a pole on the line says nothing

    TwoBoneIkSettings s;
    s.pole_model = pole;
    const glm::quat end_before = rotation_of(model[4]);
    const auto r = solve_two_bone_ik(TwoBoneChain{1, 3, 4}, target, s, model, local);
    local_to_model(parents, local, model);
    const glm::vec3 a2 = pos(model[1]), b2 = pos(model[3]), c2 = pos(model[4]);
    // The end joint's model rotation before (end_rotation_input) and after (end_rotation_model).
    ASSERT_GT(std::abs(glm::dot(r.end_rotation_input, end_before)), 1.0f - 1e-6f) << "trial " << trial;
    ASSERT_GT(std::abs(glm::dot(r.end_rotation_model, rotation_of(model[4]))), 1.0f - 1e-5f) << "trial " << trial;
    ASSERT_NEAR(glm::length(c2 - target), 0.0f, kReachTol) << "trial " << trial;
    ASSERT_NEAR(glm::length(r.end_model - c2), 0.0f, kReachTol) << "trial " << trial;
    ASSERT_NEAR(glm::length(a2 - a), 0.0f, kLengthTol);
    ASSERT_NEAR(glm::length(b2 - a2), la, kLengthTol) << "trial " << trial;
    ASSERT_NEAR(glm::length(c2 - b2), lb, kLengthTol) << "trial " << trial;
    const glm::vec3 mid_perp = (b2 - a2) - dir * glm::dot(b2 - a2, dir);
    if (glm::length(mid_perp) > 1e-3f) {  // a nearly straight chain has no side
      const glm::vec3 plane_normal = glm::normalize(glm::cross(dir, pole_perp));
      ASSERT_NEAR(glm::dot(b2 - a2, plane_normal), 0.0f, 2e-5f) << "trial " << trial;
      ASSERT_GT(glm::dot(mid_perp, pole_perp), 0.0f) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
}

}  // namespace
}  // namespace sinew
