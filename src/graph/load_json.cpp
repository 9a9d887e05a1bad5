// JSON -> GraphDesc with JSON-pointer error paths. Shape errors only; meaning is compile()'s.
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/json_guard.hpp"
#include "number_text.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::graph {
namespace {

using nlohmann::json;

// Thrown inside this file only; parse_graph_json() turns it into an Error.
struct ShapeError {
  std::string path;
  std::string message;
};

[[noreturn]] void fail(const std::string& path, std::string message) {
  throw ShapeError{path.empty() ? "/" : path, std::move(message)};
}

// The pointer of the value being read, for an nlohmann exception that would escape a reader
// (none should: every access checks the type first; this is the net under them).
thread_local std::string t_reading;

const char* json_type(const json& j) {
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
      : j_(j), path_(std::move(path)) {
    if (!j.is_object()) fail(path_, std::string("expected an object, got ") + json_type(j));
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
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

ParamDesc read_parameter(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "type", "default"});
  ParamDesc p;
  p.name = o.string("name");
  if (!o.has("type")) fail(path, "missing key 'type'");
  p.type = o.choice<ParamType>("type",
                               {{"float", ParamType::kFloat}, {"int", ParamType::kInt},
                                {"bool", ParamType::kBool}, {"trigger", ParamType::kTrigger}},
                               ParamType::kFloat);
  if (o.has("default")) {
    const json& v = o.get("default");
    const bool numeric = p.type == ParamType::kFloat || p.type == ParamType::kInt;
    if (numeric && !v.is_number()) {
      fail(o.at("default"), "type mismatch: parameter '" + p.name + "' is a number, default is " + json_type(v));
    }
    if (!numeric && !v.is_boolean()) {
      fail(o.at("default"), "type mismatch: parameter '" + p.name + "' is true/false, default is " + json_type(v));
    }
    p.default_value = numeric ? v.get<double>() : (v.get<bool>() ? 1.0 : 0.0);
  }
  return p;
}

// Reads the motion keys of `o` (clip / blend / machine, and the clip's playback keys).
MotionDesc read_motion(const Object& o) {
  MotionDesc m;
  int kinds = 0;
  for (const auto& [key, kind] : {std::pair{"clip", MotionDesc::Kind::kClip},
                                  std::pair{"blend", MotionDesc::Kind::kBlend},
                                  std::pair{"machine", MotionDesc::Kind::kMachine}}) {
    if (!o.has(key)) continue;
    ++kinds;
    m.kind = kind;
    m.name = o.string(key);
  }
  if (kinds != 1) fail(o.path(), "needs exactly one of 'clip', 'blend' or 'machine'");
  const bool clip = m.kind == MotionDesc::Kind::kClip;
  for (const char* key : {"mode", "speed", "start_time"}) {
    if (!clip && o.has(key)) fail(o.at(key), std::string("'") + key + "' applies to clips only");
  }
  m.mode = o.choice<PlayMode>("mode",
                              {{"loop", PlayMode::kLoop}, {"once", PlayMode::kOnce},
                               {"ping_pong", PlayMode::kPingPong}},
                              PlayMode::kLoop);
  m.speed = o.number_or("speed", 1.0);
  m.start_time_s = o.number_or("start_time", 0.0);
  return m;
}

MotionDesc read_motion_object(const json& j, const std::string& path) {
  return read_motion(Object(j, path, {"clip", "blend", "machine", "mode", "speed", "start_time"}));
}

BlendDesc read_blend(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "parameter", "range", "from", "to"});
  BlendDesc b;
  b.name = o.string("name");
  b.parameter = o.string("parameter");
  const json& range = o.get("range");
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number()) {
    fail(o.at("range"), "expected [min, max], two numbers");
  }
  b.min = range[0].get<double>();
  b.max = range[1].get<double>();
  b.from = read_motion_object(o.get("from"), o.at("from"));
  b.to = read_motion_object(o.get("to"), o.at("to"));
  return b;
}

StateDesc read_state(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "clip", "blend", "machine", "mode", "speed", "start_time"});
  return {o.string("name"), read_motion(o)};
}

