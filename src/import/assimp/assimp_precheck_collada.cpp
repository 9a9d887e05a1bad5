// The COLLADA pre-check: one streaming pass over the XML (no DOM, no recursion).
//
// What Assimp 5.2.5 does with the values checked here (code/AssetLib/Collada/ColladaParser.cpp,
// ColladaLoader.cpp at tag v5.2.5):
// - ReadSceneNode recurses per <node>, XmlNodeIterator collects children recursively: nesting
//   depth is limited (<node> nesting by max_hierarchy_depth, any element by that plus 64).
// - ReadDataArray reserves `count` values of a *_array before reading them: count must not
//   exceed the values present.
// - ReadAccessor keeps count / offset / stride unchecked; ColladaLoader::ReadFloat then asserts
//   `stride * index + offset + component < values` (an abort: Debian builds keep ai_assert) and
//   ExtractDataObjectFromChannel reads there without a check. So offset + stride x (count - 1) +
//   max(stride, params) must not exceed the values of the array the accessor names, as Assimp
//   counts them: the array's `count` attribute (0 when it is missing).
// - ReadPrimitives reserves (largest <input> offset + 1) x (3 x count for <triangles>, 2 x count
//   for <lines>, the sum of <vcount> for <polylist>) indices before reading <p>; <polylist>
//   reserves `count` vcount entries: both must be backed by the indices present.
// - ReadControllerWeights resizes to <vertex_weights count> and to the sum of <vcount>: backed by
//   the entries of <vcount> and the pairs of <v>.
// - An embedded <hex> image is decoded reading twice its length past its end (size computed as
//   length x 2 instead of / 2): refused.
// Attribute values that do not fit 32 bits (Assimp reads them as unsigned int) are refused.
#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "assimp_precheck.hpp"

namespace sinew::assimp_detail {
namespace {

using precheck::is_space;
using precheck::sat_add;
using precheck::sat_mul;

enum class Prim { kNone, kTriangles, kLines, kPolylist, kOther, kWeights };

Prim prim_of(std::string_view name) {
  if (name == "triangles") return Prim::kTriangles;
  if (name == "lines") return Prim::kLines;
  if (name == "polylist") return Prim::kPolylist;
  if (name == "polygons" || name == "linestrips" || name == "tristrips" || name == "trifans") return Prim::kOther;
  if (name == "vertex_weights") return Prim::kWeights;
  return Prim::kNone;
}

bool is_array(std::string_view name) {
  return name == "float_array" || name == "int_array" || name == "Name_array" || name == "IDREF_array" ||
         name == "bool_array" || name == "SIDREF_array" || name == "token_array";
}

struct Element {
  std::string_view name;
  std::size_t line;
};

struct PrimState {
  Prim kind = Prim::kNone;
  std::string_view name;
  std::size_t line = 0, depth = 0;
  std::uint64_t count = 0, max_offset = 0;
  bool has_input = false;
  std::uint64_t p_max = 0, vcount_tokens = 0, vcount_sum = 0, v_tokens = 0;
};

struct Accessor {
  std::string source;
  std::size_t line;
  std::uint64_t count, offset, stride, params;
};

struct ArrayInfo {
  std::uint64_t values;
};

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& path, const ImportLimits& limits)
      : s_(text), path_(path), limits_(limits) {}

  std::optional<Error> run();

 private:
  std::string at(std::size_t line) const { return path_ + ": line " + std::to_string(line) + ": "; }
  void advance_to(std::size_t to) {
    for (; pos_ < to && pos_ < s_.size(); ++pos_) line_ += s_[pos_] == '\n';
  }
  bool skip_past(std::string_view end) {
    const std::size_t e = s_.find(end, pos_);
    advance_to(e == std::string_view::npos ? s_.size() : e + end.size());
    return e != std::string_view::npos;
  }
  // An attribute of the tag being read, as a 32-bit unsigned value (nullopt when absent).
  std::optional<Error> number(std::string_view value, std::string_view attr, std::uint64_t& out, bool allow_negative = false);
  std::optional<Error> start_tag();
  std::optional<Error> end_element();
  void text(std::string_view t);
  std::optional<Error> finish();

