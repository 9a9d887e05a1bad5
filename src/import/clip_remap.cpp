// Clips from another file on the same skeleton: joints matched by name (docs/clips-from-files.md),
// tracks copied onto the model's joints, what cannot be placed reported in one warning per kind.
#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>

#include "common/utf8.hpp"
#include "sinew/import/asset.hpp"

namespace sinew {

std::string joint_match_key(std::string_view name) {
  const std::size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string key;
  key.reserve(name.size());
  for (const char c : name) {
    if (c == ' ' || c == '_' || c == '-' || c == '.') continue;
    key.push_back(c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c);
  }
  return key;
}

namespace {

constexpr std::size_t kNamesInMessage = 12;  // joints a message lists before "and N more"
// Rest distances from the parent differ when further apart than this fraction of the longer one
// (and than kRestAbsolute, for joints at the parent's origin).
constexpr float kRestRelative = 1e-3f;
constexpr float kRestAbsolute = 1e-6f;

std::string quoted(const std::string& name) { return "'" + utf8::escape_invalid(name) + "'"; }

// "A, B, ... and N more": at most kNamesInMessage items.
std::string short_list(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < kNamesInMessage; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > kNamesInMessage) out += " and " + std::to_string(items.size() - kNamesInMessage) + " more";
  return out;
}

std::string quoted_list(std::span<const std::string> names) {
  std::vector<std::string> items;
  for (const std::string& name : names) items.push_back(quoted(name));
  return short_list(items);
}

// Per clip-file joint, its model joint by the rule of the header; `ambiguous` collects the
// clip-file joints whose key more than one model joint has.
std::vector<JointIndex> match_joints(const Skeleton& model, const Skeleton& clips, std::vector<bool>& ambiguous) {
  std::unordered_map<std::string_view, JointIndex> by_name;
  std::unordered_map<std::string, JointIndex> by_key;  // kNoJoint when several model joints share the key
  for (std::size_t j = model.joint_count(); j-- > 0;) {  // backwards: the first joint of a name wins
    const std::string& name = model.names()[j];
    if (name.empty()) continue;
    by_name[name] = static_cast<JointIndex>(j);
  }
  for (std::size_t j = 0; j < model.joint_count(); ++j) {
    std::string key = joint_match_key(model.names()[j]);
    if (key.empty()) continue;
    auto [it, inserted] = by_key.emplace(std::move(key), static_cast<JointIndex>(j));
    if (!inserted) it->second = kNoJoint;
  }
  std::vector<JointIndex> map(clips.joint_count(), kNoJoint);
  std::vector<bool> taken(model.joint_count(), false);
  ambiguous.assign(clips.joint_count(), false);
  for (std::size_t j = 0; j < clips.joint_count(); ++j) {
    const std::string& name = clips.names()[j];
    if (name.empty()) continue;
    JointIndex found = kNoJoint;
    if (auto it = by_name.find(name); it != by_name.end()) {
      found = it->second;
    } else if (auto kt = by_key.find(joint_match_key(name)); kt != by_key.end()) {
      found = kt->second;
      ambiguous[j] = found == kNoJoint;
    }
    if (found == kNoJoint || taken[static_cast<std::size_t>(found)]) continue;
    taken[static_cast<std::size_t>(found)] = true;
    map[j] = found;
  }
  return map;
}

// The model's mesh animated by a clip-file weights track aimed at `track_mesh` (a
// WeightsTrack::mesh value): the first model mesh with the name of the clip file's mesh for that
// track and as many morph targets; its morph_track, or kNoMorphTrack.
std::uint32_t model_morph_track(const Asset& model, const Asset& clip_file, const WeightsTrack& track) {
  const auto source = std::find_if(clip_file.meshes.begin(), clip_file.meshes.end(),
                                   [&](const Mesh& m) { return m.morph_track == track.mesh; });
  if (source == clip_file.meshes.end() || source->name.empty()) return kNoMorphTrack;
  for (const Mesh& m : model.meshes) {
    if (m.name == source->name && m.morph_track != kNoMorphTrack && m.morph_targets.size() == track.weight_count) {
      return m.morph_track;
    }
  }
  return kNoMorphTrack;
}

Result<Clip> remap_clip(const Clip& clip, std::string name, const std::vector<JointIndex>& map, const Asset& model,
                        const Asset& clip_file, std::vector<bool>& dropped_joint, std::size_t& dropped_weights) {
  ClipBuilder builder(std::move(name));
  builder.extend_duration(clip.duration_s());
  const auto times = clip.times();
  for (const JointTrack& t : clip.joint_tracks()) {
    const auto source = static_cast<std::size_t>(t.joint);
    const JointIndex target = map[source];
    if (target == kNoJoint) {
      dropped_joint[source] = true;
      continue;
    }
    const std::size_t values = t.interpolation == Interpolation::kCubicSpline ? 3 * std::size_t{t.key_count} : t.key_count;
    const auto key_times = times.subspan(t.times_offset, t.key_count);
    switch (t.target) {
      case TrackTarget::kTranslation:
        builder.add_translation(target, t.interpolation, key_times, clip.vec3_values().subspan(t.values_offset, values));
        break;
      case TrackTarget::kScale:
        builder.add_scale(target, t.interpolation, key_times, clip.vec3_values().subspan(t.values_offset, values));
        break;
      case TrackTarget::kRotation:
        builder.add_rotation(target, t.interpolation, key_times, clip.quat_values().subspan(t.values_offset, values));
        break;
    }
  }
  // What the clip leaves unanimated on a matched joint is the clip file's rest there; where that
  // differs from the model's rest, a one-key track holds it, so the joint poses as in the clip file.
  std::vector<std::uint8_t> animated(map.size(), 0);  // bit per TrackTarget
  for (const JointTrack& t : clip.joint_tracks()) {
    std::uint8_t& bits = animated[static_cast<std::size_t>(t.joint)];
    bits = static_cast<std::uint8_t>(bits | (1u << static_cast<unsigned>(t.target)));
  }
  const float zero_s[] = {0.0f};
  for (std::size_t j = 0; j < map.size(); ++j) {
    if (map[j] == kNoJoint) continue;
    const Transform& own = clip_file.skeleton.rest_local()[j];
    const Transform& there = model.skeleton.rest_local()[static_cast<std::size_t>(map[j])];
    auto unanimated = [&](TrackTarget target) { return (animated[j] & (1u << static_cast<unsigned>(target))) == 0; };
    if (unanimated(TrackTarget::kTranslation) && own.translation != there.translation) {
      builder.add_translation(map[j], Interpolation::kStep, zero_s, std::span(&own.translation, 1));
    }
    if (unanimated(TrackTarget::kRotation) && own.rotation != there.rotation) {
      builder.add_rotation(map[j], Interpolation::kStep, zero_s, std::span(&own.rotation, 1));
    }
    if (unanimated(TrackTarget::kScale) && own.scale != there.scale) {
      builder.add_scale(map[j], Interpolation::kStep, zero_s, std::span(&own.scale, 1));
    }
  }
  for (const WeightsTrack& w : clip.weights_tracks()) {
    const std::uint32_t mesh = model_morph_track(model, clip_file, w);
    if (mesh == kNoMorphTrack) {
      ++dropped_weights;
      continue;
    }
    const std::size_t per_key = w.interpolation == Interpolation::kCubicSpline ? 3 : 1;
    builder.add_weights(mesh, w.weight_count, w.interpolation, times.subspan(w.times_offset, w.key_count),
                        clip.weight_values().subspan(w.values_offset, per_key * w.key_count * w.weight_count));
  }
  return std::move(builder).build(model.skeleton.joint_count());
}

// One warning when matched joints sit at different distances from their parents at rest (another
// rig's proportions, or another unit), naming the largest difference.
void warn_rest_differences(const Asset& model, const Asset& clip_file, const std::vector<JointIndex>& map,
                           std::vector<std::string>& warnings) {
  std::size_t count = 0;
  float largest = 0.0f;
  std::size_t largest_joint = 0;
  for (std::size_t j = 0; j < map.size(); ++j) {
    if (map[j] == kNoJoint) continue;
    const glm::vec3 a = clip_file.skeleton.rest_local()[j].translation;
    const glm::vec3 b = model.skeleton.rest_local()[static_cast<std::size_t>(map[j])].translation;
    const float difference = std::abs(glm::length(a) - glm::length(b));  // bone lengths: proportions
    if (difference <= kRestAbsolute || difference <= kRestRelative * std::max(glm::length(a), glm::length(b))) continue;
    ++count;
    if (difference > largest) {
      largest = difference;
      largest_joint = j;
    }
  }
  if (count == 0) return;
  const glm::vec3 a = clip_file.skeleton.rest_local()[largest_joint].translation;
  const glm::vec3 b = model.skeleton.rest_local()[static_cast<std::size_t>(map[largest_joint])].translation;
  warnings.push_back(clip_file.source.string() + ": " + std::to_string(count) + (count == 1 ? " joint is" : " joints are") +
                     " at another distance from the parent at rest than in " + model.source.string() + " (the most: '" +
                     utf8::escape_invalid(clip_file.skeleton.names()[largest_joint]) + "', " +
                     std::to_string(glm::length(a)) + " vs " + std::to_string(glm::length(b)) +
                     " units); the clips pose the matched joints as this file does, with its proportions, not the model's");
}

// remap_clips, the clips named `names` (one per clip) or as in the clip file.
Result<RemappedClips> remap(const Asset& model, const Asset& clip_file, const std::vector<std::string>* names) {
  const std::string both = clip_file.source.string() + " (clips) and " + model.source.string() + " (model)";
  if (clip_file.clips.empty()) return Error{clip_file.source.string() + ": no clips to add to " + model.source.string()};
  std::vector<bool> ambiguous;
  RemappedClips out;
  out.model_joint = match_joints(model.skeleton, clip_file.skeleton, ambiguous);
  if (std::all_of(out.model_joint.begin(), out.model_joint.end(), [](JointIndex j) { return j == kNoJoint; })) {
    const auto clip_names = clip_file.skeleton.names();
    const auto model_names = model.skeleton.names();
    return Error{both + " have no joint in common by name (docs/clips-from-files.md); the clip file's joints: " +
                 (clip_names.empty() ? "none" : quoted_list(clip_names)) +
                 "; the model's: " + (model_names.empty() ? "none" : quoted_list(model_names))};
  }
  std::vector<bool> dropped_joint(clip_file.skeleton.joint_count(), false);
  std::size_t dropped_weights = 0;
  for (std::size_t c = 0; c < clip_file.clips.size(); ++c) {
    const Clip& clip = clip_file.clips[c];
    auto remapped = remap_clip(clip, names != nullptr ? (*names)[c] : clip.name(), out.model_joint, model, clip_file, dropped_joint, dropped_weights);
    if (!remapped) return Error{clip_file.source.string() + ": clip '" + clip.name() + "' on " + model.source.string() + ": " + remapped.error().message};
    out.clips.push_back(std::move(remapped).value());
  }
  std::vector<std::string> lacking;
  for (std::size_t j = 0; j < dropped_joint.size(); ++j) {
    if (!dropped_joint[j]) continue;
    const std::string& name = clip_file.skeleton.names()[j];
    lacking.push_back(name.empty() ? "#" + std::to_string(j) : quoted(name));
    if (ambiguous[j]) lacking.back() += " (several model joints match it)";
  }
  if (!lacking.empty()) {
    const bool one = lacking.size() == 1;
    out.warnings.push_back(clip_file.source.string() + ": " + std::to_string(lacking.size()) +
                           (one ? " animated joint has" : " animated joints have") + " no joint in " +
                           model.source.string() + " (matched by name, docs/clips-from-files.md); " +
                           (one ? "its" : "their") + " tracks are dropped: " + short_list(lacking));
  }
  warn_rest_differences(model, clip_file, out.model_joint, out.warnings);
  if (dropped_weights > 0) {
    const bool one = dropped_weights == 1;
    out.warnings.push_back(clip_file.source.string() + ": " + std::to_string(dropped_weights) +
                           (one ? " morph-weight track animates" : " morph-weight tracks animate") + " no mesh of " +
                           model.source.string() + " (a mesh of the same name with as many morph targets); " +
                           (one ? "it is" : "they are") + " dropped");
  }
  return out;
}

}  // namespace

