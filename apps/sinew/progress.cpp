#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <utility>

namespace sinew::cli {

ProgressLine::ProgressLine(std::string label, std::size_t total)
    : ProgressLine(std::move(label), total, ::isatty(STDERR_FILENO) == 1 ? stderr : nullptr, 0.1) {}

ProgressLine::ProgressLine(std::string label, std::size_t total, std::FILE* out, double min_interval_s)
    : label_(std::move(label)), total_(total), out_(out), min_interval_s_(min_interval_s) {}

ProgressLine::~ProgressLine() { finish(); }

std::string ProgressLine::text(const std::string& label, std::size_t done, std::size_t total, double elapsed_s) {
  const std::size_t percent = total == 0 ? 100 : done * 100 / total;
  std::string line = label + " " + std::to_string(done) + "/" + std::to_string(total) + " (" + std::to_string(percent) + "%)";
  if (done > 0 && done < total && elapsed_s >= 1.0) {
    const double left_s = elapsed_s / static_cast<double>(done) * static_cast<double>(total - done);
    line += ", " + std::to_string(static_cast<long long>(std::ceil(left_s))) + " s left";
  }
  return line;
}

void ProgressLine::update(std::size_t done) {
  if (out_ == nullptr) return;
  const Clock::time_point now = Clock::now();
  const bool due = !drawn_ || done >= total_ ||
                   std::chrono::duration<double>(now - last_draw_).count() >= min_interval_s_;
  if (!due) return;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  // \r back to the start of the line, the text, then erase what a longer line left (ESC [ K).
  std::fprintf(out_, "\r%s\033[K", text(label_, done, total_, elapsed_s).c_str());
  std::fflush(out_);
  drawn_ = true;
  last_draw_ = now;
}

void ProgressLine::finish() {
  if (out_ == nullptr) return;
  if (drawn_) {
    std::fputs("\r\033[K", out_);
    std::fflush(out_);
  }
  out_ = nullptr;
}

}  // namespace sinew::cli
