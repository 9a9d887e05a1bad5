// `sinew view GRAPH.json` (the robot as a keyboard-driven scene actor) under Xvfb, with keys held
// by --keys since nobody types under Xvfb; its headless fallback; and `sinew graph run --render`.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_program.hpp"
#include "pixel_count.hpp"
#include "sinew/render/image_file.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;

const std::string kGraph = std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json";
constexpr int kPanelRight = 460;  // the panel covers about the left 450 pixels
constexpr double kFrame_s = 1.0 / 60.0;

ProgramResult view_under_xvfb(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", SINEW_CLI, "view", kGraph};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv);
}

// The robot's orange-yellow body as the lit shader draws it, right of the panel.
std::size_t robot_pixels(const Image& image) {
  return sinew::test::count_pixels(
      image, [](const std::uint8_t* p) { return p[0] > 170 && p[1] > 100 && p[1] < 210 && p[2] < 90 && p[0] > p[2] + 100; },
      kPanelRight);
}

// Pixels right of the panel whose colour differs by more than 48 in some channel.
std::size_t differing_pixels(const Image& a, const Image& b) {
  std::size_t count = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = kPanelRight; x < a.width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4;
      for (int c = 0; c < 3; ++c) {
        if (std::abs(int{a.rgba8[i + c]} - int{b.rgba8[i + c]}) > 48) {
          ++count;
          break;
        }
      }
    }
  }
  return count;
}

// The value of the "KEY: value" line of the command's summary ("" when missing).
std::string summary_line(const std::string& out, const std::string& key) {
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(key + ": ", 0) == 0) return line.substr(key.size() + 2);
  }
  return "";
}

// "idle@0.000 walk@0.150" -> {{"idle", 0}, {"walk", 0.15}}.
std::vector<std::pair<std::string, double>> states_entered(const std::string& out) {
  std::vector<std::pair<std::string, double>> states;
  std::istringstream items(summary_line(out, "states"));
  std::string item;
  while (items >> item) {
    const std::size_t at = item.find('@');
    if (at == std::string::npos) break;
    states.emplace_back(item.substr(0, at), std::stod(item.substr(at + 1)));
  }
  return states;
}

Image load_png(const fs::path& file) {
  auto image = render::read_image_file(file);
  EXPECT_TRUE(image.ok()) << file << ": " << (image.ok() ? "" : image.error().message);
  return image.ok() ? std::move(image).value() : Image{};
}

TEST(ViewGraph, IdleUnderXvfbShowsTheRobotInIdle) {
  const fs::path shot = fs::path(::testing::TempDir()) / "sinew_view_graph_idle.png";
  fs::remove(shot);
  const ProgramResult result = view_under_xvfb({"--frames", "30", "--screenshot", shot.string()});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_EQ(result.err.find("GL error"), std::string::npos) << result.err;
  EXPECT_EQ(summary_line(result.out, "state"), "idle") << result.out;
  EXPECT_EQ(summary_line(result.out, "speed"), "0.000") << result.out;
  EXPECT_EQ(summary_line(result.out, "states"), "idle@0.000") << result.out;
  const Image image = load_png(shot);
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 720);
  EXPECT_GT(robot_pixels(image), 5000u);
}

// W from 0.1 s, Shift from 1.5 s: the input component ramps speed at 3 m/s^2, so speed passes
// the graph's 0.1 (walk) two frames after W and 2.0 (run) 1/6 s after Shift (docs/scene.md).
TEST(ViewGraph, KeysWalkThenRunAndTheFollowingCameraKeepsTheRobotInView) {
  const fs::path idle = fs::path(::testing::TempDir()) / "sinew_view_graph_idle_ref.png";
  const fs::path run = fs::path(::testing::TempDir()) / "sinew_view_graph_run.png";
  const ProgramResult still = view_under_xvfb({"--frames", "130", "--screenshot", idle.string()});
  ASSERT_EQ(still.exit_code, 0) << still.out << still.err;
  EXPECT_EQ(summary_line(still.out, "state"), "idle") << still.out;
  const ProgramResult result = view_under_xvfb(
      {"--frames", "130", "--keys", "0.1:W,1.5:SHIFT", "--travel-per-speed", "2.2", "--screenshot", run.string()});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_EQ(summary_line(result.out, "state"), "run") << result.out;
  EXPECT_EQ(summary_line(result.out, "speed"), "3.000") << result.out;
  const auto states = states_entered(result.out);
  ASSERT_EQ(states.size(), 3u) << result.out;
  EXPECT_EQ(states[0].first, "idle");
  EXPECT_EQ(states[1].first, "walk");
  EXPECT_EQ(states[2].first, "run");
  EXPECT_NEAR(states[1].second, 0.1 + 2.0 * kFrame_s, 1.5 * kFrame_s) << result.out;
  EXPECT_NEAR(states[2].second, 1.5 + 0.5 / 3.0, 1.5 * kFrame_s) << result.out;

  const Image idle_image = load_png(idle);
  const Image run_image = load_png(run);
  ASSERT_EQ(idle_image.width, run_image.width);
  ASSERT_EQ(idle_image.height, run_image.height);
  EXPECT_GT(robot_pixels(run_image), 5000u);  // it ran about 6 units away: the camera followed
  EXPECT_GT(differing_pixels(idle_image, run_image), 3000u);  // running, not standing
}

