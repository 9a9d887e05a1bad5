#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sinew/runtime/bone_mask.hpp"

namespace sinew {
namespace {

// hips(0) -> spine(1) -> chest(2) -> neck(3) -> head(4); chest -> arm(5) -> hand(6); hips -> leg(7)
Skeleton upper_body_skeleton() {
  auto s = Skeleton::create({kNoJoint, 0, 1, 2, 3, 2, 5, 0},
                            {"hips", "spine", "chest", "neck", "head", "arm", "hand", "leg"},
                            std::vector<Transform>(8));
  EXPECT_TRUE(s.ok());
  return std::move(s).value();
}

TEST(BoneMask, UnknownBranchRootIsAnErrorNamingIt) {
  const auto mask = make_branch_mask(upper_body_skeleton(), "Abdomen", 0);
  ASSERT_FALSE(mask.ok());
  EXPECT_NE(mask.error().message.find("'Abdomen'"), std::string::npos) << mask.error().message;
}

TEST(BoneMask, NegativeBlendDepthIsAnError) {
  const auto mask = make_branch_mask(upper_body_skeleton(), "spine", -1);
  ASSERT_FALSE(mask.ok());
  EXPECT_NE(mask.error().message.find("blend_depth"), std::string::npos) << mask.error().message;
}

TEST(BoneMask, WeightListErrorsNameTheJoint) {
  const Skeleton s = upper_body_skeleton();
  const std::vector<JointWeight> unknown = {{"head", 1.0f}, {"tail", 0.5f}};
  auto m = make_weight_list_mask(s, unknown);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("'tail' not found"), std::string::npos) << m.error().message;

  const std::vector<JointWeight> twice = {{"head", 1.0f}, {"head", 0.5f}};
  m = make_weight_list_mask(s, twice);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("'head' listed twice"), std::string::npos) << m.error().message;

  const std::vector<JointWeight> too_big = {{"neck", 1.5f}};
  m = make_weight_list_mask(s, too_big);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("of joint 'neck' outside [0, 1]"), std::string::npos) << m.error().message;

  const std::vector<JointWeight> nan = {{"arm", std::numeric_limits<float>::quiet_NaN()}};
  m = make_weight_list_mask(s, nan);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("'arm'"), std::string::npos) << m.error().message;
}

TEST(BoneMask, CombiningMasksOfDifferentSizesIsAnError) {
  const auto m = combine_masks(BoneMask{{1, 0}}, BoneMask{{1, 0, 1}}, MaskCombine::kUnion);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("2 joints with one of 3"), std::string::npos) << m.error().message;
}

TEST(BoneMask, BranchWithoutFalloffIsOneOnTheSubtreeOnly) {
  const auto m = make_branch_mask(upper_body_skeleton(), "chest", 0);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const std::vector<float> expected = {0, 0, 1, 1, 1, 1, 1, 0};
  EXPECT_EQ(m->weights, expected);
}

TEST(BoneMask, BlendDepthRampsByLevelBelowTheRoot) {
  // w(k) = min(1, (k + 1) / (depth + 1)) with depth 2: spine k=0 1/3, chest k=1 2/3, then 1.
  const auto m = make_branch_mask(upper_body_skeleton(), "spine", 2);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const std::vector<float> expected = {0, 1.0f / 3, 2.0f / 3, 1, 1, 1, 1, 0};
  ASSERT_EQ(m->weights.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(m->weights[i], expected[i]) << "joint " << i;

  // Depth 4 from hips: levels hips 0, spine/leg 1, chest 2, neck/arm 3, head/hand 4 -> (k+1)/5.
  const auto deep = make_branch_mask(upper_body_skeleton(), "hips", 4);
  ASSERT_TRUE(deep.ok());
  const std::vector<float> deep_expected = {0.2f, 0.4f, 0.6f, 0.8f, 1.0f, 0.8f, 1.0f, 0.4f};
  for (std::size_t i = 0; i < deep_expected.size(); ++i)
    EXPECT_FLOAT_EQ(deep->weights[i], deep_expected[i]) << "joint " << i;
}

TEST(BoneMask, WeightListSetsListedJointsAndTheDefault) {
  const std::vector<JointWeight> entries = {{"head", 1.0f}, {"neck", 0.5f}};
  const auto m = make_weight_list_mask(upper_body_skeleton(), entries, 0.25f);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const std::vector<float> expected = {0.25f, 0.25f, 0.25f, 0.5f, 1.0f, 0.25f, 0.25f, 0.25f};
  EXPECT_EQ(m->weights, expected);
}

TEST(BoneMask, CombineRules) {
  const BoneMask a{{0.0f, 0.5f, 1.0f, 0.8f}};
  const BoneMask b{{1.0f, 0.25f, 0.5f, 0.0f}};
  EXPECT_EQ(combine_masks(a, b, MaskCombine::kUnion)->weights, (std::vector<float>{1.0f, 0.5f, 1.0f, 0.8f}));
  EXPECT_EQ(combine_masks(a, b, MaskCombine::kIntersection)->weights, (std::vector<float>{0.0f, 0.25f, 0.5f, 0.0f}));
  EXPECT_EQ(combine_masks(a, b, MaskCombine::kSubtract)->weights, (std::vector<float>{0.0f, 0.375f, 0.5f, 0.8f}));
  EXPECT_EQ(combine_masks(a, b, MaskCombine::kMultiply)->weights, (std::vector<float>{0.0f, 0.125f, 0.5f, 0.0f}));
}

TEST(BoneMask, UpperBodyMinusArmLeavesTheArmOut) {
  const Skeleton s = upper_body_skeleton();
  const auto upper = make_branch_mask(s, "spine", 0);
  const auto arm = make_branch_mask(s, "arm", 0);
  ASSERT_TRUE(upper.ok() && arm.ok());
  const auto m = combine_masks(*upper, *arm, MaskCombine::kSubtract);
  EXPECT_EQ(m->weights, (std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0}));
}

}  // namespace
}  // namespace sinew
