#include <gtest/gtest.h>

#include <vector>

#include "sinew/runtime/bone_mask.hpp"
#include "sinew/runtime/layered_blend.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;
using test::kFloatTol;
using test::rotation_between;

constexpr float kDeg = static_cast<float>(test::kPi / 180.0);

glm::quat model_rotation(const glm::mat4& m) { return glm::normalize(glm::quat_cast(glm::mat3(m))); }

TEST(LayeredBlend, LocalLayerLerpsTranslationScaleAndRotationByMaskedWeight) {
  const std::vector<JointIndex> parents = {kNoJoint, 0};
  std::vector<Transform> base(2), layer(2), out(2);
  layer[0].translation = layer[1].translation = {2, 0, 0};
  layer[0].scale = layer[1].scale = {3, 3, 3};
  layer[0].rotation = layer[1].rotation = axis_angle(90 * kDeg, 0, 0, 1);
  const std::vector<float> mask = {0.0f, 1.0f};
  const PoseLayer layers[] = {{layer, 0.5f, mask}};
  layered_blend(parents, base, layers, out, {});
  // Joint 0 masked out: the base exactly.
  EXPECT_EQ(out[0].translation, glm::vec3(0));
  EXPECT_EQ(out[0].rotation, glm::quat(1, 0, 0, 0));
  // Joint 1 at weight 0.5: (1,0,0), scale 2, and nlerp halfway = 45 degrees about z.
  EXPECT_NEAR(out[1].translation.x, 1.0f, kFloatTol);
  EXPECT_NEAR(out[1].scale.y, 2.0f, kFloatTol);
  EXPECT_NEAR(rotation_between(out[1].rotation, axis_angle(45 * kDeg, 0, 0, 1)), 0.0, 1e-6);
}

TEST(LayeredBlend, LayersApplyInOrderOverTheResultSoFar) {
  const std::vector<JointIndex> parents = {kNoJoint};
  std::vector<Transform> base(1), a(1), b(1), out(1);
  a[0].translation = {4, 0, 0};
  b[0].translation = {10, 0, 0};
  const PoseLayer ab[] = {{a, 0.5f}, {b, 0.5f}};
  layered_blend(parents, base, ab, out, {});
  EXPECT_NEAR(out[0].translation.x, 6.0f, kFloatTol);  // 0 -> 2 -> 2 + 0.5 (10 - 2)
  const PoseLayer ba[] = {{b, 0.5f}, {a, 0.5f}};
  layered_blend(parents, base, ba, out, {});
  EXPECT_NEAR(out[0].translation.x, 4.5f, kFloatTol);  // 0 -> 5 -> 5 + 0.5 (4 - 5)
}

TEST(LayeredBlend, JointWeightIsClampedToOne) {
  const std::vector<JointIndex> parents = {kNoJoint};
  std::vector<Transform> base(1), layer(1), out(1);
  layer[0].translation = {4, 0, 0};
  const PoseLayer layers[] = {{layer, 3.0f}};
  layered_blend(parents, base, layers, out, {});
  EXPECT_EQ(out[0].translation.x, 4.0f);
}

TEST(LayeredBlend, RotationTakesTheShortWayWhateverTheLayerQuaternionSign) {
  const std::vector<JointIndex> parents = {kNoJoint};
  std::vector<Transform> base(1), layer(1), out(1);
  base[0].rotation = axis_angle(10 * kDeg, 0, 1, 0);
  layer[0].rotation = -axis_angle(50 * kDeg, 0, 1, 0);
  const PoseLayer layers[] = {{layer, 0.5f}};
  layered_blend(parents, base, layers, out, {});
  EXPECT_NEAR(rotation_between(out[0].rotation, axis_angle(30 * kDeg, 0, 1, 0)), 0.0, 1e-6);
}

// hips(0) -> spine(1) -> chest(2) -> head(3)
struct Spine {
  std::vector<JointIndex> parents = {kNoJoint, 0, 1, 2};
  std::vector<Transform> base = std::vector<Transform>(4);
  std::vector<Transform> layer = std::vector<Transform>(4);
  Spine() {
    for (int i = 1; i < 4; ++i) base[i].translation = layer[i].translation = {0, 0.3f, 0};
    base[1].rotation = axis_angle(30 * kDeg, 1, 0, 0);   // the locomotion bends the spine
    base[3].rotation = axis_angle(5 * kDeg, 0, 1, 0);
    layer[1].rotation = axis_angle(-20 * kDeg, 0, 0, 1);  // the layer's own spine
    layer[2].rotation = axis_angle(10 * kDeg, 0, 0, 1);
    layer[3].rotation = axis_angle(15 * kDeg, 1, 0, 0);
  }
};

