// The driver of `sinew view GRAPH.json` allocates nothing per frame: 720 frames of the robot
// walking, running, turning, jumping and waving by scripted keys, then the graph debugger paused,
// stepped back and resumed after its rewind ring (600 frames) has wrapped, with the panel and the
// debugger window drawn into a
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
  auto keys = cli::parse_keys(
      "0.2:W,1:SHIFT,2:A,2.5:-A,3:SPACE,3.1:-SPACE,4:-W,4:-SHIFT,7:1,7.1:-1,"
      "10.5:W,10.8:P,10.85:-P,10.9:[,11.1:-[,11.2:],11.25:-],11.3:P,11.35:-P");
  ASSERT_TRUE(keys.ok()) << keys.error().message;

  cli::GraphViewDriver driver;
  const scene::CharacterAssets assets{&asset->skeleton, asset->clips,     asset->skins,
                                      asset->meshes,    asset->materials, asset->images, asset->motion_databases};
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
    driver.windows();
    ImGui::Render();
  };
  for (int i = 0; i < 5; ++i) run_frame();
  const long before = g_allocations.load();
  for (int i = 0; i < 715; ++i) run_frame();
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
  // The debugger paused at 10.8 s (frame 648) with the ring wrapped (frames 48..647 kept), went
  // 12 frames back and 3 forward (ring index 590: frame 638, t = 639/60 s), and resumed at
  // 11.3 s (frame 678) dropping 9 frames; 42 live frames followed (the ring is full again).
  const cli::GraphDebugger& debugger = driver.debugger();
  EXPECT_FALSE(debugger.paused());
  EXPECT_EQ(debugger.rewind().size(), 600u);
  EXPECT_NEAR(debugger.time_s(), 639.0 / 60.0 + 42.0 / 60.0, 1e-6);
  const cli::EventLog& log = debugger.events();
  ASSERT_GT(log.size(), 0u);
  bool resumed = false;
  for (std::size_t i = 0; i < log.size(); ++i) resumed |= log.entry(i).text() == "rewind: resumed, 9 later frames dropped";
  EXPECT_TRUE(resumed);
}

}  // namespace
}  // namespace sinew::test
