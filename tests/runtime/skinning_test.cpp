#include <gtest/gtest.h>

#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skin.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::kFloatTol;

TEST(Skinning, PaletteIsModelTimesInverseBind) {
  Skin skin;
  skin.joints = {1};
  glm::mat4 ib(1.0f);
  ib[3] = glm::vec4(0, -1, 0, 1);
  skin.inverse_bind = {ib};
  std::vector<glm::mat4> model(2, glm::mat4(1.0f));
  model[1][3] = glm::vec4(5, 1, 0, 1);
  std::vector<glm::mat4> palette(1);
  compute_skinning_palette(skin, model, palette);
  EXPECT_EQ(palette[0][3], glm::vec4(5, 0, 0, 1));
}

TEST(Skinning, WeightsBlendPalettesOverAllInfluenceSets) {
  std::vector<glm::mat4> palette(3, glm::mat4(1.0f));
  palette[1][3] = glm::vec4(2, 0, 0, 1);
  palette[2][3] = glm::vec4(0, 4, 0, 1);
  std::vector<InfluenceSet> sets(2);
  sets[0].joints = {glm::u16vec4(0, 1, 0, 0)};
  sets[0].weights = {glm::vec4(0.25f, 0.25f, 0, 0)};
  sets[1].joints = {glm::u16vec4(2, 0, 0, 0)};  // JOINTS_1: influences 5..8
  sets[1].weights = {glm::vec4(0.5f, 0, 0, 0)};
  const std::vector<glm::vec3> pos = {glm::vec3(1, 1, 1)};
  std::vector<glm::vec3> out(1);
  skin_vertices(pos, {}, sets, palette, out, {});
  EXPECT_NEAR(out[0].x, 1.0f + 0.25f * 2, kFloatTol);
  EXPECT_NEAR(out[0].y, 1.0f + 0.5f * 4, kFloatTol);
  EXPECT_NEAR(out[0].z, 1.0f, kFloatTol);
}

TEST(Skinning, StrongestFourRenormalises) {
  std::vector<InfluenceSet> sets(2);
  sets[0].joints = {glm::u16vec4(0, 1, 2, 3)};
  sets[0].weights = {glm::vec4(0.1f, 0.3f, 0.05f, 0.2f)};
  sets[1].joints = {glm::u16vec4(4, 5, 1, 7)};
  sets[1].weights = {glm::vec4(0.15f, 0.1f, 0.05f, 0.05f)};  // joint 1 appears twice: 0.35
  const InfluenceSet four = strongest_four_influences(sets, 1);
  // Kept: j1 0.35, j3 0.2, j4 0.15, then j0 or j5 at 0.1 (sum 0.8).
  EXPECT_EQ(four.joints[0][0], 1);
  EXPECT_NEAR(four.weights[0][0], 0.35f / 0.8f, kFloatTol);
  EXPECT_EQ(four.joints[0][1], 3);
  EXPECT_NEAR(four.weights[0].x + four.weights[0].y + four.weights[0].z + four.weights[0].w, 1.0f, kFloatTol);
}

}  // namespace
}  // namespace sinew
