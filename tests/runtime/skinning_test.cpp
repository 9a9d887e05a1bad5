#include <gtest/gtest.h>

#include <random>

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

TEST(Skinning, PaletteMatchesTheMatrixProductForEveryJointAndAnyInverseBind) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  auto random_matrix = [&] {
    glm::mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = u(rng);
    return m;
  };
  Skin skin;
  std::vector<glm::mat4> model(9);
  for (glm::mat4& m : model) m = random_matrix();
  for (JointIndex j : {8, 0, 3, 3, 5}) {
    skin.joints.push_back(j);
    skin.inverse_bind.push_back(random_matrix());  // not affine: every element matters
  }
  std::vector<glm::mat4> palette(skin.joints.size());
  compute_skinning_palette(skin, model, palette);
  for (std::size_t k = 0; k < palette.size(); ++k) {
    const glm::mat4 expected = model[static_cast<std::size_t>(skin.joints[k])] * skin.inverse_bind[k];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(palette[k][c][r], expected[c][r], 1e-5f) << k << " [" << c << "][" << r << "]";
  }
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
