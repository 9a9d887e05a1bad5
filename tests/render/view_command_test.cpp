// `sinew view` under Xvfb: runs 30 frames, writes the window (3D view and ImGui panel) as a PNG,
// and the fox is in it. Without a display: --fallback-out renders to a file instead.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "run_program.hpp"
#include "pixel_count.hpp"
#include "sinew/render/image_file.hpp"

namespace sinew::render::test {
namespace {

using namespace sinew::test;  // run_program, run_sinew, ProgramResult (tests/support/run_program.hpp)

namespace fs = std::filesystem;

// Fox fur: strong orange, as the lit shader draws it.
std::size_t fox_orange_pixels(const Image& image, int first_column) {
  return sinew::test::count_pixels(
      image, [](const std::uint8_t* p) { return p[0] > 150 && p[1] > 60 && p[1] < 160 && p[2] < 70 && p[0] > p[1] + 50; },
      first_column);
}

TEST(ViewCommand, ScreenshotUnderXvfbShowsTheFox) {
  const fs::path shot = fs::path(::testing::TempDir()) / "sinew_view_fox.png";
  fs::remove(shot);
  const ProgramResult result = run_program(
      {"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", SINEW_CLI, "view", std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb",
       "--clip", "Run", "--frames", "30", "--screenshot", shot.string()});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_EQ(result.err.find("GL error"), std::string::npos) << result.err;
  auto image = read_image_file(shot);
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, 1280);
  EXPECT_EQ(image->height, 720);
  // Right of the panel (which covers about the left 400 pixels), the fox fills a good area.
  EXPECT_GT(fox_orange_pixels(*image, 400), 5000u);
}

TEST(ViewCommand, WithoutADisplayRendersTheClipToTheFallbackFile) {
  const fs::path gif = fs::path(::testing::TempDir()) / "sinew_view_fallback.gif";
  fs::remove(gif);
  const ProgramResult result = run_sinew(
      {"view", std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb", "--clip", "Walk", "--fallback-out", gif.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, gif.string() + "\n");
  EXPECT_NE(result.err.find("no display"), std::string::npos) << result.err;
  EXPECT_GT(fs::file_size(gif), 1000u);
}

TEST(ViewCommand, WithoutADisplayOrFallbackItFails) {
  const ProgramResult result = run_sinew({"view", std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("sinew view: "), std::string::npos) << result.err;
}

}  // namespace
}  // namespace sinew::render::test