TEST(ViewGraph, SpaceJumpsOncePerPress) {
  const ProgramResult result = view_under_xvfb({"--frames", "40", "--keys", "0.1:SPACE,0.3:-SPACE"});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_EQ(summary_line(result.out, "state"), "jump") << result.out;
  const auto states = states_entered(result.out);
  ASSERT_EQ(states.size(), 2u) << result.out;
  EXPECT_EQ(states[1].first, "jump");
  EXPECT_NEAR(states[1].second, 0.1 + kFrame_s, 1.5 * kFrame_s) << result.out;
}

TEST(ViewGraph, BadKeysAreRejectedWithTheItem) {
  const ProgramResult result = run_sinew({"view", kGraph, "--keys", "0.5:W,1:JUMP"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("--keys: '1:JUMP': unknown key"), std::string::npos) << result.err;
  const ProgramResult time = run_sinew({"view", kGraph, "--keys", "soon:W"});
  EXPECT_NE(time.exit_code, 0);
  EXPECT_NE(time.err.find("--keys: 'soon:W'"), std::string::npos) << time.err;
}

TEST(ViewGraph, WithoutADisplayTheDrivenRunGoesToTheFallbackFile) {
  const fs::path gif = fs::path(::testing::TempDir()) / "sinew_view_graph_fallback.gif";
  fs::remove(gif);
  const ProgramResult result =
      run_sinew({"view", kGraph, "--frames", "60", "--keys", "0.1:W", "--fallback-out", gif.string()});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.err.find("no display"), std::string::npos) << result.err;
  EXPECT_EQ(summary_line(result.out, "state"), "walk") << result.out;
  EXPECT_NE(result.out.find(gif.string() + "\n"), std::string::npos) << result.out;
  EXPECT_GT(fs::file_size(gif), 1000u);
}