TransitionDesc read_transition(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"from", "to", "when", "duration", "curve", "exit_time", "priority", "allow_self",
                  "interruptible", "fade_source"});
  TransitionDesc t;
  const json& from = o.get("from");
  if (from.is_string()) {
    t.from.push_back(from.get<std::string>());
  } else if (from.is_array()) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      if (!from[i].is_string()) fail(o.at("from") + "/" + std::to_string(i), "expected a state name");
      t.from.push_back(from[i].get<std::string>());
    }
  } else {
    fail(o.at("from"), std::string("expected a state name, \"*\" or an array of names, got ") + json_type(from));
  }
  t.to = o.string("to");
  t.condition = o.string_or("when", "");
  t.duration_s = o.number_or("duration", 0.0);
  t.curve = o.choice<Curve>("curve", {{"linear", Curve::kLinear}, {"smoothstep", Curve::kSmoothstep}},
                            Curve::kLinear);
  if (o.has("exit_time")) t.exit_time = o.number("exit_time");
  t.priority = o.integer_or("priority", 0);
  t.allow_self = o.boolean_or("allow_self", false);
  t.interruptible = o.boolean_or("interruptible", true);
  t.source = o.choice<FadeSource>("fade_source", {{"freeze", FadeSource::kFreeze}, {"play", FadeSource::kPlay}},
                                  FadeSource::kFreeze);
  return t;
}

MachineDesc read_machine(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "initial", "states", "transitions"});
  MachineDesc m;
  m.name = o.string("name");
  m.initial = o.string_or("initial", "");
  const json& states = o.array_or_empty("states");
  for (std::size_t i = 0; i < states.size(); ++i) {
    m.states.push_back(read_state(states[i], o.at("states") + "/" + std::to_string(i)));
  }
  const json& transitions = o.array_or_empty("transitions");
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    m.transitions.push_back(read_transition(transitions[i], o.at("transitions") + "/" + std::to_string(i)));
  }
  return m;
}

GraphDesc read_graph(const json& j) {
  const Object o(j, "", {"$schema", "format", "version", "asset", "clips_from", "parameters", "blends", "machines", "root"});
  if (o.string("format") != "sinew-graph") fail(o.at("format"), "expected \"sinew-graph\"");
  if (o.number("version") != 1.0) fail(o.at("version"), "unsupported version (this build reads version 1)");
  GraphDesc g;
  g.asset = o.string_or("asset", "");
  const json& clip_files = o.array_or_empty("clips_from");
  for (std::size_t i = 0; i < clip_files.size(); ++i) {
    const std::string at = o.at("clips_from") + "/" + std::to_string(i);
    if (!clip_files[i].is_string() || clip_files[i].get_ref<const std::string&>().empty()) fail(at, "expected a file path (a non-empty string)");
    g.clip_files.push_back(clip_files[i].get<std::string>());
  }
  const json& params = o.array_or_empty("parameters");
  for (std::size_t i = 0; i < params.size(); ++i) {
    g.parameters.push_back(read_parameter(params[i], "/parameters/" + std::to_string(i)));
  }
  const json& blends = o.array_or_empty("blends");
  for (std::size_t i = 0; i < blends.size(); ++i) {
    g.blends.push_back(read_blend(blends[i], "/blends/" + std::to_string(i)));
  }
  const json& machines = o.array_or_empty("machines");
  for (std::size_t i = 0; i < machines.size(); ++i) {
    g.machines.push_back(read_machine(machines[i], "/machines/" + std::to_string(i)));
  }
  g.root = read_motion_object(o.get("root"), "/root");
  return g;
}

}  // namespace

Result<GraphDesc> parse_graph_json(std::string_view text, const std::string& source) {
  // Depth, syntax and number range first, without recursion (json::parse recurses per level).
  if (auto problem = json_guard::check(text, kMaxJsonDepth)) return Error{source + ": " + *problem};
  t_reading = "/";
  try {
    return read_graph(json::parse(text));
  } catch (const ShapeError& e) {
    return Error{source + ": " + e.path + ": " + e.message};
  } catch (const json::exception& e) {
    // type_error, out_of_range, invalid_iterator, other_error: named by the value being read.
    return Error{source + ": " + t_reading + ": " + json_guard::without_id(e.what())};
  }
}

Result<Definition> load_definition_from_string(std::string_view text, const std::string& source) {
  Result<GraphDesc> desc = parse_graph_json(text, source);
  if (!desc) return desc.error();
  return compile(*desc, source);
}

Result<Definition> load_definition(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot open the graph file"};
  std::ostringstream text;
  text << in.rdbuf();
  return load_definition_from_string(text.str(), file.string());
}

}  // namespace sinew::graph
