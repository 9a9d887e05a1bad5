// The FBX pre-checks, binary and ASCII.
//
// Binary layout: a 27-byte header ("Kaydara FBX Binary  \0", 0x1A 0x00, version uint32 at byte
// 23); then node records: endOffset, numProperties, propertyListLen (uint32 before version 7500,
// uint64 from 7500), nameLen (uint8), name, the properties, nested records, and a null record
// (13 or 25 zero bytes) closing the nested list. Properties: Y C I F D L (2, 1, 4, 4, 8, 8
// bytes), S R (uint32 length + bytes), arrays f d l i b (uint32 arrayLength, encoding,
// compressedLength, then compressedLength bytes; encoding 0 raw, 1 zlib).
//
// What Assimp 5.2.5 does with them (code/AssetLib/FBX/FBXBinaryTokenizer.cpp, FBXParser.cpp):
// ReadScope recurses per nested record (its own comment: "vulnerable to stack overflowing"), so
// nesting is limited by max_hierarchy_depth. ReadBinaryDataArray resizes its buffer to
// stride x arrayLength computed in 32 bits, then asserts (an abort in Debian's build) that a raw
// array's length equals compressedLength, and inflates zlib data into that buffer. So here: raw
// arrays must have arrayLength x stride == compressedLength exactly, zlib arrays must not declare
// more than deflate's maximum ratio (1032:1) of their compressed bytes nor more than 2^32 - 1
// bytes, and every length must lie inside its record.
// Both: the Model hierarchy made by "OO" connections (precheck::check_fbx_models).
// ASCII: the parser recurses per `{`, and `*N { a: ... }` arrays reserve N values: `{` depth is
// limited and N must not exceed the bytes left in the file. Embedded `Content:` must be base64
// (see check_content).
#include <algorithm>
#include <string>
#include <vector>

#include "assimp_precheck.hpp"

