// Reading a motion-matching schema from JSON (docs/motion-matching.md, "The schema file"): every
// field checked, errors naming the file and the JSON pointer.
#include "sinew/import/motion_schema_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

#include <nlohmann/json.hpp>

#include "common/json_guard.hpp"

namespace sinew {
namespace {

using nlohmann::json;

struct Reader {
  std::string file;
  Error error(const std::string& pointer, const std::string& problem) const { return Error{file + ": " + pointer + ": " + problem}; }
};

std::optional<Error> only_keys(const Reader& r, const json& object, const std::string& pointer, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : object.items()) {
    if (allowed.count(key) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      return r.error(pointer + "/" + key, "unknown field (expected one of " + list + ")");
    }
  }
  return std::nullopt;
}

// A finite number at object[key] into `out` (left alone when absent and not required).
std::optional<Error> number(const Reader& r, const json& object, const std::string& pointer, const char* key, double& out,
                            bool required) {
  if (!object.contains(key)) {
    if (required) return r.error(pointer, std::string("missing \"") + key + "\"");
    return std::nullopt;
  }
  const json& v = object.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) return r.error(pointer + "/" + key, "must be a finite number");
  out = v.get<double>();
  return std::nullopt;
}

std::optional<Error> text(const Reader& r, const json& object, const std::string& pointer, const char* key, std::string& out,
                          bool required) {
  if (!object.contains(key)) {
    if (required) return r.error(pointer, std::string("missing \"") + key + "\"");
    return std::nullopt;
  }
  const json& v = object.at(key);
  if (!v.is_string() || v.get<std::string>().empty()) return r.error(pointer + "/" + key, "must be a non-empty string");
  out = v.get<std::string>();
  return std::nullopt;
}

Result<MotionChannelKind> channel_kind(const Reader& r, const std::string& pointer, const std::string& type) {
  for (const MotionChannelKind k : {MotionChannelKind::kBonePosition, MotionChannelKind::kBoneVelocity, MotionChannelKind::kTrajectoryPosition,
                                    MotionChannelKind::kTrajectoryDirection, MotionChannelKind::kRootVelocity}) {
    if (type == motion_channel_kind_name(k)) return k;
  }
  return r.error(pointer, "'" + type +
                              "' is not a channel type (bone_position, bone_velocity, trajectory_position, trajectory_direction, "
                              "root_velocity)");
}

std::optional<Error> read_channel(const Reader& r, const json& c, const std::string& pointer, MotionSchemaChannel& out) {
  if (!c.is_object()) return r.error(pointer, "must be an object");
  if (auto e = only_keys(r, c, pointer, {"name", "type", "joint", "offsets_s", "weight", "group"})) return e;
  out.pointer = pointer;
  std::string type;
  if (auto e = text(r, c, pointer, "name", out.name, true)) return e;
  if (auto e = text(r, c, pointer, "type", type, true)) return e;
  Result<MotionChannelKind> kind = channel_kind(r, pointer + "/type", type);
  if (!kind) return kind.error();
  out.kind = *kind;
  const bool bone = out.kind == MotionChannelKind::kBonePosition || out.kind == MotionChannelKind::kBoneVelocity;
  const bool trajectory = out.kind == MotionChannelKind::kTrajectoryPosition || out.kind == MotionChannelKind::kTrajectoryDirection;
  if (bone) {
    if (auto e = text(r, c, pointer, "joint", out.joint, true)) return e;
  } else if (c.contains("joint")) {
    return r.error(pointer + "/joint", "only bone_position and bone_velocity channels name a joint");
  }
  if (trajectory) {
    if (!c.contains("offsets_s") || !c.at("offsets_s").is_array() || c.at("offsets_s").empty()) {
      return r.error(pointer + "/offsets_s", "a trajectory channel needs a non-empty array of offsets in seconds");
    }
    const json& offsets = c.at("offsets_s");
    if (offsets.size() > 64) return r.error(pointer + "/offsets_s", "more than 64 offsets");
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      const json& o = offsets[i];
      if (!o.is_number() || !std::isfinite(o.get<double>()) || std::fabs(o.get<double>()) > 60.0) {
        return r.error(pointer + "/offsets_s/" + std::to_string(i), "must be a number of seconds in [-60, 60]");
      }
      out.offsets_s.push_back(static_cast<float>(o.get<double>()));
    }
  } else if (c.contains("offsets_s")) {
    return r.error(pointer + "/offsets_s", "only trajectory channels have offsets");
  }
  double weight = 1.0;
  if (auto e = number(r, c, pointer, "weight", weight, false)) return e;
  if (!(weight > 0.0) || weight > 1e6) return r.error(pointer + "/weight", "must be a number in (0, 1e6]");
  out.weight = static_cast<float>(weight);
  if (auto e = text(r, c, pointer, "group", out.group, false)) return e;
  return std::nullopt;
}

std::optional<Error> read_range(const Reader& r, const json& v, const std::string& pointer, bool tagged, MotionTimeRange& out) {
  if (!v.is_object()) return r.error(pointer, "must be an object");
  if (auto e = only_keys(r, v, pointer, tagged ? std::set<std::string>{"tag", "clip", "from_s", "to_s"}
                                               : std::set<std::string>{"clip", "from_s", "to_s"})) {
    return e;
  }
  out.pointer = pointer;
  if (tagged) {
    if (auto e = text(r, v, pointer, "tag", out.tag, true)) return e;
  }
  if (auto e = text(r, v, pointer, "clip", out.clip, false)) return e;
  if (auto e = number(r, v, pointer, "from_s", out.from_s, true)) return e;
  if (auto e = number(r, v, pointer, "to_s", out.to_s, true)) return e;
  if (out.to_s < out.from_s) return r.error(pointer + "/to_s", "is before from_s");
  return std::nullopt;
}

}  // namespace

