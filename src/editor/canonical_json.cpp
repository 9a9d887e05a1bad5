// The canonical form (docs/editor.md): the key order and the line layout.
#include "sinew/editor/canonical_json.hpp"

#include <algorithm>
#include <unordered_map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sinew::editor {
namespace {

using nlohmann::json;

// After "name" (always first), keys in this order; keys not listed follow in byte order. One
// list for every object of the format: the contexts share no pair of keys in opposite orders.
constexpr std::string_view kKeyOrder[] = {
    "$schema", "format", "version", "asset", "clips_from", "meters_per_unit", "root_motion_joint",
    "event_min_weight", "clips", "parameters", "masks", "blends", "blend_spaces", "machines", "base",
    "layers", "additives", "two_bone_iks", "aims", "foot_placements", "mirrors", "input", "root",
    // parameters, machines, transitions
    "type", "default", "initial", "states", "transitions", "parameter", "range", "from", "to", "when",
    "duration", "curve", "exit_time", "priority", "allow_self", "interruptible", "fade_source",
    // motions (the kind keys), then blend spaces, playback and samples
    "clip", "blend", "machine", "blend_space", "layer", "additive", "two_bone_ik", "aim",
    "foot_placement", "mirror", "sync", "smoothing", "mode", "speed", "start_time", "sync_group",
    "position", "samples",
    // IK and mirror nodes
    "mid", "end", "target", "bend", "pole", "hinge_axis", "soft_start", "chain", "shares", "axis",
    "max_angle", "pelvis", "legs", "hip", "knee", "ankle", "ankle_height", "ground_point",
    "ground_normal", "up", "animation_ground_height", "max_pelvis_drop", "max_slope",
    "align_release_height", "pairs",
    // masks, layers, additives
    "branch", "blend_depth", "joints", "joint", "motion", "reference", "weight", "mask",
    "rotation_space",
    // clip settings, markers, events
    "root_motion", "root_joint", "extract_yaw", "extract_vertical", "markers", "markers_from_joints",
    "events", "time", "min_weight"};

std::size_t rank(std::string_view key) {
  static const std::unordered_map<std::string_view, std::size_t> kRanks = [] {
    std::unordered_map<std::string_view, std::size_t> ranks{{"name", 0}};
    for (std::size_t i = 0; i < std::size(kKeyOrder); ++i) ranks.emplace(kKeyOrder[i], i + 1);
    return ranks;
  }();
  const auto it = kRanks.find(key);
  return it == kRanks.end() ? std::size(kKeyOrder) + 1 : it->second;
}

std::vector<std::pair<std::string, const json*>> ordered_members(const json& object) {
  std::vector<std::pair<std::string, const json*>> members;
  for (auto it = object.begin(); it != object.end(); ++it) members.emplace_back(it.key(), &it.value());
  std::sort(members.begin(), members.end(),
            [](const auto& a, const auto& b) { return canonical_key_less(a.first, b.first); });
  return members;
}

std::string scalar(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

// Appends the one-line form of `value`; false (and stops) once `out` is longer than `limit`.
bool compact(const json& value, std::string& out, std::size_t limit) {
  if (value.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, member] : ordered_members(value)) {
      if (!first) out += ", ";
      first = false;
      out += scalar(json(key));
      out += ": ";
      if (!compact(*member, out, limit)) return false;
    }
    out += '}';
  } else if (value.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) out += ", ";
      if (!compact(value[i], out, limit)) return false;
    }
    out += ']';
  } else {
    out += scalar(value);
  }
  return out.size() <= limit;
}

// Writes `value`, whose line already holds `used` columns (indentation and key) and is followed
// by `tail` more (a comma), at nesting `indent` spaces.
void write(const json& value, std::size_t indent, std::size_t used, std::size_t tail, bool top, std::string& out) {
  const bool container = value.is_object() || value.is_array();
  if (!container || value.empty()) {
    out += scalar(value);
    return;
  }
  if (!top && used + tail < kCanonicalLineWidth) {
    std::string one_line;
    if (compact(value, one_line, kCanonicalLineWidth - used - tail)) {
      out += one_line;
      return;
    }
  }
  const std::string inner(indent + 2, ' ');
  if (value.is_object()) {
    out += "{\n";
    const auto members = ordered_members(value);
    for (std::size_t i = 0; i < members.size(); ++i) {
      const std::string key = scalar(json(members[i].first)) + ": ";
      out += inner + key;
      const std::size_t comma = i + 1 < members.size() ? 1 : 0;
      write(*members[i].second, indent + 2, inner.size() + key.size(), comma, false, out);
      out += comma != 0 ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "}";
  } else {
    out += "[\n";
    for (std::size_t i = 0; i < value.size(); ++i) {
      out += inner;
      const std::size_t comma = i + 1 < value.size() ? 1 : 0;
      write(value[i], indent + 2, inner.size(), comma, false, out);
      out += comma != 0 ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "]";
  }
}

}  // namespace

bool canonical_key_less(std::string_view a, std::string_view b) {
  const std::size_t ra = rank(a), rb = rank(b);
  return ra != rb ? ra < rb : a < b;
}

std::string canonical_json(const json& document) {
  std::string out;
  write(document, 0, 0, 0, true, out);
  out += '\n';
  return out;
}

}  // namespace sinew::editor
