// --clips-from on the command line and "clips_from" in graph files: the PAB biped's mesh
// (skeleton.fbx) posed by the clips of locomotions.fbx gives each joint the model matrix that
// `sinew pose locomotions.fbx` gives the joint of the same name (by joint_match_key), and the
// errors name the file and the JSON pointer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;
const fs::path kAssets = SINEW_ASSETS_DIR;
const std::string kModel = (kAssets / "PabLocomotion/skeleton.fbx").string();
const std::string kClips = (kAssets / "PabLocomotion/locomotions.fbx").string();
// Of the biped's size (about 187 cm): the remapped poses agree to float precision.
constexpr double kRelativeTolerance = 1e-6;
constexpr double kBipedSize_cm = 187.0;

// The key of sinew::joint_match_key, written again from docs/clips-from-files.md.
std::string key(std::string name) {
  if (const auto colon = name.rfind(':'); colon != std::string::npos) name = name.substr(colon + 1);
  std::string out;
  for (char c : name) {
    if (c == ' ' || c == '_' || c == '-' || c == '.') continue;
    out.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c);
  }
  return out;
}

nlohmann::json parse_ok(const ProgramResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

// joint key -> model matrix of the first sample of a `sinew pose`-shaped document.
std::map<std::string, std::vector<double>> matrices_by_key(const nlohmann::json& doc) {
  std::map<std::string, std::vector<double>> out;
  const auto& joints = doc.at("joints");
  const auto& model = doc.at("samples").at(0).at("model");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    out[key(joints[i].at("name").get<std::string>())] = model[i].get<std::vector<double>>();
  }
  return out;
}

// Every joint of `remapped` has the matrix of the same joint in `own`; returns how many.
std::size_t expect_same_poses(const nlohmann::json& remapped, const nlohmann::json& own) {
  const auto a = matrices_by_key(remapped);
  const auto b = matrices_by_key(own);
  std::size_t compared = 0;
  for (const auto& [name, m] : a) {
    const auto it = b.find(name);
    if (it == b.end()) {
      ADD_FAILURE() << "joint " << name << " is not in the clip file's pose";
      continue;
    }
    for (int e = 0; e < 16; ++e) {
      const double scale = e >= 12 ? kBipedSize_cm : 1.0;  // column 3: translations in cm
      EXPECT_NEAR(m[e], it->second[e], kRelativeTolerance * scale) << name << " element " << e;
    }
    ++compared;
  }
  return compared;
}

class ClipsFromCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinew-clips-from-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A graph in dir_ playing `clip` of the PAB model, with `clips_from` (JSON) after the asset.
  fs::path graph(const std::string& clips_from, const std::string& clip = "walk") {
    const fs::path p = dir_ / "pab.json";
    std::ofstream(p) << R"({"format": "sinew-graph", "version": 1, "asset": ")"
                     << fs::relative(kModel, dir_).string() << R"(", "clips_from": )" << clips_from
                     << R"(, "root": {"clip": ")" << clip << R"("}})";
    return p;
  }
  std::string relative_clips() const { return fs::relative(kClips, dir_).string(); }

  fs::path dir_;
};

TEST_F(ClipsFromCli, PoseOfARemappedClipIsTheClipFilesPose) {
  for (const char* clip : {"walk", "jog", "run"}) {
    const auto remapped = parse_ok(run_sinew({"pose", kModel, "--clips-from", kClips, "--clip", clip, "--time", "0.3", "--json"}));
    const auto own = parse_ok(run_sinew({"pose", kClips, "--clip", clip, "--time", "0.3", "--json", "--all-nodes"}));
    ASSERT_EQ(remapped.at("clip").at("name"), clip);
    EXPECT_EQ(remapped.at("clip").at("duration"), own.at("clip").at("duration"));
    // The model's skin joints: all but RootNode, Hips, the nubs and the mesh node (59 - ...).
    EXPECT_EQ(expect_same_poses(remapped, own), remapped.at("joints").size()) << clip;
    EXPECT_GE(remapped.at("joints").size(), 50u);
  }
}

TEST_F(ClipsFromCli, PoseWarnsAboutTheDroppedJointOnStderr) {
  const ProgramResult r = run_sinew({"pose", kModel, "--clips-from", kClips, "--clip", "walk", "--time", "0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("sinew pose: warning: " + kClips + ": 1 animated joint has no joint in " + kModel), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'Bip01 Footsteps'"), std::string::npos) << r.err;
}

