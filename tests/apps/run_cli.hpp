// Runs the `sinew` program built alongside the tests and captures its output and exit code.
#pragma once

#include <string>
#include <vector>

namespace sinew::test {

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs SINEW_CLI with `args` (no shell; each argument passed as is).
CliResult run_sinew(const std::vector<std::string>& args);

}  // namespace sinew::test
