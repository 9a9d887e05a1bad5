// Bad input gives a non-zero exit and a message naming the file and what is wrong: never a crash,
// a hang or a silent wrong pose. The bad files are generated here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "mini_gltf.hpp"
#include "run_program.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;

class CliErrors : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinew-cli-errors-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `sinew pose` on `file` must fail, naming the file and containing `what`.
  void expect_pose_error(const fs::path& file, const std::string& what, const std::string& clip = "#0",
                         const std::string& times = "0.5") {
    const ProgramResult r = run_sinew({"pose", file.string(), "--clip", clip, "--time", times, "--json"});
    EXPECT_NE(r.exit_code, 0) << r.out;
    EXPECT_LT(r.exit_code, 128) << "crashed: " << r.err;
    EXPECT_TRUE(r.out.empty()) << "printed a pose despite the error: " << r.out.substr(0, 200);
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << "expected '" << what << "' in: " << r.err;
  }

  std::vector<char> fox() {
    std::ifstream in(std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb", std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  fs::path write(const std::string& name, const std::vector<char>& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }

  fs::path dir_;
};

TEST_F(CliErrors, GoodMiniFileWorks) {
  const fs::path p = two_joint_skin().write_gltf(dir_ / "good.gltf");
  const ProgramResult r = run_sinew({"pose", p.string(), "--clip", "Bend", "--time", "0.5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"Bend\""), std::string::npos);
}

TEST_F(CliErrors, MissingFile) { expect_pose_error(dir_ / "nope.glb", "no such file"); }

TEST_F(CliErrors, TruncatedGlb) {
  auto bytes = fox();
  bytes.resize(bytes.size() / 2);
  expect_pose_error(write("truncated.glb", bytes), "truncated");
}

TEST_F(CliErrors, TinyGlb) { expect_pose_error(write("tiny.glb", {'g', 'l', 'T'}), "too short"); }

TEST_F(CliErrors, WrongMagic) {
  auto bytes = fox();
  bytes[0] = 'X';
  expect_pose_error(write("magic.glb", bytes), "wrong magic");
}

TEST_F(CliErrors, CorruptJsonChunk) {
  auto bytes = fox();
  for (std::size_t i = 20; i < 60; ++i) bytes[i] = '#';
  expect_pose_error(write("corrupt.glb", bytes), "corrupt.glb: invalid JSON at byte 1: ");
}

TEST_F(CliErrors, AccessorPastBufferView) {
  MiniGltf g = two_joint_skin();
  g.json()["accessors"][0]["count"] = 1000;  // POSITION
  expect_pose_error(g.write_gltf(dir_ / "accessor.gltf"), "accessors[0]");
}

TEST_F(CliErrors, AccessorIndexMissing) {
  MiniGltf g = two_joint_skin();
  g.json()["animations"][0]["samplers"][0]["output"] = 99;
  expect_pose_error(g.write_gltf(dir_ / "accessor-index.gltf"), "accessor 99 does not exist");
}

TEST_F(CliErrors, BufferViewPastBuffer) {
  MiniGltf g = two_joint_skin();
  g.json()["bufferViews"][1]["byteLength"] = 100000;
  expect_pose_error(g.write_glb(dir_ / "view.glb"), "bufferView");
}

TEST_F(CliErrors, MissingExternalBuffer) {
  MiniGltf g = two_joint_skin();
  const fs::path p = g.write_gltf(dir_ / "external.gltf", "external.bin");
  fs::remove(dir_ / "external.bin");
  expect_pose_error(p, "external.bin");
}

TEST_F(CliErrors, NanRotationKey) {
  MiniGltf g = two_joint_skin();
  const int rot = g.json()["animations"][0]["samplers"][0]["output"];
  const std::size_t offset = g.json()["bufferViews"][static_cast<std::size_t>(g.json()["accessors"][rot]["bufferView"])]["byteOffset"];
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(g.blob().data() + offset + 16, &nan, 4);
  expect_pose_error(g.write_gltf(dir_ / "nan.gltf"), "not finite");
}

TEST_F(CliErrors, InfKeyTime) {
  MiniGltf g = two_joint_skin();
  const int input = g.json()["animations"][0]["samplers"][0]["input"];
  const std::size_t offset = g.json()["bufferViews"][static_cast<std::size_t>(g.json()["accessors"][input]["bufferView"])]["byteOffset"];
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(g.blob().data() + offset + 4, &inf, 4);
  expect_pose_error(g.write_gltf(dir_ / "inf.gltf"), "not finite");
}

TEST_F(CliErrors, JointIndexOutOfSkin) {
  MiniGltf g = two_joint_skin();
  const int joints = g.json()["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"];
  const std::size_t offset = g.json()["bufferViews"][static_cast<std::size_t>(g.json()["accessors"][joints]["bufferView"])]["byteOffset"];
  g.blob()[offset + 4] = 7;  // vertex 1, weight 1
  const fs::path p = g.write_gltf(dir_ / "joint.gltf");
  const ProgramResult r = run_sinew({"pose", p.string(), "--clip", "Bend", "--time", "0", "--json", "--vertices"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("joint 7"), std::string::npos) << r.err;
}

TEST_F(CliErrors, ChildWithTwoParents) {
  MiniGltf g = two_joint_skin();
  g.json()["nodes"][2]["children"] = {1};
  expect_pose_error(g.write_gltf(dir_ / "dag.gltf"), "more than one parent");
}

TEST_F(CliErrors, UnknownClip) {
  const fs::path p = two_joint_skin().write_gltf(dir_ / "clip.gltf");
  expect_pose_error(p, "no clip named 'Walk'", "Walk");
  expect_pose_error(p, "no clip named '#3'", "#3");
}

TEST_F(CliErrors, UnknownClipInBenchListsTheClips) {
  const std::string fox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";
  const ProgramResult r = run_sinew({"bench", fox, "--clips", "Walk,Trot", "--frames", "1", "--json"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(fox + ": no clip named 'Trot' (clips: Survey, Walk, Run)"), std::string::npos) << r.err;
}

TEST_F(CliErrors, MalformedTimes) {
  const fs::path p = two_joint_skin().write_gltf(dir_ / "times.gltf");
  for (const char* bad : {"abc", "0,,1", "1;2", "nan", "inf", "", "0.5,"}) {
    const ProgramResult r = run_sinew({"pose", p.string(), "--clip", "Bend", "--time", bad, "--json"});
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.err.find("--time"), std::string::npos) << bad << ": " << r.err;
  }
}

TEST_F(CliErrors, GarbageNonGltf) {
  expect_pose_error(write("garbage.fbx", std::vector<char>(4096, '\x7f')), "Assimp");
}

TEST(CliPose, FilesWithoutSkinsReportTheirWholeSkeleton) {
  // pirouette.bvh: 43 joints + 14 end sites, no skin; the root "hip" is at the frame's position.
  const ProgramResult r = run_sinew({"pose", std::string(SINEW_ASSETS_DIR) + "/Pirouette/pirouette.bvh", "--clip", "#0",
                                 "--time", "0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["joints"].size(), 57u);
  bool has_hip = false;
  for (const auto& j : doc["joints"]) {
    has_hip = has_hip || j["name"] == "hip";
    EXPECT_TRUE(j["node"].is_null());
  }
  EXPECT_TRUE(has_hip);
  EXPECT_EQ(doc["samples"][0]["model"].size(), 57u);
}

TEST_F(CliErrors, HelpOnEverySubcommand) {
  for (const char* sub : {"inspect", "pose", "bench"}) {
    const ProgramResult r = run_sinew({sub, "--help"});
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

// A BVH whose joint names are Latin-1 ("Hüfte", "Knöchel"), not UTF-8: the names stay as they
// are (clips find them), the import warns once, and the JSON output is valid UTF-8 with the
// invalid bytes written as \xNN.
TEST_F(CliErrors, JointNamesThatAreNotUtf8AreEscapedInJsonAndWarnedOnce) {
  const std::string bvh =
      "HIERARCHY\nROOT H\xFC" "fte\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
      "  JOINT Kn\xF6" "chel\n  {\n    OFFSET 0 1 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.5\n0 0 0 0 0 0\n1 0 0 0 90 0\n";
  const fs::path p = write("latin1.bvh", std::vector<char>(bvh.begin(), bvh.end()));
  const ProgramResult r = run_sinew({"inspect", p.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);  // throws on invalid UTF-8
  std::vector<std::string> names;
  for (const auto& j : doc["joints"]) names.push_back(j["name"]);
  EXPECT_NE(std::find(names.begin(), names.end(), "H\\xFCfte"), names.end()) << r.out.substr(0, 400);
  EXPECT_NE(std::find(names.begin(), names.end(), "Kn\\xF6chel"), names.end());
  std::size_t utf8_warnings = 0;
  for (const auto& w : doc["warnings"]) {
    const std::string text = w;
    if (text.find("not valid UTF-8") != std::string::npos) {
      ++utf8_warnings;
      EXPECT_NE(text.find(p.string() + ": 3 names are not valid UTF-8 (the first: joint 0 'H\\xFCfte'); JSON output writes their invalid bytes as \\xNN"), std::string::npos) << text;
    }
  }
  EXPECT_EQ(utf8_warnings, 1u);
  // `sinew pose` writes the same names through the same escape.
  const ProgramResult pose = run_sinew({"pose", p.string(), "--clip", "#0", "--time", "0.5", "--json"});
  ASSERT_EQ(pose.exit_code, 0) << pose.err;
  EXPECT_NE(nlohmann::json::parse(pose.out).dump().find("Kn\\\\xF6chel"), std::string::npos) << pose.out.substr(0, 300);
}

}  // namespace
}  // namespace sinew::test
