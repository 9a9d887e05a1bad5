// Numbers in error messages (internal to sinew_graph): the shortest text that reads back as the
// same double, exponent without '+' or leading zeros ("1e20", "-2.5e-7", "3000000000").
#pragma once

#include <charconv>
#include <string>

#include "sinew/graph/limits.hpp"

namespace sinew::graph::detail {

inline std::string number_text(double value) {
  char buffer[40];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (ec != std::errc()) return "a number";
  std::string text(buffer, end);
  if (const auto e = text.find('e'); e != std::string::npos) {
    std::string exponent = text.substr(e + 1);
    const bool negative = !exponent.empty() && exponent[0] == '-';
    if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) exponent.erase(0, 1);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    text = text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
  }
  return text;
}

// True when `value` is a whole number in [-2^31, 2^31) (the range of int parameters and priorities).
inline bool is_int32(double value) {
  return value >= kMinInteger && value < kMaxIntegerExclusive && value == static_cast<double>(static_cast<long long>(value));
}

// "<value> is not an integer in [-2^31, 2^31)".
inline std::string not_int32(double value) { return number_text(value) + " is not an integer in [-2^31, 2^31)"; }

// A key as a JSON pointer token (RFC 6901: '~' -> "~0", '/' -> "~1").
inline std::string pointer_token(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace sinew::graph::detail
