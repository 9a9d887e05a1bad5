// `sinew graph run` on examples/robot-locomotion.json: state sequence, transition frames and
// durations at 30/60/144 fps, mid-crossfade poses against an independent blend of the clips,
// byte-identical reruns, and malformed graphs failing with file + JSON path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/inertialization.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "run_program.hpp"
#include "temp_file.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using CliRun = sinew::test::ProgramResult;
using sinew::test::run_sinew_line;

const std::string kSource = SINEW_SOURCE_DIR;
const std::string kGraph = kSource + "/examples/robot-locomotion.json";
const std::string kScript = kSource + "/examples/scripts/robot-demo.json";
constexpr double kCrossfade_s = 0.2;  // every transition of the example
constexpr float kMatrixTolerance = 2e-5f;

std::vector<json> trace_lines(const std::string& out) {
  std::vector<json> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  return lines;
}

struct Switch {
  std::string to;
  double t_s;  // first frame of the new state
  int fade_frames;
};

std::vector<Switch> switches(const std::vector<json>& lines) {
  std::vector<Switch> out;
  std::string state;
  for (const json& line : lines) {
    if (line["state"] != state) {
      state = line["state"].get<std::string>();
      out.push_back({state, line["t"].get<double>(), 0});
    }
    if (line["status"] == "transitioning") ++out.back().fade_frames;
  }
  return out;
}

class GraphRunAtFps : public ::testing::TestWithParam<int> {};

