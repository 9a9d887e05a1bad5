// `sinew render` shows a progress line when its stderr is a terminal (here a pseudo-terminal)
// and prints nothing of it when stderr is a pipe.
#include <gtest/gtest.h>

#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "run_program.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;
const std::string kFox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";

struct PtyResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr, as the terminal saw them
};

// Runs `sinew args...` with stdout and stderr on a new pseudo-terminal, without DISPLAY.
PtyResult run_on_terminal(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {SINEW_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  int master = -1;
  const pid_t pid = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (pid == 0) {
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    ::execv(c_argv[0], c_argv.data());
    ::_exit(127);
  }
  PtyResult result;
  if (pid < 0) return result;
  char buffer[4096];
  while (true) {
    pollfd p{master, POLLIN, 0};
    if (::poll(&p, 1, 60'000) <= 0) break;  // a minute without output: give up
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n <= 0) break;  // EIO once the child has closed the terminal
    result.output.append(buffer, static_cast<std::size_t>(n));
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(master);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

class RenderProgress : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinew-render-progress-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RenderProgress, OnATerminal) {
  const std::string out = (dir_ / "frames").string() + "/";
  const PtyResult r = run_on_terminal({"render", kFox, "--clip", "Run", "--frames", "6", "--size", "64x36", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The first and the last frame are always drawn; the line is erased before the path is printed.
  EXPECT_NE(r.output.find("\rsinew render: frame 1/6 (16%)\033[K"), std::string::npos) << r.output;
  const auto last = r.output.find("\rsinew render: frame 6/6 (100%)\033[K");
  ASSERT_NE(last, std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\r\033[K" + out, last), std::string::npos) << r.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "frames"), fs::directory_iterator{}), 6);
}

TEST_F(RenderProgress, SilentThroughAPipe) {
  const std::string out = (dir_ / "frames").string() + "/";
  const ProgramResult r = run_sinew({"render", kFox, "--clip", "Run", "--frames", "6", "--size", "64x36", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("frame"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(r.out, out + "\n");
}

}  // namespace
}  // namespace sinew::test