std::string file_head(const fs::path& file, std::size_t n) {
  std::ifstream in(file, std::ios::binary);
  std::string head(n, '\0');
  in.read(head.data(), static_cast<std::streamsize>(n));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

TEST(GraphRunRender, WritesTheRunAsAGifAndNamesItInTheSummary) {
  const fs::path gif = fs::path(::testing::TempDir()) / "sinew_graph_run_render.gif";
  fs::remove(gif);
  const ProgramResult result =
      run_sinew({"graph", "run", kGraph, "--script", std::string(SINEW_SOURCE_DIR) + "/examples/scripts/robot-demo.json",
                 "--fps", "10", "--duration", "5", "--render", gif.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(result.out);
  EXPECT_EQ(summary["frames"], 51);
  EXPECT_EQ(summary["render"], gif.string());
  EXPECT_EQ(summary["states"].size(), 5u) << result.out;  // idle walk run jump run
  EXPECT_EQ(file_head(gif, 4), "GIF8");
  EXPECT_GT(fs::file_size(gif), 10000u);
}

TEST(GraphRunRender, APngIsRefusedForAManyFrameRun) {
  const fs::path png = fs::path(::testing::TempDir()) / "sinew_graph_run_render.png";
  const ProgramResult result = run_sinew({"graph", "run", kGraph, "--duration", "1", "--render", png.string()});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("--render " + png.string() + ": "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(".gif, .mp4 or a folder"), std::string::npos) << result.err;
}


// The graph debugger window (apps/sinew/graph_view/graph_debugger.hpp) under Xvfb: --debugger-json gives
// its diagram's boxes in window pixels, the screenshot shows them.
nlohmann::json load_json(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  return in.good() ? nlohmann::json::parse(in) : nlohmann::json{};
}

// The share of a state box's pixels in the given fill colour (graph_diagram.hpp's constants).
double fill_share(const Image& image, const nlohmann::json& box, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const int x0 = box[0].get<int>() + 2;
  const int y0 = box[1].get<int>() + 2;
  const int x1 = x0 + box[2].get<int>() - 4;
  const int y1 = y0 + box[3].get<int>() - 4;
  std::size_t hits = 0;
  std::size_t total = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
      ++total;
      if (std::abs(image.rgba8[i] - r) <= 3 && std::abs(image.rgba8[i + 1] - g) <= 3 && std::abs(image.rgba8[i + 2] - b) <= 3) ++hits;
    }
  }
  return total > 0 ? static_cast<double>(hits) / static_cast<double>(total) : 0.0;
}

const nlohmann::json& state_box(const nlohmann::json& machine, const std::string& name) {
  for (const auto& state : machine["states"]) {
    if (state["name"] == name) return state["box"];
  }
  static const nlohmann::json none = nlohmann::json::array({0, 0, 0, 0});
  ADD_FAILURE() << "no state " << name;
  return none;
}

// Active fill (36, 150, 64), idle fill (52, 56, 66): the highlight follows the state W enters.
TEST(ViewGraphDebugger, TheActiveStateBoxIsHighlightedAndMovesWithTheKeys) {
  for (const bool walk : {false, true}) {
    const fs::path shot = fs::path(::testing::TempDir()) / (walk ? "sinew_debugger_walk.png" : "sinew_debugger_idle.png");
    const fs::path json = fs::path(::testing::TempDir()) / (walk ? "sinew_debugger_walk.json" : "sinew_debugger_idle.json");
    std::vector<std::string> args = {"--frames", "60", "--screenshot", shot.string(), "--debugger-json", json.string()};
    if (walk) args.insert(args.end(), {"--keys", "0.1:W"});
    const ProgramResult result = view_under_xvfb(args);
    ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
    const Image image = load_png(shot);
    const nlohmann::json doc = load_json(json);
    ASSERT_EQ(doc["machines"].size(), 1u) << doc.dump();
    const nlohmann::json& machine = doc["machines"][0];
    const std::string active = walk ? "walk" : "idle";
    const std::string other = walk ? "idle" : "walk";
    EXPECT_EQ(machine["current"], active);
    EXPECT_EQ(summary_line(result.out, "state"), active);
    // The debugger window is at the right edge; its boxes are on screen, right of the 3D view.
    EXPECT_GT(doc["window_width_px"].get<double>(), 300.0);
    EXPECT_GT(state_box(machine, "idle")[0].get<int>(), 1280 - doc["window_width_px"].get<int>());
    EXPECT_GT(fill_share(image, state_box(machine, active), 36, 150, 64), 0.5) << active;
    EXPECT_LT(fill_share(image, state_box(machine, other), 36, 150, 64), 0.01) << other;
    EXPECT_GT(fill_share(image, state_box(machine, other), 52, 56, 66), 0.5) << other;
    EXPECT_LT(fill_share(image, state_box(machine, "run"), 36, 150, 64), 0.01);
    EXPECT_GT(robot_pixels(image), 5000u);  // the robot is still in view between the two windows
    if (walk) {
      ASSERT_EQ(doc["events"].size(), 1u) << doc.dump();
      EXPECT_EQ(doc["events"][0]["name"], "locomotion: idle -> walk");
      EXPECT_NEAR(doc["events"][0]["t_s"].get<double>(), 0.1 + 2.0 * kFrame_s, 1.5 * kFrame_s);
    }
  }
}

// W from 0.1 s; P pauses at 1.0 s (frame 60); [ held for 30 frames steps back to frame 29
// (t = 0.5 s, walking at 1.2 m/s: 24 ticks at 3 m/s^2); W is let go; P at 2.0 s resumes there,
// dropping frames 30..59. Live again, the speed falls at 3 m/s^2 and passes 0.1 after
// (1.2 - 0.1) / 3 s: walk -> idle at t = 0.5 + 0.367 s on the timeline. The actor travelled
// (0.05 + ... + 1.2) / 60 m walking and (1.15 + ... + 0.05) / 60 m slowing: 0.25 + 0.23 m.
TEST(ViewGraphDebugger, RewindByKeysResumesFromTheScrubbedFrame) {
  const fs::path json = fs::path(::testing::TempDir()) / "sinew_debugger_rewind.json";
  const ProgramResult result = view_under_xvfb(
      {"--frames", "150", "--keys", "0.1:W,1:P,1.05:-P,1.1:[,1.6:-[,1.7:-W,2:P,2.05:-P", "--debugger-json", json.string()});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const nlohmann::json doc = load_json(json);
  EXPECT_EQ(doc["machines"][0]["current"], "idle");
  EXPECT_EQ(doc["rewind"]["paused"], false);
  EXPECT_EQ(doc["rewind"]["frames"], 60);  // 30 kept + 30 live after the resume
  EXPECT_NEAR(doc["rewind"]["last_s"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(doc["time_s"].get<double>(), 1.0, 1e-6);
  const auto& events = doc["events"];
  ASSERT_EQ(events.size(), 3u) << doc.dump();
  EXPECT_EQ(events[0]["name"], "locomotion: idle -> walk");
  EXPECT_EQ(events[1]["source"], "rewind");
  EXPECT_EQ(events[1]["name"], "rewind: resumed, 30 later frames dropped");
  EXPECT_NEAR(events[1]["t_s"].get<double>(), 0.5, 1e-6);
  EXPECT_EQ(events[2]["name"], "locomotion: walk -> idle");
  EXPECT_NEAR(events[2]["t_s"].get<double>(), 0.5 + 1.1 / 3.0, 1.5 * kFrame_s);
  EXPECT_NEAR(doc["actor"][2].get<double>(), 0.48, 0.02) << doc["actor"].dump();
  EXPECT_EQ(summary_line(result.out, "speed"), "0.000");
}

TEST(ViewGraphDebugger, DebuggerJsonIsForGraphs) {
  const ProgramResult result = run_sinew(
      {"view", std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb", "--debugger-json", "x.json"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("--debugger-json is for graph files"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace sinew::test
