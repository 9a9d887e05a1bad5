// sinew retarget and sinew inspect --humanoid: the written .sinew file read back gives, at its key
// times, the poses the in-memory retarget gives; the report's contacts hold; errors name the file.
#include <gtest/gtest.h>

#include <filesystem>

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
  const ProgramResult r = run_sinew({"retarget", kPab, kRobot, "--clips", "walk", "--out", out, "--report"});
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

TEST_F(RetargetCli, ErrorsNameTheFile) {
  const ProgramResult fox = run_sinew({"retarget", kPab, kFox, "--out", (dir_ / "x.sinew").string()});
  EXPECT_NE(fox.exit_code, 0);
  EXPECT_NE(fox.err.find("Fox.glb: not a humanoid"), std::string::npos) << fox.err;
  const ProgramResult clip = run_sinew({"retarget", kPab, kRobot, "--clips", "swim", "--out", (dir_ / "x.sinew").string()});
  EXPECT_NE(clip.err.find("has no clip 'swim'"), std::string::npos) << clip.err;
  const ProgramResult glb = run_sinew({"retarget", kPab, kRobot, "--out", (dir_ / "x.glb").string()});
  EXPECT_NE(glb.exit_code, 0);
  EXPECT_NE(glb.err.find(".glb output is not implemented yet"), std::string::npos) << glb.err;
  const ProgramResult profile = run_sinew({"retarget", kPab, kRobot, "--target-profile", (dir_ / "none.json").string()});
  EXPECT_NE(profile.err.find("none.json: cannot open the retarget profile"), std::string::npos) << profile.err;
}

}  // namespace
}  // namespace sinew::test
