// JSON -> GraphDesc with JSON-pointer error paths. Shape errors only; meaning is compile()'s.
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/file_kind.hpp"
#include "common/json_guard.hpp"
#include "load_json_support.hpp"
#include "number_text.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::graph {
namespace load_detail {

ParamDesc read_parameter(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "type", "default"});
  ParamDesc p;
  p.name = o.string("name");
  if (!o.has("type")) fail(path, "missing key 'type'");
  p.type = o.choice<ParamType>("type",
                               {{"float", ParamType::kFloat}, {"int", ParamType::kInt},
                                {"bool", ParamType::kBool}, {"trigger", ParamType::kTrigger},
                                {"vec3", ParamType::kVec3}},
                               ParamType::kFloat);
  if (p.type == ParamType::kVec3) {
    if (t_version < 2) fail(o.at("type"), "vec3 parameters need \"version\": 2");
    if (o.has("default")) p.default_vec3 = read_vec3(o.get("default"), o.at("default"));
    return p;
  }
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
                                  std::pair{"machine", MotionDesc::Kind::kMachine},
                                  std::pair{"blend_space", MotionDesc::Kind::kBlendSpace},
                                  std::pair{"layer", MotionDesc::Kind::kLayer},
                                  std::pair{"additive", MotionDesc::Kind::kAdditive},
                                  std::pair{"two_bone_ik", MotionDesc::Kind::kTwoBoneIk},
                                  std::pair{"aim", MotionDesc::Kind::kAim},
                                  std::pair{"foot_placement", MotionDesc::Kind::kFootPlacement}}) {
    if (!o.has(key)) continue;
    ++kinds;
    m.kind = kind;
    m.name = o.string(key);
  }
  if (kinds != 1) {
    fail(o.path(), t_version >= 2 ? "needs exactly one of 'clip', 'blend', 'machine', 'blend_space', 'layer', 'additive', "
                                    "'two_bone_ik', 'aim' or 'foot_placement'"
                                  : "needs exactly one of 'clip', 'blend' or 'machine'");
  }
  if (m.kind == MotionDesc::Kind::kBlendSpace && t_version < 2) fail(o.at("blend_space"), "blend spaces need \"version\": 2");
  if (m.kind == MotionDesc::Kind::kLayer && t_version < 2) fail(o.at("layer"), "layers need \"version\": 2");
  if (m.kind == MotionDesc::Kind::kAdditive && t_version < 2) fail(o.at("additive"), "additives need \"version\": 2");
  check_ik_motion_version(o, m.kind);
  const bool clip = m.kind == MotionDesc::Kind::kClip;
  for (const char* key : {"mode", "speed", "start_time", "sync_group"}) {
    if (!clip && o.has(key)) fail(o.at(key), std::string("'") + key + "' applies to clips only");
  }
  if (o.has("sync_group") && t_version < 2) fail(o.at("sync_group"), "'sync_group' needs \"version\": 2");
  m.sync_group = o.string_or("sync_group", "");
  m.mode = o.choice<PlayMode>("mode",
                              {{"loop", PlayMode::kLoop}, {"once", PlayMode::kOnce},
                               {"ping_pong", PlayMode::kPingPong}},
                              PlayMode::kLoop);
  m.speed = o.number_or("speed", 1.0);
  m.start_time_s = o.number_or("start_time", 0.0);
  return m;
}

MotionDesc read_motion_object(const json& j, const std::string& path) {
  return read_motion(
      Object(j, path, {"clip", "blend", "machine", "blend_space", "layer", "additive", "two_bone_ik", "aim", "foot_placement", "mode", "speed", "start_time",
                       "sync_group"}));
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
  const Object o(j, path, {"name", "clip", "blend", "machine", "blend_space", "layer", "additive", "two_bone_ik", "aim",
                           "foot_placement", "mode", "speed",
                           "start_time", "sync_group"});
  return {o.string("name"), read_motion(o)};
}

TransitionDesc read_transition(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"from", "to", "when", "duration", "curve", "exit_time", "priority", "allow_self",
                  "interruptible", "fade_source", "sync", "blend"});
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
  if (o.has("sync") && t_version < 2) fail(o.at("sync"), "'sync' needs \"version\": 2");
  t.sync = o.boolean_or("sync", false);
  if (o.has("blend") && t_version < 2) fail(o.at("blend"), "'blend' needs \"version\": 2");
  t.blend = o.choice<TransitionBlend>(
      "blend", {{"crossfade", TransitionBlend::kCrossfade}, {"inertialize", TransitionBlend::kInertialize}},
      TransitionBlend::kCrossfade);
  if (t.blend == TransitionBlend::kInertialize) {
    // Neither applies: the target has the whole weight at once and the source is not evaluated.
    if (o.has("curve")) fail(o.at("curve"), "'curve' shapes a crossfade; an inertialized transition has none");
    if (o.has("fade_source")) fail(o.at("fade_source"), "'fade_source' is a crossfade's; an inertialized transition does not play its source");
  }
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

