// Runs a program (found on PATH) with arguments, no shell, capturing stdout, stderr and status.
#pragma once

#include <string>
#include <vector>

namespace sinew::test {

struct ProgramResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// argv[0] is the program. The child runs without DISPLAY unless `keep_display`.
ProgramResult run_program(const std::vector<std::string>& argv, bool keep_display = false);

// `sinew` built with the tests (SINEW_CLI), with `args`; no DISPLAY.
ProgramResult run_sinew(const std::vector<std::string>& args);

// The same with `args` split at spaces: "graph run a.json --fps 30". No quoting, so no argument
// may contain a space.
ProgramResult run_sinew_line(const std::string& args);

}  // namespace sinew::test