TEST_P(GraphRunAtFps, StateSequenceTransitionFramesAndDurations) {
  const int fps = GetParam();
  const CliRun run = run_sinew_line("graph run " + kGraph + " --script " + kScript + " --fps " + std::to_string(fps) +
                                 " --duration 10 --trace");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> lines = trace_lines(run.out);
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(10 * fps + 1));
  EXPECT_EQ(lines.front()["t"], 0.0);
  EXPECT_EQ(lines.front()["status"], "normal");
  EXPECT_TRUE(lines.front()["transition"].is_null());

  // Script: speed 1.5 at 1 s, 3 at 3 s, jump at 4.2 s, speed 0 at 6 s, wave at 7 s.
  // Jump (0.708 s) and Wave (1.833 s) are once-clips left when they finish.
  const double jump_s = 0.708333313465, wave_s = 1.833333373070;  // float32 key times
  const std::vector<Switch> expected = {{"idle", 0.0, 0},   {"walk", 1.0, 0},          {"run", 3.0, 0},
                                        {"jump", 4.2, 0},   {"run", 4.2 + jump_s, 0},  {"idle", 6.0, 0},
                                        {"wave", 7.0, 0},   {"idle", 7.0 + wave_s, 0}};
  const std::vector<Switch> actual = switches(lines);
  ASSERT_EQ(actual.size(), expected.size()) << run.out.substr(0, 2000);
  const double frame_s = 1.0 / fps;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(actual[i].to, expected[i].to) << i;
    // A switch happens in the first frame at or after its cause: within one frame after it.
    EXPECT_GE(actual[i].t_s, expected[i].t_s - 1e-6) << actual[i].to << " at " << fps << " fps";
    EXPECT_LT(actual[i].t_s, expected[i].t_s + frame_s + 1e-6) << actual[i].to << " at " << fps << " fps";
    if (i == 0) continue;
    // The fade covers kCrossfade_s: frames with status "transitioning", then one "finished".
    EXPECT_NEAR(actual[i].fade_frames * frame_s, kCrossfade_s, frame_s + 1e-9) << actual[i].to;
  }
  // During a fade the weight is elapsed / duration (linear curve).
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k]["status"] != "transitioning") continue;
    std::size_t start = k;
    while (start > 0 && lines[start]["transition"]["weight"].get<double>() > 0.0) --start;
    const double elapsed_s = lines[k]["t"].get<double>() - lines[start]["t"].get<double>();
    EXPECT_NEAR(lines[k]["transition"]["weight"].get<double>(), elapsed_s / kCrossfade_s, 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(Fps, GraphRunAtFps, ::testing::Values(30, 60, 144));

TEST(GraphRun, RepeatedRunsAreByteIdentical) {
  const std::string args = "graph run " + kGraph + " --script " + kScript +
                           " --fps 60 --duration 8 --trace --pose-times 1.05,4.3,6.1";
  const CliRun first = run_sinew_line(args);
  const CliRun second = run_sinew_line(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_FALSE(first.out.empty());
  EXPECT_EQ(first.out, second.out);
}

// The pose at t in the idle -> walk fade (switch at 1.0 s) must be the blend of Idle frozen at
// 1.0 s and Walking at t - 1.0 s with weight (t - 1.0) / 0.2, computed here from the clips.
TEST(GraphRun, MidCrossfadePoseIsTheBlendOfBothStates) {
  const auto asset = sinew::import_asset(kSource + "/assets/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const sinew::Clip& idle = asset->clips[*asset->find_clip("Idle")];
  const sinew::Clip& walk = asset->clips[*asset->find_clip("Walking")];
  const sinew::Skeleton& skeleton = asset->skeleton;

  for (const int fps : {30, 144}) {
    const CliRun run = run_sinew_line("graph run " + kGraph + " --script " + kScript + " --fps " + std::to_string(fps) +
                                   " --duration 2 --pose-times 1.05,1.1,1.15");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json doc = json::parse(run.out);
    ASSERT_EQ(doc["samples"].size(), 3u);
    for (const json& sample : doc["samples"]) {
      const double t = sample["time"].get<double>();
      const auto weight = static_cast<float>((t - 1.0) / kCrossfade_s);
      std::vector<sinew::Transform> a(skeleton.joint_count()), b(skeleton.joint_count());
      sinew::SamplingCache ca(idle), cb(walk);
      sinew::sample_clip(idle, skeleton.rest_local(), 1.0f, ca, a);
      sinew::sample_clip(walk, skeleton.rest_local(), static_cast<float>(t - 1.0), cb, b);
      sinew::blend_two(a, b, weight, a);
      std::vector<glm::mat4> model(skeleton.joint_count());
      sinew::local_to_model(skeleton.parents(), a, model);

      const json& joints = doc["joints"];
      for (std::size_t j = 0; j < joints.size(); ++j) {
        const int node = joints[j]["node"].get<int>();
        std::size_t s = 0;
        while (s < asset->joint_node.size() && asset->joint_node[s] != node) ++s;
        ASSERT_LT(s, asset->joint_node.size());
        const float* expected = &model[s][0][0];
        for (int e = 0; e < 16; ++e) {
          ASSERT_NEAR(sample["model"][j][e].get<float>(), expected[e], kMatrixTolerance)
              << "t=" << t << " fps=" << fps << " joint " << joints[j]["name"] << " element " << e;
        }
      }
    }
  }
}

// examples/robot-inertialize.json at 30 fps, punch at 0.5 s: the switch frame shows the source
// (Running at 0.5 s), a frame later the target plus the decaying offset computed here from the
// documented rule (source velocity from the frame before, the target at its entry as its own
// earlier pose), and from the end of the 0.3 s on exactly the target (Punch at its time).
TEST(GraphRun, InertializedTransitionPosesFollowTheDocumentedRule) {
  const auto asset = sinew::import_asset(kSource + "/assets/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const sinew::Clip& run_clip = asset->clips[*asset->find_clip("Running")];
  const sinew::Clip& punch = asset->clips[*asset->find_clip("Punch")];
  const sinew::Skeleton& skeleton = asset->skeleton;
  const std::size_t n = skeleton.joint_count();
  const auto sample = [&](const sinew::Clip& clip, double t) {
    std::vector<sinew::Transform> pose(n);
    sinew::SamplingCache cache(clip);
    sinew::sample_clip(clip, skeleton.rest_local(), static_cast<float>(t), cache, pose);
    return pose;
  };
  const double dt = 1.0 / 30.0, duration = 0.3;
  std::vector<sinew::InertialJoint> state(n);
  const auto earlier = sample(run_clip, 14 * dt), source = sample(run_clip, 15 * dt), target = sample(punch, 0.0);
  sinew::start_inertialization(earlier, source, target, target, static_cast<float>(dt), static_cast<float>(duration), state);
  // At the switch (frames_after 0) that is the source up to float rounding: checked below.
  const auto expected_at = [&](int frames_after) {
    std::vector<sinew::Transform> out = sample(punch, frames_after * dt);
    sinew::apply_inertialization(state, static_cast<float>(frames_after * dt), out, out);
    return out;
  };

  const CliRun run = run_sinew_line("graph run " + kSource + "/examples/robot-inertialize.json --script " +
                                    kSource + "/examples/scripts/robot-punch.json --fps 30 --duration 1.2" +
                                    " --pose-times 0.5,0.6,0.9");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  ASSERT_EQ(doc["samples"].size(), 3u);
  const int frames_after[] = {0, 3, 12};
  for (std::size_t i = 0; i < 3; ++i) {
    const json& sample_json = doc["samples"][i];
    std::vector<glm::mat4> model(n);
    sinew::local_to_model(skeleton.parents(), expected_at(frames_after[i]), model);
    const json& joints = doc["joints"];
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const int node = joints[j]["node"].get<int>();
      std::size_t s = 0;
      while (s < asset->joint_node.size() && asset->joint_node[s] != node) ++s;
      ASSERT_LT(s, asset->joint_node.size());
      const float* expected = &model[s][0][0];
      for (int e = 0; e < 16; ++e) {
        // Relative: the robot's matrices hold scales of 100 (its centimetre nodes).
        ASSERT_NEAR(sample_json["model"][j][e].get<float>(), expected[e], kMatrixTolerance * std::max(1.0f, std::abs(expected[e])))
            << "t=" << sample_json["time"] << " joint " << joints[j]["name"] << " element " << e;
      }
    }
  }
  std::vector<glm::mat4> source_model(n), switch_model(n);
  sinew::local_to_model(skeleton.parents(), source, source_model);
  sinew::local_to_model(skeleton.parents(), expected_at(0), switch_model);
  for (std::size_t j = 0; j < n; ++j) {
    for (int e = 0; e < 16; ++e) {
      ASSERT_NEAR(switch_model[j][e / 4][e % 4], source_model[j][e / 4][e % 4],
                  2e-4f * std::max(1.0f, std::abs(source_model[j][e / 4][e % 4])))
          << "joint " << j << " element " << e;
    }
  }
  const json& mid = doc["samples"][1]["graph"]["trace"]["transition"];
  EXPECT_EQ(mid["blend"], "inertialize");
  EXPECT_NEAR(mid["elapsed"].get<double>(), 0.1, 1e-9);
  EXPECT_TRUE(doc["samples"][2]["graph"]["trace"]["transition"].is_null());
}

// Writes `text` to a temporary graph file next to the example (so its asset path resolves).
std::string write_graph(const std::string& name, const std::string& text) {
  return sinew::test::write_temp_file("sinew_graph_cli_test", name, text);
}

TEST(GraphRun, MalformedGraphsFailWithFileAndJsonPath) {
  std::ifstream in(kGraph);
  std::ostringstream text;
  text << in.rdbuf();
  std::string graph = text.str();
  const std::string asset_abs = kSource + "/assets/RobotExpressive/RobotExpressive.glb";
  graph.replace(graph.find("../assets/RobotExpressive/RobotExpressive.glb"),
                std::string("../assets/RobotExpressive/RobotExpressive.glb").size(), asset_abs);

  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {R"("clip": "Walking")", R"("clip": "Wlk")", "/machines/0/states/1/clip: unknown clip 'Wlk'"},
      {R"("when": "speed > 2.0")", R"("when": "speed >> 2.0")", "/machines/0/transitions/1/when: column 8:"},
      {R"("when": "speed > 0.1")", R"("when": "sped > 0.1")",
       "/machines/0/transitions/2/when: column 1: unknown parameter 'sped'"},
      {R"({"name": "punch", "clip": "Punch", "mode": "once"})", R"({"name": "punch", "machine": "locomotion"})",
       "/machines/0/states/5/machine: sub-graph cycle"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::string bad = graph;
    const std::size_t at = bad.find(cases[i].from);
    ASSERT_NE(at, std::string::npos) << cases[i].from;
    bad.replace(at, cases[i].from.size(), cases[i].to);
    const std::string file = write_graph("bad" + std::to_string(i) + ".json", bad);
    const CliRun run = run_sinew_line("graph run " + file + " --fps 30 --duration 1");
    EXPECT_NE(run.exit_code, 0) << cases[i].to;
    EXPECT_NE(run.err.find(file + ": " + cases[i].message), std::string::npos) << run.err;
  }
}

// Nested machine + blend: the trace's state is the path through the machines.
TEST(GraphRun, NestedExampleReportsStatePaths) {
  const CliRun run = run_sinew_line("graph run " + kSource + "/examples/robot-nested.json --script " + kSource +
                                    "/examples/scripts/robot-nested-demo.json --fps 60 --duration 6 --trace");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::vector<std::string> sequence;
  for (const Switch& s : switches(trace_lines(run.out))) sequence.push_back(s.to);
  // Jump returns to "ground", which restarts at its initial state "idle", then moves on.
  const std::vector<std::string> expected = {"ground/idle", "ground/move", "jump", "ground/idle", "ground/move",
                                             "ground/idle"};
  EXPECT_EQ(sequence, expected);
}

TEST(GraphCheck, PrintsTheBoundGraphOrTheError) {
  CliRun run = run_sinew_line("graph check " + kGraph);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc["machines"][0]["name"], "locomotion");
  EXPECT_EQ(doc["machines"][0]["states"],
            json::parse(R"(["idle", "walk", "run", "jump", "wave", "punch"])"));
  EXPECT_EQ(doc["parameters"][0]["name"], "speed");

  const std::string file = write_graph("unreachable.json", R"({"format": "sinew-graph", "version": 1,
    "asset": ")" + kSource + R"(/assets/RobotExpressive/RobotExpressive.glb",
    "machines": [{"name": "m", "states": [{"name": "a", "clip": "Idle"}, {"name": "b", "clip": "Walking"}]}],
    "root": {"machine": "m"}})");
  run = run_sinew_line("graph check " + file);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find(file + ": /machines/0/states/1: state 'b' is unreachable"), std::string::npos) << run.err;
}

