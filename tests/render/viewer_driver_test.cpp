// run_viewer with a ViewerDriver (what a host with an animation graph or a scene plugs in): the
// driver is called once per frame with the fixed step, poses the character, moves it, and adds to
// the panel. Needs a display: without one the test runs itself again under xvfb-run.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "run_program.hpp"
#include "pixel_count.hpp"
#include "sinew/render/image_file.hpp"
#include "sinew/render/viewer.hpp"
#include "test_character.hpp"

namespace sinew::render::test {
namespace {

using namespace sinew::test;  // run_program, run_sinew, ProgramResult (tests/support/run_program.hpp)

namespace fs = std::filesystem;

constexpr const char* kChildMarker = "SINEW_VIEWER_DRIVER_CHILD";
constexpr int kFrames = 12;

// Pixels of the box's colour (0.2, 0.6, 0.9 linear: light blue when lit) in columns [first, last).
std::size_t blue_pixels(const Image& image, int first_column, int last_column) {
  return sinew::test::count_pixels(
      image, [](const std::uint8_t* p) { return p[2] > 150 && p[2] > p[0] + 60 && p[1] > p[0] + 30; }, first_column,
      last_column);
}

void run_driven_viewer() {
  const TestCharacter box = make_rigid_box_character(1);
  int updates = 0;
  int panels = 0;
  double total_dt_s = 0.0;
  ViewerScene scene;
  scene.title = "driven box";
  scene.model = box.desc();
  scene.driver.label = "test driver";
  scene.driver.update = [&](const ViewerFrame& frame, std::span<Transform> local, glm::mat4& world_from_model) {
    ++updates;
    total_dt_s += frame.dt_s;
    ASSERT_EQ(local.size(), 2u);
    local[1].translation = glm::vec3(0.0f, 2.0f + 0.02f * static_cast<float>(updates), 0.0f);
    world_from_model = glm::translate(glm::mat4(1.0f), glm::vec3(0.25f * static_cast<float>(updates), 0.0f, 0.0f));
    EXPECT_FALSE(frame.key_down(87));  // GLFW_KEY_W: nobody presses keys under Xvfb
  };
  scene.driver.panel = [&] { ++panels; };
  ViewerOptions options;
  options.frames = kFrames;
  options.screenshot = fs::path(::testing::TempDir()) / "sinew_viewer_driver.png";
  auto result = run_viewer(scene, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(updates, kFrames);
  EXPECT_EQ(panels, kFrames);
  EXPECT_NEAR(total_dt_s, kFrames / 60.0, 1e-9);
  auto image = read_image_file(options.screenshot);
  ASSERT_TRUE(image.ok());
  // The camera follows the box: it is drawn right of the panel, not left behind at the start.
  EXPECT_GT(blue_pixels(*image, 460, image->width), 2000u);
}

TEST(ViewerDriver, PosesMovesAndExtendsThePanel) {
  if (std::getenv(kChildMarker) != nullptr) {
    run_driven_viewer();
    return;
  }
  setenv(kChildMarker, "1", 1);
  const ProgramResult child = run_program({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24",
                                           fs::read_symlink("/proc/self/exe").string(),
                                           "--gtest_filter=ViewerDriver.PosesMovesAndExtendsThePanel"});
  unsetenv(kChildMarker);
  EXPECT_EQ(child.exit_code, 0) << child.out << child.err;
  EXPECT_NE(child.out.find("[  PASSED  ] 1 test"), std::string::npos) << child.out;
}

}  // namespace
}  // namespace sinew::render::test
