// A first pass over untrusted JSON text, before any recursive code sees it: nlohmann's SAX parser
// (iterative, no tree built) counts the nesting depth and stops at the first syntax error or
// out-of-range number, so the caller can report "file: at byte N: ..." instead of overflowing the
// stack in a recursive walker (tinygltf's extras, nlohmann's dump) or throwing out_of_range from
// deep inside a loader.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace sinew::json_guard {

// The deepest nesting Sinew's JSON inputs accept by default (glTF, graph, script). Real files
// nest well under 20; the limit only has to keep recursive walkers far from the stack's end.
inline constexpr std::size_t kDefaultMaxDepth = 128;

// nlohmann's what() reads "[json.exception.type_error.302] type must be number, but is string";
// this keeps what follows the bracketed id.
inline std::string without_id(std::string text) {
  if (const auto close = text.find("] "); text.rfind("[json.exception.", 0) == 0 && close != std::string::npos) {
    return text.substr(close + 2);
  }
  return text;
}

namespace detail {

class DepthSax final : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit DepthSax(std::size_t max_depth) : max_depth_(max_depth) {}
  std::optional<std::string> problem;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return enter(); }
  bool key(string_t&) override { return true; }
  bool end_object() override { return leave(); }
  bool start_array(std::size_t) override { return enter(); }
  bool end_array() override { return leave(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    // "[json.exception.parse_error.101] parse error at line 1, column 5: ..." -> "parse error at ...".
    problem = "invalid JSON at byte " + std::to_string(position) + ": " + without_id(e.what());
    return false;
  }

 private:
  bool enter() {
    if (++depth_ <= max_depth_) return true;
    problem = "JSON nests deeper than " + std::to_string(max_depth_) + " levels";
    return false;
  }
  bool leave() {
    --depth_;
    return true;
  }
  std::size_t max_depth_;
  std::size_t depth_ = 0;
};

}  // namespace detail

// nullopt when `text` is one well-formed JSON value nesting at most `max_depth` arrays/objects
// with every number in range; otherwise what is wrong, without the file name (the caller adds it).
inline std::optional<std::string> check(std::string_view text, std::size_t max_depth = kDefaultMaxDepth) {
  detail::DepthSax sax(max_depth);
  const bool ok = nlohmann::json::sax_parse(text.begin(), text.end(), &sax, nlohmann::json::input_format_t::json,
                                            /*strict=*/true, /*ignore_comments=*/false);
  if (ok) return std::nullopt;
  return sax.problem ? sax.problem : std::optional<std::string>("invalid JSON");
}

}  // namespace sinew::json_guard
