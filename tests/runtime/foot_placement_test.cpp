#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sinew/runtime/foot_placement.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;
using test::rotation_between;

constexpr float kDeg = static_cast<float>(test::kPi / 180.0);
constexpr float kReachTol = 1e-4f;

glm::vec3 pos(const glm::mat4& m) { return glm::vec3(m[3]); }
glm::quat rot(const glm::mat4& m) { return glm::normalize(glm::quat_cast(glm::mat3(m))); }

// pelvis(0) -> left hip(1) -> knee(2) -> ankle(3); pelvis -> right hip(4) -> knee(5) -> ankle(6).
// Knees slightly bent; the pelvis height puts both ankles 0.1 m above the floor y = 0, the sole on it.
struct Legs {
  std::vector<JointIndex> parents = {kNoJoint, 0, 1, 2, 0, 4, 5};
  std::vector<Transform> local = std::vector<Transform>(7);
  std::vector<glm::mat4> model = std::vector<glm::mat4>(7);
  std::vector<FootLeg> legs;
  Legs() {
    local[0].translation = {0, 1, 0};
    for (int side = 0; side < 2; ++side) {
      const int hip = 1 + 3 * side;
      local[hip].translation = {side == 0 ? 0.1f : -0.1f, 0, 0};
      local[hip].rotation = axis_angle(-0.15f, 1, 0, 0);
      local[hip + 1].translation = {0, -0.45f, 0};
      local[hip + 1].rotation = axis_angle(0.3f, 1, 0, 0);
      local[hip + 2].translation = {0, -0.45f, 0};
      local[hip + 2].rotation = axis_angle(-0.15f, 1, 0, 0);  // foot flat again
      FootLeg leg;
      leg.chain = {JointIndex(hip), JointIndex(hip + 1), JointIndex(hip + 2)};
      leg.ankle_height = 0.1f;
      leg.ik.bend = TwoBoneBend::kPlane;
      legs.push_back(leg);
    }
    update();
    local[0].translation.y += 0.1f - pos(model[3]).y;
    update();
  }
  void update() { local_to_model(parents, local, model); }
};

TEST(FootPlacement, StepAndSlopeLowerThePelvisAndPlantBothFeet) {
  Legs rig;
  const std::vector<glm::mat4> before = rig.model;
  const float slope = 20 * kDeg;
  const glm::vec3 slope_normal(0, std::cos(slope), std::sin(slope));
  const FootGround ground[] = {{0.2f, {0, 1, 0}}, {-0.15f, slope_normal}};  // left on a step, right down a slope
  FootPlacementSettings s;
  const auto r = place_feet(rig.parents, 0, rig.legs, ground, s, rig.local, rig.model);

  // Right ankle target height: ground + ankle_height / cos(slope); it needs the larger drop.
  const float right_target_y = -0.15f + 0.1f / std::cos(slope);
  const float drop = right_target_y - 0.1f;
  EXPECT_NEAR(r.pelvis_offset_model.y, drop, 1e-6f);
  EXPECT_NEAR(pos(rig.model[0]).y, pos(before[0]).y + drop, 1e-6f);
  // Ankles straight above where the animation had them, on the ground.
  const glm::vec3 left_expected(pos(before[3]).x, 0.3f, pos(before[3]).z);
  const glm::vec3 right_expected(pos(before[6]).x, right_target_y, pos(before[6]).z);
  EXPECT_NEAR(glm::length(pos(rig.model[3]) - left_expected), 0.0f, kReachTol);
  EXPECT_NEAR(glm::length(pos(rig.model[6]) - right_expected), 0.0f, kReachTol);
  // The right ankle is ankle_height from the slope's plane, measured along its normal.
  const glm::vec3 ground_point(pos(before[6]).x, -0.15f, pos(before[6]).z);
  EXPECT_NEAR(glm::dot(pos(rig.model[6]) - ground_point, slope_normal), 0.1f, kReachTol);
  // Soles: the left keeps its input orientation, the right is turned by the slope (20 deg about x).
  EXPECT_NEAR(rotation_between(rot(rig.model[3]), rot(before[3])), 0.0, 2e-6);
  EXPECT_NEAR(rotation_between(rot(rig.model[6]), axis_angle(slope, 1, 0, 0) * rot(before[6])), 0.0, 2e-6);
  // Bone lengths kept.
  for (int j : {2, 3, 5, 6})
    EXPECT_NEAR(glm::length(pos(rig.model[j]) - pos(rig.model[j - 1])), 0.45f, 1e-5f) << "joint " << j;
}

