// Internal to load_json*.cpp and load_ik.cpp: the JSON object reader with JSON-pointer errors, and the readers
// the loader's files share.
#pragma once

#include <array>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/json_guard.hpp"
#include "number_text.hpp"
#include "sinew/graph/desc.hpp"

namespace sinew::graph::load_detail {

using nlohmann::json;

// Thrown inside this file only; parse_graph_json() turns it into an Error.
struct ShapeError {
  std::string path;
  std::string message;
};

[[noreturn]] inline void fail(const std::string& path, std::string message) {
  throw ShapeError{path.empty() ? "/" : path, std::move(message)};
}

// The pointer of the value being read, for an nlohmann exception that would escape a reader
// (none should: every access checks the type first; this is the net under them).
inline thread_local std::string t_reading;
// The file's format version while it is read (1 or 2): version-2 keys are errors in version 1.
inline thread_local int t_version = 1;

inline const char* json_type(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

// A JSON object being read: remembers its path and rejects keys it was not asked about.
class Object {
 public:
  Object(const json& j, std::string path, std::initializer_list<const char*> allowed)
      : Object(j, std::move(path), allowed.begin(), allowed.end()) {}
  Object(const json& j, std::string path, const std::vector<const char*>& allowed)
      : Object(j, std::move(path), allowed.data(), allowed.data() + allowed.size()) {}
  Object(const json& j, std::string path, const char* const* allowed_begin, const char* const* allowed_end)
      : j_(j), path_(std::move(path)) {
    if (!j.is_object()) fail(path_, std::string("expected an object, got ") + json_type(j));
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* const* a = allowed_begin; a != allowed_end; ++a) known = known || key == *a;
      if (!known) fail(at(key), "unknown key '" + key + "'");
    }
  }

  std::string at(std::string_view key) const { return path_ + "/" + detail::pointer_token(key); }
  const std::string& path() const { return path_; }
  bool has(const char* key) const { return j_.contains(key); }
  const json& get(const char* key) const {
    if (!has(key)) fail(path_, std::string("missing key '") + key + "'");
    t_reading = at(key);
    return j_.at(key);
  }

  std::string string(const char* key) const {
    const json& v = get(key);
    if (!v.is_string()) fail(at(key), std::string("expected a string, got ") + json_type(v));
    return v.get<std::string>();
  }
  std::string string_or(const char* key, std::string fallback) const {
    return has(key) ? string(key) : std::move(fallback);
  }
  double number(const char* key) const {
    const json& v = get(key);
    if (!v.is_number()) fail(at(key), std::string("expected a number, got ") + json_type(v));
    return v.get<double>();
  }
  double number_or(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }
  bool boolean_or(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    const json& v = get(key);
    if (!v.is_boolean()) fail(at(key), std::string("expected true or false, got ") + json_type(v));
    return v.get<bool>();
  }
  // A whole number in [-2^31, 2^31), written as an integer or not (2, 2.0, 2e0).
  int integer_or(const char* key, int fallback) const {
    if (!has(key)) return fallback;
    const json& v = get(key);
    if (!v.is_number()) fail(at(key), std::string("expected an integer, got ") + json_type(v));
    const double d = v.get<double>();
    if (!detail::is_int32(d)) fail(at(key), detail::not_int32(d));
    return static_cast<int>(d);
  }
  const json& array_or_empty(const char* key) const {
    static const json kEmpty = json::array();
    if (!has(key)) return kEmpty;
    const json& v = get(key);
    if (!v.is_array()) fail(at(key), std::string("expected an array, got ") + json_type(v));
    return v;
  }

  // One of `names` spelled in the file -> its enum value.
  template <typename E>
  E choice(const char* key, std::initializer_list<std::pair<const char*, E>> names, E fallback) const {
    if (!has(key)) return fallback;
    const std::string value = string(key);
    std::string options;
    for (const auto& [name, e] : names) {
      if (value == name) return e;
      options += options.empty() ? std::string("'") + name + "'" : std::string(", '") + name + "'";
    }
    fail(at(key), "unknown value '" + value + "' (expected " + options + ")");
  }

 private:
  const json& j_;
  std::string path_;
};

// load_json.cpp: a motion reference (one kind's key and a name, e.g. {"clip": ...}).
MotionDesc read_motion(const Object& o);
MotionDesc read_motion_object(const json& j, const std::string& path);
// The keys a motion reference may have (every kind's key and the clip's playback keys), with
// `extra` first (a state's "name").
std::vector<const char*> motion_keys(std::initializer_list<const char*> extra);

inline std::string item(const std::string& path, std::size_t i) { return path + "/" + std::to_string(i); }

// Reads array `key` of the graph object (absent: none) into `out`, at most `limit` entries.
template <typename T, typename Read>
void read_items(const Object& graph, const char* key, std::size_t limit, const char* what, std::vector<T>& out, Read read) {
  const json& items = graph.array_or_empty(key);
  if (items.size() > limit) fail(graph.at(key), "more than " + std::to_string(limit) + " " + what);
  for (std::size_t i = 0; i < items.size(); ++i) out.push_back(read(items[i], item(graph.at(key), i)));
}

// load_masks.cpp: a named mask ("masks"), a mask reference ("mask": a name or an inline mask),
// a weight ("weight": a number or a parameter's name; 1 when absent), a rotation space.
MaskDesc read_mask(const json& j, const std::string& path);
MaskRefDesc read_mask_ref(const Object& o);
WeightDesc read_weight(const Object& o);
LayerSpace read_space(const Object& o, const char* key);

// load_inputs.cpp: [x, y, z], three finite numbers; vec3 and number inputs; a node's one input.
std::array<double, 3> read_vec3(const json& j, const std::string& path);
Vec3InputDesc read_vec3_input(const Object& o, const char* key);
Vec3InputDesc read_vec3_input_or(const Object& o, const char* key, std::array<double, 3> fallback);
NumberInputDesc read_number_input(const Object& o, const char* key, double fallback);
std::array<double, 3> vec3_or(const Object& o, const char* key, std::array<double, 3> fallback);
std::vector<MotionDesc> read_input(const Object& o);
// contact_setup.cpp: the top-level "contacts" object, and a clip settings entry's "contacts".
void read_contacts(const Object& graph, GraphDesc& out);
void read_clip_contacts(const Object& clip, ClipSettingsDesc& out);
// curve_setup.cpp: a clip settings entry's authored "curves".
void read_clip_curves(const Object& clip, ClipSettingsDesc& out);

}  // namespace sinew::graph::load_detail
