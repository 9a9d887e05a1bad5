// Binding, part 2: root motion and markers of every clip node (docs/graph-format.md, "Root motion"
// and "Markers").
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "bind_steps.hpp"
#include "number_text.hpp"
#include "root_motion_eval.hpp"
#include "sinew/graph/limits.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sample_track.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew::graph {
using detail::quoted;
namespace {


// The rule when no joint is named: the first joint, parents first, whose translation the clip animates.
JointIndex default_root_joint(const Clip& clip, const Skeleton& skeleton) {
  for (std::size_t j = 0; j < skeleton.joint_count(); ++j) {
    const auto joint = static_cast<JointIndex>(j);
    if (find_track(clip, joint, TrackTarget::kTranslation) != nullptr) return joint;
  }
  return kNoJoint;
}

}  // namespace

std::optional<Error> BindSteps::root_motion(Binding& b) {
  const Definition& def = *b.definition_;
  const Skeleton& skeleton = *b.skeleton_;
  const std::string& source = def.source();
  // Settings by asset clip index.
  std::unordered_map<std::size_t, std::size_t> settings_of;
  for (std::size_t s = 0; s < def.clip_settings().size(); ++s) {
    const long index = find_clip_index(*b.asset_clips_, def.clip_settings()[s].clip);
    if (index < 0) {
      return Error{source + ": /clips/" + std::to_string(s) + "/clip: unknown clip " +
                   quoted(def.clip_settings()[s].clip)};
    }
    settings_of.emplace(static_cast<std::size_t>(index), s);
  }
  const std::size_t n = def.clips().size();
  b.root_motion_.assign(n, BoundRootMotion{});
  b.markers_.assign(n, {});
  for (std::size_t c = 0; c < n; ++c) {
    const Clip& clip = *b.clips_[c];
    const auto found = settings_of.find(b.clip_indices_[c]);
    if (found == settings_of.end()) continue;
    const ClipSettingsDesc& settings = def.clip_settings()[found->second];
    const std::string path = "/clips/" + std::to_string(found->second);
    BoundRootMotion& rm = b.root_motion_[c];
    rm.mode = settings.root_motion;
    rm.extract_yaw = settings.extract_yaw;
    rm.extract_vertical = settings.extract_vertical;
    rm.duration_s = static_cast<double>(clip.duration_s());
    if (!settings.root_joint.empty() || !def.root_motion_joint().empty()) {
      const bool own = !settings.root_joint.empty();
      const std::string& name = own ? settings.root_joint : def.root_motion_joint();
      rm.joint = skeleton.find(name);
      if (rm.joint == kNoJoint) {
        return Error{source + ": " + (own ? path + "/root_joint" : std::string("/root_motion_joint")) +
                     ": the skeleton has no joint " + quoted(name)};
      }
    } else {
      rm.joint = default_root_joint(clip, skeleton);
    }
    if (rm.joint != kNoJoint) {
      glm::mat4 ancestors(1.0f);
      glm::quat rotation(1.0f, 0.0f, 0.0f, 0.0f);
      // Walk up, composing on the left (parent * child).
      for (JointIndex a = skeleton.parents()[rm.joint]; a != kNoJoint; a = skeleton.parents()[a]) {
        for (const TrackTarget t : {TrackTarget::kTranslation, TrackTarget::kRotation, TrackTarget::kScale}) {
          if (find_track(clip, a, t) != nullptr) {
            return Error{source + ": " + path + ": clip " + quoted(clip.name()) + " animates " +
                         quoted(skeleton.names()[a]) + ", an ancestor of the root motion joint " +
                         quoted(skeleton.names()[rm.joint]) + " (name the topmost moving joint as root_joint)"};
          }
        }
        ancestors = matrix_from_transform(skeleton.rest_local()[a]) * ancestors;
        rotation = skeleton.rest_local()[a].rotation * rotation;
      }
      rm.ancestors = ancestors;
      rm.inverse_ancestors = glm::inverse(ancestors);
      rm.ancestors_rotation = glm::normalize(rotation);
      rm.translation = find_track(clip, rm.joint, TrackTarget::kTranslation);
      rm.rotation = find_track(clip, rm.joint, TrackTarget::kRotation);
      Transform local = skeleton.rest_local()[rm.joint];
      if (rm.translation != nullptr) local.translation = sample_vec3_track(clip, *rm.translation, 0.0f);
      if (rm.rotation != nullptr) local.rotation = sample_rotation_track(clip, *rm.rotation, 0.0f);
      detail::joint_model(rm, local, rm.start_position, rm.start_yaw);
      rm.cycle = detail::frame_at(clip, rm, skeleton.rest_local(), rm.duration_s);
    } else if (rm.mode != RootMotionMode::kNone) {
      return Error{source + ": " + path + "/root_motion: clip " + quoted(clip.name()) +
                   " animates no joint's translation; name the root joint with \"root_joint\""};
    }
    if (rm.mode == RootMotionMode::kExtract) b.extracts_root_motion_ = true;
    if (auto error = resolve_markers(b, c, settings, path)) return error;
  }
  return {};
}

