// ProgressLine: one line on a terminal saying how far a long command is, redrawn in place
// ("sinew render: frame 120/240 (50%), 3 s left"). Silent when stderr is not a terminal, so
// pipes, logs and tests see nothing of it. For any command with a known number of steps (render,
// convert, ...).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace sinew::cli {

class ProgressLine {
 public:
  // `label` starts the line ("sinew render: frame"); `total` steps. Writes to stderr when stderr
  // is a terminal (isatty), otherwise nothing.
  ProgressLine(std::string label, std::size_t total);
  // To `out` regardless of what it is (null: silent), redrawn at most every `min_interval_s`
  // seconds (the first and last steps are always drawn). For tests and callers that decide.
  ProgressLine(std::string label, std::size_t total, std::FILE* out, double min_interval_s);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine();  // finish()

  // `done` of `total` steps are finished.
  void update(std::size_t done);
  // Erases the line (the terminal's next output starts on a clean line). Idempotent.
  void finish();

  bool active() const { return out_ != nullptr; }

  // The line's text for `done` steps after `elapsed_s` seconds: "LABEL DONE/TOTAL (P%)", plus
  // ", N s left" once a step has finished and a second has passed (linear estimate).
  static std::string text(const std::string& label, std::size_t done, std::size_t total, double elapsed_s);

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  std::size_t total_ = 0;
  std::FILE* out_ = nullptr;
  double min_interval_s_ = 0.1;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_draw_{};
  bool drawn_ = false;
};

}  // namespace sinew::cli
