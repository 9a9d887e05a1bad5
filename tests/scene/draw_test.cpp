// draw_world on a headless GL context (EGL, no display): the same pixels as drawing each mesh
// component by hand with Renderer::draw_model; meshes without a RenderModel or hidden are skipped.
// Skipped where no headless context can be made: the rest of the scene tests need no GL at all.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "robot_support.hpp"
#include "sinew/render/camera.hpp"
#include "sinew/render/context.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/render/renderer.hpp"
#include "sinew/scene/draw.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

constexpr int kWidth_px = 160;
constexpr int kHeight_px = 120;

TEST(DrawWorld, SamePixelsAsDrawingEachMeshByHand) {
  auto context = render::HeadlessContext::create();
  if (!context) GTEST_SKIP() << "no headless GL context: " << context.error().message;
  ASSERT_TRUE(context->make_current());
  auto renderer = render::Renderer::create();
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  auto target = render::OffscreenTarget::create(kWidth_px, kHeight_px, 1);
  ASSERT_TRUE(target.ok()) << target.error().message;

  const Robot robot = load_robot();
  World world;
  std::vector<Character> robots;
  for (int i = 0; i < 3; ++i) {
    CharacterOptions options;
    options.world_from_actor.translation = {2.5f * static_cast<float>(i - 1), 0.0f, 0.0f};
    Result<Character> c = spawn_character(world, "robot", robot.assets(), robot.graph, options);
    ASSERT_TRUE(c.ok()) << c.error().message;
    robots.push_back(*c);
  }
  std::optional<render::RenderModel> gpu;
  gpu.emplace(renderer->upload(robots[0].mesh->model()));
  robots[0].mesh->set_render_model(&*gpu);
  robots[1].mesh->set_render_model(&*gpu);  // one upload serves every robot
  // robots[2] has none: not drawn.
  InputState keys;
  keys.forward = true;
  robots[1].input->set_state(keys);
  for (int frame = 0; frame < 40; ++frame) world.tick(1.0 / 30.0);

  render::OrbitCamera camera;
  camera.target_world = {0.0f, 2.0f, 0.0f};
  camera.distance = 12.0f;
  const glm::mat4 clip_from_world = camera.clip_from_world(float(kWidth_px) / float(kHeight_px));

  target->bind();
  renderer->begin_frame(kWidth_px, kHeight_px, clip_from_world);
  draw_world(world, *renderer);
  const std::size_t world_draws = renderer->stats().draw_calls;
  const Image by_world = target->read_pixels();

  target->bind();
  renderer->begin_frame(kWidth_px, kHeight_px, clip_from_world);
  for (int i = 0; i < 2; ++i) {
    const SkeletalMeshComponent& mesh = *robots[i].mesh;
    renderer->draw_model(*gpu, mesh.model_from_joint(), mesh.world_from_model());
  }
  const std::size_t hand_draws = renderer->stats().draw_calls;
  const Image by_hand = target->read_pixels();

  EXPECT_GT(world_draws, 0u);
  EXPECT_EQ(world_draws, hand_draws);
  EXPECT_EQ(by_world.rgba8, by_hand.rgba8);
  // Something was drawn: a good part of the picture differs from the clear colour (the corner).
  std::size_t covered = 0;
  for (std::size_t p = 0; p + 3 < by_world.rgba8.size(); p += 4) {
    for (std::size_t ch = 0; ch < 3; ++ch) {
      if (by_world.rgba8[p + ch] != by_world.rgba8[ch]) {
        ++covered;
        break;
      }
    }
  }
  EXPECT_GT(covered, static_cast<std::size_t>(kWidth_px * kHeight_px / 50)) << covered << " pixels";

  // Hidden meshes are skipped too.
  robots[0].mesh->set_visible(false);
  target->bind();
  renderer->begin_frame(kWidth_px, kHeight_px, clip_from_world);
  draw_world(world, *renderer);
  EXPECT_EQ(renderer->stats().draw_calls, world_draws / 2);

  gpu.reset();  // before the renderer and the context
}

}  // namespace
}  // namespace sinew::scene::test