namespace sinew::assimp_detail {
namespace {

using precheck::is_space;
using precheck::sat_add;
using precheck::sat_mul;

constexpr std::uint64_t kHeaderBytes = 27;
constexpr std::uint64_t kMaxDeflateRatio = 1032;

std::uint64_t read_le(std::string_view s, std::uint64_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(s[at + static_cast<std::uint64_t>(i)]);
  return v;
}

// A record name for a message: printable ASCII, at most 64 characters.
std::string printable(std::string_view name) {
  std::string out;
  for (char c : name.substr(0, 64)) {
    const auto u = static_cast<unsigned char>(c);
    out.push_back(u >= 0x20 && u < 0x7f ? c : '?');
  }
  if (name.size() > 64) out += "...";
  return out;
}

// The integer after `at` (spaces skipped) as FBX object ids are stored, or nullopt.
std::optional<std::uint64_t> ascii_id(std::string_view s, std::size_t at) {
  while (at < s.size() && (s[at] == ' ' || s[at] == '\t')) ++at;
  const bool negative = at < s.size() && s[at] == '-';
  if (negative) ++at;
  std::uint64_t v = 0;
  const std::size_t start = at;
  for (; at < s.size() && s[at] >= '0' && s[at] <= '9'; ++at) v = v * 10 + static_cast<std::uint64_t>(s[at] - '0');
  if (at == start) return std::nullopt;
  return negative ? ~v + 1 : v;  // two's complement, as Assimp keeps int64 ids in uint64_t
}

bool is_base64(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
}

// The quoted strings after an ASCII `Content:` (an embedded texture): base64, '=' only as the
// last two characters. Assimp 5.2.5's Video::Video deletes content that decodes to another
// length, throws, catches its own error and deletes it again in its destructor.
std::optional<Error> check_content(std::string_view s, std::size_t i, std::size_t line, const std::string& path) {
  for (;;) {
    while (i < s.size() && (is_space(s[i]) || s[i] == ',')) line += s[i++] == '\n';
    if (i >= s.size() || s[i] != '"') return std::nullopt;
    const std::size_t begin = ++i;
    while (i < s.size() && s[i] != '"') ++i;
    const std::string_view data = s.substr(begin, i - begin);
    ++i;
    for (std::size_t k = 0; k < data.size(); ++k) {
      const char c = data[k];
      if (is_base64(c) || (c == '=' && k + 2 >= data.size() && (k + 1 == data.size() || data[k + 1] == '='))) continue;
      return Error{path + ": line " + std::to_string(line) + ": embedded Content holds " +
                   (c >= 0x20 && c < 0x7f ? "'" + std::string(1, c) + "'" : "byte " + std::to_string(static_cast<unsigned char>(c))) +
                   " at character " + std::to_string(k) + ", which is not base64 (Assimp 5.2.5 frees such content twice)"};
    }
  }
}

}  // namespace

std::optional<Error> precheck_fbx_binary(std::string_view s, const std::string& path, const ImportLimits& limits) {
  const std::uint64_t size = s.size();
  auto at = [&](std::uint64_t byte) { return path + ": byte " + std::to_string(byte) + ": "; };
  if (size < kHeaderBytes) return Error{path + ": a binary FBX file shorter than its 27-byte header"};
  const std::uint64_t version = read_le(s, 23, 4);
  const int word = version >= 7500 ? 8 : 4;
  const std::uint64_t header = 3 * static_cast<std::uint64_t>(word) + 1;
  const std::uint64_t sentinel = header;
  std::vector<std::uint64_t> open;  // end offsets of the records whose nested list is being read
  precheck::FbxLinks links;
  std::uint64_t pos = kHeaderBytes;
  for (;;) {
    if (!open.empty() && pos + sentinel >= open.back()) {
      pos = open.back();
      open.pop_back();
      continue;
    }
    const std::uint64_t limit = open.empty() ? size : open.back() - sentinel;
    if (pos >= limit) break;
    if (limit - pos < header) {
      if (open.empty()) break;  // the footer
      return Error{at(pos) + "a node record header runs past the end of its parent"};
    }
    const std::uint64_t end = read_le(s, pos, word);
    if (end == 0) {
      if (open.empty()) break;  // the null record before the footer
      pos += header;
      continue;
    }
    const std::uint64_t num_props = read_le(s, pos + static_cast<std::uint64_t>(word), word);
    const std::uint64_t prop_len = read_le(s, pos + 2 * static_cast<std::uint64_t>(word), word);
    const std::uint64_t name_len = static_cast<unsigned char>(s[pos + 3 * static_cast<std::uint64_t>(word)]);
    const std::uint64_t parent_end = open.empty() ? size : open.back();
    const std::uint64_t props = pos + header + name_len;
    const std::string name = printable(s.substr(pos + header, std::min(name_len, size - std::min(size, pos + header))));
    const std::string what = "node record '" + name + "'";
    if (end <= pos || end > parent_end) {
      return Error{at(pos) + what + " ends at byte " + std::to_string(end) + ", outside its parent (bytes " + std::to_string(pos) + " to " +
                   std::to_string(parent_end) + ")"};
    }
    const std::uint64_t props_end = sat_add(props, prop_len);
    if (props > end || props_end > end) {
      return Error{at(pos) + what + " declares " + std::to_string(prop_len) + " bytes of properties, past its end at byte " + std::to_string(end)};
    }
    std::uint64_t p = props;
    std::uint64_t ids[3] = {0, 0, 0};  // the L values among the first three properties
    bool first_is_id = false, object_link = false;
    for (std::uint64_t k = 0; k < num_props; ++k) {
      if (p >= props_end) {
        return Error{at(pos) + what + " declares " + std::to_string(num_props) + " properties, its property list holds " + std::to_string(k)};
      }
      const char type = s[p];
      const std::uint64_t left = props_end - p - 1;
      std::uint64_t need = 0;
      switch (type) {
        case 'C': need = 1; break;
        case 'Y': need = 2; break;
        case 'I': case 'F': need = 4; break;
        case 'D': case 'L': need = 8; break;
        case 'S': case 'R':
          need = left < 4 ? 4 : 4 + read_le(s, p + 1, 4);
          break;
        case 'f': case 'd': case 'l': case 'i': case 'b': case 'c': {
          if (left < 12) return Error{at(p) + what + ": array property '" + std::string(1, type) + "' is cut off"};
          const std::uint64_t count = read_le(s, p + 1, 4), encoding = read_le(s, p + 5, 4), compressed = read_le(s, p + 9, 4);
          const std::uint64_t stride = (type == 'd' || type == 'l') ? 8 : (type == 'f' || type == 'i') ? 4 : 1;
          const std::uint64_t bytes = count * stride;  // < 2^35, no overflow
          const std::string arr = what + ": array property '" + std::string(1, type) + "' of " + std::to_string(count) + " elements";
          if (compressed > left - 12) {
            return Error{at(p) + arr + " declares " + std::to_string(compressed) + " bytes, only " + std::to_string(left - 12) + " are left in the record"};
          }
          if (encoding == 0 && bytes != compressed) {
            return Error{at(p) + arr + " (" + std::to_string(bytes) + " bytes) is stored raw in " + std::to_string(compressed) + " bytes"};
          }
          if (encoding == 1 && (bytes > UINT32_MAX || bytes > sat_mul(compressed, kMaxDeflateRatio) + 64)) {
            return Error{at(p) + arr + " (" + std::to_string(bytes) + " bytes) cannot inflate from " + std::to_string(compressed) +
                         " zlib bytes (at most 1032:1, and under 4 GiB)"};
          }
          if (encoding > 1) return Error{at(p) + arr + " has an unknown encoding " + std::to_string(encoding)};
          need = 12 + compressed;
          break;
        }
        default:
          return Error{at(p) + what + ": unknown property type code " + std::to_string(static_cast<unsigned char>(type))};
      }
      if (need > left) return Error{at(p) + what + ": property '" + std::string(1, type) + "' runs past its property list"};
      if (type == 'L' && k < 3) ids[k] = read_le(s, p + 1, 8);
      if (type == 'L' && k == 0) first_is_id = true;
      if (type == 'S' && k == 0) object_link = s.substr(p + 5, need - 4) == "OO";
      p += 1 + need;
    }
    if (name == "Model" && first_is_id) links.models.push_back(ids[0]);
    if (name == "C" && object_link && num_props >= 3) links.links.push_back({ids[1], ids[2], "byte " + std::to_string(pos)});
    if (props_end < end) {
      if (end - props_end < sentinel) {
        return Error{at(pos) + what + " has " + std::to_string(end - props_end) + " bytes of nested records, less than a null record"};
      }
      if (open.size() + 1 > limits.max_hierarchy_depth) {
        return Error{at(pos) + what + " nests deeper than " + std::to_string(limits.max_hierarchy_depth) + " levels (limit max_hierarchy_depth)"};
      }
      open.push_back(end);
      pos = props_end;
    } else {
      pos = end;
    }
  }
  return precheck::check_fbx_models(links, path, limits);
}

std::optional<Error> precheck_fbx_ascii(std::string_view s, const std::string& path, const ImportLimits& limits) {
  std::size_t depth = 0, line = 1;
  bool line_start = true;
  precheck::FbxLinks links;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (line_start && !is_space(c)) {
      line_start = false;
      if (s.substr(i, 6) == "Model:") {
        if (auto id = ascii_id(s, i + 6)) links.models.push_back(*id);
      } else if (s.substr(i, 2) == "C:") {
        std::size_t j = i + 2;
        while (j < s.size() && (s[j] == ' ' || s[j] == '\t')) ++j;
        if (s.substr(j, 5) == "\"OO\",") {
          const std::size_t comma = s.find(',', j + 5);
          auto child = ascii_id(s, j + 5);
          auto parent = comma == std::string_view::npos ? std::nullopt : ascii_id(s, comma + 1);
          if (child && parent) links.links.push_back({*child, *parent, "line " + std::to_string(line)});
        }
      }
    }
    if (c == '\n') {
      ++line;
      line_start = true;
    } else if (c == ';') {  // comment to the end of the line
      while (i + 1 < s.size() && s[i + 1] != '\n') ++i;
    } else if (c == '"') {
      while (i + 1 < s.size() && s[i + 1] != '"') line += s[++i] == '\n';
      ++i;
    } else if (c == 'C' && s.substr(i, 8) == "Content:" && (i == 0 || is_space(s[i - 1]))) {
      if (auto e = check_content(s, i + 8, line, path)) return e;
    } else if (c == '{') {
      if (++depth > limits.max_hierarchy_depth) {
        return Error{path + ": line " + std::to_string(line) + ": `{` blocks nest deeper than " + std::to_string(limits.max_hierarchy_depth) +
                     " (limit max_hierarchy_depth)"};
      }
    } else if (c == '}') {
      if (depth > 0) --depth;
    } else if (c == '*' && i + 1 < s.size() && s[i + 1] >= '0' && s[i + 1] <= '9') {
      std::uint64_t n = 0;
      std::size_t j = i + 1;
      for (; j < s.size() && s[j] >= '0' && s[j] <= '9'; ++j) n = sat_add(sat_mul(n, 10), static_cast<std::uint64_t>(s[j] - '0'));
      const std::uint64_t left = s.size() - j;
      if (n > left) {
        return Error{path + ": line " + std::to_string(line) + ": array *" + std::to_string(n) + " declares more values than the " +
                     std::to_string(left) + " bytes left in the file"};
      }
      i = j - 1;
    }
  }
  return precheck::check_fbx_models(links, path, limits);
}

}  // namespace sinew::assimp_detail
