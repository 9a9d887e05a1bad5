// `sinew convert`: the report's numbers, the written file as every command reads it (the same
// poses as the import for raw keys), and bad arguments.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;

class Convert : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinew-convert-" + std::to_string(::getpid()) + "-" +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string asset(const char* path) { return std::string(SINEW_ASSETS_DIR) + "/" + path; }
  fs::path dir_;
};

TEST_F(Convert, ReducedFoxReportMeetsTheToleranceAndKeepsFewerKeys) {
  const fs::path out = dir_ / "fox.sinew";
  const ProgramResult r = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--json", "--repeat", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["keys"], "reduced");
  EXPECT_EQ(doc["bytes"].get<std::uintmax_t>(), fs::file_size(out));
  EXPECT_FLOAT_EQ(doc["tolerance_m"].get<float>(), 0.001f);
  EXPECT_FLOAT_EQ(doc["virtual_vertex_distance_m"].get<float>(), 0.1f);
  ASSERT_EQ(doc["clips"].size(), 3u);
  std::size_t before = 0, after = 0;
  for (const auto& clip : doc["clips"]) {
    EXPECT_LE(clip["max_error_m"].get<float>(), 0.001f) << clip.dump();
    EXPECT_LE(clip["p99_error_m"].get<float>(), clip["max_error_m"].get<float>()) << clip.dump();
    EXPECT_GT(clip["error_samples"].get<std::size_t>(), 0u);
    before += clip["keys_before"].get<std::size_t>();
    after += clip["keys_after"].get<std::size_t>();
  }
  EXPECT_EQ(doc["keys_before"].get<std::size_t>(), before);
  EXPECT_EQ(doc["keys_after"].get<std::size_t>(), after);
  EXPECT_LT(after, before);
  EXPECT_NEAR(doc["ratio"].get<double>(), static_cast<double>(before) / after, 0.2);  // keys of one size, roughly
  EXPECT_GT(doc["load_seconds"].get<double>(), 0.0);
  EXPECT_GT(doc["import_seconds"].get<double>(), 0.0);
}