TEST(LayeredBlend, ModelSpaceLayerKeepsItsOrientationWhileTheSpineBelowMoves) {
  Spine s;
  std::vector<float> mask(4);
  fill_branch_mask(s.parents, 2, 0, mask);  // chest and head
  std::vector<Transform> out(4);
  std::vector<glm::quat> scratch(layered_blend_scratch_size(4));
  const PoseLayer layers[] = {{s.layer, 1.0f, mask, LayerRotationSpace::kModel}};
  layered_blend(s.parents, s.base, layers, out, scratch);

  std::vector<glm::mat4> layer_model(4), out_model(4), base_model(4);
  local_to_model(s.parents, s.layer, layer_model);
  local_to_model(s.parents, out, out_model);
  local_to_model(s.parents, s.base, base_model);
  // Below the mask: the base's locals exactly.
  EXPECT_EQ(out[0].rotation, s.base[0].rotation);
  EXPECT_EQ(out[1].rotation, s.base[1].rotation);
  // Chest and head: the layer's model-space orientation, though the spine under them is the base's.
  for (int j : {2, 3})
    EXPECT_NEAR(rotation_between(model_rotation(out_model[j]), model_rotation(layer_model[j])), 0.0, 2e-6)
        << "joint " << j;
  // Hand-computed chest local: spine_base_model^-1 * (layer spine * layer chest).
  const glm::quat expected_chest = glm::inverse(s.base[1].rotation) * (s.layer[1].rotation * s.layer[2].rotation);
  EXPECT_NEAR(rotation_between(out[2].rotation, expected_chest), 0.0, 2e-6);
  // Translations stay local: the chest sits where the base spine puts it.
  EXPECT_NEAR(glm::length(glm::vec3(out_model[2][3]) - glm::vec3(base_model[2][3])), 0.0f, kFloatTol);

  // The same layer in local space gives a different chest orientation (base spine * layer chest).
  const PoseLayer local_layers[] = {{s.layer, 1.0f, mask, LayerRotationSpace::kLocal}};
  layered_blend(s.parents, s.base, local_layers, out, scratch);
  local_to_model(s.parents, out, out_model);
  EXPECT_NEAR(rotation_between(model_rotation(out_model[2]), s.base[1].rotation * s.layer[2].rotation), 0.0, 2e-6);
  EXPECT_GT(rotation_between(model_rotation(out_model[2]), model_rotation(layer_model[2])), 0.3);
}

TEST(LayeredBlend, ModelSpacePartialWeightNlerpsModelRotations) {
  Spine s;
  const std::vector<float> mask = {0, 0, 0.5f, 0};  // the chest only, half
  std::vector<Transform> out(4);
  std::vector<glm::quat> scratch(layered_blend_scratch_size(4));
  const PoseLayer layers[] = {{s.layer, 1.0f, mask, LayerRotationSpace::kModel}};
  layered_blend(s.parents, s.base, layers, out, scratch);
  // R_keep = base spine (30 x) * base chest (identity); R_layer = (-20 z) * (10 z) = -10 z.
  const glm::quat keep = s.base[1].rotation;
  const glm::quat lay = axis_angle(-10 * kDeg, 0, 0, 1);
  const glm::quat mid = glm::normalize(glm::quat(0.5f * (keep.w + lay.w), 0.5f * (keep.x + lay.x),
                                                 0.5f * (keep.y + lay.y), 0.5f * (keep.z + lay.z)));
  EXPECT_NEAR(rotation_between(out[2].rotation, glm::inverse(keep) * mid), 0.0, 2e-6);
  // The head (weight 0) keeps its local rotation under the moved chest.
  EXPECT_EQ(out[3].rotation, s.base[3].rotation);
}

TEST(LayeredBlend, OutMayAliasBase) {
  Spine s;
  std::vector<Transform> expected(4);
  std::vector<glm::quat> scratch(layered_blend_scratch_size(4));
  const PoseLayer layers[] = {{s.layer, 0.7f, {}, LayerRotationSpace::kModel}};
  layered_blend(s.parents, s.base, layers, expected, scratch);
  layered_blend(s.parents, s.base, layers, s.base, scratch);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(rotation_between(s.base[j].rotation, expected[j].rotation), 0.0, 1e-7);
}

}  // namespace
}  // namespace sinew