TEST(GraphRun, ScriptErrorsAndRenderWithoutRenderer) {
  const std::string script = write_graph("bad-script.json", R"({"events": [{"t": 1, "set": {"sped": 1}}]})");
  CliRun run = run_sinew_line("graph run " + kGraph + " --script " + script + " --fps 30 --duration 1");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find(script + ": /events/0/set/sped: unknown parameter 'sped'"), std::string::npos) << run.err;
  // A .png is refused with a message naming --render, with or without the renderer (with it, a
  // .gif works: tests/apps/view_graph_test.cpp).
  run = run_sinew_line("graph run " + kGraph + " --fps 30 --duration 1 --render out.png");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.err.find("--render"), std::string::npos) << run.err;
}

// --fps, --duration and --pose-times are bounded (docs/graph-format.md, "Limits"): a hostile
// command line fails at once instead of looping or allocating for ever.
TEST(GraphRun, RunLengthIsBounded) {
  struct Case {
    std::string options, message;
  };
  const std::vector<Case> cases = {
      {"--fps 60 --duration 1e300", "sinew graph run: --duration must be a number of seconds >= 0 and <= 86400\n"},
      {"--fps 1e300 --duration 1", "sinew graph run: --fps must be a number > 0 and <= 1000\n"},
      {"--fps 0 --duration 1", "sinew graph run: --fps must be a number > 0 and <= 1000\n"},
      {"--fps 60 --duration 1 --pose-times 0.5,1e300", "sinew graph run: --pose-times must be <= 86400\n"},
      {"--fps 1000 --duration 86400",
       "sinew graph run: the run would take 86400001 frames, more than 10000000 (--duration or the last "
       "--pose-times, times --fps, plus 1)\n"},
      {"--fps 200 --duration 1 --pose-times 50000",
       "sinew graph run: the run would take 10000001 frames, more than 10000000 (--duration or the last "
       "--pose-times, times --fps, plus 1)\n"},
  };
  for (const Case& c : cases) {
    const CliRun run = run_sinew_line("graph run " + kGraph + " " + c.options);
    EXPECT_EQ(run.exit_code, 1) << c.options;
    EXPECT_EQ(run.err, c.message) << c.options;
  }
  // The largest run allowed starts (one frame: 0 s).
  const CliRun one = run_sinew_line("graph run " + kGraph + " --fps 1000 --duration 0");
  EXPECT_EQ(one.exit_code, 0) << one.err;
}

