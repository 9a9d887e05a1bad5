// The command line against hostile options (issue 25, classes 5, 6, 11, 12): usage errors exit
// with the one documented code (2), --help and --version with 0; `sinew pose` streams the same
// bytes a single dump of the whole document gives; options whose text a file cannot hold (a FIFO
// given as a script, a symbolic link to /dev/zero) are named for what they are. The option limits
// themselves are in tests/data/hostile/cli/ (replayed by hostile_corpus_test).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;

const std::string kFox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";

TEST(CliHostile, UsageErrorsExitWithTwo) {
  const std::vector<std::vector<std::string>> usage_errors = {
      {},                                                                      // no command
      {"nope"},                                                                // unknown command
      {"pose", kFox, "--clip", "Run", "--json"},                               // --time missing
      {"pose", kFox, "--clip", "Run", "--time", "0", "--json", "--bogus"},     // unknown option
      {"bench", kFox, "--clips", "Run,Walk", "--frames", "abc"},               // not an integer
      {"bench", kFox, "--clips", "Run,Walk", "--frames", "1.5"},               // not a whole number
      {"bench", kFox, "--clips", "Run,Walk", "--frames", "1", "--fps", "fast"},    // not a number
      {"inspect", kFox, "extra-positional"},
  };
  for (const auto& args : usage_errors) {
    const ProgramResult r = run_sinew(args);
    std::string line;
    for (const auto& a : args) line += a + " ";
    EXPECT_EQ(r.exit_code, 2) << line << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << line;
  }
  EXPECT_EQ(run_sinew({"--help"}).exit_code, 0);
  EXPECT_EQ(run_sinew({"pose", "--help"}).exit_code, 0);
  EXPECT_EQ(run_sinew({"--version"}).exit_code, 0);
  // The code is documented where a user looks: the top-level --help.
  EXPECT_NE(run_sinew({"--help"}).out.find("2 the command line is malformed"), std::string::npos);
  // An input problem is 1, not 2.
  EXPECT_EQ(run_sinew({"pose", kFox, "--clip", "Nope", "--time", "0", "--json"}).exit_code, 1);
}

TEST(CliHostile, PoseStreamsTheBytesOfOneDump) {
  // Streamed sample by sample, the output must be exactly nlohmann's dump of the whole document.
  for (const std::vector<std::string>& extra : {std::vector<std::string>{}, std::vector<std::string>{"--vertices"}}) {
    std::vector<std::string> args = {"pose", kFox, "--clip", "Run", "--time", "0,0.25,0.5,10", "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProgramResult r = run_sinew(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc.dump() + "\n", r.out);
    ASSERT_EQ(doc["samples"].size(), 4u);
    EXPECT_EQ(doc["samples"][3]["time"], 10.0);
    EXPECT_EQ(doc["clip"]["name"], "Run");
  }
}

TEST(CliHostile, PathsThatAreNotRegularFilesAreNamed) {
  const fs::path dir = fs::temp_directory_path() / ("sinew-cli-hostile-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path fifo = dir / "script.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path zero = dir / "zero.json";
  fs::create_symlink("/dev/zero", zero);
  const std::string graph = std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json";
  ProgramResult r = run_sinew({"graph", "run", graph, "--script", fifo.string(), "--duration", "0.1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(fifo.string() + ": is a FIFO (named pipe), not a regular file"), std::string::npos) << r.err;
  r = run_sinew({"graph", "run", graph, "--script", zero.string(), "--duration", "0.1"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(zero.string() + ": is a symbolic link to '/dev/zero', a device (character special file), not a regular file"),
            std::string::npos)
      << r.err;
  r = run_sinew({"pose", kFox, "--clips-from", zero.string(), "--clip", "Run", "--time", "0", "--json"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--clips-from: " + zero.string() + ": is a symbolic link to '/dev/zero'"), std::string::npos) << r.err;
  // A broken link is named as one, not "no such file" alone.
  const fs::path broken = dir / "broken.glb";
  fs::create_symlink(dir / "missing.glb", broken);
  r = run_sinew({"inspect", broken.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is a symbolic link to '" + (dir / "missing.glb").string() + "', which cannot be followed"),
            std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sinew::test