  std::string_view s_;
  const std::string& path_;
  const ImportLimits& limits_;
  std::size_t pos_ = 0, line_ = 1;
  std::vector<Element> stack_;
  std::size_t node_depth_ = 0, nodes_ = 0;
  std::vector<std::size_t> node_levels_;  // stack_ sizes at which a <node> is open
  std::vector<PrimState> prims_;          // open primitive / vertex_weights elements
  std::vector<Accessor> accessors_;
  std::optional<Accessor> open_accessor_;
  std::size_t accessor_depth_ = 0;
  std::unordered_map<std::string, ArrayInfo> arrays_;
  // The open *_array element: id, declared count, values seen.
  std::string array_id_;
  std::uint64_t array_count_ = 0, array_values_ = 0;
  std::size_t array_line_ = 0, array_depth_ = 0;
  std::uint64_t text_tokens_ = 0, text_sum_ = 0;  // of the innermost element's text
};

std::optional<Error> Scanner::number(std::string_view value, std::string_view attr, std::uint64_t& out, bool allow_negative) {
  std::size_t i = 0;
  while (i < value.size() && is_space(value[i])) ++i;
  bool negative = false;
  if (i < value.size() && (value[i] == '-' || value[i] == '+')) negative = value[i++] == '-';
  std::uint64_t v = 0;
  const std::size_t digits_start = i;
  for (; i < value.size() && value[i] >= '0' && value[i] <= '9'; ++i) v = sat_add(sat_mul(v, 10), static_cast<std::uint64_t>(value[i] - '0'));
  const std::string where = at(line_) + "<" + std::string(stack_.back().name) + "> " + std::string(attr) + "=\"" + std::string(value) + "\"";
  if (i == digits_start) return std::nullopt;  // not a number: Assimp reads 0
  if (negative && v != 0 && !allow_negative) return Error{where + " is negative"};
  if (v > UINT32_MAX) return Error{where + " does not fit 32 bits"};
  out = negative ? 0 : v;
  return std::nullopt;
}

void Scanner::text(std::string_view t) {
  bool in_token = false;
  std::uint64_t value = 0;
  for (char c : t) {
    if (is_space(c)) {
      if (in_token) {
        ++text_tokens_;
        text_sum_ = sat_add(text_sum_, value);
      }
      in_token = false;
      value = 0;
    } else {
      in_token = true;
      if (c >= '0' && c <= '9') value = sat_add(sat_mul(value, 10), static_cast<std::uint64_t>(c - '0'));
    }
  }
  if (in_token) {  // a token that runs into the next markup
    ++text_tokens_;
    text_sum_ = sat_add(text_sum_, value);
  }
}

