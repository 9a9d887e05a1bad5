// The renderer on meshes built in code, headless: GPU vs CPU skinning, uniform block vs texture
// buffer palettes, a 300-joint skeleton, rigid meshes, textures (sRGB, missing, broken), a model
// far from the origin, and repairs of bad input. No GL error may be reported in any test.
#include <algorithm>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "headless_gl.hpp"
#include "pixel_count.hpp"
#include "sinew/render/bounds.hpp"
#include "sinew/render/image_file.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "test_character.hpp"

namespace sinew::render::test {
namespace {

// Same pictures by two paths: at most this fraction of pixels may differ by more than
// kChannelTolerance (the ctest contract for Fox, used here on built meshes too).
constexpr double kMaxDifferingFraction = 0.005;
constexpr int kChannelTolerance = 1;
// A framed model covers at least this fraction of the frame.
constexpr double kMinCoverage = 0.03;

double coverage(const Image& image) {
  return static_cast<double>(count_pixels_unlike(image, corner_color(image))) /
         (static_cast<double>(image.width) * image.height);
}

std::size_t magenta_pixels(const Image& image) { return sinew::test::count_pixels(image, sinew::test::is_checker_magenta); }

bool any_warning_contains(const RenderModel& model, const std::string& text) {
  return std::any_of(model.warnings().begin(), model.warnings().end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

class RendererTest : public HeadlessGlTest {};

TEST_F(RendererTest, GpuAndCpuSkinningDrawTheSamePicture) {
  Renderer renderer = make_renderer();
  const TestCharacter chain = make_chain_character(6, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  RenderModel model = renderer.upload(chain.desc());
  EXPECT_TRUE(model.warnings().empty());
  const auto pose = bent_chain_pose(chain.skeleton, 20.0f);
  const Bounds bounds = posed_bounds(chain.desc(), pose);
  Shot shot;
  const Image gpu = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  EXPECT_EQ(renderer.stats().uniform_palette_uploads, 1u);
  shot.draw.skinning = SkinningMode::kCpu;
  const Image cpu = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  EXPECT_EQ(renderer.stats().uniform_palette_uploads, 0u);
  EXPECT_GT(coverage(gpu), kMinCoverage);
  const ImageDifference difference = compare_images(gpu, cpu, kChannelTolerance);
  EXPECT_LE(difference.differing_fraction(), kMaxDifferingFraction) << difference.max_channel_delta;
  // And the GPU path again after the CPU path rewrote the vertex buffer.
  shot.draw.skinning = SkinningMode::kGpu;
  const Image gpu_again = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  EXPECT_EQ(compare_images(gpu, gpu_again, 0).differing_pixels, 0u);
}

TEST_F(RendererTest, MeshesSharingASkinComputeAndUploadItsPaletteOnce) {
  Renderer renderer = make_renderer();
  TestCharacter chain = make_chain_character(6, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  chain.meshes.push_back(chain.meshes[0]);  // a second mesh (a submesh split, say) on skin 0
  chain.meshes.push_back(chain.meshes[0]);
  RenderModel model = renderer.upload(chain.desc());
  const auto pose = bent_chain_pose(chain.skeleton, 20.0f);
  render_shot(renderer, model, pose, glm::mat4(1.0f), posed_bounds(chain.desc(), pose), Shot{});
  EXPECT_EQ(renderer.stats().draw_calls, 3u);
  EXPECT_EQ(renderer.stats().uniform_palette_uploads, 1u);
  EXPECT_EQ(renderer.stats().skipped_meshes, 0u);
}

TEST_F(RendererTest, PalettesComputedByTheCallerDrawTheSamePicture) {
  Renderer renderer = make_renderer();
  const TestCharacter chain = make_chain_character(6, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  RenderModel model = renderer.upload(chain.desc());
  const auto pose = bent_chain_pose(chain.skeleton, 25.0f);
  const Bounds bounds = posed_bounds(chain.desc(), pose);
  const Image own = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, Shot{});
  std::vector<glm::mat4> palette(chain.skins[0].joints.size());
  compute_skinning_palette(chain.skins[0], pose, palette);
  const std::span<const glm::mat4> palettes[] = {palette};
  const Image given = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, Shot{}, palettes, 1);
  EXPECT_EQ(renderer.stats().uniform_palette_uploads, 1u);
  EXPECT_GT(coverage(given), kMinCoverage);
  EXPECT_EQ(compare_images(own, given, 0).differing_pixels, 0u);
  // The rest pose's palette (identity) draws something else: the given palette is what is used.
  const std::vector<glm::mat4> rest_palette(palette.size(), glm::mat4(1.0f));
  const std::span<const glm::mat4> rest[] = {rest_palette};
  const Image unbent = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, Shot{}, rest, 1);
  EXPECT_GT(compare_images(own, unbent, kChannelTolerance).differing_fraction(), 0.01);
  // A palette of the wrong size skips the mesh instead of reading past it.
  const std::span<const glm::mat4> short_palette[] = {std::span<const glm::mat4>(palette).first(2)};
  render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, Shot{}, short_palette, 1);
  EXPECT_EQ(renderer.stats().skipped_meshes, 1u);
  EXPECT_EQ(renderer.stats().draw_calls, 0u);
}

TEST_F(RendererTest, BendingTheSkeletonMovesTheSkinnedMesh) {
  Renderer renderer = make_renderer();
  const TestCharacter chain = make_chain_character(6, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  RenderModel model = renderer.upload(chain.desc());
  const auto straight = bent_chain_pose(chain.skeleton, 0.0f);
  const auto bent = bent_chain_pose(chain.skeleton, 25.0f);
  const Bounds bounds = posed_bounds(chain.desc(), bent);
  const Image a = render_shot(renderer, model, straight, glm::mat4(1.0f), bounds, {});
  const Image b = render_shot(renderer, model, bent, glm::mat4(1.0f), bounds, {});
  EXPECT_GT(compare_images(a, b, 8).differing_fraction(), 0.02);
}

TEST_F(RendererTest, TextureBufferPaletteMatchesUniformBlockPalette) {
  Renderer uniform_renderer = make_renderer();
  Renderer texture_renderer = make_renderer({.max_uniform_palette_joints = 0});
  EXPECT_EQ(texture_renderer.limits().uniform_palette_joints, 0u);
  const TestCharacter chain = make_chain_character(8, 0.4f, {0.2f, 0.7f, 0.3f, 1.0f});
  const auto pose = bent_chain_pose(chain.skeleton, 15.0f);
  const Bounds bounds = posed_bounds(chain.desc(), pose);
  RenderModel uniform_model = uniform_renderer.upload(chain.desc());
  const Image by_uniform = render_shot(uniform_renderer, uniform_model, pose, glm::mat4(1.0f), bounds, {});
  EXPECT_EQ(uniform_renderer.stats().uniform_palette_uploads, 1u);
  RenderModel texture_model = texture_renderer.upload(chain.desc());
  const Image by_texture = render_shot(texture_renderer, texture_model, pose, glm::mat4(1.0f), bounds, {});
  EXPECT_EQ(texture_renderer.stats().texture_palette_uploads, 1u);
  EXPECT_EQ(compare_images(by_uniform, by_texture, 0).differing_pixels, 0u);
}

TEST_F(RendererTest, ThreeHundredJointSkeletonGoesThroughTheTextureBuffer) {
  // 256 joints is the uniform block every GL 3.3 context must hold (16 KiB); 300 exceed it.
  Renderer renderer = make_renderer({.max_uniform_palette_joints = 256});
  ASSERT_LE(renderer.limits().uniform_palette_joints, 256u);
  ASSERT_GE(renderer.limits().texture_palette_joints, 300u);
  const TestCharacter chain = make_chain_character(300, 0.05f, {0.9f, 0.8f, 0.2f, 1.0f}, 0.15f);
  RenderModel model = renderer.upload(chain.desc());
  EXPECT_TRUE(model.warnings().empty());
  const auto pose = bent_chain_pose(chain.skeleton, 1.0f);  // a 300-degree curl
  const Bounds bounds = posed_bounds(chain.desc(), pose);
  Shot shot;
  const Image gpu = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  EXPECT_EQ(renderer.stats().texture_palette_uploads, 1u);
  EXPECT_EQ(renderer.stats().skipped_meshes, 0u);
  EXPECT_GT(coverage(gpu), kMinCoverage);
  shot.draw.skinning = SkinningMode::kCpu;
  const Image cpu = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot);
  EXPECT_LE(compare_images(gpu, cpu, kChannelTolerance).differing_fraction(), kMaxDifferingFraction);
}

TEST_F(RendererTest, MeshWithoutSkinFollowsItsJoint) {
  Renderer renderer = make_renderer();
  const TestCharacter on_top = make_rigid_box_character(1);
  RenderModel model = renderer.upload(on_top.desc());
  std::vector<glm::mat4> pose(2, glm::mat4(1.0f));
  pose[1] = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, 0.0f));
  Bounds frame;
  frame.extend(glm::vec3(-2.0f, -1.0f, -2.0f));
  frame.extend(glm::vec3(2.0f, 3.0f, 2.0f));
  const Image up = render_shot(renderer, model, pose, glm::mat4(1.0f), frame, {});
  EXPECT_EQ(renderer.stats().draw_calls, 1u);
  pose[1] = glm::mat4(1.0f);
  const Image down = render_shot(renderer, model, pose, glm::mat4(1.0f), frame, {});
  EXPECT_GT(coverage(up), 0.02);
  EXPECT_GT(coverage(down), 0.02);
  // The box is in the upper half of the frame in one picture and the lower half in the other.
  const auto rows_with_box = [](const Image& image, int first_row, int last_row) {
    Image half = image;
    half.rgba8.assign(image.rgba8.begin() + first_row * image.width * 4, image.rgba8.begin() + last_row * image.width * 4);
    half.height = last_row - first_row;
    return count_pixels_unlike(half, corner_color(image));
  };
  EXPECT_GT(rows_with_box(up, 0, up.height / 2), rows_with_box(up, up.height / 2, up.height));
  EXPECT_LT(rows_with_box(down, 0, down.height / 2), rows_with_box(down, down.height / 2, down.height));
}

TEST_F(RendererTest, TextureIsDecodedFromSrgbLikeTheLinearFactor) {
  Renderer renderer = make_renderer();
  // sRGB 188 is linear 0.5029; a white factor times that texture must equal a 0.5029 factor.
  TestCharacter textured = make_rigid_box_character(kNoJoint);
  textured.images.push_back(solid_image("grey188.png", 4, 4, {188, 188, 188, 255}));
  textured.materials[0].base_color_factor = glm::vec4(1.0f);
  textured.materials[0].base_color_texture = 0;
  TestCharacter plain = make_rigid_box_character(kNoJoint);
  plain.materials[0].base_color_factor = glm::vec4(glm::vec3(0.50289f), 1.0f);
  RenderModel textured_model = renderer.upload(textured.desc());
  RenderModel plain_model = renderer.upload(plain.desc());
  EXPECT_TRUE(textured_model.warnings().empty());
  const std::vector<glm::mat4> pose(2, glm::mat4(1.0f));
  const Bounds bounds = posed_bounds(plain.desc(), pose);
  const Shot shot{.yaw_deg = 35.0f, .pitch_deg = 25.0f, .draw = {}};
  const Image a = render_shot(renderer, textured_model, pose, glm::mat4(1.0f), bounds, shot);
  const Image b = render_shot(renderer, plain_model, pose, glm::mat4(1.0f), bounds, shot);
  EXPECT_GT(coverage(a), 0.1);
  EXPECT_LE(compare_images(a, b, 1).differing_pixels, 0u);
}

TEST_F(RendererTest, MissingAndBrokenTexturesDrawTheCheckerAndWarn) {
  Renderer renderer = make_renderer();
  TestCharacter missing = make_rigid_box_character(kNoJoint);
  missing.materials[0].base_color_texture = 3;  // there are no images
  TestCharacter broken = make_rigid_box_character(kNoJoint);
  broken.images.push_back(Image{"broken.png", 0, 0, {}});  // what the importer keeps on a decode failure
  broken.images.push_back(Image{"short.png", 4, 4, std::vector<std::uint8_t>(10, 255)});
  broken.materials[0].base_color_texture = 0;
  broken.materials.push_back({"second", glm::vec4(1.0f), 1, false});
  RenderModel missing_model = renderer.upload(missing.desc());
  RenderModel broken_model = renderer.upload(broken.desc());
  EXPECT_TRUE(any_warning_contains(missing_model, "material 'box material': base colour image 3 does not exist"));
  EXPECT_TRUE(any_warning_contains(broken_model, "image 'broken.png'"));
  EXPECT_TRUE(any_warning_contains(broken_model, "image 'short.png'"));
  const std::vector<glm::mat4> pose(2, glm::mat4(1.0f));
  const Bounds bounds = posed_bounds(missing.desc(), pose);
  const Shot shot{.yaw_deg = 35.0f, .pitch_deg = 25.0f, .draw = {}};
  EXPECT_GT(magenta_pixels(render_shot(renderer, missing_model, pose, glm::mat4(1.0f), bounds, shot)), 500u);
  EXPECT_GT(magenta_pixels(render_shot(renderer, broken_model, pose, glm::mat4(1.0f), bounds, shot)), 500u);
}

TEST_F(RendererTest, ModelFarFromTheOriginLooksTheSame) {
  Renderer renderer = make_renderer();
  const TestCharacter chain = make_chain_character(6, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  RenderModel model = renderer.upload(chain.desc());
  const auto pose = bent_chain_pose(chain.skeleton, 20.0f);
  const Bounds bounds = posed_bounds(chain.desc(), pose);
  const glm::mat4 far_away = glm::translate(glm::mat4(1.0f), glm::vec3(50000.0f, 1200.0f, -80000.0f));
  const Image here = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, {});
  const Image there = render_shot(renderer, model, pose, far_away, bounds.transformed(far_away), {});
  EXPECT_GT(coverage(there), kMinCoverage);
  // Float precision 1e5 units out costs some edge pixels, not the picture.
  EXPECT_LE(compare_images(here, there, 24).differing_fraction(), 0.02);
}

TEST_F(RendererTest, BadIndicesJointsAndSubmeshesAreRepairedWithWarnings) {
  Renderer renderer = make_renderer();
  TestCharacter chain = make_chain_character(4, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  Mesh& mesh = chain.meshes[0];
  mesh.indices[5] = 100000;
  mesh.influences[0].joints[3] = {9, 0, 0, 0};  // the skin has 4 joints
  mesh.submeshes.push_back({static_cast<std::uint32_t>(mesh.indices.size()) - 6, 60, 7});
  mesh.normals.clear();
  RenderModel model = renderer.upload(chain.desc());
  EXPECT_TRUE(any_warning_contains(model, "mesh 'tube': 1 indices past its vertices"));
  EXPECT_TRUE(any_warning_contains(model, "influences name joints outside its skin of 4"));
  EXPECT_TRUE(any_warning_contains(model, "is clipped to its"));
  EXPECT_TRUE(any_warning_contains(model, "material 7 does not exist"));
  const auto pose = bent_chain_pose(chain.skeleton, 10.0f);
  const Image image = render_shot(renderer, model, pose, glm::mat4(1.0f), posed_bounds(chain.desc(), pose), {});
  EXPECT_GT(coverage(image), kMinCoverage);
  EXPECT_EQ(renderer.stats().draw_calls, 2u);
}

TEST_F(RendererTest, WireframeDrawsTheEdgesOnly) {
  Renderer renderer = make_renderer();
  const TestCharacter chain = make_chain_character(6, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  RenderModel model = renderer.upload(chain.desc());
  const auto pose = bent_chain_pose(chain.skeleton, 20.0f);
  const Bounds bounds = posed_bounds(chain.desc(), pose);
  Shot shot;
  const double filled = coverage(render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot));
  shot.draw.wireframe = true;
  const double wire = coverage(render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, shot));
  EXPECT_GT(wire, 0.1 * filled);
  EXPECT_LT(wire, 0.9 * filled);
}

TEST_F(RendererTest, MeshNamingAMissingSkinIsDrawnUnskinnedWithAWarning) {
  Renderer renderer = make_renderer();
  TestCharacter chain = make_chain_character(3, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  chain.meshes[0].skin = 3;
  RenderModel model = renderer.upload(chain.desc());
  EXPECT_TRUE(any_warning_contains(model, "mesh 'tube': skin 3 does not exist"));
  const auto pose = bent_chain_pose(chain.skeleton, 30.0f);
  const Image image = render_shot(renderer, model, pose, glm::mat4(1.0f), posed_bounds(chain.desc(), pose), {});
  EXPECT_EQ(renderer.stats().uniform_palette_uploads, 0u);
  EXPECT_GT(coverage(image), kMinCoverage);
}

TEST_F(RendererTest, PoseWithTooFewJointsSkipsTheSkinnedMesh) {
  Renderer renderer = make_renderer();
  const TestCharacter chain = make_chain_character(4, 0.5f, {0.8f, 0.3f, 0.1f, 1.0f});
  RenderModel model = renderer.upload(chain.desc());
  const std::vector<glm::mat4> short_pose(2, glm::mat4(1.0f));
  Bounds bounds;
  bounds.extend(glm::vec3(-1.0f));
  bounds.extend(glm::vec3(1.0f));
  const Image image = render_shot(renderer, model, short_pose, glm::mat4(1.0f), bounds, {});
  EXPECT_EQ(renderer.stats().skipped_meshes, 1u);
  EXPECT_EQ(renderer.stats().draw_calls, 0u);
  EXPECT_EQ(count_pixels_unlike(image, corner_color(image), 0), 0u);
}

TEST_F(RendererTest, ASecondHeadlessContextComesAndGoesWithoutBreakingTheFirst) {
  {
    ContextOptions options;
    options.debug = true;
    auto second = HeadlessContext::create(options);
    ASSERT_TRUE(second.ok()) << second.error().message;
    Renderer renderer = make_renderer();
    const TestCharacter box = make_rigid_box_character(kNoJoint);
    RenderModel model = renderer.upload(box.desc());
    const std::vector<glm::mat4> pose(2, glm::mat4(1.0f));
    EXPECT_GT(coverage(render_shot(renderer, model, pose, glm::mat4(1.0f), posed_bounds(box.desc(), pose), {})), 0.05);
  }
  ASSERT_TRUE(make_suite_context_current());
  Renderer renderer = make_renderer();
  const TestCharacter box = make_rigid_box_character(kNoJoint);
  RenderModel model = renderer.upload(box.desc());
  const std::vector<glm::mat4> pose(2, glm::mat4(1.0f));
  EXPECT_GT(coverage(render_shot(renderer, model, pose, glm::mat4(1.0f), posed_bounds(box.desc(), pose), {})), 0.05);
}

TEST_F(RendererTest, DebugDrawDrawsLinesAndPointsOverTheModel) {
  Renderer renderer = make_renderer();
  const TestCharacter chain = make_chain_character(5, 0.5f, {0.3f, 0.3f, 0.3f, 1.0f});
  RenderModel model = renderer.upload(chain.desc());
  const auto pose = bent_chain_pose(chain.skeleton, 15.0f);
  const Bounds bounds = posed_bounds(chain.desc(), pose);
  const Image plain = render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, {});
  DebugDraw debug;
  add_skeleton(debug, chain.skeleton, pose, glm::mat4(1.0f));
  EXPECT_EQ(debug.line_vertices().size(), 2u * 4u);
  EXPECT_EQ(debug.point_vertices().size(), 5u);
  // The same picture with the overlay, drawn into a target kept for reading.
  auto target = OffscreenTarget::create(320, 240, 4);
  const OrbitCamera camera = frame_bounds(bounds, 320.0f / 240.0f, 0.0f, 0.0f);
  target->bind();
  renderer.begin_frame(320, 240, camera.clip_from_world(320.0f / 240.0f));
  renderer.draw_model(model, pose, glm::mat4(1.0f));
  renderer.draw_debug(debug, true, 3.0f, 8.0f);
  const Image overlay = target->read_pixels();
  EXPECT_EQ(compare_images(plain, render_shot(renderer, model, pose, glm::mat4(1.0f), bounds, {}), 0).differing_pixels, 0u);
  std::size_t orange = 0;  // the default bone and joint colours are orange and yellow
  for (std::size_t i = 0; i + 3 < overlay.rgba8.size(); i += 4) {
    if (overlay.rgba8[i] > 200 && overlay.rgba8[i + 1] > 100 && overlay.rgba8[i + 2] < 90) ++orange;
  }
  EXPECT_GT(orange, 200u);
}

}  // namespace
}  // namespace sinew::render::test