std::optional<Error> BindSteps::resolve_markers(Binding& b, std::size_t c, const ClipSettingsDesc& settings,
                                        const std::string& path) {
  const Clip& clip = *b.clips_[c];
  const Skeleton& skeleton = *b.skeleton_;
  const std::string& source = b.definition_->source();
  const double duration = static_cast<double>(clip.duration_s());
  std::vector<BoundMarker>& out = b.markers_[c];
  for (std::size_t m = 0; m < settings.markers.size(); ++m) {
    const MarkerDesc& marker = settings.markers[m];
    if (!(marker.time_s < duration)) {
      return Error{source + ": " + path + "/markers/" + std::to_string(m) + "/time: marker time " +
                   std::to_string(marker.time_s) + " s is not before the end of clip " + quoted(clip.name()) + " (" +
                   std::to_string(duration) + " s)"};
    }
    out.push_back({marker.name, marker.time_s});
  }
  if (!settings.markers_from_joints.empty()) {
    // Foot down: the start of the joint's longest still period in the clip, on a grid of 240 samples
    // per second (docs/graph-format.md, "Markers"), for clips no longer than the limit (the grid's
    // size and the work grow with the duration; a NaN duration is refused too).
    if (!(duration <= kMaxMarkersFromJointsDuration_s)) {
      return Error{source + ": " + path + "/markers_from_joints: clip " + quoted(clip.name()) + " lasts " +
                   detail::number_text(duration) + " s, longer than the " + detail::number_text(kMaxMarkersFromJointsDuration_s) +
                   " s markers_from_joints can search (240 samples a second)"};
    }
    const std::size_t steps = std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(duration * 240.0)));
    std::vector<Transform> local(skeleton.joint_count());
    std::vector<glm::mat4> model(skeleton.joint_count());
    SamplingCache cache(clip);
    std::vector<JointIndex> joints;
    for (std::size_t m = 0; m < settings.markers_from_joints.size(); ++m) {
      const JointIndex j = skeleton.find(settings.markers_from_joints[m].joint);
      if (j == kNoJoint) {
        return Error{source + ": " + path + "/markers_from_joints/" + std::to_string(m) +
                     "/joint: the skeleton has no joint " + quoted(settings.markers_from_joints[m].joint)};
      }
      joints.push_back(j);
    }
    // Horizontal model-space positions on the grid (the clip as authored: a planted foot is still
    // there whether the clip moves its root or plays in place).
    std::vector<std::vector<glm::dvec2>> ground(joints.size(), std::vector<glm::dvec2>(steps));
    for (std::size_t k = 0; k < steps; ++k) {
      const double t = duration * static_cast<double>(k) / static_cast<double>(steps);
      sample_clip(clip, skeleton.rest_local(), static_cast<float>(t), cache, local);
      local_to_model(skeleton.parents(), local, model);
      for (std::size_t m = 0; m < joints.size(); ++m) {
        ground[m][k] = {static_cast<double>(model[joints[m]][3][0]), static_cast<double>(model[joints[m]][3][2])};
      }
    }
    std::vector<double> at(joints.size(), 0.0);
    std::vector<double> speed(steps);
    for (std::size_t m = 0; m < joints.size(); ++m) {
      // Speed over each grid step; the step across the loop seam compares with the cycle's motion
      // taken out (the end of the clip against its start moved by one cycle).
      for (std::size_t k = 0; k < steps; ++k) {
        const glm::dvec2 next = k + 1 < steps ? ground[m][k + 1] : ground[m][0];
        speed[k] = k + 1 < steps ? glm::length(next - ground[m][k]) : speed[k == 0 ? 0 : k - 1];
      }
      const auto [slowest, fastest] = std::minmax_element(speed.begin(), speed.end());
      const double threshold = *slowest + 0.1 * (*fastest - *slowest);
      // The longest cyclic run of slow steps; its first step is the foot-down time.
      std::size_t best_start = 0, best_length = 0;
      for (std::size_t k = 0; k < steps; ++k) {
        if (speed[k] > threshold || speed[(k + steps - 1) % steps] <= threshold) continue;  // not a run start
        std::size_t length = 0;
        while (length < steps && speed[(k + length) % steps] <= threshold) ++length;
        if (length > best_length) {
          best_length = length;
          best_start = k;
        }
      }
      at[m] = duration * static_cast<double>(best_start) / static_cast<double>(steps);
    }
    for (std::size_t m = 0; m < joints.size(); ++m) out.push_back({settings.markers_from_joints[m].name, at[m]});
  }
  std::stable_sort(out.begin(), out.end(), [](const BoundMarker& x, const BoundMarker& y) { return x.time_s < y.time_s; });
  for (std::size_t m = 1; m < out.size(); ++m) {
    if (out[m].time_s == out[m - 1].time_s) {
      return Error{source + ": " + path + ": markers " + quoted(out[m - 1].name) + " and " + quoted(out[m].name) +
                   " of clip " + quoted(clip.name()) + " are at the same time"};
    }
  }
  return {};
}

}  // namespace sinew::graph
