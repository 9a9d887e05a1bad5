#include "sinew/offline/key_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

// What moving one joint's local transform costs at the virtual vertices, measured on the source
// clip at the error sample times.
struct JointLever {
  double subtree_radius_m = 0;  // farthest virtual vertex of the joint or a descendant from the joint's origin
  double parent_scale = 1;      // largest column length of the parent's model 3x3 (1 for roots)
};

glm::dmat4 dmatrix(const Transform& t) {
  glm::dmat4 m(glm::mat3_cast(glm::dquat(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)));
  m[0] *= static_cast<double>(t.scale.x);
  m[1] *= static_cast<double>(t.scale.y);
  m[2] *= static_cast<double>(t.scale.z);
  m[3] = glm::dvec4(glm::dvec3(t.translation), 1.0);
  return m;
}

std::vector<JointLever> measure_levers(const Skeleton& skeleton, std::span<const Transform> rest_local,
                                       const Clip& clip, std::span<const float> times, double d) {
  const std::size_t n = skeleton.joint_count();
  const auto parents = skeleton.parents();
  std::vector<JointLever> levers(n);
  std::vector<Transform> local(n);
  std::vector<glm::dmat4> model(n);
  SamplingCache cache(clip);
  for (const float t : times) {
    sample_clip(clip, rest_local, t, cache, local);
    for (std::size_t j = 0; j < n; ++j) {
      const glm::dmat4 m = dmatrix(local[j]);
      model[j] = parents[j] == kNoJoint ? m : model[static_cast<std::size_t>(parents[j])] * m;
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (parents[j] != kNoJoint) {
        const glm::dmat4& p = model[static_cast<std::size_t>(parents[j])];
        for (int c = 0; c < 3; ++c) {
          levers[j].parent_scale = std::max(levers[j].parent_scale, glm::length(glm::dvec3(p[c])));
        }
      }
      for (int axis = 0; axis < 3; ++axis) {
        const glm::dvec3 vertex = glm::dvec3(model[j][3]) + d * glm::dvec3(model[j][axis]);
        for (JointIndex a = static_cast<JointIndex>(j); a != kNoJoint; a = parents[static_cast<std::size_t>(a)]) {
          JointLever& lever = levers[static_cast<std::size_t>(a)];
          lever.subtree_radius_m = std::max(lever.subtree_radius_m, glm::length(vertex - glm::dvec3(model[static_cast<std::size_t>(a)][3])));
        }
      }
    }
  }
  return levers;
}

// Estimated virtual-vertex error of `approx` standing for `exact` on a track of a joint.
double vec3_error(TrackTarget target, const JointLever& lever, const glm::vec3& exact, const glm::vec3& approx) {
  const glm::dvec3 delta = glm::dvec3(approx) - glm::dvec3(exact);
  if (target == TrackTarget::kTranslation) return lever.parent_scale * glm::length(delta);
  double relative = 0;  // scale: the largest relative change of a component
  for (int i = 0; i < 3; ++i) {
    relative = std::max(relative, std::abs(delta[i]) / std::max(std::abs(static_cast<double>(exact[i])), 1e-6));
  }
  return relative * lever.subtree_radius_m;
}

double quat_error(const JointLever& lever, const glm::quat& exact, const glm::quat& approx) {
  // |vector part of conj(exact) * approx| = sin(angle / 2), whichever hemisphere.
  const glm::dquat r = glm::conjugate(glm::dquat(exact.w, exact.x, exact.y, exact.z)) *
                       glm::dquat(approx.w, approx.x, approx.y, approx.z);
  const double half_sin = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  return 2.0 * half_sin * lever.subtree_radius_m;
}

// Which keys of a track to keep (STEP or LINEAR). `error(k, a, b)`: the error at key k of the
// curve through kept keys a and b (for STEP, of holding key a).
template <typename ErrorAt>
std::vector<bool> keys_to_keep(std::span<const float> times, Interpolation interp, double budget, const ErrorAt& error) {
  const std::size_t n = times.size();
  std::vector<bool> keep(n, false);
  keep[0] = true;
  if (n == 1) return keep;
  // One key when every key is within the budget of the first (a constant track).
  bool constant = true;
  for (std::size_t k = 1; k < n && constant; ++k) constant = error(k, 0, 0) <= budget;
  if (constant) return keep;
  if (interp == Interpolation::kStep) {
    std::size_t last = 0;
    for (std::size_t k = 1; k < n; ++k) {
      if (error(k, last, last) > budget) {
        keep[k] = true;
        last = k;
      }
    }
    return keep;
  }
  keep[n - 1] = true;
  std::vector<std::pair<std::size_t, std::size_t>> segments = {{0, n - 1}};
  while (!segments.empty()) {
    const auto [a, b] = segments.back();
    segments.pop_back();
    double worst = budget;
    std::size_t worst_key = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double e = error(k, a, b);
      if (!(e <= worst)) {  // NaN keeps the key
        worst = e;
        worst_key = k;
        if (std::isnan(e)) break;
      }
    }
    if (worst_key != a) {
      keep[worst_key] = true;
      segments.emplace_back(a, worst_key);
      segments.emplace_back(worst_key, b);
    }
  }
  return keep;
}

float alpha_between(std::span<const float> times, std::size_t k, std::size_t a, std::size_t b) {
  const float span = times[b] - times[a];
  return span > 0 ? (times[k] - times[a]) / span : 0.0f;
}

