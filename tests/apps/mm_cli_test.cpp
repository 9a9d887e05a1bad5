// `sinew mm build / info / features` on the two O3DE clips of assets/: the summary it prints, the
// file it writes (read back by info and features), and its errors naming the file, the JSON
// pointer or the option.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace sinew {
namespace {

using test::run_sinew;

const std::string kRun = std::string(SINEW_ASSETS_DIR) + "/O3DEMotionMatching/RunPivotTurn1.fbx";
const std::string kWalk = std::string(SINEW_ASSETS_DIR) + "/O3DEMotionMatching/WalkPivotTurn1.fbx";
const std::string kSchema = std::string(SINEW_SOURCE_DIR) + "/examples/motion-matching-schema.json";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(MmCli, BuildInfoAndFeatures) {
  const std::string out = ::testing::TempDir() + "two.mmdb";
  const auto built = run_sinew({"mm", "build", kSchema, "--clips-from", kRun, kWalk, "--out", out, "--json"});
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const auto summary = nlohmann::json::parse(built.out);
  EXPECT_EQ(summary["clips"], 2);
  EXPECT_EQ(summary["features"], 27);
  EXPECT_EQ(summary["channels"], 7);
  // RunPivotTurn1 35.8 s and WalkPivotTurn1 47.1 s at 60 Hz, less 62 keys each.
  EXPECT_EQ(summary["frames"].get<int>(), summary["keys"].get<int>() - 124);
  EXPECT_GT(summary["bytes"].get<int>(), 4 * 27 * summary["frames"].get<int>());
  EXPECT_TRUE(built.err.empty()) << built.err;  // no progress line off a terminal

  const auto plain = run_sinew({"mm", "build", kSchema, "--clips-from", kRun, "--out", out});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.out.find(" frames searchable of "), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find(" in 1 clips, 27 features in 7 channels, "), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find(" s, build "), std::string::npos) << plain.out;

  const auto info = run_sinew({"mm", "info", out, "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto doc = nlohmann::json::parse(info.out);
  EXPECT_EQ(doc["root"], "root");
  EXPECT_EQ(doc["skeleton_joints"], 182);
  EXPECT_EQ(doc["clips"][0]["name"], "RunPivotTurn1");
  EXPECT_EQ(doc["channels"][6]["name"], "trajectory_direction");
  EXPECT_EQ(doc["channels"][6]["first_dim"], 21);
  EXPECT_EQ(doc["channels"][0]["group"], "foot_position");
  EXPECT_EQ(doc["channels"][0]["scale"].size(), 3u);

  const auto features = run_sinew({"mm", "features", out, "--frames", "0,10", "--json"});
  ASSERT_EQ(features.exit_code, 0) << features.err;
  const auto frames = nlohmann::json::parse(features.out);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0]["clip"], "RunPivotTurn1");
  EXPECT_EQ(frames[0]["key"], 2);
  EXPECT_EQ(frames[1]["key"], 12);
  EXPECT_NEAR(frames[1]["time_s"].get<double>(), 0.2, 1e-9);
  ASSERT_EQ(frames[0]["raw"].size(), 27u);
  // normalised = (raw - mean) * scale, from info's numbers.
  const double raw = frames[1]["raw"][4].get<double>();
  const double mean = doc["channels"][1]["mean"][1].get<double>();
  const double scale = doc["channels"][1]["scale"][1].get<double>();
  EXPECT_NEAR(frames[1]["normalised"][4].get<double>(), (raw - mean) * scale, 1e-4);
  const auto past = run_sinew({"mm", "features", out, "--frames", "9999999"});
  EXPECT_EQ(past.exit_code, 1);
  EXPECT_NE(past.err.find("--frames: "), std::string::npos) << past.err;
}

