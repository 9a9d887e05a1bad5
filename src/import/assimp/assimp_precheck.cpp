// Pre-checks of the Assimp path: the file size, the format dispatch, BVH and OBJ. COLLADA is in
// assimp_precheck_collada.cpp, FBX in assimp_precheck_fbx.cpp.
//
// BVH (Assimp 5.2.5, BVHLoader.cpp): ReadNodeHierarchy recurses once per JOINT, so the nesting
// depth is limited; ReadMotion reserves channels x Frames floats per joint before reading any
// value, so Frames x (channels of all joints) must not exceed the values present after
// "Frame Time:"; Frames is read as a float and cast to unsigned (undefined beyond 2^32).
//
// OBJ: Assimp's parser is flat; only face indices are checked (0 and references to vertices the
// file never defines are refused).
#include "assimp_precheck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace sinew::assimp_detail {
namespace {

using precheck::is_space;
using precheck::sat_add;
using precheck::sat_mul;

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string_view skip_bom_and_space(std::string_view s) {
  if (s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  return s;
}

// Whitespace-separated tokens with their line numbers (1-based), as Assimp's BVH reader sees them.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}
  std::optional<std::string_view> next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

std::optional<double> to_number(std::string_view token) {
  const std::string s(token);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<Error> precheck_bvh(std::string_view text, const std::string& path, const ImportLimits& limits) {
  Tokens tokens(text);
  auto at = [&](std::size_t line) { return path + ": line " + std::to_string(line) + ": "; };
  std::size_t depth = 0, joints = 0;
  std::uint64_t channels = 0;
  bool motion = false;
  while (auto t = tokens.next()) {
    if (*t == "{") {
      if (++depth > limits.max_hierarchy_depth) {
        return Error{at(tokens.line()) + "the joint hierarchy nests deeper than " + std::to_string(limits.max_hierarchy_depth) +
                     " levels (limit max_hierarchy_depth)"};
      }
    } else if (*t == "}") {
      if (depth > 0) --depth;
    } else if (*t == "ROOT" || *t == "JOINT" || *t == "End") {
      if (++joints > limits.max_joints) {
        return Error{at(tokens.line()) + "more than " + std::to_string(limits.max_joints) + " joints and end sites (limit max_joints)"};
      }
    } else if (*t == "CHANNELS") {
      const std::size_t line = tokens.line();
      auto n = tokens.next();
      const std::optional<double> v = n ? to_number(*n) : std::nullopt;
      if (!v || !(*v >= 0.0 && *v <= 6.0)) {
        return Error{at(line) + "CHANNELS " + std::string(n ? *n : "") + " is not a channel count from 0 to 6"};
      }
      channels += static_cast<std::uint64_t>(*v);
    } else if (*t == "MOTION") {
      motion = true;
      break;
    }
  }
  if (!motion) return std::nullopt;  // Assimp reports the missing section itself
  auto frames_tok = tokens.next();
  if (!frames_tok || *frames_tok != "Frames:") return std::nullopt;
  const std::size_t frames_line = tokens.line();
  auto frames_value = tokens.next();
  const std::optional<double> frames = frames_value ? to_number(*frames_value) : std::nullopt;
  if (!frames || !std::isfinite(*frames) || *frames < 0.0 || *frames != std::floor(*frames) || *frames > 4294967295.0) {
    return Error{at(frames_line) + "Frames: " + std::string(frames_value ? *frames_value : "") +
                 " is not a whole number of frames from 0 to 2^32 - 1"};
  }
  const auto frame_count = static_cast<std::uint64_t>(*frames);
  if (frame_count > limits.max_keys) {
    return Error{at(frames_line) + "Frames: " + std::to_string(frame_count) + " is more than " + std::to_string(limits.max_keys) +
                 " keys per track (limit max_keys)"};
  }
  auto w1 = tokens.next(), w2 = tokens.next();
  if (!w1 || !w2 || *w1 != "Frame" || *w2 != "Time:") return std::nullopt;
  const std::size_t time_line = tokens.line();
  auto time_value = tokens.next();
  const std::optional<double> frame_time = time_value ? to_number(*time_value) : std::nullopt;
  if (!frame_time || !std::isfinite(*frame_time) || *frame_time <= 0.0) {
    return Error{at(time_line) + "Frame Time: " + std::string(time_value ? *time_value : "") + " is not a finite number of seconds above 0"};
  }
  std::uint64_t values = 0;
  while (tokens.next()) ++values;
  const std::uint64_t needed = sat_mul(frame_count, channels);
  if (needed > values) {
    return Error{at(frames_line) + "Frames: " + std::to_string(frame_count) + " x " + std::to_string(channels) + " channels needs " +
                 std::to_string(needed) + " values, but the MOTION section holds " + std::to_string(values)};
  }
  return std::nullopt;
}

std::optional<Error> precheck_obj(std::string_view text, const std::string& path, const ImportLimits& limits) {
  (void)limits;
  std::uint64_t count[3] = {0, 0, 0};  // v, vt, vn defined so far
  std::uint64_t max_index[3] = {0, 0, 0};
  std::size_t max_line[3] = {0, 0, 0};
  std::size_t line = 0, pos = 0;
  static constexpr const char* kWhat[3] = {"vertex", "texture coordinate", "normal"};
  while (pos < text.size()) {
    ++line;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    pos = end + 1;
    while (!l.empty() && is_space(l.front())) l.remove_prefix(1);
    auto keyword = [&](std::string_view k) { return l.starts_with(k) && l.size() > k.size() && is_space(l[k.size()]); };
    if (keyword("v")) ++count[0];
    else if (keyword("vt")) ++count[1];
    else if (keyword("vn")) ++count[2];
    else if (keyword("f") || keyword("l") || keyword("p")) {
      std::size_t i = 2;
      while (i < l.size()) {
        while (i < l.size() && is_space(l[i])) ++i;
        for (int slot = 0; i < l.size() && !is_space(l[i]) && l[i] != '#'; ++slot) {
          if (l[i] == '/') {
            ++i;
            continue;
          }
          const char* begin = l.data() + i;
          char* stop = nullptr;
          const long long v = std::strtoll(begin, &stop, 10);
          if (stop == begin) break;  // not a number: Assimp's business
          i += static_cast<std::size_t>(stop - begin);
          const int kind = std::min(slot, 2);
          if (v == 0) return Error{path + ": line " + std::to_string(line) + ": face index 0 (OBJ indices start at 1)"};
          if (v < 0 && static_cast<std::uint64_t>(-(v + 1)) + 1 > count[kind]) {
            return Error{path + ": line " + std::to_string(line) + ": relative " + kWhat[kind] + " index " + std::to_string(v) +
                         " reaches before the first of the " + std::to_string(count[kind]) + " defined so far"};
          }
          if (v > 0 && static_cast<std::uint64_t>(v) > max_index[kind]) {
            max_index[kind] = static_cast<std::uint64_t>(v);
            max_line[kind] = line;
          }
          if (i < l.size() && l[i] == '/') ++i;
          else break;
        }
        while (i < l.size() && !is_space(l[i])) ++i;
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    if (max_index[k] > count[k]) {
      return Error{path + ": line " + std::to_string(max_line[k]) + ": " + kWhat[k] + " index " + std::to_string(max_index[k]) +
                   " refers past the " + std::to_string(count[k]) + " the file defines"};
    }
  }
  return std::nullopt;
}

std::optional<Error> precheck_for_assimp(const std::filesystem::path& file, const ImportLimits& limits) {
  const std::string path = file.string();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return Error{path + ": cannot read it (" + ec.message() + ")"};
  if (size > limits.max_file_bytes) {
    return Error{path + ": the file has " + std::to_string(size) + " bytes, more than " + std::to_string(limits.max_file_bytes) +
                 " (limit max_file_bytes)"};
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  std::ifstream in(file, std::ios::binary);
  if (!in || !in.read(bytes.data(), static_cast<std::streamsize>(size))) return Error{path + ": cannot read it"};
  const std::string_view all(bytes);
  const std::string_view head = skip_bom_and_space(all);
  const std::string ext = lower_extension(file);
  if (all.starts_with("Kaydara FBX Binary")) return precheck_fbx_binary(all, path, limits);
  if (head.starts_with("HIERARCHY")) return precheck_bvh(all, path, limits);
  const std::string_view probe = all.substr(0, 4096);
  if (probe.find("<COLLADA") != std::string_view::npos || ext == ".dae") return precheck_collada(all, path, limits);
  if (probe.find("FBXHeaderExtension") != std::string_view::npos || ext == ".fbx") return precheck_fbx_ascii(all, path, limits);
  if (ext == ".bvh") return precheck_bvh(all, path, limits);
  if (ext == ".obj") return precheck_obj(all, path, limits);
  return std::nullopt;
}

}  // namespace sinew::assimp_detail