AxisValueDesc read_axis_value(const json& v, const std::string& path) {
  if (v.is_number()) return {AxisValueDesc::Source::kValue, v.get<double>()};
  if (v.is_string()) {
    const std::string name = v.get<std::string>();
    for (const auto& [spelling, source] :
         {std::pair{"speed", AxisValueDesc::Source::kSpeed}, std::pair{"velocity_x", AxisValueDesc::Source::kVelocityX},
          std::pair{"velocity_z", AxisValueDesc::Source::kVelocityZ},
          std::pair{"turn_rate", AxisValueDesc::Source::kTurnRate}}) {
      if (name == spelling) return {source, 0.0};
    }
    fail(path, "unknown value '" + name + "' (expected a number, 'speed', 'velocity_x', 'velocity_z' or 'turn_rate')");
  }
  fail(path, std::string("expected a number or 'speed', 'velocity_x', 'velocity_z', 'turn_rate', got ") + json_type(v));
}

BlendSampleDesc read_sample(const json& j, const std::string& path) {
  const Object o(j, path, {"clip", "mode", "speed", "start_time", "position"});
  BlendSampleDesc sample;
  if (!o.has("clip")) fail(path, "missing key 'clip' (a blend space sample plays a clip)");
  sample.motion = read_motion(o);
  const json& position = o.get("position");
  if (position.is_array()) {
    if (position.size() > 2) fail(o.at("position"), "expected one value per parameter (at most two)");
    for (std::size_t a = 0; a < position.size(); ++a) {
      sample.position.push_back(read_axis_value(position[a], o.at("position") + "/" + std::to_string(a)));
    }
  } else {
    sample.position.push_back(read_axis_value(position, o.at("position")));
  }
  return sample;
}

BlendSpaceDesc read_blend_space(const json& j, const std::string& path) {
  const Object o(j, path, {"name", "parameters", "samples", "sync", "smoothing", "speed"});
  BlendSpaceDesc b;
  b.name = o.string("name");
  const json& params = o.get("parameters");
  if (!params.is_array()) fail(o.at("parameters"), std::string("expected an array of parameter names, got ") + json_type(params));
  if (params.size() > 2) fail(o.at("parameters"), "a blend space has one parameter (1D) or two (2D)");
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (!params[i].is_string()) fail(o.at("parameters") + "/" + std::to_string(i), "expected a parameter name");
    b.parameters.push_back(params[i].get<std::string>());
  }
  const json& samples = o.array_or_empty("samples");
  if (samples.size() > kMaxBlendSpaceSamples) {
    fail(o.at("samples"), "more than " + std::to_string(kMaxBlendSpaceSamples) + " samples");
  }
  for (std::size_t i = 0; i < samples.size(); ++i) b.samples.push_back(read_sample(samples[i], o.at("samples") + "/" + std::to_string(i)));
  b.sync = o.boolean_or("sync", true);
  b.smoothing_s = o.number_or("smoothing", 0.0);
  b.speed = o.number_or("speed", 1.0);
  return b;
}

ClipSettingsDesc read_clip_settings(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"clip", "root_motion", "root_joint", "extract_yaw", "extract_vertical", "markers", "markers_from_joints",
                  "events"});
  ClipSettingsDesc c;
  c.clip = o.string("clip");
  c.root_motion = o.choice<RootMotionMode>(
      "root_motion",
      {{"none", RootMotionMode::kNone}, {"in_place", RootMotionMode::kInPlace}, {"extract", RootMotionMode::kExtract}},
      RootMotionMode::kNone);
  c.root_joint = o.string_or("root_joint", "");
  c.extract_yaw = o.boolean_or("extract_yaw", true);
  c.extract_vertical = o.boolean_or("extract_vertical", false);
  const json& markers = o.array_or_empty("markers");
  if (markers.size() > kMaxMarkersPerClip) fail(o.at("markers"), "more than " + std::to_string(kMaxMarkersPerClip) + " markers");
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const Object m(markers[i], o.at("markers") + "/" + std::to_string(i), {"name", "time"});
    c.markers.push_back({m.string("name"), m.number("time")});
  }
  const json& from_joints = o.array_or_empty("markers_from_joints");
  if (from_joints.size() > kMaxMarkersPerClip) {
    fail(o.at("markers_from_joints"), "more than " + std::to_string(kMaxMarkersPerClip) + " markers");
  }
  for (std::size_t i = 0; i < from_joints.size(); ++i) {
    const Object m(from_joints[i], o.at("markers_from_joints") + "/" + std::to_string(i), {"name", "joint"});
    c.markers_from_joints.push_back({m.string("name"), m.string("joint")});
  }
  const json& events = o.array_or_empty("events");
  if (events.size() > kMaxEventsPerClip) fail(o.at("events"), "more than " + std::to_string(kMaxEventsPerClip) + " events");
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Object e(events[i], o.at("events") + "/" + std::to_string(i), {"name", "time", "min_weight"});
    EventDesc event{e.string("name"), e.number("time"), std::nullopt};
    if (e.has("min_weight")) event.min_weight = e.number("min_weight");
    c.events.push_back(std::move(event));
  }
  return c;
}

