// CrowdRenderer against the Renderer: a crowd of Foxes (each in its own pose, at its own place)
// drawn with one instanced draw per submesh gives the picture of N separate draw_model calls
// (no pixel differs by more than 1); wrong palette sizes and rigid meshes behave as documented.
// (Batching beyond GL_MAX_TEXTURE_BUFFER_SIZE is not exercised: llvmpipe's limit is far above
// any crowd a test can draw.)
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "headless_gl.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/render/bounds.hpp"
#include "sinew/render/camera.hpp"
#include "sinew/render/crowd_renderer.hpp"
#include "sinew/render/image_file.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"
#include "test_character.hpp"

namespace sinew::render::test {
namespace {

const Asset& fox() {
  static const Asset* loaded = [] {
    auto asset = import_asset(std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb");
    if (!asset) throw std::runtime_error(asset.error().message);
    return new Asset(std::move(asset).value());
  }();
  return *loaded;
}

ModelDesc fox_desc() { return {&fox().skeleton, fox().skins, fox().meshes, fox().materials, fox().images}; }

// Instance i: the Run clip at 0.07 i seconds, on a grid `spacing` apart, turned by 25 i degrees.
struct CrowdPose {
  std::vector<glm::mat4> model_from_joint;
  std::vector<glm::mat4> palette;  // the one skin's
  glm::mat4 world_from_model{1.0f};
};

std::vector<CrowdPose> make_crowd(std::size_t count, float spacing) {
  const Asset& a = fox();
  const Clip& run = a.clips[*a.find_clip("Run")];
  const std::size_t side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
  std::vector<CrowdPose> crowd(count);
  std::vector<Transform> local(a.skeleton.joint_count());
  for (std::size_t i = 0; i < count; ++i) {
    SamplingCache cache(run);
    sample_clip(run, a.skeleton.rest_local(), 0.07f * static_cast<float>(i), cache, local);
    crowd[i].model_from_joint.resize(a.skeleton.joint_count());
    local_to_model(a.skeleton.parents(), local, crowd[i].model_from_joint);
    crowd[i].palette.resize(a.skins[0].joints.size());
    compute_skinning_palette(a.skins[0], crowd[i].model_from_joint, crowd[i].palette);
    const glm::vec3 at{spacing * static_cast<float>(i % side), 0.0f, -spacing * static_cast<float>(i / side)};
    crowd[i].world_from_model =
        glm::rotate(glm::translate(glm::mat4(1.0f), at), glm::radians(25.0f * static_cast<float>(i)), glm::vec3(0, 1, 0));
  }
  return crowd;
}

glm::mat4 camera_on(const std::vector<CrowdPose>& crowd, float aspect) {
  Bounds all;
  for (const CrowdPose& p : crowd) {
    const Bounds b = posed_bounds(fox_desc(), p.model_from_joint);
    for (int c = 0; c < 8; ++c) {
      const glm::vec3 corner{(c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z};
      all.extend(glm::vec3(p.world_from_model * glm::vec4(corner, 1.0f)));
    }
  }
  return frame_bounds(all, aspect, 20.0f, 25.0f).clip_from_world(aspect);
}

class CrowdRenderTest : public HeadlessGlTest {};

constexpr int kWidth = 480;
constexpr int kHeight = 320;

Image draw_separately(Renderer& renderer, RenderModel& model, const std::vector<CrowdPose>& crowd,
                      const glm::mat4& clip_from_world, const OffscreenTarget& target) {
  target.bind();
  renderer.begin_frame(kWidth, kHeight, clip_from_world);
  for (const CrowdPose& p : crowd) {
    const std::span<const glm::mat4> palettes[] = {p.palette};
    renderer.draw_model(model, p.model_from_joint, palettes, p.world_from_model);
  }
  return target.read_pixels();
}

TEST_F(CrowdRenderTest, InstancedFoxCrowdEqualsSeparateDraws) {
  Renderer renderer = make_renderer();
  RenderModel model = renderer.upload(fox_desc());
  auto crowd_renderer = CrowdRenderer::create();
  ASSERT_TRUE(crowd_renderer.ok()) << crowd_renderer.error().message;
  const std::vector<CrowdPose> crowd = make_crowd(25, 120.0f);
  const glm::mat4 clip_from_world = camera_on(crowd, static_cast<float>(kWidth) / kHeight);
  auto target = OffscreenTarget::create(kWidth, kHeight, 1);
  ASSERT_TRUE(target.ok()) << target.error().message;

  const Image separate = draw_separately(renderer, model, crowd, clip_from_world, *target);
  EXPECT_EQ(renderer.stats().draw_calls, crowd.size() * model.draw_count());

  target->bind();
  renderer.begin_frame(kWidth, kHeight, clip_from_world);
  crowd_renderer->begin(model);
  for (const CrowdPose& p : crowd) ASSERT_TRUE(crowd_renderer->add(p.world_from_model, p.palette));
  crowd_renderer->draw(clip_from_world);
  const Image instanced = target->read_pixels();
  EXPECT_EQ(crowd_renderer->stats().instances, crowd.size());
  EXPECT_EQ(crowd_renderer->stats().draw_calls, model.draw_count());  // one per submesh, not per fox
  EXPECT_EQ(crowd_renderer->stats().buffer_uploads, 1u);
  EXPECT_EQ(crowd_renderer->stats().skipped_meshes, 0u);

  // Something was drawn (the foxes cover a good part of the frame), and the same thing.
  const std::size_t covered = count_pixels_unlike(separate, corner_color(separate));
  EXPECT_GT(covered, static_cast<std::size_t>(kWidth * kHeight / 20));
  const ImageDifference difference = compare_images(separate, instanced, 1);
  EXPECT_TRUE(difference.same_size);
  EXPECT_LE(difference.differing_pixels, 0u) << "max channel delta " << difference.max_channel_delta;

  // A crowd whose poses differ from the separate draws' does not match (the test can fail).
  crowd_renderer->begin(model);
  for (std::size_t i = 0; i < crowd.size(); ++i) {
    ASSERT_TRUE(crowd_renderer->add(crowd[i].world_from_model, crowd[(i + 1) % crowd.size()].palette));
  }
  target->bind();
  renderer.begin_frame(kWidth, kHeight, clip_from_world);
  crowd_renderer->draw(clip_from_world);
  EXPECT_GT(compare_images(separate, target->read_pixels(), 1).differing_pixels, 500u);
}

TEST_F(CrowdRenderTest, WrongPaletteSizeIsRefusedAndRigidMeshesAreSkipped) {
  Renderer renderer = make_renderer();
  RenderModel model = renderer.upload(fox_desc());
  auto crowd = CrowdRenderer::create();
  ASSERT_TRUE(crowd.ok());
  crowd->begin(model);
  std::vector<glm::mat4> short_palette(fox().skins[0].joints.size() - 1);
  EXPECT_FALSE(crowd->add(glm::mat4(1.0f), short_palette));
  EXPECT_EQ(crowd->instance_count(), 0u);

  const TestCharacter box = make_rigid_box_character(1);
  RenderModel box_model = renderer.upload(box.desc());
  crowd->begin(box_model);
  EXPECT_TRUE(crowd->add(glm::mat4(1.0f), {}));  // no skins: no palettes
  auto target = OffscreenTarget::create(64, 64, 1);
  ASSERT_TRUE(target.ok());
  target->bind();
  renderer.begin_frame(64, 64, glm::mat4(1.0f));
  crowd->draw(glm::mat4(1.0f));
  EXPECT_EQ(crowd->stats().skipped_meshes, 1u);
  EXPECT_EQ(crowd->stats().draw_calls, 0u);
}

}  // namespace
}  // namespace sinew::render::test