// A file listed twice is added once (docs/clip-formats.md, clips_from); two files with the same
// clip names (here the same bytes under another path: a hard link, else a copy) rename the
// second file's clips.
TEST_F(ClipsFromCli, InspectListsTheAddedClipsAndRenamesTakenNames) {
  const auto twice = parse_ok(run_sinew({"inspect", kModel, "--clips-from", kClips, "--clips-from", kClips, "--json"}));
  std::vector<std::string> once;
  for (const auto& c : twice.at("clips")) once.push_back(c.at("name"));
  EXPECT_EQ(once, (std::vector<std::string>{"Take 001", "jog", "run", "walk"}));

  const std::string other = (dir_ / "locomotions.fbx").string();
  std::error_code ec;
  fs::create_hard_link(kClips, other, ec);
  if (ec) fs::copy_file(kClips, other);
  const auto doc = parse_ok(run_sinew({"inspect", kModel, "--clips-from", kClips, "--clips-from", other, "--json"}));
  EXPECT_EQ(doc.at("clips_from"), nlohmann::json({kClips, other}));
  std::vector<std::string> names;
  for (const auto& c : doc.at("clips")) names.push_back(c.at("name"));
  EXPECT_EQ(names, (std::vector<std::string>{"Take 001", "jog", "run", "walk", "jog (locomotions.fbx)",
                                             "run (locomotions.fbx)", "walk (locomotions.fbx)"}));
  const std::string warnings = doc.at("warnings").dump();
  EXPECT_NE(warnings.find("clip names already taken; added 'jog' as 'jog (locomotions.fbx)'"), std::string::npos) << warnings;
  // A renamed clip is found by its new name.
  const auto renamed = parse_ok(run_sinew({"pose", kModel, "--clips-from", kClips, "--clips-from", other, "--clip",
                                           "walk (locomotions.fbx)", "--time", "0.3", "--json"}));
  const auto own = parse_ok(run_sinew({"pose", kClips, "--clip", "walk", "--time", "0.3", "--json", "--all-nodes"}));
  EXPECT_GE(expect_same_poses(renamed, own), 50u);
}

TEST_F(ClipsFromCli, NothingInCommonIsAnErrorNamingBothFiles) {
  const std::string fox = (kAssets / "Fox/Fox.glb").string();
  for (const char* command : {"inspect", "pose"}) {
    std::vector<std::string> args = {command, kModel, "--clips-from", fox};
    if (std::string(command) == "pose") args.insert(args.end(), {"--clip", "#0", "--time", "0", "--json"});
    const ProgramResult r = run_sinew(args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("sinew " + std::string(command) + ": --clips-from: " + fox + " (clips) and " + kModel +
                         " (model) have no joint in common"),
              std::string::npos)
        << r.err;
  }
  const ProgramResult missing = run_sinew({"inspect", kModel, "--clips-from", (dir_ / "nope.fbx").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("--clips-from: " + (dir_ / "nope.fbx").string() + ": no such file"), std::string::npos) << missing.err;
}

TEST_F(ClipsFromCli, GraphClipsFromRelativeToTheGraphFile) {
  const fs::path g = graph("[\"" + relative_clips() + "\"]");
  const auto run = parse_ok(run_sinew({"graph", "run", g.string(), "--duration", "1", "--pose-times", "0.3"}));
  const auto own = parse_ok(run_sinew({"pose", kClips, "--clip", "walk", "--time", "0.3", "--json", "--all-nodes"}));
  EXPECT_GE(expect_same_poses(run, own), 50u);
  // The clip files' clips come after the asset's: #1 is jog.
  const ProgramResult check = run_sinew({"graph", "check", graph("[\"" + relative_clips() + "\"]", "#1").string()});
  ASSERT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("\"duration\":0.8"), std::string::npos) << check.out;
}

TEST_F(ClipsFromCli, GraphClipsFromErrorsNameThePointer) {
  const ProgramResult not_string = run_sinew({"graph", "check", graph("[\"" + relative_clips() + "\", 3]").string()});
  EXPECT_EQ(not_string.exit_code, 1);
  EXPECT_NE(not_string.err.find((dir_ / "pab.json").string() + ": /clips_from/1: expected a file path"), std::string::npos)
      << not_string.err;
  const ProgramResult not_array = run_sinew({"graph", "check", graph("\"" + relative_clips() + "\"").string()});
  EXPECT_EQ(not_array.exit_code, 1);
  EXPECT_NE(not_array.err.find("/clips_from: expected an array"), std::string::npos) << not_array.err;
  const ProgramResult missing = run_sinew({"graph", "check", graph("[\"nope.fbx\"]").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find(": /clips_from/0: " + (dir_ / "nope.fbx").string() + ": no such file"), std::string::npos)
      << missing.err;
  const ProgramResult unrelated = run_sinew({"graph", "check", graph("[\"" + fs::relative(kAssets / "Fox/Fox.glb", dir_).string() + "\"]").string()});
  EXPECT_EQ(unrelated.exit_code, 1);
  EXPECT_NE(unrelated.err.find("have no joint in common"), std::string::npos) << unrelated.err;
  // A clip only the clip file has, without it: the binding names the clips there are.
  const ProgramResult without = run_sinew({"graph", "check", graph("[]").string()});
  EXPECT_EQ(without.exit_code, 1);
  EXPECT_NE(without.err.find("walk"), std::string::npos) << without.err;
}

TEST_F(ClipsFromCli, ViewTakesClipsFromForModelsNotGraphs) {
  const ProgramResult r = run_sinew({"view", graph("[]").string(), "--clips-from", kClips});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--clips-from is for asset files; a graph names its clip files in its \"clips_from\" list"),
            std::string::npos)
      << r.err;
  const ProgramResult bad = run_sinew({"view", kModel, "--clips-from", (kAssets / "Fox/Fox.glb").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("have no joint in common"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace sinew::test
