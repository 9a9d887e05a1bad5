// Parts of sinew::render that need no GL: playback clock, bounds, camera framing, debug draw
// geometry, image comparison and output format choice.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "sinew/render/camera.hpp"
#include "sinew/render/debug_draw.hpp"
#include "sinew/render/frame_writer.hpp"
#include "sinew/render/image_file.hpp"
#include "sinew/render/playback.hpp"
#include "test_character.hpp"

namespace sinew::render::test {
namespace {

constexpr double kTimeTolerance_s = 1e-9;

TEST(RenderPlayback, LoopingWrapsForwardAndBackward) {
  Playback playback;
  playback.advance(2.5, 1.0);
  EXPECT_NEAR(playback.time_s, 0.5, kTimeTolerance_s);
  playback.speed = -1.0;
  playback.advance(0.75, 1.0);
  EXPECT_NEAR(playback.time_s, 0.75, kTimeTolerance_s);
  EXPECT_TRUE(playback.playing);
}

TEST(RenderPlayback, WithoutLoopStopsAtTheEnd) {
  Playback playback;
  playback.loop = false;
  playback.advance(0.0, 1.0);
  EXPECT_TRUE(playback.playing);  // a zero step at time 0 is not the end
  playback.advance(0.6, 1.0);
  playback.advance(0.6, 1.0);
  EXPECT_DOUBLE_EQ(playback.time_s, 1.0);
  EXPECT_FALSE(playback.playing);
  playback.advance(0.6, 1.0);  // paused: stays
  EXPECT_DOUBLE_EQ(playback.time_s, 1.0);
}

TEST(RenderPlayback, SpeedScalesAndPauseHolds) {
  Playback playback;
  playback.speed = 0.5;
  playback.advance(0.4, 2.0);
  EXPECT_NEAR(playback.time_s, 0.2, kTimeTolerance_s);
  playback.playing = false;
  playback.advance(1.0, 2.0);
  EXPECT_NEAR(playback.time_s, 0.2, kTimeTolerance_s);
  playback.seek(5.0, 2.0);
  EXPECT_DOUBLE_EQ(playback.time_s, 2.0);
  playback.seek(-1.0, 2.0);
  EXPECT_DOUBLE_EQ(playback.time_s, 0.0);
}

TEST(RenderBounds, ExtendTransformAndRadius) {
  Bounds bounds;
  EXPECT_TRUE(bounds.empty());
  bounds.extend(glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_FALSE(bounds.empty());
  EXPECT_EQ(bounds.size(), glm::vec3(0.0f));
  bounds.extend(glm::vec3(-1.0f, 0.0f, 3.0f));
  EXPECT_EQ(bounds.center(), glm::vec3(0.0f, 1.0f, 3.0f));
  EXPECT_NEAR(bounds.radius(), std::sqrt(2.0f), 1e-6f);
  const Bounds moved = bounds.transformed(glm::translate(glm::mat4(1.0f), glm::vec3(10.0f, 0.0f, 0.0f)));
  EXPECT_EQ(moved.min, glm::vec3(9.0f, 0.0f, 3.0f));
  EXPECT_EQ(moved.max, glm::vec3(11.0f, 2.0f, 3.0f));
}

TEST(RenderBounds, PosedBoundsFollowTheSkinnedPose) {
  const TestCharacter chain = make_chain_character(3, 1.0f, glm::vec4(1.0f));
  const Bounds straight = posed_bounds(chain.desc(), bent_chain_pose(chain.skeleton, 0.0f));
  EXPECT_NEAR(straight.max.y, 2.0f, 1e-5f);
  EXPECT_NEAR(straight.min.y, 0.0f, 1e-5f);
  const Bounds bent = posed_bounds(chain.desc(), bent_chain_pose(chain.skeleton, 90.0f));
  EXPECT_LT(bent.max.y, 1.5f);  // the tip folded down
  EXPECT_LT(bent.min.x, -0.9f);  // to -x (positive rotation about z turns +y to -x)
}

TEST(RenderCamera, FramedBoundsProjectInsideTheView) {
  Bounds bounds;
  bounds.extend(glm::vec3(100.0f, -3.0f, 40.0f));
  bounds.extend(glm::vec3(104.0f, 5.0f, 41.0f));
  for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
    const OrbitCamera camera = frame_bounds(bounds, aspect, 30.0f, 15.0f, 1.15f);
    const glm::mat4 clip_from_world = camera.clip_from_world(aspect);
    float largest = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p((corner & 1) ? bounds.max.x : bounds.min.x, (corner & 2) ? bounds.max.y : bounds.min.y,
                        (corner & 4) ? bounds.max.z : bounds.min.z);
      const glm::vec4 clip = clip_from_world * glm::vec4(p, 1.0f);
      ASSERT_GT(clip.w, 0.0f);
      largest = std::max({largest, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
      EXPECT_GT(clip.z / clip.w, -1.0f);  // inside the near and far planes
      EXPECT_LT(clip.z / clip.w, 1.0f);
    }
    // Tight: some corner reaches the 1/1.15 fill line (bisected to well under 1%).
    EXPECT_NEAR(largest, 1.0f / 1.15f, 0.005f) << "aspect " << aspect;
  }
}

TEST(RenderCamera, YawZeroLooksFromPlusZ) {
  OrbitCamera camera;
  camera.yaw_deg = 0.0f;
  camera.pitch_deg = 0.0f;
  camera.distance = 4.0f;
  const glm::vec3 eye = camera.eye_world();
  EXPECT_NEAR(eye.z, 4.0f, 1e-5f);
  EXPECT_NEAR(eye.x, 0.0f, 1e-5f);
  camera.yaw_deg = 90.0f;
  EXPECT_NEAR(camera.eye_world().x, 4.0f, 1e-5f);
}

TEST(RenderDebugDraw, GridAndBoundsLineCounts) {
  DebugDraw draw;
  add_grid(draw, glm::vec3(0.0f), 2.0f, 1.0f, 0.0f);
  EXPECT_EQ(draw.line_vertices().size(), 2u * 2u * 5u);  // five lines each way
  draw.clear();
  Bounds bounds;
  bounds.extend(glm::vec3(0.0f));
  bounds.extend(glm::vec3(1.0f));
  add_bounds(draw, bounds);
  EXPECT_EQ(draw.line_vertices().size(), 24u);
  EXPECT_TRUE(draw.point_vertices().empty());
}

TEST(RenderImageCompare, CountsPixelsBeyondTheTolerance) {
  Image a = solid_image("a", 4, 4, {10, 20, 30, 255});
  Image b = a;
  b.rgba8[0] = 12;   // pixel 0 off by 2
  b.rgba8[5] = 21;   // pixel 1 off by 1
  EXPECT_EQ(compare_images(a, b, 1).differing_pixels, 1u);
  EXPECT_EQ(compare_images(a, b, 0).differing_pixels, 2u);
  EXPECT_EQ(compare_images(a, b, 0).max_channel_delta, 2);
  EXPECT_EQ(count_pixels_unlike(b, {10, 20, 30}, 1), 1u);
  const Image small = solid_image("s", 2, 2, {0, 0, 0, 255});
  EXPECT_FALSE(compare_images(a, small, 255).same_size);
}

TEST(RenderFrameWriter, FormatFollowsTheExtension) {
  EXPECT_EQ(frame_format_for("out/fox.png"), FrameFormat::kPng);
  EXPECT_EQ(frame_format_for("fox.gif"), FrameFormat::kGif);
  EXPECT_EQ(frame_format_for("fox.mp4"), FrameFormat::kMp4);
  EXPECT_EQ(frame_format_for("frames/"), FrameFormat::kPngSequence);
  EXPECT_EQ(frame_format_for("frames"), FrameFormat::kPngSequence);
}

TEST(RenderFrameWriter, PngHoldsOneFrameAndSequencesNumberTheirs) {
  const auto folder = std::filesystem::path(::testing::TempDir()) / "sinew_frame_writer";
  std::filesystem::remove_all(folder);
  const Image frame = solid_image("f", 8, 6, {1, 2, 3, 255});
  auto sequence = FrameWriter::open(folder / "seq", FrameFormat::kPngSequence, 8, 6, 30.0);
  ASSERT_TRUE(sequence.ok()) << sequence.error().message;
  EXPECT_FALSE(sequence->write(frame).has_value());
  EXPECT_FALSE(sequence->write(frame).has_value());
  EXPECT_TRUE(sequence->write(solid_image("wrong", 2, 2, {0, 0, 0, 255})).has_value());
  EXPECT_FALSE(sequence->finish().has_value());
  EXPECT_TRUE(std::filesystem::exists(folder / "seq" / "frame_0001.png"));
  auto png = FrameWriter::open(folder / "one.png", FrameFormat::kPng, 8, 6, 30.0);
  ASSERT_TRUE(png.ok());
  EXPECT_FALSE(png->write(frame).has_value());
  EXPECT_TRUE(png->write(frame).has_value());
  auto read = read_image_file(folder / "one.png");
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(compare_images(*read, frame, 0).differing_pixels, 0u);
  EXPECT_TRUE(FrameWriter::open(folder / "odd.mp4", FrameFormat::kMp4, 7, 6, 30.0).error().message.find("even") !=
              std::string::npos);
}

}  // namespace
}  // namespace sinew::render::test
