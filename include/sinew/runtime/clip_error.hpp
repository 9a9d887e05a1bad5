// Clip error: how far a sampled pose strays from a reference clip, measured on virtual vertices
// in model space (the metric of ACL and ozz-animation's optimizer). For tools (key reduction,
// compression, tests); it allocates and is not meant for per-frame use.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// Writes the local pose (one Transform per skeleton joint, each in its parent's space) of the
// clip under test at `time_s`, seconds since clip start. measure_clip_error fills `out_local` with
// the rest pose before each call, so a sampler may write only the properties it animates.
using LocalPoseSampler = std::function<void(float time_s, std::span<Transform> out_local)>;

// The error of a test pose source against a reference clip, in the skeleton's length unit (metres
// for glTF). Over every (time, joint) sample the error is the largest distance between a virtual
// vertex of the joint in the reference pose and the same vertex in the test pose.
struct ClipError {
  float max_m = 0;   // largest error over all samples
  float p99_m = 0;   // 99th percentile of the per-(time, joint) errors (nearest rank)
  JointIndex worst_joint = kNoJoint;  // the joint of the largest error (kNoJoint when no samples)
  float worst_time_s = 0;             // the time of the largest error
  std::size_t sample_count = 0;       // (time, joint) samples: times x joints
};

// Every key time of the joint tracks of `clip` (morph-weight tracks do not move joints) plus the
// midpoint of each pair of consecutive distinct key times, sorted, unique. Empty for a clip
// without joint tracks.
std::vector<float> error_sample_times(const Clip& clip);

// Samples `reference` exactly (sample_clip) and `test` at each of `times_s`, takes both local
// poses to model space (in double precision, identity above the roots) and measures, per joint,
// the three virtual vertices M * (d, 0, 0), M * (0, d, 0), M * (0, 0, d) with d =
// `virtual_vertex_distance_m` and M the joint's model matrix (its scale included), so that an
// error in a parent moves every descendant's vertices too. Returns the max and 99th percentile
// over all (time, joint) samples of the largest of the three distances. `rest_local` has the
// skeleton's joint count (the pose of unanimated properties, as in sample_clip).
ClipError measure_clip_error(const Skeleton& skeleton, std::span<const Transform> rest_local,
                             const Clip& reference, const LocalPoseSampler& test,
                             float virtual_vertex_distance_m, std::span<const float> times_s);

// A LocalPoseSampler that samples `clip` exactly with sample_clip (its own cursor cache). `clip`
// and `rest_local` must outlive it.
LocalPoseSampler clip_pose_sampler(const Clip& clip, std::span<const Transform> rest_local);

}  // namespace sinew