TEST(MmCli, ErrorsNameTheFileAndField) {
  const std::string out = ::testing::TempDir() + "bad.mmdb";
  const std::string missing_joint = write_temp("missing_joint.json", R"({"version": 1, "root": "root", "skip_first_keys": 1,
    "channels": [{"name": "toe", "type": "bone_position", "joint": "L_toe"}]})");
  auto r = run_sinew({"mm", "build", missing_joint, "--clips-from", kRun, "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "sinew mm build: " + missing_joint + ": /channels/0/joint: no joint named 'L_toe' in the skeleton (182 joints)\n");
  const std::string still = write_temp("still.json", R"({"version": 1, "root": "root", "skip_first_keys": 1,
    "channels": [{"name": "root_position", "type": "bone_position", "joint": "root"}]})");
  r = run_sinew({"mm", "build", still, "--clips-from", kRun, "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(still + ": /channels/0: channel 'root_position' (group 'root_position') has no variance over the database"),
            std::string::npos)
      << r.err;
  r = run_sinew({"mm", "build", kSchema, "--clips-from", "/nonexistent.fbx", "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("sinew mm build: --clips-from: /nonexistent.fbx"), std::string::npos) << r.err;
  r = run_sinew({"mm", "build", "/nonexistent.json", "--clips-from", kRun, "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("sinew mm build: /nonexistent.json: cannot read it"), std::string::npos) << r.err;
  // A model file is not a database.
  r = run_sinew({"mm", "info", kRun});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("sinew mm info: " + kRun + ": header magic: not a .sinew file"), std::string::npos) << r.err;
}

// `sinew mm run`: the controller on a scripted path, its figures, its trace, and its errors.
TEST(MmCli, RunAScriptedPath) {
  const std::string db = ::testing::TempDir() + "run.mmdb";
  ASSERT_EQ(run_sinew({"mm", "build", kSchema, "--clips-from", kRun, kWalk, "--out", db}).exit_code, 0);
  const auto ran = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--path", "stop", "--speed", "1.5", "--json"});
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  const auto doc = nlohmann::json::parse(ran.out);
  EXPECT_EQ(doc["path"], "stop");
  EXPECT_EQ(doc["duration_s"], 9.0);
  // A search every 0.1 s (6 updates at 60 fps) and at the two goal changes beyond the interval.
  EXPECT_GE(doc["searches"].get<int>(), 90);
  EXPECT_LE(doc["searches"].get<int>(), 93);
  // 1 s windows [i, i + 60] of updates with no goal change inside (changes at updates 180 and 360 of
  // 540): starts 0..119, 180..299 and 360..480.
  EXPECT_EQ(doc["windows"], 120 + 120 + 121);
  EXPECT_GT(doc["position_error_cm"]["mean"].get<double>(), 0.0);
  EXPECT_LE(doc["position_error_cm"]["mean"].get<double>(), doc["position_error_cm"]["p95"].get<double>() + 1e-9);
  EXPECT_LT(doc["position_error_cm"]["mean"].get<double>(), 50.0);
  EXPECT_LT(doc["facing_error_deg"]["p95"].get<double>(), 30.0);
  EXPECT_EQ(doc["longest_without_valid_match_s"], 0.0);
  EXPECT_NEAR(doc["transitions_per_s"].get<double>(), doc["transitions"].get<double>() / 9.0, 1e-9);

  const auto traced = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--path", "straight", "--trace"});
  ASSERT_EQ(traced.exit_code, 0) << traced.err;
  std::size_t lines = 0;
  for (std::size_t start = 0; start < traced.out.size();) {
    const std::size_t end = traced.out.find('\n', start);
    const std::string line = traced.out.substr(start, end - start);
    start = end == std::string::npos ? traced.out.size() : end + 1;
    if (line.empty() || line[0] != '{') continue;
    const auto search = nlohmann::json::parse(line);
    if (lines++ == 0) {
      EXPECT_EQ(search["reason"], "input_change");  // the first update's goal differs from standing
      EXPECT_NEAR(search["t"].get<double>(), 1.0 / 60.0, 1e-9);
    }
    double parts = 0.0;
    for (const auto& [name, cost] : search["channel_costs"].items()) parts += cost.get<double>();
    const double bias = search["frame"] == search["continuing_frame"] ? 0.0 : 0.5;  // the default transition cost
    EXPECT_NEAR(parts + bias, search["cost"].get<double>(), 1e-3 * (1.0 + search["cost"].get<double>()));
    EXPECT_EQ(search["channel_costs"].size(), 7u);
    EXPECT_GE(search["search_us"].get<double>(), 0.0);
  }
  EXPECT_EQ(lines, 80u);
  EXPECT_NE(traced.out.find("straight, 8.0 s at 60 fps, 3.50 m/s: position error 1 s ahead mean "), std::string::npos) << traced.out;

  const auto bad_path = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--path", "zigzag"});
  EXPECT_NE(bad_path.exit_code, 0);
  EXPECT_NE(bad_path.err.find("--path: 'zigzag' is not one of straight, turns, stop, strafe"), std::string::npos) << bad_path.err;
  const auto nan_speed = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--speed", "nan"});
  EXPECT_NE(nan_speed.exit_code, 0);
  EXPECT_NE(nan_speed.err.find("--speed: not in [0, 100] m/s"), std::string::npos) << nan_speed.err;
  // The clips in another order than the database's.
  const auto swapped = run_sinew({"mm", "run", db, "--clips-from", kWalk, kRun});
  EXPECT_NE(swapped.exit_code, 0);
  EXPECT_NE(swapped.err.find("motion matcher: clip 0 is 'WalkPivotTurn1'"), std::string::npos) << swapped.err;
}

// `sinew mm run --script`: a path of one's own; the built-in 'stop' written as a script gives the
// same figures; errors name the file and the JSON pointer.
TEST(MmCli, RunAScript) {
  const std::string db = ::testing::TempDir() + "script.mmdb";
  ASSERT_EQ(run_sinew({"mm", "build", kSchema, "--clips-from", kRun, kWalk, "--out", db}).exit_code, 0);
  const std::string stop = write_temp("stop.json", R"({"duration_s": 9, "goals": [
    {"t": 0, "speed_m_s": 1.5, "heading_deg": 0}, {"t": 3, "speed_m_s": 0, "heading_deg": 0, "facing_deg": 0},
    {"t": 6, "speed_m_s": 1.5, "heading_deg": 0}]})");
  const auto scripted = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--script", stop, "--json"});
  ASSERT_EQ(scripted.exit_code, 0) << scripted.err;
  const auto builtin = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--path", "stop", "--speed", "1.5", "--json"});
  ASSERT_EQ(builtin.exit_code, 0) << builtin.err;
  auto a = nlohmann::json::parse(scripted.out), b = nlohmann::json::parse(builtin.out);
  EXPECT_EQ(a["path"], stop);
  for (const char* key : {"windows", "position_error_cm", "facing_error_deg", "searches", "transitions"}) EXPECT_EQ(a[key], b[key]) << key;

  const auto zigzag = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--script", std::string(SINEW_SOURCE_DIR) + "/examples/scripts/mm-zigzag.json", "--json"});
  ASSERT_EQ(zigzag.exit_code, 0) << zigzag.err;
  EXPECT_EQ(nlohmann::json::parse(zigzag.out)["duration_s"], 10.0);

  const auto error_of = [&](const std::string& text) {
    const std::string file = write_temp("bad.json", text);
    const auto r = run_sinew({"mm", "run", db, "--clips-from", kRun, kWalk, "--script", file});
    EXPECT_NE(r.exit_code, 0);
    return r.err;
  };
  EXPECT_NE(error_of(R"({"duration_s": 2, "goals": [{"t": 0, "speed_m_s": 1, "heading_deg": 0}, {"t": 1, "speed_m_s": 500, "heading_deg": 0}]})")
                .find("bad.json: /goals/1/speed_m_s: not a number in [0, 100]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"duration_s": 2, "goals": [{"t": 0.5, "speed_m_s": 1, "heading_deg": 0}]})").find("bad.json: /goals/0/t: the first goal starts at 0"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"duration_s": 2, "goals": [{"t": 0, "speed": 1, "heading_deg": 0}]})").find("bad.json: /goals/0/speed: unknown field"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"goals": [{"t": 0, "speed_m_s": 1, "heading_deg": 0}]})").find("bad.json: /duration_s: missing"), std::string::npos);
  EXPECT_NE(error_of("[1, 2").find("bad.json: not a JSON object"), std::string::npos);
}

}  // namespace
}  // namespace sinew