std::optional<Error> Scanner::start_tag() {
  // pos_ is at '<' of a start tag.
  const std::size_t tag_line = line_;
  std::size_t i = pos_ + 1;
  const std::size_t name_start = i;
  while (i < s_.size() && !is_space(s_[i]) && s_[i] != '>' && s_[i] != '/') ++i;
  const std::string_view name = s_.substr(name_start, i - name_start);
  stack_.push_back({name, tag_line});
  const std::size_t depth_limit = limits_.max_hierarchy_depth + 64;
  if (stack_.size() > depth_limit) {
    return Error{at(tag_line) + "XML elements nest deeper than " + std::to_string(depth_limit) + " (limit max_hierarchy_depth + 64)"};
  }
  // Attributes.
  std::unordered_map<std::string_view, std::string_view> attrs;
  bool self_closing = false;
  while (i < s_.size()) {
    const char c = s_[i];
    if (c == '>') break;
    if (c == '/' && i + 1 < s_.size() && s_[i + 1] == '>') {
      self_closing = true;
      ++i;
      break;
    }
    if (is_space(c)) {
      ++i;
      continue;
    }
    const std::size_t a = i;
    while (i < s_.size() && s_[i] != '=' && !is_space(s_[i]) && s_[i] != '>') ++i;
    const std::string_view key = s_.substr(a, i - a);
    while (i < s_.size() && (is_space(s_[i]) || s_[i] == '=')) ++i;
    if (i < s_.size() && (s_[i] == '"' || s_[i] == '\'')) {
      const char q = s_[i++];
      const std::size_t v = i;
      while (i < s_.size() && s_[i] != q) ++i;
      attrs[key] = s_.substr(v, i - v);
      ++i;
    }
  }
  advance_to(i + 1);
  auto attr = [&](std::string_view k) -> std::optional<std::string_view> {
    auto it = attrs.find(k);
    return it == attrs.end() ? std::nullopt : std::optional(it->second);
  };
  std::uint64_t v = 0;
  for (const char* k : {"count", "stride", "offset", "set"}) {
    if (auto a = attr(k)) {
      if (auto e = number(*a, k, v, name == "accessor" || name == "input")) return e;
    }
  }
  if (name == "node") {
    node_levels_.push_back(stack_.size());
    if (++nodes_ > limits_.max_nodes) {
      return Error{at(tag_line) + "more than " + std::to_string(limits_.max_nodes) + " <node> elements (limit max_nodes)"};
    }
    if (node_levels_.size() > limits_.max_hierarchy_depth) {
      return Error{at(tag_line) + "<node> elements nest deeper than " + std::to_string(limits_.max_hierarchy_depth) +
                   " (limit max_hierarchy_depth)"};
    }
  } else if (name == "hex") {
    return Error{at(tag_line) + "an embedded <hex> image, which Assimp 5.2.5 decodes reading past its end (not supported)"};
  } else if (const Prim kind = prim_of(name); kind != Prim::kNone) {
    PrimState p;
    p.kind = kind;
    p.name = name;
    p.line = tag_line;
    p.depth = stack_.size();
    if (auto a = attr("count")) (void)number(*a, "count", p.count);
    prims_.push_back(p);
  } else if (name == "input" && !prims_.empty() && prims_.back().depth + 1 == stack_.size()) {
    std::uint64_t offset = 0;
    if (auto a = attr("offset")) (void)number(*a, "offset", offset, true);
    prims_.back().has_input = true;
    prims_.back().max_offset = std::max(prims_.back().max_offset, offset);
  } else if (name == "accessor") {
    Accessor acc{"", tag_line, 0, 0, 1, 0};
    if (auto a = attr("source")) acc.source = std::string(a->starts_with('#') ? a->substr(1) : *a);
    if (auto a = attr("count")) {
      if (a->find('-') != std::string_view::npos) return Error{at(tag_line) + "<accessor> count=\"" + std::string(*a) + "\" is negative"};
      (void)number(*a, "count", acc.count);
    }
    if (auto a = attr("offset")) (void)number(*a, "offset", acc.offset);
    if (auto a = attr("stride")) (void)number(*a, "stride", acc.stride);
    open_accessor_ = acc;
    accessor_depth_ = stack_.size();
  } else if (name == "param" && open_accessor_) {
    ++open_accessor_->params;
  } else if (is_array(name)) {
    array_id_ = std::string(attr("id").value_or(""));
    array_count_ = 0;
    if (auto a = attr("count")) (void)number(*a, "count", array_count_);
    array_values_ = 0;
    array_line_ = tag_line;
    array_depth_ = stack_.size();
  }
  text_tokens_ = 0;
  text_sum_ = 0;
  if (self_closing) return end_element();
  return std::nullopt;
}

