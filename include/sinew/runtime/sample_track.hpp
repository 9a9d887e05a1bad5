// Random access to one joint track: the value a full sample_clip would give that property, for
// code that needs a single joint at arbitrary times (root motion, markers, tools).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/clip.hpp"

namespace sinew {

// Value of a translation or scale track at `time_s` (clamped to the track's keys), per glTF 2.0
// §3.11: STEP, LINEAR (lerp) or CUBICSPLINE (Hermite). No allocation; binary search.
glm::vec3 sample_vec3_track(const Clip& clip, const JointTrack& track, float time_s);
// Value of a rotation track at `time_s`: STEP, LINEAR (shortest-path slerp) or CUBICSPLINE
// (Hermite, then normalised).
glm::quat sample_rotation_track(const Clip& clip, const JointTrack& track, float time_s);
// The clip's track of (joint, target), or nullptr when the clip does not animate it.
const JointTrack* find_track(const Clip& clip, JointIndex joint, TrackTarget target);

}  // namespace sinew