TEST_F(Convert, RawKeysGiveTheImportsPosesAndVerticesByteForByte) {
  const fs::path out = dir_ / "fox.sinew";
  ProgramResult r = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--keys", "raw"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 clips, keys raw"), std::string::npos) << r.out;
  for (const char* clip : {"Survey", "Walk", "Run"}) {
    const std::vector<std::string> args = {"--clip", clip, "--time", "0,0.1,0.37,0.7,5", "--json", "--vertices"};
    std::vector<std::string> from_glb = {"pose", asset("Fox/Fox.glb")}, from_native = {"pose", out.string()};
    from_glb.insert(from_glb.end(), args.begin(), args.end());
    from_native.insert(from_native.end(), args.begin(), args.end());
    const ProgramResult a = run_sinew(from_glb);
    const ProgramResult b = run_sinew(from_native);
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_EQ(a.out, b.out) << clip;
  }
  // `sinew inspect` tells the same story of both files (but for the file's name).
  r = run_sinew({"inspect", out.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto native = nlohmann::json::parse(r.out);
  r = run_sinew({"inspect", asset("Fox/Fox.glb"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto glb = nlohmann::json::parse(r.out);
  native.erase("file");
  glb.erase("file");
  EXPECT_EQ(native, glb);
  EXPECT_EQ(native["clips"].size(), 3u);
  EXPECT_EQ(native["vertices"].get<std::size_t>(), 1728u);
  EXPECT_EQ(native["textures"].size(), 1u);
}

TEST_F(Convert, UnitScalesTheToleranceIntoTheFilesUnitAndTheErrorsBackToMetres) {
  // The Fox is in centimetres: 1 mm at 10 cm is 0.1 units at 10 units, a looser bound than 0.001
  // units, so more keys go, and the errors reported in metres still meet 1 mm.
  const fs::path out = dir_ / "fox.sinew";
  auto run = [&](const char* unit) {
    const ProgramResult r = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--json", "--repeat", "1", "--unit", unit});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto metres = run("1");
  const auto centimetres = run("0.01");
  EXPECT_FLOAT_EQ(centimetres["unit_m"].get<float>(), 0.01f);
  EXPECT_LT(centimetres["keys_after"].get<std::size_t>(), metres["keys_after"].get<std::size_t>());
  EXPECT_LE(centimetres["max_error_m"].get<float>(), 0.001f);
  EXPECT_GT(centimetres["max_error_m"].get<float>(), 0.0001f);  // in metres: 0.01 x the file's units
  const ProgramResult bad = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--unit", "0"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--unit"), std::string::npos) << bad.err;
}

TEST_F(Convert, TextReportNamesEveryClipAndTheLoadSpeedup) {
  const fs::path out = dir_ / "man.sinew";
  const ProgramResult r = run_sinew({"convert", asset("CesiumMan/CesiumMan.glb"), out.string(), "--report", "--repeat", "1",
                                     "--tolerance", "0.002", "--distance", "0.2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("tolerance 0.002 m at 0.2 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#0"), std::string::npos) << r.out;  // the unnamed clip
  EXPECT_NE(r.out.find("faster"), std::string::npos) << r.out;
}

TEST_F(Convert, NoMeshesWritesTheSkeletonAndClipsOnly) {
  const fs::path out = dir_ / "fox.sinew";
  ProgramResult r = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--no-meshes"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(fs::file_size(out), 100'000u);  // no 1024 x 1024 texture
  r = run_sinew({"inspect", out.string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["meshes"].size(), 0u);
}

// A graph whose `asset` is a .sinew file plays exactly as the same graph on the .glb.
TEST_F(Convert, AGraphsAssetMayBeASinewFile) {
  ASSERT_EQ(run_sinew({"convert", asset("RobotExpressive/RobotExpressive.glb"), (dir_ / "robot.sinew").string(), "--keys", "raw"}).exit_code, 0);
  std::ifstream in(std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json");
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  const std::string glb_ref = "\"../assets/RobotExpressive/RobotExpressive.glb\"";
  const std::size_t at = text.find(glb_ref);
  ASSERT_NE(at, std::string::npos);
  auto write_graph = [&](const std::string& name, const std::string& asset_path) {
    std::string graph = text;
    graph.replace(at, glb_ref.size(), "\"" + asset_path + "\"");
    std::ofstream(dir_ / name) << graph;
    return (dir_ / name).string();
  };
  const std::string on_native = write_graph("native.json", "robot.sinew");
  const std::string on_glb = write_graph("glb.json", asset("RobotExpressive/RobotExpressive.glb"));
  const std::string script = std::string(SINEW_SOURCE_DIR) + "/examples/scripts/robot-demo.json";
  auto run = [&](const std::string& graph) {
    const ProgramResult r = run_sinew({"graph", "run", graph, "--script", script, "--fps", "30", "--duration", "3", "--pose-times", "0.5,1.5,2.9"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    auto doc = nlohmann::json::parse(r.out);
    doc.erase("clip");  // names the graph file
    return doc;
  };
  const auto a = run(on_native);
  const auto b = run(on_glb);
  EXPECT_FALSE(a["samples"].empty());
  EXPECT_EQ(a, b);
}

TEST_F(Convert, HelpListsTheOptions) {
  const ProgramResult r = run_sinew({"convert", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* option : {"--keys", "--tolerance", "--distance", "--unit", "--report", "--json", "--no-meshes"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
}

TEST_F(Convert, BadArgumentsAndFilesAreErrorsThatSayWhat) {
  const fs::path out = dir_ / "x.sinew";
  ProgramResult r = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--keys", "bogus"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--keys must be raw, reduced or compressed"), std::string::npos) << r.err;
  r = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--keys", "compressed"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_sinew({"inspect", out.string()});
  EXPECT_NE(r.out.find("Run: 1.15833 s"), std::string::npos) << r.out;
  r = run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--tolerance", "-1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("tolerance"), std::string::npos) << r.err;
  r = run_sinew({"convert", (dir_ / "missing.glb").string(), out.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.glb"), std::string::npos) << r.err;
  r = run_sinew({"convert", asset("Fox/Fox.glb"), (dir_ / "no" / "such" / "dir.sinew").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot open it for writing"), std::string::npos) << r.err;
  // A damaged .sinew read by another command: the error names the file and the field.
  ASSERT_EQ(run_sinew({"convert", asset("Fox/Fox.glb"), out.string(), "--no-meshes"}).exit_code, 0);
  fs::resize_file(out, fs::file_size(out) - 10);
  r = run_sinew({"pose", out.string(), "--clip", "Run", "--time", "0", "--json"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(out.string() + ": header file_bytes"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sinew::test
