// libFuzzer target (issue 25, classes 11 and 12): the command line's own number formats, through
// the one parser each uses (apps/sinew/cli_util.cpp): integers (parse_integer), picture sizes
// (parse_size: "4294967297x1" once rendered a 1x1 PNG), time lists (parse_time_list). Each result
// is checked against an independent reading of the same text: an integer must be exactly the
// decimal the text spells and inside the range, a size two such integers, a time list finite
// numbers no more than the cap, and every error must start with the option's name.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cli_util.hpp"
#include "fuzz_support.hpp"

namespace {

// The decimal integer `text` spells, in [min, max], by long division in 128 bits (not
// from_chars, which parse_integer uses), or false.
bool reference_integer(std::string_view text, long long min, long long max, long long& out) {
  if (text.empty()) return false;
  bool negative = false;
  std::size_t i = 0;
  if (text[0] == '-') {
    if (min >= 0) return false;
    negative = true;
    i = 1;
  }
  if (i == text.size()) return false;
  __int128 value = 0;
  for (; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
    value = value * 10 + (text[i] - '0');
    if (value > (static_cast<__int128>(1) << 64)) return false;
  }
  if (negative) value = -value;
  if (value < min || value > max) return false;
  out = static_cast<long long>(value);
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  using sinew::fuzz::broken_promise;
  {
    const long long min = mode % 2 ? -1000 : 0, max = mode % 4 < 2 ? 8192 : 9223372036854775807LL;
    const auto got = sinew::cli::parse_integer(text, min, max);
    long long want = 0;
    const bool ok = reference_integer(text, min, max, want);
    if (got.has_value() != ok || (ok && *got != want)) broken_promise("parse_integer disagrees with the reference reading");
  }
  {
    const auto size_px = sinew::cli::parse_size("--size", text, 8192);
    const std::size_t x = text.find('x');
    long long w = 0, h = 0;
    const bool ok = x != std::string_view::npos && reference_integer(text.substr(0, x), 1, 8192, w) &&
                    reference_integer(text.substr(x + 1), 1, 8192, h);
    if (size_px.ok() != ok) broken_promise("parse_size accepts or refuses what the reference does not");
    if (ok && (size_px->first != w || size_px->second != h)) broken_promise("parse_size read other numbers");
    if (!size_px.ok() && size_px.error().message.rfind("--size ", 0) != 0) broken_promise("a --size error that does not name --size");
  }
  {
    const std::size_t cap = 1 + mode % 16;
    const auto times = sinew::cli::parse_time_list("--pose-times", text, cap);
    if (times.ok()) {
      if (times->size() > cap) broken_promise("parse_time_list went past its cap");
      for (const double t : *times) {
        if (!std::isfinite(t)) broken_promise("parse_time_list accepted a number that is not finite");
      }
    } else if (times.error().message.rfind("--pose-times: ", 0) != 0) {
      broken_promise("a time-list error that does not name its option");
    }
  }
  return 0;
}