GraphDesc read_graph(const json& j) {
  const Object o(j, "",
                 {"$schema", "format", "version", "asset", "clips_from", "parameters", "blends", "machines", "root",
                  "blend_spaces", "clips", "root_motion_joint", "meters_per_unit", "masks", "layers", "additives", "event_min_weight", "two_bone_iks", "aims", "foot_placements"});
  if (o.string("format") != "sinew-graph") fail(o.at("format"), "expected \"sinew-graph\"");
  const double version = o.number("version");
  if (version != 1.0 && version != 2.0) fail(o.at("version"), "unsupported version (this build reads versions 1 and 2)");
  t_version = static_cast<int>(version);
  if (t_version < 2) {
    for (const char* key : {"blend_spaces", "clips", "root_motion_joint", "meters_per_unit", "masks", "layers", "additives", "event_min_weight", "two_bone_iks", "aims", "foot_placements"}) {
      if (o.has(key)) fail(o.at(key), std::string("'") + key + "' needs \"version\": 2");
    }
  }
  GraphDesc g;
  const json& spaces = o.array_or_empty("blend_spaces");
  if (spaces.size() > kMaxBlendSpaces) fail(o.at("blend_spaces"), "more than " + std::to_string(kMaxBlendSpaces) + " blend spaces");
  for (std::size_t i = 0; i < spaces.size(); ++i) {
    g.blend_spaces.push_back(read_blend_space(spaces[i], "/blend_spaces/" + std::to_string(i)));
  }
  const json& clips = o.array_or_empty("clips");
  if (clips.size() > kMaxClipSettings) fail(o.at("clips"), "more than " + std::to_string(kMaxClipSettings) + " clip settings");
  for (std::size_t i = 0; i < clips.size(); ++i) g.clip_settings.push_back(read_clip_settings(clips[i], "/clips/" + std::to_string(i)));
  const auto read_all = [&](const char* key, std::size_t limit, const char* what, auto& out, auto reader) {
    const json& items = o.array_or_empty(key);
    if (items.size() > limit) fail(o.at(key), "more than " + std::to_string(limit) + " " + what);
    for (std::size_t i = 0; i < items.size(); ++i) out.push_back(reader(items[i], o.at(key) + "/" + std::to_string(i)));
  };
  read_all("masks", kMaxMasks, "masks", g.masks, read_mask);
  read_all("layers", kMaxLayerNodes, "layer nodes", g.layers, read_layer);
  read_all("additives", kMaxAdditives, "additives", g.additives, read_additive);
  g.root_motion_joint = o.string_or("root_motion_joint", "");
  g.meters_per_unit = o.number_or("meters_per_unit", 1.0);
  g.event_min_weight = o.number_or("event_min_weight", 0.5);
  g.asset = o.string_or("asset", "");
  const json& clip_files = o.array_or_empty("clips_from");
  if (clip_files.size() > kMaxClipFiles) fail(o.at("clips_from"), "more than " + std::to_string(kMaxClipFiles) + " files");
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
  read_ik_nodes(o, g);
  g.root = read_motion_object(o.get("root"), "/root");
  return g;
}

}  // namespace load_detail

using load_detail::json;
using load_detail::ShapeError;
using load_detail::t_reading;

Result<GraphDesc> parse_graph_json(std::string_view text, const std::string& source) {
  // Depth, syntax and number range first, without recursion (json::parse recurses per level).
  if (auto problem = json_guard::check(text, kMaxJsonDepth)) return Error{source + ": " + *problem};
  t_reading = "/";
  try {
    return load_detail::read_graph(json::parse(text));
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
  if (auto problem = files::not_regular_file(file)) return Error{file.string() + ": " + *problem};
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot open the graph file"};
  std::ostringstream text;
  text << in.rdbuf();
  return load_definition_from_string(text.str(), file.string());
}

}  // namespace sinew::graph
