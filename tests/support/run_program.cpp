#include "run_program.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sinew::test {
namespace {

std::string slurp_and_remove(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::remove(path);
  return text.str();
}

}  // namespace

ProgramResult run_program(const std::vector<std::string>& argv, bool keep_display) {
  char out_path[] = "/tmp/sinew-test-out-XXXXXX";
  char err_path[] = "/tmp/sinew-test-err-XXXXXX";
  const int out_fd = mkstemp(out_path);
  const int err_fd = mkstemp(err_path);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    if (!keep_display) unsetenv("DISPLAY");
    std::vector<std::string> copy = argv;
    std::vector<char*> pointers;
    for (std::string& arg : copy) pointers.push_back(arg.data());
    pointers.push_back(nullptr);
    execvp(pointers[0], pointers.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  close(out_fd);
  close(err_fd);
  ProgramResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp_and_remove(out_path);
  result.err = slurp_and_remove(err_path);
  return result;
}

ProgramResult run_sinew(const std::vector<std::string>& args) {
  std::vector<std::string> argv{SINEW_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv);
}

ProgramResult run_sinew_line(const std::string& args) {
  std::vector<std::string> words;
  std::istringstream in(args);
  for (std::string word; in >> word;) words.push_back(word);
  return run_sinew(words);
}

}  // namespace sinew::test
