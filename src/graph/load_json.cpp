// JSON -> GraphDesc with JSON-pointer error paths. Shape errors only; meaning is compile()'s.
#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/file_kind.hpp"
#include "common/json_guard.hpp"
#include "load_json_support.hpp"
#include "nodes/kind_table.hpp"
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

// The keys of a motion reference: every kind's key, then the clip's playback keys.
std::vector<const char*> motion_keys(std::initializer_list<const char*> extra) {
  std::vector<const char*> keys(extra);
  for (std::size_t k = 0; k < kNodeKindCount; ++k) keys.push_back(detail::kind_row(static_cast<NodeKind>(k)).key);
  for (const char* key : {"mode", "speed", "start_time", "sync_group"}) keys.push_back(key);
  return keys;
}

// Reads the motion keys of `o` (exactly one kind's key, and the clip's playback keys).
MotionDesc read_motion(const Object& o) {
  MotionDesc m;
  int kinds = 0;
  for (std::size_t k = 0; k < kNodeKindCount; ++k) {
    const detail::KindRow& row = detail::kind_row(static_cast<NodeKind>(k));
    if (!o.has(row.key)) continue;
    ++kinds;
    m.kind = row.kind;
    m.name = o.string(row.key);
  }
  if (kinds != 1) {
    // "needs exactly one of 'clip', 'blend' or 'machine'": the keys this version reads, those of
    // kinds without entries of their own (a clip) first, then the others by key.
    std::vector<const detail::KindRow*> rows;
    for (const detail::KindRow* row : detail::kind_rows()) {
      if (row->version <= t_version) rows.push_back(row);
    }
    std::sort(rows.begin(), rows.end(), [](const detail::KindRow* a, const detail::KindRow* b) {
      const bool a_leaf = a->item_count == nullptr, b_leaf = b->item_count == nullptr;
      return a_leaf != b_leaf ? a_leaf : std::string_view(a->key) < std::string_view(b->key);
    });
    std::vector<const char*> keys;
    for (const detail::KindRow* row : rows) keys.push_back(row->key);
    std::string message = "needs exactly one of ";
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (i > 0) message += i + 1 == keys.size() ? " or " : ", ";
      message += std::string("'") + keys[i] + "'";
    }
    fail(o.path(), message);
  }
  const detail::KindRow& row = detail::kind_row(m.kind);
  if (row.version > t_version) fail(o.at(row.key), row.version_message);
  const bool clip = row.playback;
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
  static const std::vector<const char*> keys = motion_keys({});
  return read_motion(Object(j, path, keys));
}

// A "clips_from" entry: "FILE", or {"file": FILE, "retarget": "humanoid" | PROFILE, "source_profile": PROFILE}.
ClipFileDesc read_clip_file(const json& j, const std::string& path) {
  const auto non_empty = [](const json& v) { return v.is_string() && !v.get_ref<const std::string&>().empty(); };
  if (j.is_string()) {
    if (!non_empty(j)) fail(path, "expected a file path (a non-empty string)");
    return {j.get<std::string>(), {}, {}};
  }
  if (!j.is_object()) fail(path, std::string("expected a file path or {\"file\", \"retarget\"}, got ") + json_type(j));
  const Object o(j, path, {"file", "retarget", "source_profile"});
  ClipFileDesc c;
  if (!non_empty(o.get("file"))) fail(o.at("file"), "expected a file path (a non-empty string)");
  c.path = o.string("file");
  if (o.has("retarget")) {
    if (!non_empty(o.get("retarget"))) fail(o.at("retarget"), "expected \"humanoid\" or a retarget profile file (a non-empty string)");
    c.retarget = o.string("retarget");
  }
  if (o.has("source_profile")) {
    if (!non_empty(o.get("source_profile"))) fail(o.at("source_profile"), "expected a retarget profile file (a non-empty string)");
    if (c.retarget.empty()) fail(o.at("source_profile"), "a source profile needs \"retarget\" (the clips are matched by joint name without it)");
    c.source_profile = o.string("source_profile");
  }
  return c;
}

ClipSettingsDesc read_clip_settings(const json& j, const std::string& path) {
  const Object o(j, path,
                 {"clip", "root_motion", "root_joint", "extract_yaw", "extract_vertical", "markers", "markers_from_joints",
                  "events", "contacts", "curves"});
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
  read_clip_contacts(o, c);
  read_clip_curves(o, c);
  return c;
}

GraphDesc read_graph(const json& j) {
  std::vector<const char*> keys{"$schema", "format", "version", "asset", "clips_from", "parameters", "root", "clips",
                                "root_motion_joint", "meters_per_unit", "masks", "event_min_weight", "contacts", "editor"};
  for (const detail::KindRow* row : detail::kind_rows()) {
    if (row->items_key != nullptr) keys.push_back(row->items_key);
  }
  const Object o(j, "", keys);
  if (o.string("format") != "sinew-graph") fail(o.at("format"), "expected \"sinew-graph\"");
  const double version = o.number("version");
  if (version != 1.0 && version != 2.0) fail(o.at("version"), "unsupported version (this build reads versions 1 and 2)");
  t_version = static_cast<int>(version);
  if (t_version < 2) {
    std::vector<const char*> v2{"clips", "root_motion_joint", "meters_per_unit", "masks", "event_min_weight", "contacts"};
    for (const detail::KindRow* row : detail::kind_rows()) {
      if (row->items_key != nullptr && row->version >= 2) v2.push_back(row->items_key);
    }
    for (const char* key : v2) {
      if (o.has(key)) fail(o.at(key), std::string("'") + key + "' needs \"version\": 2");
    }
  }
  // "editor": the graph editor's own data (box positions, docs/editor.md), not read here.
  if (o.has("editor") && !o.get("editor").is_object()) fail(o.at("editor"), "expected an object (the editor's data)");
  GraphDesc g;
  read_items(o, "clips", kMaxClipSettings, "clip settings", g.clip_settings, read_clip_settings);
  read_items(o, "masks", kMaxMasks, "masks", g.masks, read_mask);
  g.root_motion_joint = o.string_or("root_motion_joint", "");
  g.meters_per_unit = o.number_or("meters_per_unit", 1.0);
  g.event_min_weight = o.number_or("event_min_weight", 0.5);
  read_contacts(o, g);
  g.asset = o.string_or("asset", "");
  const json& clip_files = o.array_or_empty("clips_from");
  if (clip_files.size() > kMaxClipFiles) fail(o.at("clips_from"), "more than " + std::to_string(kMaxClipFiles) + " files");
  for (std::size_t i = 0; i < clip_files.size(); ++i) {
    g.clip_files.push_back(read_clip_file(clip_files[i], o.at("clips_from") + "/" + std::to_string(i)));
  }
  const json& params = o.array_or_empty("parameters");
  for (std::size_t i = 0; i < params.size(); ++i) {
    g.parameters.push_back(read_parameter(params[i], "/parameters/" + std::to_string(i)));
  }
  for (const detail::KindRow* row : detail::kind_rows()) {
    if (row->read_items != nullptr) row->read_items(o, g);
  }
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