Result<MotionSchema> parse_motion_schema(std::string_view json_text, const std::string& file_name) {
  const Reader r{file_name};
  if (auto problem = json_guard::check(json_text, 32)) return Error{file_name + ": " + *problem};
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const std::exception& e) {
    return Error{file_name + ": " + json_guard::without_id(e.what())};
  }
  if (!doc.is_object()) return r.error("/", "a schema is a JSON object");
  if (auto e = only_keys(r, doc, "", {"version", "sample_rate_hz", "root", "root_forward", "skip_first_keys", "channels", "tags", "exclude"})) {
    return *e;
  }
  MotionSchema s;
  s.source = file_name;
  double version = 0;
  if (auto e = number(r, doc, "", "version", version, true)) return *e;
  if (version != 1.0) return r.error("/version", std::to_string(version) + " (this reader reads version 1)");
  double rate = 60.0;
  if (auto e = number(r, doc, "", "sample_rate_hz", rate, false)) return *e;
  if (!(rate >= 1.0 && rate <= 1000.0)) return r.error("/sample_rate_hz", "must be a number of keys per second in [1, 1000]");
  s.sample_rate_hz = static_cast<float>(rate);
  if (auto e = text(r, doc, "", "root", s.root_joint, true)) return *e;
  if (doc.contains("root_forward")) {
    const json& f = doc.at("root_forward");
    if (!f.is_array() || f.size() != 3 || !f[0].is_number() || !f[1].is_number() || !f[2].is_number()) {
      return r.error("/root_forward", "must be an array of three numbers");
    }
    s.root_forward = glm::vec3(f[0].get<float>(), f[1].get<float>(), f[2].get<float>());
    const float len = std::sqrt(s.root_forward.x * s.root_forward.x + s.root_forward.y * s.root_forward.y + s.root_forward.z * s.root_forward.z);
    if (!(len > 1e-6f) || !std::isfinite(len)) return r.error("/root_forward", "must be a non-zero finite vector");
    s.root_forward /= len;
  }
  double skip = 0;
  if (auto e = number(r, doc, "", "skip_first_keys", skip, false)) return *e;
  if (skip < 0 || skip > 1e6 || skip != std::floor(skip)) return r.error("/skip_first_keys", "must be a whole number in [0, 1e6]");
  s.skip_first_keys = static_cast<std::uint32_t>(skip);

  if (!doc.contains("channels") || !doc.at("channels").is_array() || doc.at("channels").empty()) {
    return r.error("/channels", "a schema needs a non-empty array of channels");
  }
  std::uint32_t dims = 0;
  for (std::size_t i = 0; i < doc.at("channels").size(); ++i) {
    MotionSchemaChannel ch;
    if (auto e = read_channel(r, doc.at("channels")[i], "/channels/" + std::to_string(i), ch)) return *e;
    for (const MotionSchemaChannel& other : s.channels) {
      if (other.name == ch.name) return r.error(ch.pointer + "/name", "'" + ch.name + "' names " + other.pointer + " too");
    }
    dims += motion_channel_dims(ch.kind, ch.offsets_s.size());
    if (dims > kMotionMaxDims) return r.error(ch.pointer, "the channels have more than " + std::to_string(kMotionMaxDims) + " dims");
    s.channels.push_back(std::move(ch));
  }
  // Tags: [{"tag": NAME, "clip": CLIP, "from_s": A, "to_s": B}, ...]; bit order is first appearance.
  if (doc.contains("tags")) {
    const json& tags = doc.at("tags");
    if (!tags.is_array()) return r.error("/tags", "must be an array of tag ranges");
    for (std::size_t i = 0; i < tags.size(); ++i) {
      MotionTimeRange range;
      if (auto e = read_range(r, tags[i], "/tags/" + std::to_string(i), true, range)) return *e;
      if (std::find(s.tags.begin(), s.tags.end(), range.tag) == s.tags.end()) {
        if (s.tags.size() == 32) return r.error(range.pointer + "/tag", "more than 32 distinct tags");
        s.tags.push_back(range.tag);
      }
      s.tag_ranges.push_back(std::move(range));
    }
  }
  if (doc.contains("exclude")) {
    const json& ex = doc.at("exclude");
    if (!ex.is_array()) return r.error("/exclude", "must be an array of time ranges");
    for (std::size_t i = 0; i < ex.size(); ++i) {
      MotionTimeRange range;
      if (auto e = read_range(r, ex[i], "/exclude/" + std::to_string(i), false, range)) return *e;
      s.exclude.push_back(std::move(range));
    }
  }
  return s;
}

Result<MotionSchema> load_motion_schema(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return Error{file.string() + ": cannot read it: " + ec.message()};
  if (size > (std::uintmax_t{16} << 20)) return Error{file.string() + ": " + std::to_string(size) + " bytes; a schema is at most 16 MiB"};
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{file.string() + ": cannot open it"};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_motion_schema(text, file.string());
}

}  // namespace sinew
