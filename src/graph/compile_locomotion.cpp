// Compiling, version 2 parts: blend spaces and the per-clip settings (docs/graph-format.md,
// "Version 2: locomotion"), and the Compiler's expansion of a blend space (compiler.hpp).
#include <cmath>
#include <string>
#include <string_view>
#include <unordered_map>

#include "compile_support.hpp"
#include "compiler.hpp"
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

void check_blend_space(const GraphDesc& desc, const ParamNames& names, const NameIndex& space_names, std::size_t b) {
  const BlendSpaceDesc& space = desc.blend_spaces[b];
  const std::string path = "/blend_spaces/" + std::to_string(b);
  if (space.name.empty()) fail(path + "/name", "empty blend space name");
  if (space_names.find(space.name) != b) fail(path + "/name", "duplicate blend space " + quoted(space.name));
  if (space.parameters.empty() || space.parameters.size() > 2) {
    fail(path + "/parameters", "a blend space has one parameter (1D) or two (2D)");
  }
  for (std::size_t p = 0; p < space.parameters.size(); ++p) {
    check_number_parameter(desc, names, space.parameters[p], path + "/parameters/" + std::to_string(p), "blend space");
  }
  if (!std::isfinite(space.smoothing_s) || space.smoothing_s < 0.0) {
    fail(path + "/smoothing", "smoothing must be a number >= 0 (seconds)");
  }
  if (!(std::fabs(space.speed) <= kMaxPlaybackSpeed)) fail(path + "/speed", kPlaybackSpeedRange);
  const std::size_t minimum = space.parameters.size() == 2 ? 3 : 2;
  if (space.samples.size() < minimum) {
    fail(path + "/samples", "a " + std::to_string(space.parameters.size()) + "D blend space needs at least " +
                                std::to_string(minimum) + " samples");
  }
  if (space.samples.size() > kMaxBlendSpaceSamples) {
    fail(path + "/samples", "more than " + std::to_string(kMaxBlendSpaceSamples) + " samples");
  }
  for (std::size_t s = 0; s < space.samples.size(); ++s) {
    const BlendSampleDesc& sample = space.samples[s];
    const std::string spath = path + "/samples/" + std::to_string(s);
    if (sample.motion.kind != MotionDesc::Kind::kClip) fail(spath, "a blend space sample plays a clip");
    if (sample.motion.name.empty()) fail(spath + "/clip", "empty name");
    if (!sample.motion.sync_group.empty()) {
      fail(spath + "/sync_group", "blend space samples sync within their space, not in a named sync group");
    }
    check_clip_playback(sample.motion, spath);
    if (space.sync && sample.motion.mode != PlayMode::kLoop) {
      fail(spath + "/mode", "samples of a synced blend space loop (set \"sync\": false to play them otherwise)");
    }
    if (space.sync && !(sample.motion.speed > 0.0)) {
      fail(spath + "/speed", "samples of a synced blend space need a speed > 0 (the space's own speed may be negative)");
    }
    if (sample.position.size() != space.parameters.size()) {
      fail(spath + "/position", "expected " + std::to_string(space.parameters.size()) + " value(s), one per parameter");
    }
    for (std::size_t a = 0; a < sample.position.size(); ++a) {
      if (sample.position[a].source == AxisValueDesc::Source::kValue && !std::isfinite(sample.position[a].value)) {
        fail(spath + "/position/" + std::to_string(a), "position must be finite");
      }
    }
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

namespace sinew::graph {

NodeIndex Compiler::expand_blend_space(const MotionDesc& m, const std::string& path) {
  enter(m, path);
  const std::uint32_t b = *space_names_.find(m.name);
  const BlendSpaceDesc& desc = desc_.blend_spaces[b];
  const std::string base = "/blend_spaces/" + std::to_string(b);
  BlendSpaceNode space;
  space.name = desc.name;
  space.json_path = base;
  space.axis_count = static_cast<std::uint32_t>(desc.parameters.size());
  for (std::size_t a = 0; a < desc.parameters.size(); ++a) space.parameters[a] = *def_.find_parameter(desc.parameters[a]);
  space.first_sample = static_cast<std::uint32_t>(def_.blend_space_samples_.size());
  space.sample_count = static_cast<std::uint32_t>(desc.samples.size());
  space.sync = desc.sync;
  space.smoothing_s = desc.smoothing_s;
  space.speed = desc.speed;
  const auto space_index = static_cast<std::uint32_t>(def_.blend_spaces_.size());
  def_.blend_spaces_.push_back(std::move(space));
  const NodeIndex node = add_node(NodeKind::kBlendSpace, space_index, path);
  def_.blend_space_samples_.resize(def_.blend_space_samples_.size() + desc.samples.size());
  for (std::size_t s = 0; s < desc.samples.size(); ++s) {
    const std::string spath = base + "/samples/" + std::to_string(s);
    BlendSampleNode sample;
    sample.clip_node = expand(desc.samples[s].motion, spath);
    sample.position = desc.samples[s].position;
    sample.json_path = spath;
    def_.blend_space_samples_[def_.blend_spaces_[space_index].first_sample + s] = std::move(sample);
  }
  open_.pop_back();
  return node;
}

}  // namespace sinew::graph
