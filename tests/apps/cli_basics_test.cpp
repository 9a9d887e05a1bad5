// What users expect of a command-line program: --version, --help with examples, outputs that say
// what they are (render --out by extension or FOLDER/), a folder named as a folder; and the
// progress line's text and its silence off a terminal (apps/sinew/progress.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "progress.hpp"
#include "run_program.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;
const std::string kFox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";

TEST(CliBasics, VersionIsTheProjectVersion) {
  const ProgramResult r = run_sinew({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("sinew ") + SINEW_PROJECT_VERSION + "\n");
  const ProgramResult inspect = run_sinew({"inspect", kFox, "--json"});
  ASSERT_EQ(inspect.exit_code, 0) << inspect.err;
  EXPECT_NE(inspect.out.find(std::string("\"version\": \"") + SINEW_PROJECT_VERSION + "\""), std::string::npos);
}

TEST(CliBasics, EverySubcommandsHelpHasExamples) {
  for (const char* command : {"inspect", "pose", "render", "view"}) {
    const ProgramResult r = run_sinew({command, "--help"});
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    const auto examples = r.out.find("Examples:\n  sinew " + std::string(command) + " ");
    EXPECT_NE(examples, std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--clips-from"), std::string::npos) << r.out;
  }
  const ProgramResult top = run_sinew({"--help"});
  EXPECT_NE(top.out.find("Examples:\n  sinew inspect "), std::string::npos) << top.out;
}

TEST(CliBasics, AFolderIsNamedAsAFolder) {
  const std::string assets = SINEW_ASSETS_DIR + std::string("/");
  const ProgramResult inspect = run_sinew({"inspect", assets});
  EXPECT_EQ(inspect.exit_code, 1);
  EXPECT_EQ(inspect.err, "sinew inspect: " + assets +
                             ": is a folder, not a model file (name a file in it: .glb, .gltf, .fbx, .dae, .bvh, ...)\n");
  const ProgramResult pose = run_sinew({"pose", SINEW_ASSETS_DIR, "--clip", "#0", "--time", "0", "--json"});
  EXPECT_NE(pose.err.find(std::string(SINEW_ASSETS_DIR) + ": is a folder, not a model file"), std::string::npos) << pose.err;
  const ProgramResult missing = run_sinew({"inspect", assets + "nope.glb"});
  EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;
}

class RenderOut : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinew-render-out-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RenderOut, UnknownExtensionIsAnErrorNamingTheAcceptedOnes) {
  const std::string out = (dir_ / "x.bmp").string();
  const ProgramResult r = run_sinew({"render", kFox, "--out", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "sinew render: --out '" + out + "': unknown extension '.bmp'; give PATH.png (one frame), PATH.gif, "
                   "PATH.mp4, or FOLDER/ (a trailing '/') for numbered PNGs\n");
  EXPECT_FALSE(fs::exists(out));  // no folder named x.bmp any more
  const ProgramResult none = run_sinew({"render", kFox, "--out", (dir_ / "frames").string(), "--frames", "3"});
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("'" + (dir_ / "frames").string() + "': no extension; give PATH.png"), std::string::npos) << none.err;
  const ProgramResult view = run_sinew({"view", kFox, "--fallback-out", out});
  EXPECT_EQ(view.exit_code, 1);
  EXPECT_NE(view.err.find("sinew view: --fallback-out '" + out + "': unknown extension '.bmp'"), std::string::npos) << view.err;
}

TEST_F(RenderOut, AnExistingFolderNeedsTheTrailingSlash) {
  const ProgramResult r = run_sinew({"render", kFox, "--out", dir_.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "sinew render: --out '" + dir_.string() + "' is a folder; write '" + dir_.string() +
                       "/' for numbered PNGs in it\n");
}

TEST(ProgressLine, Text) {
  using sinew::cli::ProgressLine;
  EXPECT_EQ(ProgressLine::text("sinew render: frame", 0, 240, 0.0), "sinew render: frame 0/240 (0%)");
  EXPECT_EQ(ProgressLine::text("sinew render: frame", 120, 240, 0.5), "sinew render: frame 120/240 (50%)");
  // 60 of 240 frames in 2 s: 180 more at 30 frames/s take 6 s.
  EXPECT_EQ(ProgressLine::text("sinew render: frame", 60, 240, 2.0), "sinew render: frame 60/240 (25%), 6 s left");
  EXPECT_EQ(ProgressLine::text("x", 1, 3, 1.0), "x 1/3 (33%), 2 s left");
  EXPECT_EQ(ProgressLine::text("x", 3, 3, 9.0), "x 3/3 (100%)");
  EXPECT_EQ(ProgressLine::text("x", 0, 0, 0.0), "x 0/0 (100%)");
}

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text.push_back(static_cast<char>(c));
  return text;
}

TEST(ProgressLine, RedrawsInPlaceAndErasesItselfAtTheEnd) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    sinew::cli::ProgressLine line("step", 3, f, 0.0);
    EXPECT_TRUE(line.active());
    line.update(1);
    line.update(2);
    line.update(3);
  }  // the destructor finishes
  EXPECT_EQ(read_all(f), "\rstep 1/3 (33%)\033[K\rstep 2/3 (66%)\033[K\rstep 3/3 (100%)\033[K\r\033[K");
  std::fclose(f);
}

TEST(ProgressLine, RateLimitedButFirstAndLastAlwaysDrawn) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  sinew::cli::ProgressLine line("step", 1000, f, 3600.0);
  for (std::size_t i = 1; i <= 1000; ++i) line.update(i);
  line.finish();
  line.finish();  // idempotent
  EXPECT_EQ(read_all(f), "\rstep 1/1000 (0%)\033[K\rstep 1000/1000 (100%)\033[K\r\033[K");
  std::fclose(f);
}

TEST(ProgressLine, SilentWithoutATerminal) {
  // This test's stderr is ctest's pipe or a file, not a terminal (when run by hand on a
  // terminal, the check is skipped).
  if (::isatty(STDERR_FILENO) == 1) GTEST_SKIP() << "stderr is a terminal";
  sinew::cli::ProgressLine line("step", 3);
  EXPECT_FALSE(line.active());
  sinew::cli::ProgressLine silent("step", 3, nullptr, 0.0);
  silent.update(1);  // nothing to write to, no crash
  EXPECT_FALSE(silent.active());
}

}  // namespace
}  // namespace sinew::test
