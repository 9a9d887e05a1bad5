// `sinew graph run` on the feet examples and motion matching on a mesh: foot locks over the PAB
// locomotion, walking over a terrain (--ground), the O3DE clips retargeted onto the PAB through a
// source profile. Split from graph_cli_test.cpp (same binary, graph_cli_tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "run_program.hpp"
#include "temp_file.hpp"

namespace {

using json = nlohmann::json;
using CliRun = sinew::test::ProgramResult;
using sinew::test::run_sinew_line;

const std::string kSource = SINEW_SOURCE_DIR;

// Writes `text` to a temporary file of this suite's own folder.
std::string write_graph(const std::string& name, const std::string& text) {
  return sinew::test::write_temp_file("sinew_feet_cli_test", name, text);
}

// examples/pab-foot-locks.json through the speed changes: the --contacts meter over the output's
// contacts (docs/graph-format.md, "Foot skate", "Foot locks"), the trace's contacts and foot
// locks, and the meter's errors.
TEST(GraphRun, PabFootLocksHoldTheToesDuringContacts) {
  const std::string graph = kSource + "/examples/pab-foot-locks.json";
  const std::string script = kSource + "/examples/scripts/pab-speeds.json";
  const CliRun skate = run_sinew_line("graph run " + graph + " --script " + script +
                                      " --fps 60 --duration 15 --foot-skate LeftFootThumb1,RightFootThumb1 --contacts");
  ASSERT_EQ(skate.exit_code, 0) << skate.err;
  const json contacts = json::parse(skate.out)["foot_skate"]["contacts"];
  ASSERT_EQ(contacts["feet"].size(), 2u);
  EXPECT_GT(contacts["feet"][0]["plants"].get<int>(), 5);
  EXPECT_GT(contacts["feet"][1]["plants"].get<int>(), 5);
  // Measured 0.042 cm/s, pop 0.33 cm, drift 4.2 mm (one plant released and gripped again).
  EXPECT_LT(contacts["mean_cm_s"].get<double>(), 0.1);
  EXPECT_LT(contacts["pop_cm"].get<double>(), 0.5);
  EXPECT_LT(contacts["drift_max_mm"].get<double>(), 5.0);

  const CliRun trace = run_sinew_line("graph run " + graph + " --script " + script + " --fps 60 --duration 2 --trace");
  ASSERT_EQ(trace.exit_code, 0) << trace.err;
  std::istringstream lines(trace.out);
  int locked = 0;
  for (std::string line; std::getline(lines, line);) {
    const json j = json::parse(line);
    ASSERT_TRUE(j["contacts"].contains("left")) << line;
    const json& legs = j["foot_locks"]["planted"]["legs"];
    ASSERT_EQ(legs.size(), 2u);
    for (const json& leg : legs) {
      EXPECT_LE(leg["extension"].get<double>(), 0.99 + 1e-4) << line;
      if (leg["phase"] == "locked") {
        ++locked;
        EXPECT_GE(j["contacts"][leg["contact"].get<std::string>()].get<double>(), 0.5) << line;
      }
    }
  }
  EXPECT_GT(locked, 60);

  const CliRun alone = run_sinew_line("graph run " + graph + " --duration 1 --contacts");
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_EQ(alone.err, "sinew graph run: --contacts needs --foot-skate JOINTS\n");
  const CliRun none = run_sinew_line("graph run " + kSource + "/examples/pab-locomotion.json --duration 1 --foot-skate LeftFoot --contacts");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_EQ(none.err, "sinew graph run: " + kSource + "/examples/pab-locomotion.json: --contacts: the graph declares no contacts (a top-level \"contacts\" object)\n");
  const CliRun above = run_sinew_line("graph run " + graph + " --duration 1 --foot-skate LeftLeg --contacts");
  EXPECT_EQ(above.exit_code, 1);
  EXPECT_EQ(above.err, "sinew graph run: " + graph + ": --contacts: joint 'LeftLeg' is no contact foot's joint and is below none\n");
}

// examples/pab-locomotion-terrain.json walking over examples/steps-and-slope.ground.json (three
// 12 cm steps and a ramp back down, docs/scene.md "Terrain"): the actor's height follows the
// ground, the toes hold during contacts with the locks (measured 0.021 cm/s mean, 0.35 max, drift
// 1.48 mm, pop 0.02 cm) and slide without them (3.49 cm/s mean); the ground file's errors.
TEST(GraphRun, PabWalksOverStepsAndARampWithItsFeetOnThem) {
  const std::string graph = kSource + "/examples/pab-locomotion-terrain.json";
  const std::string ground = kSource + "/examples/steps-and-slope.ground.json";
  const std::string locked = write_graph("terrain-locked.json", R"({"events": [{"t": 0, "set": {"speed": 1.2, "requested_speed": 1.2}}]})");
  const std::string unlocked =
      write_graph("terrain-unlocked.json", R"({"events": [{"t": 0, "set": {"speed": 1.2, "requested_speed": 1.2, "locks": 0}}]})");
  const std::string meter = " --fps 60 --duration 8 --foot-skate-from 1 --foot-skate LeftFootThumb1,RightFootThumb1 --contacts";
  const CliRun with = run_sinew_line("graph run " + graph + " --ground " + ground + " --script " + locked + meter);
  ASSERT_EQ(with.exit_code, 0) << with.err;
  const json on = json::parse(with.out)["foot_skate"]["contacts"];
  EXPECT_GE(on["feet"][0]["plants"].get<int>(), 5);
  EXPECT_LT(on["mean_cm_s"].get<double>(), 0.1);
  EXPECT_LT(on["max_cm_s"].get<double>(), 1.0);
  EXPECT_LT(on["drift_max_mm"].get<double>(), 2.0);
  EXPECT_LT(on["pop_cm"].get<double>(), 0.2);
  const CliRun without = run_sinew_line("graph run " + graph + " --ground " + ground + " --script " + unlocked + meter);
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_GT(json::parse(without.out)["foot_skate"]["contacts"]["mean_cm_s"].get<double>(), 2.0);

  // The actor's height (cm): on the top step (36 cm, z in [5, 7) m) at 4.5 s, back on the floor at the end.
  const CliRun trace = run_sinew_line("graph run " + graph + " --ground " + ground + " --script " + locked + " --fps 60 --duration 9.5 --trace");
  ASSERT_EQ(trace.exit_code, 0) << trace.err;
  std::istringstream lines(trace.out);
  double top = 0.0, last_y = 1.0, last_z = 0.0;
  for (std::string line; std::getline(lines, line);) {
    const json j = json::parse(line);
    const json& p = j["actor"]["position"];
    if (p[2].get<double>() >= 550.0 && p[2].get<double>() < 650.0) top = std::max(top, p[1].get<double>());
    last_y = p[1].get<double>();
    last_z = p[2].get<double>();
  }
  EXPECT_NEAR(top, 36.0, 0.5);
  EXPECT_GT(last_z, 1050.0);
  EXPECT_NEAR(last_y, 0.0, 0.5);

  // Without --ground the same graph stands on its flat default ground: the locks hold exactly.
  const CliRun flat = run_sinew_line("graph run " + graph + " --script " + locked + meter);
  ASSERT_EQ(flat.exit_code, 0) << flat.err;
  EXPECT_LT(json::parse(flat.out)["foot_skate"]["contacts"]["mean_cm_s"].get<double>(), 0.01);

  const auto error_of = [&](const std::string& name, const std::string& text) {
    const std::string file = write_graph(name, text);
    const CliRun run = run_sinew_line("graph run " + graph + " --duration 0.1 --ground " + file);
    EXPECT_EQ(run.exit_code, 1) << text;
    return std::make_pair(file, run.err);
  };
  {
    const auto [file, err] = error_of("g1.json", R"({"format": "sinew-ground", "version": 1, "patches": [{"x": [1, 0], "z": [0, 1], "height": 0.1}]})");
    EXPECT_EQ(err, "sinew graph run: --ground: " + file + ": /patches/0/x: expected [min, max], metres, min < max, |value| <= 10000\n");
  }
  {
    const auto [file, err] = error_of("g2.json", R"({"format": "sinew-ground", "version": 1, "patches": [{"x": [0, 1], "z": [0, 1], "height": [0, 1]}]})");
    EXPECT_EQ(err, "sinew graph run: --ground: " + file + ": /patches/0/along: required with a [start, end] height (\"x\" or \"z\")\n");
  }
  {
    const auto [file, err] = error_of("g3.json", R"({"format": "sinew-ground", "version": 1, "slopes": []})");
    EXPECT_EQ(err, "sinew graph run: --ground: " + file + ": /slopes: unknown key\n");
  }
  {
    const auto [file, err] = error_of("g4.json", R"({"format": "sinew-ground", "version": 2})");
    EXPECT_EQ(err, "sinew graph run: --ground: " + file + ": /version: expected 1\n");
  }
  {
    const auto [file, err] = error_of("g5.json", R"({"format": "sinew-ground", "version": 1, "patches": [{"x": [0, 1], "z": [0, 1e9], "height": 0}]})");
    EXPECT_EQ(err, "sinew graph run: --ground: " + file + ": /patches/0/z: expected [min, max], metres, min < max, |value| <= 10000\n");
  }
  const CliRun camera = run_sinew_line("graph run " + graph + " --duration 0.1 --camera 90,10");
  EXPECT_EQ(camera.exit_code, 1);
  EXPECT_EQ(camera.err, "sinew graph run: --camera needs --render\n");
}

// Motion matching on a mesh (examples/motion-matching-pab.json): the O3DE clips retargeted onto
// the PAB biped through a profile of the O3DE skeleton ("source_profile", whose names the humanoid
// auto map does not read), the database built on the retargeted clips; the scripted path moves the
// actor metres away; the entry's errors.
TEST(GraphRun, MotionMatchingPlaysRetargetedO3deClipsOnThePab) {
  const std::string graph = kSource + "/examples/motion-matching-pab.json";
  const CliRun check = run_sinew_line("graph check " + graph);
  ASSERT_EQ(check.exit_code, 0) << check.err;
  const json entry = json::parse(check.out)["clips_from"][0];
  EXPECT_EQ(entry["source_profile"], "o3de-retarget-profile.json");
  EXPECT_EQ(entry["retarget"], "humanoid");
  const CliRun run = run_sinew_line("graph run " + graph + " --script " + kSource + "/examples/scripts/mm-path.json --duration 13.5");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json actor = json::parse(run.out)["actor"]["position"];
  EXPECT_GT(std::hypot(actor[0].get<double>(), actor[2].get<double>()), 500.0);  // cm

  const std::string o3de = kSource + "/assets/O3DEMotionMatching/WalkPivotTurn1.fbx";
  const std::string pab = kSource + "/assets/PabLocomotion/skeleton.fbx";
  const std::string alone = write_graph("source-alone.json", R"({"format": "sinew-graph", "version": 2, "asset": ")" + pab +
                                                                 R"(", "clips_from": [{"file": ")" + o3de +
                                                                 R"(", "source_profile": "p.json"}], "root": {"clip": "x"}})");
  const CliRun no_retarget = run_sinew_line("graph check " + alone);
  EXPECT_EQ(no_retarget.exit_code, 1);
  EXPECT_EQ(no_retarget.err, "sinew graph check: " + alone +
                                 ": /clips_from/0/source_profile: a source profile needs \"retarget\" (the clips are matched by joint name without it)\n");
  const std::string missing = write_graph("source-missing.json", R"({"format": "sinew-graph", "version": 2, "asset": ")" + pab +
                                                                     R"(", "clips_from": [{"file": ")" + o3de +
                                                                     R"(", "retarget": "humanoid", "source_profile": "nowhere.json"}], "root": {"clip": "x"}})");
  const CliRun not_found = run_sinew_line("graph check " + missing);
  EXPECT_EQ(not_found.exit_code, 1);
  const std::string folder = std::filesystem::path(missing).parent_path().string();
  EXPECT_EQ(not_found.err, "sinew graph check: " + missing + ": /clips_from/0/source_profile: " + folder +
                               "/nowhere.json: cannot open the retarget profile\n");
  // Without the profile, the auto map cannot read O3DE's names.
  const std::string automap = write_graph("source-automap.json", R"({"format": "sinew-graph", "version": 2, "asset": ")" + pab +
                                                                     R"(", "clips_from": [{"file": ")" + o3de +
                                                                     R"(", "retarget": "humanoid"}], "root": {"clip": "x"}})");
  const CliRun unread = run_sinew_line("graph check " + automap);
  EXPECT_EQ(unread.exit_code, 1);
  EXPECT_NE(unread.err.find("not a humanoid"), std::string::npos) << unread.err;
}

}  // namespace
