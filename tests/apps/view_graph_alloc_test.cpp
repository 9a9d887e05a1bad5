// The driver of `sinew view GRAPH.json` allocates nothing per frame: 600 frames of the robot
// walking, running, turning, jumping and waving by scripted keys, with the panel drawn into a
// Dear ImGui context each frame (no window: ImGui only builds its draw lists). Counts operator
// new program-wide (Dear ImGui's own buffers use its malloc-based allocator and are not counted).
#include "count_allocations.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sinew/graph/load.hpp"
#include "sinew/import/asset.hpp"
#include "view_graph_driver.hpp"

namespace sinew::test {
namespace {

TEST(ViewGraphDriver, UpdateAndPanelAllocateNothingPerFrame) {
  auto asset = import_asset(std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  auto loaded = graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto definition = std::make_shared<const graph::Definition>(std::move(loaded).value());
  auto keys = cli::parse_keys("0.2:W,1:SHIFT,2:A,2.5:-A,3:SPACE,3.1:-SPACE,4:-W,4:-SHIFT,7:1,7.1:-1");
  ASSERT_TRUE(keys.ok()) << keys.error().message;

  cli::GraphViewDriver driver;
  const scene::CharacterAssets assets{&asset->skeleton, asset->clips,     asset->skins,
                                      asset->meshes,    asset->materials, asset->images};
  auto error = driver.spawn(assets, definition, {}, std::move(keys).value());
  ASSERT_FALSE(error) << error->message;

  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(1280.0f, 720.0f);
  io.DeltaTime = 1.0f / 60.0f;
  unsigned char* pixels = nullptr;
  int width = 0;
  int height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);

  std::vector<Transform> local(asset->skeleton.joint_count());
  glm::mat4 world_from_model(1.0f);
  render::ViewerFrame frame;
  frame.dt_s = 1.0 / 60.0;
  frame.key_down = [](int) { return false; };
  auto run_frame = [&] {
    driver.update(frame, local, world_from_model);
    ImGui::NewFrame();
    ImGui::Begin("panel");
    driver.panel();
    ImGui::End();
    ImGui::Render();
  };
  for (int i = 0; i < 5; ++i) run_frame();
  const long before = g_allocations.load();
  for (int i = 0; i < 595; ++i) run_frame();
  const long allocations = g_allocations.load() - before;
  ImGui::DestroyContext();

  EXPECT_EQ(allocations, 0);
  const long probe = g_allocations.load();
  delete new std::string(64, 'x');  // the counter counts in this binary
  EXPECT_GT(g_allocations.load(), probe);
  const std::string states = driver.states_entered();
  for (const char* state : {"idle@", "walk@", "run@", "jump@", "wave@"}) {
    EXPECT_NE(states.find(state), std::string::npos) << state << " in " << states;
  }
  EXPECT_GT(glm::length(glm::vec3(world_from_model[3])), 1.0f);  // it went somewhere
}

}  // namespace
}  // namespace sinew::test