Result<Clip> reduce_once(const Clip& clip, std::span<const JointLever> levers, std::size_t joint_count, double budget) {
  ClipBuilder builder(clip.name());
  builder.assume_unit_rotations();
  builder.extend_duration(clip.duration_s());
  std::vector<float> kept_times;
  std::vector<glm::vec3> kept_vec3;
  std::vector<glm::quat> kept_quat;
  for (const JointTrack& track : clip.joint_tracks()) {
    const auto times = clip.times().subspan(track.times_offset, track.key_count);
    const JointLever& lever = levers[static_cast<std::size_t>(track.joint)];
    if (track.target == TrackTarget::kRotation) {
      const std::size_t stride = track.interpolation == Interpolation::kCubicSpline ? 3 : 1;
      const auto values = clip.quat_values().subspan(track.values_offset, track.key_count * stride);
      if (stride == 3) {
        builder.add_rotation(track.joint, track.interpolation, times, values);
        continue;
      }
      const auto keep = keys_to_keep(times, track.interpolation, budget, [&](std::size_t k, std::size_t a, std::size_t b) {
        const glm::quat approx = a == b ? values[a] : slerp_shortest(values[a], values[b], alpha_between(times, k, a, b));
        return quat_error(lever, values[k], approx);
      });
      kept_times.clear();
      kept_quat.clear();
      for (std::size_t k = 0; k < keep.size(); ++k) {
        if (!keep[k]) continue;
        kept_times.push_back(times[k]);
        kept_quat.push_back(values[k]);
      }
      builder.add_rotation(track.joint, track.interpolation, kept_times, kept_quat);
    } else {
      const std::size_t stride = track.interpolation == Interpolation::kCubicSpline ? 3 : 1;
      const auto values = clip.vec3_values().subspan(track.values_offset, track.key_count * stride);
      auto add = [&](std::span<const float> t, std::span<const glm::vec3> v) {
        if (track.target == TrackTarget::kTranslation) {
          builder.add_translation(track.joint, track.interpolation, t, v);
        } else {
          builder.add_scale(track.joint, track.interpolation, t, v);
        }
      };
      if (stride == 3) {
        add(times, values);
        continue;
      }
      const auto keep = keys_to_keep(times, track.interpolation, budget, [&](std::size_t k, std::size_t a, std::size_t b) {
        const glm::vec3 approx = a == b ? values[a] : glm::mix(values[a], values[b], alpha_between(times, k, a, b));
        return vec3_error(track.target, lever, values[k], approx);
      });
      kept_times.clear();
      kept_vec3.clear();
      for (std::size_t k = 0; k < keep.size(); ++k) {
        if (!keep[k]) continue;
        kept_times.push_back(times[k]);
        kept_vec3.push_back(values[k]);
      }
      add(kept_times, kept_vec3);
    }
  }
  for (const WeightsTrack& track : clip.weights_tracks()) {
    const std::size_t stride = (track.interpolation == Interpolation::kCubicSpline ? 3 : 1) * track.weight_count;
    builder.add_weights(track.mesh, track.weight_count, track.interpolation,
                        clip.times().subspan(track.times_offset, track.key_count),
                        clip.weight_values().subspan(track.values_offset, track.key_count * stride));
  }
  return std::move(builder).build(joint_count);
}

}  // namespace

Result<KeyReduction> reduce_keys(const Skeleton& skeleton, std::span<const Transform> rest_local,
                                 const Clip& clip, const KeyReductionSettings& settings) {
  const std::string where = "key reduction of clip '" + clip.name() + "': ";
  if (!(std::isfinite(settings.tolerance_m) && settings.tolerance_m > 0)) {
    return Error{where + "the tolerance must be a positive number of metres (got " + std::to_string(settings.tolerance_m) + ")"};
  }
  if (!(std::isfinite(settings.virtual_vertex_distance_m) && settings.virtual_vertex_distance_m > 0)) {
    return Error{where + "the virtual vertex distance must be a positive number of metres (got " +
                 std::to_string(settings.virtual_vertex_distance_m) + ")"};
  }
  if (rest_local.size() != skeleton.joint_count()) {
    return Error{where + "the rest pose has " + std::to_string(rest_local.size()) + " joints, the skeleton " +
                 std::to_string(skeleton.joint_count())};
  }
  for (const JointTrack& t : clip.joint_tracks()) {
    if (t.joint < 0 || static_cast<std::size_t>(t.joint) >= skeleton.joint_count()) {
      return Error{where + "a track targets joint " + std::to_string(t.joint) + " of a " +
                   std::to_string(skeleton.joint_count()) + "-joint skeleton"};
    }
  }
  const double d = settings.virtual_vertex_distance_m;
  const std::vector<float> times = error_sample_times(clip);
  const std::vector<JointLever> levers = measure_levers(skeleton, rest_local, clip, times, d);

  KeyReduction out{clip, clip.key_count(), clip.key_count(), {}, 0};
  double budget = settings.tolerance_m;
  constexpr int kMaxPasses = 12;
  for (int pass = 1; pass <= kMaxPasses; ++pass) {
    Result<Clip> reduced = reduce_once(clip, levers, skeleton.joint_count(), budget);
    if (!reduced) return Error{where + reduced.error().message};
    const ClipError error = measure_clip_error(skeleton, rest_local, clip, clip_pose_sampler(*reduced, rest_local), settings.virtual_vertex_distance_m, times);
    out.passes = pass;
    if (error.max_m <= settings.tolerance_m) {
      out.keys_after = reduced->key_count();
      out.error = error;
      out.clip = std::move(reduced).value();
      return out;
    }
    // Shrink the budget toward what would have met the tolerance, by at least half.
    budget *= std::clamp(0.9 * static_cast<double>(settings.tolerance_m) / static_cast<double>(error.max_m), 0.05, 0.5);
  }
  // No budget met it (errors that the lever estimate misses): every key, exactly the source.
  out.error = measure_clip_error(skeleton, rest_local, clip, clip_pose_sampler(clip, rest_local),
                                 settings.virtual_vertex_distance_m, times);
  return out;
}

}  // namespace sinew