std::optional<Error> Scanner::end_element() {
  if (stack_.empty()) return std::nullopt;  // unbalanced: pugixml reports it
  const Element el = stack_.back();
  const std::size_t depth = stack_.size();
  if (!prims_.empty()) {
    PrimState& p = prims_.back();
    if (depth == p.depth + 1) {
      if (el.name == "p") p.p_max = std::max(p.p_max, text_tokens_);
      else if (el.name == "vcount") {
        p.vcount_tokens = text_tokens_;
        p.vcount_sum = text_sum_;
      } else if (el.name == "v") p.v_tokens = text_tokens_;
    } else if (depth == p.depth) {
      const std::string where = at(p.line) + "<" + std::string(p.name) + " count=\"" + std::to_string(p.count) + "\">";
      if (p.kind == Prim::kWeights) {
        if (p.count > p.vcount_tokens) {
          return Error{where + " declares more vertices than the " + std::to_string(p.vcount_tokens) + " entries of its <vcount>"};
        }
        if (sat_mul(p.vcount_sum, 2) > p.v_tokens) {
          return Error{where + ": its <vcount> sums to " + std::to_string(p.vcount_sum) + " weights, but <v> holds " +
                       std::to_string(p.v_tokens) + " values (2 per weight needed)"};
        }
      } else if (p.count > 0 && p.p_max > 0) {
        const std::uint64_t span = sat_add(p.max_offset, 1);
        if (span > p.p_max) {
          return Error{where + ": <input> offset " + std::to_string(p.max_offset) + " is beyond the " + std::to_string(p.p_max) +
                       " indices of its <p>"};
        }
        std::uint64_t expected = 0;
        if (p.kind == Prim::kTriangles) expected = sat_mul(p.count, 3);
        if (p.kind == Prim::kLines) expected = sat_mul(p.count, 2);
        if (p.kind == Prim::kPolylist) {
          if (p.count > p.vcount_tokens) {
            return Error{where + " declares more polygons than the " + std::to_string(p.vcount_tokens) + " entries of its <vcount>"};
          }
          expected = p.vcount_sum;
        }
        // <lines> may under-count (SketchUp 15.3); Assimp then warns, so allow twice the indices.
        const std::uint64_t present = p.kind == Prim::kLines ? sat_mul(p.p_max, 2) : p.p_max;
        if (sat_mul(expected, span) > present) {
          return Error{where + " needs " + std::to_string(sat_mul(expected, span)) + " indices (" + std::to_string(expected) + " x " +
                       std::to_string(span) + " inputs), but its <p> holds " + std::to_string(p.p_max)};
        }
      }
      prims_.pop_back();
    }
  }
  if (open_accessor_ && depth == accessor_depth_) {
    accessors_.push_back(std::move(*open_accessor_));
    open_accessor_.reset();
  }
  if (array_depth_ == depth && is_array(el.name)) {
    array_values_ = text_tokens_;
    if (array_count_ > array_values_) {
      return Error{at(array_line_) + "<" + std::string(el.name) + " id=\"" + array_id_ + "\"> declares count=\"" +
                   std::to_string(array_count_) + "\" but holds " + std::to_string(array_values_) + " values"};
    }
    // Assimp keeps exactly `count` values (none when the attribute is missing or unreadable).
    arrays_[array_id_] = {array_count_};
    array_depth_ = 0;
  }
  if (!node_levels_.empty() && node_levels_.back() == depth) node_levels_.pop_back();
  stack_.pop_back();
  text_tokens_ = 0;
  text_sum_ = 0;
  return std::nullopt;
}

std::optional<Error> Scanner::finish() {
  for (const Accessor& a : accessors_) {
    auto it = arrays_.find(a.source);
    if (it == arrays_.end() || a.count == 0) continue;  // Assimp reports unknown sources itself
    const std::uint64_t width = std::max<std::uint64_t>({a.stride, a.params, 1});
    const std::uint64_t needed = sat_add(sat_add(a.offset, sat_mul(a.stride, a.count - 1)), width);
    if (needed > it->second.values) {
      return Error{at(a.line) + "<accessor source=\"#" + a.source + "\" count=\"" + std::to_string(a.count) + "\" stride=\"" +
                   std::to_string(a.stride) + "\" offset=\"" + std::to_string(a.offset) + "\"> reaches value " + std::to_string(needed) +
                   " of an array holding " + std::to_string(it->second.values)};
    }
  }
  return std::nullopt;
}

std::optional<Error> Scanner::run() {
  while (pos_ < s_.size()) {
    const std::size_t lt = s_.find('<', pos_);
    const std::size_t stop = lt == std::string_view::npos ? s_.size() : lt;
    if (!stack_.empty()) text(s_.substr(pos_, stop - pos_));
    advance_to(stop);
    if (pos_ >= s_.size()) break;
    const std::string_view rest = s_.substr(pos_);
    if (rest.starts_with("<!--")) {
      skip_past("-->");
    } else if (rest.starts_with("<![CDATA[")) {
      const std::size_t begin = pos_ + 9;
      const std::size_t e = s_.find("]]>", begin);
      if (!stack_.empty()) text(s_.substr(begin, (e == std::string_view::npos ? s_.size() : e) - begin));
      skip_past("]]>");
    } else if (rest.starts_with("<?")) {
      skip_past("?>");
    } else if (rest.starts_with("<!")) {
      int brackets = 0;  // a DOCTYPE may hold an internal subset in [ ]
      std::size_t i = pos_ + 2;
      for (; i < s_.size(); ++i) {
        if (s_[i] == '[') ++brackets;
        else if (s_[i] == ']') --brackets;
        else if (s_[i] == '>' && brackets <= 0) break;
      }
      advance_to(i + 1);
    } else if (rest.starts_with("</")) {
      skip_past(">");
      if (auto e = end_element()) return e;
    } else {
      if (auto e = start_tag()) return e;
    }
  }
  return finish();
}

}  // namespace

std::optional<Error> precheck_collada(std::string_view text, const std::string& path, const ImportLimits& limits) {
  return Scanner(text, path, limits).run();
}

}  // namespace sinew::assimp_detail