Result<RemappedClips> remap_clips(const Asset& model, const Asset& clip_file) {
  return remap(model, clip_file, nullptr);
}

std::optional<Error> add_clips_from(Asset& model, const Asset& clip_file) {
  const std::string file_name = clip_file.source.filename().string();
  std::vector<std::string> names;  // the model's clips' and those given so far
  for (const Clip& c : model.clips) names.push_back(c.name());
  auto taken = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  std::vector<std::string> renames;
  for (const Clip& clip : clip_file.clips) {
    std::string name = clip.name();
    if (!name.empty() && taken(name)) {
      const std::string base = clip.name() + " (" + file_name + ")";
      name = base;
      for (int n = 2; taken(name); ++n) name = base + " " + std::to_string(n);
      renames.push_back("'" + utf8::escape_invalid(clip.name()) + "' as '" + utf8::escape_invalid(name) + "'");
    }
    names.push_back(std::move(name));
  }
  names.erase(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(model.clips.size()));
  auto remapped = remap(model, clip_file, &names);
  if (!remapped) return remapped.error();
  for (Clip& clip : remapped->clips) model.clips.push_back(std::move(clip));
  for (std::string& warning : remapped->warnings) model.warnings.push_back(std::move(warning));
  if (!renames.empty()) {
    std::string list;
    for (std::size_t i = 0; i < renames.size(); ++i) list += (i ? ", " : "") + renames[i];
    model.warnings.push_back(clip_file.source.string() + ": clip names already taken; added " + list);
  }
  return std::nullopt;
}

}  // namespace sinew
