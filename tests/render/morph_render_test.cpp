// Morph targets drawn (glTF 2.0 §3.7.2.2): the vertex shader's path against the CPU's, more
// non-zero weights than the shader takes, weights that change between draws, a rigid mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "headless_gl.hpp"
#include "pixel_count.hpp"
#include "sinew/render/bounds.hpp"
#include "sinew/render/image_file.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "test_character.hpp"

namespace sinew::render::test {
namespace {

constexpr double kMaxDifferingFraction = 0.005;  // as renderer_test's GPU vs CPU skinning
constexpr int kChannelTolerance = 1;

// A displacement of the chain's vertices: +X in proportion to their height, so the tube leans.
MorphTarget lean_target(const Mesh& mesh, float scale) {
  MorphTarget target;
  target.name = "lean";
  for (const glm::vec3& p : mesh.positions) target.position_deltas.push_back({scale * p.y, 0.0f, 0.0f});
  return target;
}

class MorphRenderTest : public HeadlessGlTest {
 protected:
  Image draw(Renderer& renderer, RenderModel& model, const TestCharacter& c, SkinningMode mode) {
    const auto pose = bent_chain_pose(c.skeleton, 15.0f);
    Shot shot;
    shot.draw.skinning = mode;
    // The same framing for every picture: the bounds of the rest pose widened by the lean.
    Bounds bounds = posed_bounds(c.desc(), pose);
    bounds.max.x += 2.0f;
    return render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  }
};

TEST_F(MorphRenderTest, GpuAndCpuMorphingDrawTheSamePictureAndTheWeightMatters) {
  Renderer renderer = make_renderer();
  TestCharacter c = make_chain_character(6, 0.5f, {0.2f, 0.6f, 0.3f, 1.0f});
  c.meshes[0].morph_targets = {lean_target(c.meshes[0], 0.5f)};
  c.meshes[0].morph_weights = {0.0f};
  RenderModel model = renderer.upload(c.desc());
  ASSERT_TRUE(model.meshes()[0].morph_texture) << "the displacements fit a texture buffer";
  const Image rest = draw(renderer, model, c, SkinningMode::kGpu);
  const float weight[] = {0.7f};
  model.set_morph_weights(0, weight);
  const Image gpu = draw(renderer, model, c, SkinningMode::kGpu);
  const Image cpu = draw(renderer, model, c, SkinningMode::kCpu);
  const ImageDifference same = compare_images(gpu, cpu, kChannelTolerance);
  EXPECT_LE(same.differing_fraction(), kMaxDifferingFraction) << same.max_channel_delta;
  EXPECT_GT(compare_images(rest, gpu, kChannelTolerance).differing_fraction(), 0.02) << "the lean must show";
  // Back to weight 0 after the CPU path rewrote the vertex buffer: the rest picture again.
  const float zero[] = {0.0f};
  model.set_morph_weights(0, zero);
  EXPECT_EQ(compare_images(rest, draw(renderer, model, c, SkinningMode::kGpu), 0).differing_pixels, 0u);
}

TEST_F(MorphRenderTest, MoreNonZeroWeightsThanTheShaderTakesAreMorphedOnTheCpu) {
  Renderer renderer = make_renderer();
  TestCharacter one = make_chain_character(6, 0.5f, {0.6f, 0.3f, 0.2f, 1.0f});
  TestCharacter forty = one;
  one.meshes[0].morph_targets = {lean_target(one.meshes[0], 0.4f)};
  one.meshes[0].morph_weights = {1.0f};
  // 40 targets, each a fortieth of the lean, all at weight 1: the same displacement in sum.
  forty.meshes[0].morph_targets.assign(40, lean_target(forty.meshes[0], 0.01f));
  forty.meshes[0].morph_weights.assign(40, 1.0f);
  RenderModel one_model = renderer.upload(one.desc());
  RenderModel forty_model = renderer.upload(forty.desc());
  const Image a = draw(renderer, one_model, one, SkinningMode::kGpu);
  const Image b = draw(renderer, forty_model, forty, SkinningMode::kGpu);
  const ImageDifference d = compare_images(a, b, kChannelTolerance);
  EXPECT_LE(d.differing_fraction(), kMaxDifferingFraction) << d.max_channel_delta;
}

TEST_F(MorphRenderTest, RigidMeshMorphsOnBothPaths) {
  Renderer renderer = make_renderer();
  TestCharacter c = make_rigid_box_character(1);
  MorphTarget squash;
  for (const glm::vec3& p : c.meshes[0].positions) squash.position_deltas.push_back({0.0f, -0.6f * p.y, 0.3f * p.x});
  c.meshes[0].morph_targets = {squash};
  c.meshes[0].morph_weights = {1.0f};
  RenderModel model = renderer.upload(c.desc());
  std::vector<glm::mat4> pose(c.skeleton.joint_count());
  local_to_model(c.skeleton.parents(), c.skeleton.rest_local(), pose);
  Shot shot;
  const Bounds bounds = posed_bounds(c.desc(), pose);
  const Image gpu = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  shot.draw.skinning = SkinningMode::kCpu;
  const Image cpu = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  const ImageDifference d = compare_images(gpu, cpu, kChannelTolerance);
  EXPECT_LE(d.differing_fraction(), kMaxDifferingFraction) << d.max_channel_delta;
  const float zero[] = {0.0f};
  model.set_morph_weights(0, zero);
  shot.draw.skinning = SkinningMode::kGpu;
  EXPECT_GT(compare_images(gpu, render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot), kChannelTolerance)
                .differing_fraction(),
            0.01);
}

}  // namespace
}  // namespace sinew::render::test
