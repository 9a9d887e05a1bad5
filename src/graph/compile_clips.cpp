// Compiling the parts of clips every kind shares: a clip reference's playback keys, the "clips"
// settings with the length unit (docs/graph-format.md, "Version 2: locomotion"), and the check
// that a parameter is a number.
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>

#include "compile_support.hpp"
#include "sinew/graph/limits.hpp"

namespace sinew::graph::detail {

void check_clip_playback(const MotionDesc& m, const std::string& base) {
  if (!(std::fabs(m.speed) <= kMaxPlaybackSpeed)) fail(base + "/speed", kPlaybackSpeedRange);
  if (!std::isfinite(m.start_time_s) || m.start_time_s < 0.0) {
    fail(base + "/start_time", "start time must be a number >= 0 (seconds)");
  }
  if (!m.sync_group.empty()) {
    if (m.mode != PlayMode::kLoop) fail(base + "/sync_group", "the clips of a sync group loop (mode \"loop\")");
    if (m.speed == 0.0) fail(base + "/sync_group", "a clip in a sync group needs a non-zero speed");
  }
}

void check_number_parameter(const GraphDesc& desc, const ParamNames& names, const std::string& name,
                            const std::string& path, const char* what) {
  const auto param = names.find(name);
  if (!param) fail(path, "unknown parameter " + quoted(name));
  const ParamType type = desc.parameters[*param].type;
  if (type != ParamType::kFloat && type != ParamType::kInt) {
    fail(path, std::string("type mismatch: ") + what + " parameter " + quoted(name) + " must be float or int");
  }
}

void check_clip_settings(const GraphDesc& desc) {
  if (!std::isfinite(desc.meters_per_unit) || !(desc.meters_per_unit > 0.0)) {
    fail("/meters_per_unit", "meters_per_unit must be a number > 0");
  }
  const NameIndex clip_names(desc.clip_settings, &ClipSettingsDesc::clip);
  for (std::size_t c = 0; c < desc.clip_settings.size(); ++c) {
    const ClipSettingsDesc& clip = desc.clip_settings[c];
    const std::string path = "/clips/" + std::to_string(c);
    if (clip.clip.empty()) fail(path + "/clip", "empty clip name");
    if (clip_names.find(clip.clip) != c) fail(path + "/clip", "settings for clip " + quoted(clip.clip) + " given twice");
    if (clip.markers.size() + clip.markers_from_joints.size() > kMaxMarkersPerClip) {
      fail(path + "/markers", "more than " + std::to_string(kMaxMarkersPerClip) + " markers");
    }
    std::unordered_map<std::string_view, std::size_t> marker_names;
    for (std::size_t m = 0; m < clip.markers.size(); ++m) {
      const std::string mpath = path + "/markers/" + std::to_string(m);
      if (clip.markers[m].name.empty()) fail(mpath + "/name", "empty marker name");
      if (!marker_names.emplace(clip.markers[m].name, m).second) {
        fail(mpath + "/name", "duplicate marker " + quoted(clip.markers[m].name));
      }
      if (!std::isfinite(clip.markers[m].time_s) || clip.markers[m].time_s < 0.0) {
        fail(mpath + "/time", "marker time must be a number >= 0 (seconds)");
      }
    }
    for (std::size_t m = 0; m < clip.markers_from_joints.size(); ++m) {
      const std::string mpath = path + "/markers_from_joints/" + std::to_string(m);
      const MarkerFromJointDesc& marker = clip.markers_from_joints[m];
      if (marker.name.empty()) fail(mpath + "/name", "empty marker name");
      if (marker.joint.empty()) fail(mpath + "/joint", "empty joint name");
      if (!marker_names.emplace(marker.name, m).second) fail(mpath + "/name", "duplicate marker " + quoted(marker.name));
    }
  }
}

}  // namespace sinew::graph::detail
