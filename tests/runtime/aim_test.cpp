#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sinew/runtime/aim.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;
using test::rotation_between;

constexpr float kDeg = static_cast<float>(test::kPi / 180.0);
constexpr float kDirTol = 1e-5f;  // unit directions, componentwise

glm::vec3 pos(const glm::mat4& m) { return glm::vec3(m[3]); }
glm::vec3 axis_z(const glm::mat4& m) { return glm::normalize(glm::vec3(m[2])); }
double angle(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(glm::dvec3(a), glm::dvec3(b))), glm::dot(glm::dvec3(a), glm::dvec3(b)));
}

// hips(0) at (0,1,0) -> neck(1) 0.4 up -> head(2) 0.2 up; the head looks along its +z.
struct Body {
  std::vector<JointIndex> parents = {kNoJoint, 0, 1};
  std::vector<Transform> local = std::vector<Transform>(3);
  std::vector<glm::mat4> model = std::vector<glm::mat4>(3);
  Body() {
    local[0].translation = {0, 1, 0};
    local[1].translation = {0, 0.4f, 0};
    local[2].translation = {0, 0.2f, 0};
    update();
  }
  void update() { local_to_model(parents, local, model); }
};

TEST(Aim, ChainByNamesIsCheckedAndErrorsNameTheJoint) {
  auto skeleton = Skeleton::create({kNoJoint, 0, 1, 0}, {"hips", "neck", "head", "leg"}, std::vector<Transform>(4));
  ASSERT_TRUE(skeleton.ok());
  const std::vector<std::string> good = {"hips", "head"};
  const auto ok = make_aim_chain(*skeleton, good);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(*ok, (std::vector<JointIndex>{0, 2}));
  const std::vector<std::string> not_below = {"leg", "head"};
  auto bad = make_aim_chain(*skeleton, not_below);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "aim: joint 'head' is not below 'leg'");
  const std::vector<std::string> unknown = {"hips", "eye"};
  bad = make_aim_chain(*skeleton, unknown);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "aim: joint 'eye' not found in the skeleton");
  EXPECT_FALSE(make_aim_chain(*skeleton, {}).ok());
}

TEST(Aim, SingleJointTurnsItsAxisOntoTheTarget) {
  Body b;
  const JointIndex head[] = {2};
  const auto r = solve_aim({head}, {1, 1.6f, 1}, {}, b.model, b.local);
  b.update();
  EXPECT_NEAR(angle(axis_z(b.model[2]), glm::normalize(glm::vec3(1, 0, 1))), 0.0, kDirTol);
  EXPECT_NEAR(rotation_between(b.local[2].rotation, axis_angle(45 * kDeg, 0, 1, 0)), 0.0, 2e-6);
  EXPECT_NEAR(r.angle_from_input_rad, 45 * kDeg, 1e-5f);
  EXPECT_FALSE(r.limited);
}

TEST(Aim, ConeLimitsTheAngleFromTheInputDirection) {
  Body b;
  const JointIndex head[] = {2};
  AimSettings s;
  s.max_angle_rad = 30 * kDeg;
  const auto r = solve_aim({head}, {5, 1.6f, 0}, s, b.model, b.local);  // 90 deg to the side
  b.update();
  EXPECT_TRUE(r.limited);
  EXPECT_NEAR(angle(axis_z(b.model[2]), glm::vec3(std::sin(30 * kDeg), 0, std::cos(30 * kDeg))), 0.0, kDirTol);
  EXPECT_NEAR(r.angle_from_input_rad, 30 * kDeg, 1e-5f);
}

TEST(Aim, WeightTurnsThatFractionOfTheLimitedAngle) {
  Body b;
  const JointIndex head[] = {2};
  AimSettings s;
  s.weight = 0.5f;
  s.max_angle_rad = 60 * kDeg;
  solve_aim({head}, {-5, 1.6f, 0}, s, b.model, b.local);  // 90 deg, limited to 60, half: 30
  b.update();
  EXPECT_NEAR(rotation_between(b.local[2].rotation, axis_angle(-30 * kDeg, 0, 1, 0)), 0.0, 2e-6);
}

TEST(Aim, ChainSharesTheTurnAndTheLastJointAimsExactly) {
  Body b;
  const JointIndex joints[] = {0, 1, 2};
  const float shares[] = {1, 1, 2};
  // A far target: the turns split as the shares, 1/4, 1/4, 1/2 of 40 degrees.
  const glm::vec3 far(1000 * std::sin(40 * kDeg), 1.6f, 1000 * std::cos(40 * kDeg));
  solve_aim({joints, shares}, far, {}, b.model, b.local);
  b.update();
  EXPECT_NEAR(rotation_between(b.local[0].rotation, glm::quat(1, 0, 0, 0)), 10 * kDeg, 1e-3);
  EXPECT_NEAR(rotation_between(b.local[1].rotation, glm::quat(1, 0, 0, 0)), 10 * kDeg, 1e-3);
  EXPECT_NEAR(rotation_between(b.local[2].rotation, glm::quat(1, 0, 0, 0)), 20 * kDeg, 1e-3);
  EXPECT_NEAR(angle(axis_z(b.model[2]), glm::normalize(far - pos(b.model[2]))), 0.0, kDirTol);

  // A near target off the axes: whatever the parents' turns did to the head's position, it aims at it.
  Body c;
  const glm::vec3 near(0.3f, 2.0f, 0.4f);
  solve_aim({joints, shares}, near, {}, c.model, c.local);
  c.update();
  EXPECT_NEAR(angle(axis_z(c.model[2]), glm::normalize(near - pos(c.model[2]))), 0.0, kDirTol);
}

TEST(Aim, RandomTargetsStayInsideTheConeAlongAChain) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  const JointIndex joints[] = {0, 1, 2};
  const float shares[] = {0.2f, 0.3f, 0.5f};
  AimSettings s;
  s.max_angle_rad = 50 * kDeg;
  for (int trial = 0; trial < 300; ++trial) {
    Body b;
    b.local[1].rotation = glm::normalize(glm::quat(1, 0.3f * u(rng), 0.3f * u(rng), 0.3f * u(rng)));
    b.update();
    const glm::vec3 input_dir = axis_z(b.model[2]);
    const glm::vec3 target(u(rng), 1.6f + u(rng), u(rng));
    const auto r = solve_aim({joints, shares}, target, s, b.model, b.local);
    b.update();
    const glm::vec3 out_dir = axis_z(b.model[2]);
    ASSERT_LE(angle(out_dir, input_dir), s.max_angle_rad + 1e-5) << "trial " << trial;
    if (!r.limited) {
      ASSERT_NEAR(angle(out_dir, glm::normalize(target - pos(b.model[2]))), 0.0, 1e-4) << trial;
    }
    ASSERT_NEAR(glm::length(out_dir - r.aim_direction_model), 0.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace sinew