TEST(FootPlacement, PelvisNeverRisesAndItsDropIsLimited) {
  {
    Legs rig;
    const float pelvis_y = pos(rig.model[0]).y;
    const FootGround up_high[] = {{0.1f, {0, 1, 0}}, {0.05f, {0, 1, 0}}};
    const auto r = place_feet(rig.parents, 0, rig.legs, up_high, {}, rig.local, rig.model);
    EXPECT_EQ(r.pelvis_offset_model, glm::vec3(0));
    EXPECT_EQ(pos(rig.model[0]).y, pelvis_y);
    EXPECT_NEAR(pos(rig.model[3]).y, 0.2f, kReachTol);
    EXPECT_NEAR(pos(rig.model[6]).y, 0.15f, kReachTol);
  }
  {
    Legs rig;
    FootPlacementSettings s;
    s.max_pelvis_drop = 0.1f;
    const FootGround hole[] = {{0.0f, {0, 1, 0}}, {-0.4f, {0, 1, 0}}};
    const auto r = place_feet(rig.parents, 0, rig.legs, hole, s, rig.local, rig.model);
    EXPECT_NEAR(r.pelvis_offset_model.y, -0.1f, 1e-6f);
  }
}

TEST(FootPlacement, SteepNormalsAreClampedToTheSlopeLimit) {
  Legs rig;
  const std::vector<glm::mat4> before = rig.model;
  const glm::vec3 steep(0, std::cos(60 * kDeg), std::sin(60 * kDeg));
  const FootGround ground[] = {{0.0f, {0, 1, 0}}, {0.0f, steep}};
  FootPlacementSettings s;
  s.max_slope_rad = 30 * kDeg;
  place_feet(rig.parents, 0, rig.legs, ground, s, rig.local, rig.model);
  EXPECT_NEAR(rotation_between(rot(rig.model[6]), axis_angle(30 * kDeg, 1, 0, 0) * rot(before[6])), 0.0, 2e-6);
  EXPECT_NEAR(pos(rig.model[6]).y, 0.1f / std::cos(30 * kDeg), kReachTol);
}

TEST(FootPlacement, WeightZeroLeavesThePose) {
  Legs rig;
  const std::vector<Transform> input = rig.local;
  FootPlacementSettings s;
  s.weight = 0.0f;
  const FootGround ground[] = {{0.2f, {0, 1, 0}}, {-0.2f, glm::normalize(glm::vec3(0, 1, 0.3f))}};
  place_feet(rig.parents, 0, rig.legs, ground, s, rig.local, rig.model);
  for (std::size_t j = 0; j < input.size(); ++j) {
    EXPECT_NEAR(glm::length(rig.local[j].translation - input[j].translation), 0.0f, 1e-7f);
    EXPECT_NEAR(rotation_between(rig.local[j].rotation, input[j].rotation), 0.0, 1e-6) << "joint " << j;
  }
}

TEST(FootPlacement, LiftedFootKeepsItsLiftAndReleasesAlignment) {
  Legs rig;
  // The animation lifts the right foot 0.1 m (hip bends): the target keeps that lift above the ground.
  rig.local[4].rotation = axis_angle(-0.5f, 1, 0, 0);
  rig.local[5].rotation = axis_angle(0.9f, 1, 0, 0);
  rig.update();
  const std::vector<glm::mat4> before = rig.model;
  const float lift = pos(before[6]).y - 0.1f;
  ASSERT_GT(lift, 0.05f);
  FootPlacementSettings s;
  s.align_release_height = 2 * lift;  // half aligned
  const glm::vec3 n(0, std::cos(20 * kDeg), std::sin(20 * kDeg));
  const FootGround ground[] = {{0.0f, {0, 1, 0}}, {0.05f, n}};
  place_feet(rig.parents, 0, rig.legs, ground, s, rig.local, rig.model);
  EXPECT_NEAR(pos(rig.model[6]).y, 0.05f + lift + 0.1f / std::cos(20 * kDeg), kReachTol);
  EXPECT_NEAR(rotation_between(rot(rig.model[6]), axis_angle(10 * kDeg, 1, 0, 0) * rot(before[6])), 0.0, 2e-6);
}

}  // namespace
}  // namespace sinew
