// Replays the hostile-input corpus through the `sinew` program: every file of
// tests/data/hostile/<kind>/ (with NAME.<ext>.expected beside it) and the big generated entries.
// cli/NAME.args holds a whole command line (one argument per line, {SOURCE} the source tree);
// graph/run_*.json are run (graph run --trace) rather than checked.
// Each must end by itself within the time limit, exit 0 or 1, and never reach main's catch-all
// ("internal error"); a failure must name the file and contain the expected substring, and an
// entry expected "OK" must succeed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "hostile_generate.hpp"
#include "run_program.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;

// Seconds one command may take (a hang or quadratic work is a failure, not a slow pass). The
// sanitizer build runs the same corpus several times slower.
constexpr int kTimeLimitSeconds = 30;

struct Entry {
  std::string kind;
  fs::path file;
  std::string expected;
};

void PrintTo(const Entry& entry, std::ostream* out) { *out << entry.file << " (expects '" << entry.expected << "')"; }

std::string trim(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  return text;
}

std::vector<Entry> committed_entries() {
  std::vector<Entry> entries;
  for (const auto& kind : fs::directory_iterator(fs::path(SINEW_TEST_DATA_DIR) / "hostile")) {
    // _assets/: files the entries name (a long clip for a graph), not entries themselves.
    if (!kind.is_directory() || kind.path().filename().string().front() == '_') continue;
    for (const auto& file : fs::directory_iterator(kind.path())) {
      const fs::path path = file.path();
      if (path.extension() == ".expected") continue;
      std::ifstream in(path.string() + ".expected");
      std::string expected((std::istreambuf_iterator<char>(in)), {});
      entries.push_back({kind.path().filename().string(), path, trim(expected)});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.file < b.file; });
  return entries;
}

// This process's directory of generated entries, removed at exit (test listing included).
struct GeneratedDir {
  fs::path path = fs::temp_directory_path() / ("sinew-hostile-" + std::to_string(::getpid()));
  GeneratedDir() { fs::create_directories(path); }
  ~GeneratedDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& generated_dir() {
  static const GeneratedDir dir;
  return dir.path;
}

std::vector<Entry> all_entries() {
  std::vector<Entry> entries = committed_entries();
  for (GeneratedEntry& g : generate_hostile_entries(generated_dir())) {
    entries.push_back({g.kind, g.file, g.expected});
  }
  return entries;
}

// A cli/NAME.args entry: one argument per line, with {SOURCE} replaced by the source tree.
std::vector<std::string> cli_arguments(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> args;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    for (std::size_t at = line.find("{SOURCE}"); at != std::string::npos; at = line.find("{SOURCE}")) {
      line.replace(at, 8, SINEW_SOURCE_DIR);
    }
    args.push_back(line);
  }
  return args;
}

// The command that reads an entry of `kind`.
std::vector<std::string> command_for(const Entry& entry) {
  const std::string file = entry.file.string();
  if (entry.kind == "cli") return cli_arguments(entry.file);
  if (entry.kind == "graph") {
    const std::string name = entry.file.filename().string();
    if (name.rfind("parameters_", 0) == 0 || name.rfind("run_", 0) == 0) {  // the per-frame path too
      return {"graph", "run", file, "--duration", "0.5", "--fps", "10", "--trace"};
    }
    return {"graph", "check", file};
  }
  if (entry.kind == "script") {
    return {"graph", "run", std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json", "--script", file,
            "--duration", "2", "--fps", "30", "--trace"};
  }
  return {"inspect", file, "--json"};
}

std::string test_name(const Entry& entry) {
  std::string name = entry.kind + "_" + entry.file.filename().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class HostileCorpus : public testing::TestWithParam<Entry> {};

TEST_P(HostileCorpus, EndsWithANamedResult) {
  const Entry& entry = GetParam();
  std::vector<std::string> argv = {"timeout", "-s", "KILL", std::to_string(kTimeLimitSeconds), SINEW_CLI};
  for (std::string& arg : command_for(entry)) argv.push_back(std::move(arg));
  const ProgramResult r = run_program(argv);
  const std::string output = r.out + r.err;
  const std::string excerpt = r.err.substr(0, 2000);

  ASSERT_NE(r.exit_code, 128 + 9) << "killed after " << kTimeLimitSeconds << " s (hang or runaway work): " << entry.file;
  ASSERT_LT(r.exit_code, 128) << "died of signal " << r.exit_code - 128 << ": " << excerpt;
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << "exit code " << r.exit_code << ": " << excerpt;
  EXPECT_EQ(output.find("internal error"), std::string::npos) << "an unnamed failure reached main: " << excerpt;
  // A sanitizer report of this process (the Assimp child's are summarised in the message).
  EXPECT_EQ(output.find("ERROR: AddressSanitizer"), std::string::npos) << excerpt;
  EXPECT_EQ(output.find("runtime error:"), std::string::npos) << "UBSan: " << excerpt;
  if (entry.expected == "OK") {
    EXPECT_EQ(r.exit_code, 0) << excerpt;
  } else {
    EXPECT_EQ(r.exit_code, 1) << "accepted a file expected to fail with '" << entry.expected << "'";
    if (entry.kind != "cli") {  // a command line's error names the option (in .expected) instead
      EXPECT_NE(r.err.find(entry.file.filename().string()), std::string::npos) << "the error names no file: " << excerpt;
    }
    EXPECT_NE(output.find(entry.expected), std::string::npos) << "expected '" << entry.expected << "' in: " << excerpt;
  }
}

INSTANTIATE_TEST_SUITE_P(Files, HostileCorpus, testing::ValuesIn(all_entries()),
                         [](const testing::TestParamInfo<Entry>& param) { return test_name(param.param); });

}  // namespace
}  // namespace sinew::test