// The PAB locomotion example (version 2): the blend space as bound, root motion summed into the
// actor frame by frame, the foot skate report and the speed-driven fallback.
TEST(GraphRun, PabLocomotionRootMotionAndFootSkate) {
  const std::string graph = kSource + "/examples/pab-locomotion.json";
  const std::string script = kSource + "/examples/scripts/pab-speeds.json";
  const CliRun check = run_sinew_line("graph check " + graph);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const json doc = json::parse(check.out);
  ASSERT_EQ(doc["blend_spaces"].size(), 1u);
  const json& positions = doc["blend_spaces"][0]["positions"];
  // Derived from each clip's root motion: 142.53 cm per 1.333 s, 250 cm per 0.8 s, ... in m/s.
  EXPECT_NEAR(positions[0].get<double>(), 1.42530 / (4.0 / 3.0), 1e-3);
  EXPECT_NEAR(positions[1].get<double>(), 2.50 / 0.8, 1e-3);
  EXPECT_EQ(doc["blend_spaces"][0]["markers"], json::array({"foot_r_down", "foot_l_down"}));
  EXPECT_EQ(doc["clips_from"], json::array({"../assets/PabLocomotion/locomotions.fbx"}));

  const CliRun trace = run_sinew_line("graph run " + graph + " --script " + script + " --fps 60 --duration 8 --trace");
  ASSERT_EQ(trace.exit_code, 0) << trace.err;
  std::istringstream lines(trace.out);
  double z = 0.0;
  json last;
  for (std::string line; std::getline(lines, line);) {
    last = json::parse(line);
    z += last["root_motion"]["translation"][2].get<double>();  // straight on: deltas add up along +Z
    EXPECT_NEAR(last["actor"]["position"][2].get<double>(), z, 1e-3) << line;
  }
  EXPECT_EQ(last["state"], "move");
  // 0.5 s standing, then 1.2, 3 and 5 m/s with smoothing: well over 15 m by 8 s.
  EXPECT_GT(z, 1500.0);
  EXPECT_LT(std::fabs(last["actor"]["position"][0].get<double>()), 50.0);  // a few cm of drift at most

  const CliRun skate = run_sinew_line("graph run " + graph + " --script " + script +
                                      " --fps 60 --duration 8 --foot-skate LeftFootThumb1,RightFootThumb1");
  ASSERT_EQ(skate.exit_code, 0) << skate.err;
  const json report = json::parse(skate.out)["foot_skate"];
  ASSERT_EQ(report["feet"].size(), 2u);
  EXPECT_GT(report["feet"][0]["planted_pairs"].get<int>(), 50);
  // At the level of the clips themselves (7-22 cm/s, docs/graph-format.md); far below the swing.
  EXPECT_LT(report["mean_cm_s"].get<double>(), 25.0);
  const CliRun bad = run_sinew_line("graph run " + graph + " --duration 1 --foot-skate LeftFot");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err, "sinew graph run: --foot-skate: the skeleton has no joint 'LeftFot'\n");
}

}  // namespace

