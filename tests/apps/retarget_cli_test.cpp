// sinew retarget and sinew inspect --humanoid: the written .sinew file read back gives, at its key
// times, the poses the in-memory retarget gives; the report's contacts hold; errors name the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "run_program.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/offline/retarget_profile.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "temp_dir_test.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;
const fs::path kAssets = SINEW_ASSETS_DIR;
const std::string kPab = (kAssets / "PabLocomotion/locomotions.fbx").string();
const std::string kRobot = (kAssets / "RobotExpressive/RobotExpressive.glb").string();
const std::string kFox = (kAssets / "Fox/Fox.glb").string();

class RetargetCli : public TempDirTest {
 protected:
  RetargetCli() : TempDirTest("retarget") {}
};

TEST_F(RetargetCli, InspectHumanoid) {
  const ProgramResult ok = run_sinew({"inspect", (kAssets / "CMU_01_01/01_01.bvh").string(), "--humanoid", "--json"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto doc = nlohmann::json::parse(ok.out);
  EXPECT_EQ(doc["profile"]["root"], "Hips");
  EXPECT_EQ(doc["profile"]["chains"]["leg_left"]["start"], "LeftUpLeg");
  const ProgramResult fox = run_sinew({"inspect", kFox, "--humanoid"});
  EXPECT_NE(fox.exit_code, 0);
  EXPECT_NE(fox.err.find("Fox.glb: not a humanoid: the head 'b_Head_05'"), std::string::npos) << fox.err;
}

TEST_F(RetargetCli, WritesTheTargetWithTheClipsAndReadsBackTheSamePoses) {
  const std::string out = (dir_ / "robot.sinew").string();
  const ProgramResult r = run_sinew({"retarget", kPab, kRobot, "--clips", "walk", "--out", out, "--report", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["report"].size(), 1u);
  for (const auto& f : doc["report"][0]["feet"]) EXPECT_LE(f["target_speed_hips"].get<double>(), 0.02) << f.dump();

  auto file = import_asset(out);
  ASSERT_TRUE(file.ok()) << file.error().message;
  ASSERT_EQ(file->clips.size(), 1u);
  EXPECT_EQ(file->clips[0].name(), "walk");
  EXPECT_GE(file->meshes.size(), 1u);  // the robot itself
  auto pab = import_asset(kPab);
  auto robot = import_asset(kRobot);
  ASSERT_TRUE(pab.ok() && robot.ok());
  auto rt = offline::make_retargeter({&pab->skeleton, kPab, nullptr}, {&robot->skeleton, kRobot, nullptr}, offline::ReferencePose::kTPose);
  ASSERT_TRUE(rt.ok()) << rt.error().message;
  const Clip& walk = pab->clips[*pab->find_clip("walk")];
  std::vector<Transform> s(pab->skeleton.joint_count()), t(robot->skeleton.joint_count()), back(t.size());
  std::vector<glm::mat4> mt(t.size()), mb(t.size());
  SamplingCache cs, cb;
  float worst = 0;
  for (int k = 0; k <= 30; ++k) {  // the keys at 60 Hz over the first half second, retargeted in order
    const float time = static_cast<float>(k) / 60.0f;
    sample_clip(walk, pab->skeleton.rest_local(), time, cs, s);
    rt->retarget(s, k == 0 ? 0.0f : 1.0f / 60.0f, t);
    sample_clip(file->clips[0], file->skeleton.rest_local(), time, cb, back);
    local_to_model(robot->skeleton.parents(), t, mt);
    local_to_model(file->skeleton.parents(), back, mb);
    for (std::size_t j = 0; j < mt.size(); ++j)
      for (int c = 0; c < 4; ++c) worst = std::max(worst, glm::length(mt[j][c] - mb[j][c]));
  }
  EXPECT_LE(worst, 1e-4f);  // the robot's model space is 4 units tall: float precision
}

// The .glb output read back by `sinew pose` (through Sinew's glTF importer) gives the joint
// matrices and skinned vertices that `sinew pose` gives on the .sinew output, which the test above
// holds equal to the in-memory retarget: vertices to 1e-5 robot units (the robot is 4.8 units
// tall), matrix entries to 1e-6 of their column's largest (its armature scales by 100); the difference is the float
// rounding of quaternion keys renormalised on import.
TEST_F(RetargetCli, GlbGivesTheSamePosesAsTheInMemoryResult) {
  const std::string glb = (dir_ / "robot.glb").string(), native = (dir_ / "robot.sinew").string();
  for (const std::string& out : {glb, native}) {
    const ProgramResult r = run_sinew({"retarget", kPab, kRobot, "--clips", "walk,run", "--out", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string times = "0,0.1,0.25,0.5,0.75,1,1.2,1.3333";
  for (const char* clip : {"walk", "run"}) {
    const ProgramResult a = run_sinew({"pose", native, "--clip", clip, "--time", times, "--json", "--vertices"});
    const ProgramResult b = run_sinew({"pose", glb, "--clip", clip, "--time", times, "--json", "--vertices"});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const auto da = nlohmann::json::parse(a.out), db = nlohmann::json::parse(b.out);
    // Joints by (name, occurrence): the two files list the skins' joints in their own orders.
    auto keys = [](const nlohmann::json& joints) {
      std::map<std::string, int> seen;
      std::vector<std::string> k;
      for (const auto& j : joints) {
        const std::string n = j["name"].get<std::string>();
        k.push_back(n + "#" + std::to_string(seen[n]++));
      }
      return k;
    };
    const auto ka = keys(da["joints"]), kb = keys(db["joints"]);
    ASSERT_EQ(ka.size(), kb.size());
    std::map<std::string, std::size_t> index_b;
    for (std::size_t i = 0; i < kb.size(); ++i) index_b[kb[i]] = i;
    ASSERT_EQ(da["samples"].size(), db["samples"].size());
    double worst_joint = 0, worst_vertex = 0;
    for (std::size_t s = 0; s < da["samples"].size(); ++s) {
      const auto& sa = da["samples"][s];
      const auto& sb = db["samples"][s];
      for (std::size_t i = 0; i < ka.size(); ++i) {
        ASSERT_TRUE(index_b.count(ka[i])) << ka[i];
        const auto& ma = sa["model"][i];
        const auto& mb = sb["model"][index_b[ka[i]]];
        ASSERT_EQ(ma.size(), mb.size());
        ASSERT_EQ(ma.size(), 16u);
        for (std::size_t col = 0; col < 4; ++col) {  // relative to the column: the robot's armature scales by 100
          double size = 1.0;
          for (std::size_t r = 0; r < 4; ++r) size = std::max(size, std::abs(ma[col * 4 + r].get<double>()));
          for (std::size_t r = 0; r < 4; ++r)
            worst_joint = std::max(worst_joint, std::abs(ma[col * 4 + r].get<double>() - mb[col * 4 + r].get<double>()) / size);
        }
      }
      ASSERT_EQ(sa["vertices"].size(), sb["vertices"].size());
      ASSERT_GT(sa["vertices"].size(), 1000u);
      for (std::size_t v = 0; v < sa["vertices"].size(); ++v)
        for (int c = 0; c < 3; ++c)
          worst_vertex = std::max(worst_vertex, std::abs(sa["vertices"][v][c].get<double>() - sb["vertices"][v][c].get<double>()));
    }
    EXPECT_LE(worst_joint, 1e-6) << clip;
    EXPECT_LE(worst_vertex, 1e-5) << clip;
  }
}

// --report as text: one block per clip with the three figures.
TEST_F(RetargetCli, ReportPrintsTheQualityFigures) {
  const ProgramResult r = run_sinew({"retarget", kPab, kRobot, "--clips", "walk", "--report"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("clip 'walk' at 120 Hz"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("largest per-frame rotation change source"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("foot skate leg_left"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cm/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bone direction arm_right"), std::string::npos) << r.out;
  // JSON: the cm/s figures are hip heights per second times 93.
  const ProgramResult j = run_sinew({"retarget", kPab, kRobot, "--clips", "walk", "--report", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  for (const auto& f : doc["report"][0]["feet"]) {
    EXPECT_NEAR(f["source_cm_s"].get<double>(), 93.0 * f["source_speed_hips"].get<double>(), 1e-4);
    EXPECT_GE(f["planted_frames"].get<int>(), 40) << f.dump();  // the biped's walk plants each foot for ~0.4 s
    EXPECT_LE(f["target_cm_s"].get<double>(), 0.5) << f.dump();
  }
}

// --clips-from FILE --retarget humanoid: the clips of another humanoid, retargeted, on inspect and
// pose; the pose equals the .sinew that `sinew retarget` writes (the same bake at 60 Hz).
TEST_F(RetargetCli, ClipsFromRetargetHumanoid) {
  const ProgramResult in = run_sinew({"inspect", kRobot, "--clips-from", kPab, "--retarget", "humanoid", "--json"});
  ASSERT_EQ(in.exit_code, 0) << in.err;
  const auto doc = nlohmann::json::parse(in.out);
  std::vector<std::string> names;
  for (const auto& c : doc["clips"]) names.push_back(c["name"].get<std::string>());
  EXPECT_NE(std::find(names.begin(), names.end(), "walk"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "Walking"), names.end());  // the robot's own clips stay
  const std::string native = (dir_ / "robot.sinew").string();
  ASSERT_EQ(run_sinew({"retarget", kPab, kRobot, "--out", native}).exit_code, 0);
  const ProgramResult a = run_sinew({"pose", kRobot, "--clips-from", kPab, "--retarget", "humanoid", "--clip", "walk", "--time", "0,0.3,0.9", "--json"});
  const ProgramResult b = run_sinew({"pose", native, "--clip", "walk", "--time", "0,0.3,0.9", "--json"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto da = nlohmann::json::parse(a.out), db = nlohmann::json::parse(b.out);
  ASSERT_EQ(da["samples"].size(), 3u);
  double worst = 0;
  for (std::size_t s = 0; s < 3; ++s)
    for (std::size_t j = 0; j < da["samples"][s]["model"].size(); ++j)
      for (std::size_t c = 0; c < 16; ++c)
        worst = std::max(worst, std::abs(da["samples"][s]["model"][j][c].get<double>() - db["samples"][s]["model"][j][c].get<double>()));
  EXPECT_EQ(worst, 0.0);  // the same bake, the same floats
  // Errors: --retarget without --clips-from, a missing profile, a clip file that is not a humanoid.
  EXPECT_NE(run_sinew({"inspect", kRobot, "--retarget", "humanoid"}).exit_code, 0);
  const ProgramResult missing = run_sinew({"inspect", kRobot, "--clips-from", kPab, "--retarget", (dir_ / "p.json").string()});
  EXPECT_NE(missing.err.find("p.json: cannot open the retarget profile"), std::string::npos) << missing.err;
  const ProgramResult fox = run_sinew({"inspect", kRobot, "--clips-from", kFox, "--retarget", "humanoid"});
  EXPECT_NE(fox.err.find("Fox.glb: not a humanoid"), std::string::npos) << fox.err;
}

// A BVH humanoid (hips, spine, head, two legs of three joints; centimetres), with the left leg's
// knee and foot offsets given, or without legs.
std::string little_bvh(const std::string& knee, const std::string& foot, bool legs = true) {
  auto joint = [](const std::string& name, const std::string& offset, const std::string& body) {
    return "JOINT " + name + "\n{\nOFFSET " + offset + "\nCHANNELS 3 Zrotation Xrotation Yrotation\n" + body + "}\n";
  };
  const std::string end = "End Site\n{\nOFFSET 0 -5 10\n}\n";
  std::string s = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  s += joint("Spine", "0 30 0", joint("Head", "0 40 0", "End Site\n{\nOFFSET 0 10 0\n}\n"));
  int channels = 12;
  if (legs) {
    s += joint("LeftUpLeg", "10 0 0", joint("LeftLeg", knee, joint("LeftFoot", foot, end)));
    s += joint("RightUpLeg", "-10 0 0", joint("RightLeg", "0 -45 0", joint("RightFoot", "0 -45 0", end)));
    channels += 18;
  }
  s += "}\nMOTION\nFrames: 2\nFrame Time: 0.0333333\n";
  for (int f = 0; f < 2; ++f) {
    s += "0 90 0";
    for (int c = 3; c < channels; ++c) s += " 0";
    s += "\n";
  }
  return s;
}

// Bad input (issue 20, item 7): each a clear error naming the file and the joint, exit code 1 (no
// crash, no output file).
TEST_F(RetargetCli, BadInputNamesTheFileAndTheJoint) {
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  };
  const std::string man = write("man.bvh", little_bvh("0 -45 0", "0 -45 0"));
  const std::string out = (dir_ / "out.sinew").string();
  ASSERT_EQ(run_sinew({"retarget", kPab, man, "--clips", "walk", "--out", out}).exit_code, 0);  // the control
  ASSERT_TRUE(fs::remove(out));
  struct Bad {
    std::string file;
    bool as_source;
    std::string error;
  };
  const Bad cases[] = {
      {write("no_legs.bvh", little_bvh("", "", false)), false,
       "no_legs.bvh: not a humanoid: no left upper leg (no joint named like LeftUpLeg"},
      {write("zero_leg.bvh", little_bvh("0 0 0", "0 0 0")), false,
       "zero_leg.bvh: chain 'leg_left': the bones from 'LeftUpLeg' to 'LeftFoot' have zero length"},
      {write("zero_thigh.bvh", little_bvh("0 0 0", "0 -90 0")), true,
       "zero_thigh.bvh: chain 'leg_left': the bone from 'LeftUpLeg' to 'LeftLeg' has zero length"},
      {write("foot_up.bvh", little_bvh("0 30 0", "0 30 0")), false,
       "foot_up.bvh: chain 'leg_left': end joint 'LeftFoot' is not below its start 'LeftUpLeg' at the reference pose"},
      {(kAssets / "RiggedSimple/RiggedSimple.glb").string(), false, "RiggedSimple.glb: not a humanoid"},
  };
  for (const Bad& b : cases) {
    const ProgramResult r = b.as_source ? run_sinew({"retarget", b.file, kRobot, "--out", out})
                                        : run_sinew({"retarget", kPab, b.file, "--clips", "walk", "--out", out});
    EXPECT_EQ(r.exit_code, 1) << b.file << ": " << r.err;
    EXPECT_NE(r.err.find(b.error), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << b.file;
  }
  // Profiles: a chain whose joint does not exist, an end not below its start, a JSON error.
  struct BadProfile {
    std::string json;
    std::string error;
  };
  const std::string base = R"({"root": "Hips", "chains": {"leg_right": {"start": "RightUpLeg", "end": "RightFoot"}, )";
  const BadProfile profiles[] = {
      {base + R"("leg_left": {"start": "LeftThigh", "end": "LeftFoot"}}})", "p.json (profile of " + man + "): chain 'leg_left': start joint 'LeftThigh': no such joint"},
      {base + R"("leg_left": {"start": "LeftFoot", "end": "LeftUpLeg"}}})",
       "p.json (profile of " + man + "): chain 'leg_left': end joint 'LeftUpLeg' is not below its start 'LeftFoot' in the hierarchy"},
      {base + R"("leg_left": {"start": "LeftUpLeg", "end": "LeftFoot", "ik": 1}}})", "p.json: /chains/leg_left/ik: true or false"},
      {R"({"root": "Hips", "chains": {"leg_left": {"start": "LeftUpLeg", "end": "LeftFoot"}}})", "p.json (profile of " + man + "): no leg_right chain"},
  };
  for (const BadProfile& p : profiles) {
    const std::string profile = write("p.json", p.json);
    const ProgramResult r = run_sinew({"retarget", kPab, man, "--clips", "walk", "--target-profile", profile, "--out", out});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(p.error), std::string::npos) << p.error << " in: " << r.err;
  }
  // The same profile, good, is taken.
  const std::string good = write("good.json", base + R"("leg_left": {"start": "LeftUpLeg", "end": "LeftFoot"}}})");
  EXPECT_EQ(run_sinew({"retarget", kPab, man, "--clips", "walk", "--target-profile", good, "--out", out}).exit_code, 0);
}

TEST_F(RetargetCli, ErrorsNameTheFile) {
  const ProgramResult fox = run_sinew({"retarget", kPab, kFox, "--out", (dir_ / "x.sinew").string()});
  EXPECT_NE(fox.exit_code, 0);
  EXPECT_NE(fox.err.find("Fox.glb: not a humanoid"), std::string::npos) << fox.err;
  const ProgramResult clip = run_sinew({"retarget", kPab, kRobot, "--clips", "swim", "--out", (dir_ / "x.sinew").string()});
  EXPECT_NE(clip.err.find("has no clip 'swim'"), std::string::npos) << clip.err;
  const ProgramResult fbx = run_sinew({"retarget", kPab, kRobot, "--out", (dir_ / "x.fbx").string()});
  EXPECT_NE(fbx.exit_code, 0);
  EXPECT_NE(fbx.err.find("x.fbx: the output must be a .sinew or a .glb file"), std::string::npos) << fbx.err;
  const ProgramResult profile = run_sinew({"retarget", kPab, kRobot, "--target-profile", (dir_ / "none.json").string()});
  EXPECT_NE(profile.err.find("none.json: cannot open the retarget profile"), std::string::npos) << profile.err;
}

// A graph file's {"file", "retarget"} entry in clips_from: the clip file's clips retargeted onto
// the asset as `--clips-from F --retarget humanoid` does (the same bake), a profile path relative
// to the graph file, and errors at the entry's JSON pointers.
TEST_F(RetargetCli, GraphClipsFromRetargetsLikeTheCommandLine) {
  int written = 0;
  const auto write_graph = [&](const std::string& clips_from) {
    const fs::path g = dir_ / ("robot-pab-" + std::to_string(written++) + ".json");
    std::ofstream(g) << R"({"format": "sinew-graph", "version": 1, "asset": ")" << kRobot
                     << R"(", "clips_from": )" << clips_from << R"(, "root": {"clip": "walk"}})";
    return g.string();
  };
  const std::string graph = write_graph(R"([{"file": ")" + kPab + R"(", "retarget": "humanoid"}])");
  const ProgramResult run = run_sinew({"graph", "run", graph, "--duration", "1", "--pose-times", "0.5"});
  const ProgramResult pose = run_sinew({"pose", kRobot, "--clips-from", kPab, "--retarget", "humanoid", "--clip", "walk", "--time", "0.5", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_EQ(pose.exit_code, 0) << pose.err;
  const auto a = nlohmann::json::parse(run.out), b = nlohmann::json::parse(pose.out);
  ASSERT_EQ(a["joints"].size(), b["joints"].size());
  double worst = 0;
  for (std::size_t j = 0; j < b["samples"][0]["model"].size(); ++j)
    for (std::size_t c = 0; c < 16; ++c)
      worst = std::max(worst, std::abs(a["samples"][0]["model"][j][c].get<double>() - b["samples"][0]["model"][j][c].get<double>()));
  EXPECT_LT(worst, 1e-5);  // the same clip; the graph's time is 30 steps of 1/60 s
  // graph check prints the entry as written.
  const ProgramResult check = run_sinew({"graph", "check", graph});
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find(R"("clips_from":[{"file":")" + kPab + R"(","retarget":"humanoid"}])"), std::string::npos) << check.out;
  // Errors name the entry; a profile is relative to the graph file.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"([{"file": ")" + kPab + R"(", "retarget": "p.json"}])",
       ": /clips_from/0/retarget: " + (dir_ / "p.json").string() + ": cannot open the retarget profile"},
      {R"([{"file": ")" + kFox + R"(", "retarget": "humanoid"}])", ": /clips_from/0/retarget: "},
      {R"([{"file": ")" + kPab + R"(", "retarget": ""}])", ": /clips_from/0/retarget: expected \"humanoid\" or a retarget profile file"},
      {R"([{"file": ")" + kPab + R"(", "retarget": 3}])", ": /clips_from/0/retarget: expected \"humanoid\" or a retarget profile file"},
      {R"([{"retarget": "humanoid"}])", ": /clips_from/0: missing key 'file'"},
      {R"([{"file": ""}])", ": /clips_from/0/file: expected a file path"},
      {R"([{"file": "x.fbx", "scale": 2}])", ": /clips_from/0/scale: unknown key 'scale'"},
      {R"([true])", ": /clips_from/0: expected a file path or {\"file\", \"retarget\"}, got a boolean"},
  };
  for (const auto& [entries, expected] : bad) {
    const ProgramResult r = run_sinew({"graph", "check", write_graph(entries)});
    EXPECT_EQ(r.exit_code, 1) << entries;
    EXPECT_NE(r.err.find(".json" + expected), std::string::npos) << entries << "\n" << r.err;
  }
  const ProgramResult fox = run_sinew({"graph", "check", write_graph(R"([{"file": ")" + kFox + R"(", "retarget": "humanoid"}])")});
  EXPECT_NE(fox.err.find("Fox.glb: not a humanoid"), std::string::npos) << fox.err;
}

}  // namespace
}  // namespace sinew::test