namespace {

// Events (docs/graph-format.md, "Events"): Walking (loops) with step_l at 0.23 s and step_r at
// 0.71 s. The trace lists each crossing on the frame whose update crossed it; --pose-times
// samples list every crossing since the previous requested time, at any frame rate.
TEST(GraphRun, EventsInTheTraceAndBetweenRequestedPoseTimes) {
  const std::string graph = write_graph("events.json", R"({"format": "sinew-graph", "version": 2, "asset": ")" + kSource +
                                                           R"(/assets/RobotExpressive/RobotExpressive.glb",
    "clips": [{"clip": "Walking", "events": [{"name": "step_l", "time": 0.23}, {"name": "step_r", "time": 0.71}]}],
    "root": {"clip": "Walking"}})");
  const CliRun check = run_sinew_line("graph check " + graph);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const double duration_s = json::parse(check.out)["clips"][0]["duration"].get<double>();
  ASSERT_NEAR(duration_s, 0.9583333, 1e-6);

  // Trace at 10 fps for 2 s: image x = t + n * duration fires on frame ceil(10 x) / 10, at
  // offset x - (frame - 0.1).
  const CliRun trace = run_sinew_line("graph run " + graph + " --fps 10 --duration 2 --trace");
  ASSERT_EQ(trace.exit_code, 0) << trace.err;
  struct Expected {
    std::size_t frame;
    std::string name;
    double time_s, offset_s;
  };
  std::vector<Expected> expected;
  for (int n = 0; n < 3; ++n) {
    for (const auto& [name, t] : {std::pair<std::string, double>{"step_l", 0.23}, {"step_r", 0.71}}) {
      const double x = t + n * duration_s;
      const auto frame = static_cast<std::size_t>(std::ceil(x * 10.0));
      if (frame <= 20) expected.push_back({frame, name, t, x - (frame - 1) / 10.0});
    }
  }
  std::sort(expected.begin(), expected.end(), [](const Expected& a, const Expected& b) { return a.frame < b.frame; });
  ASSERT_EQ(expected.size(), 4u);  // 0.23, 0.71, 1.188, 1.668 (2.147 is past the run)
  const std::vector<json> lines = trace_lines(trace.out);
  ASSERT_EQ(lines.size(), 21u);
  std::size_t next = 0;
  for (std::size_t f = 0; f < lines.size(); ++f) {
    for (const json& e : lines[f]["events"]) {
      ASSERT_LT(next, expected.size()) << lines[f].dump();
      EXPECT_EQ(f, expected[next].frame) << lines[f].dump();
      EXPECT_EQ(e["name"], expected[next].name);
      EXPECT_EQ(e["clip"], "Walking");
      EXPECT_DOUBLE_EQ(e["time"].get<double>(), expected[next].time_s);
      EXPECT_NEAR(e["offset"].get<double>(), expected[next].offset_s, 1e-6);
      EXPECT_EQ(e["weight"].get<double>(), 1.0);
      ++next;
    }
  }
  EXPECT_EQ(next, expected.size());

  // Pose times, unsorted, between frames and on one (0.5 at 10 fps): (0, 0.15] none, (0.15, 0.25]
  // step_l, (0.25, 0.5] and (0.5, 0.65] none, (0.65, 0.75] step_r, (0.75, 1.9] the next cycle's
  // step_l (1.188) and step_r (1.668).
  const std::vector<std::vector<std::string>> wanted = {{"step_l", "step_r"}, {}, {}, {"step_l"}, {}, {"step_r"}};
  for (const int fps : {10, 7, 60}) {
    const CliRun poses = run_sinew_line("graph run " + graph + " --fps " + std::to_string(fps) +
                                        " --duration 0 --pose-times 1.9,0.15,0.5,0.25,0.65,0.75");
    ASSERT_EQ(poses.exit_code, 0) << poses.err;
    const json samples = json::parse(poses.out)["samples"];
    ASSERT_EQ(samples.size(), wanted.size());
    for (std::size_t i = 0; i < wanted.size(); ++i) {
      std::vector<std::string> names;
      for (const json& e : samples[i]["graph"]["trace"]["events"]) names.push_back(e["name"].get<std::string>());
      EXPECT_EQ(names, wanted[i]) << "sample " << i << " at " << fps << " fps";
    }
  }
}

}  // namespace
