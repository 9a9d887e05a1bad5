#include "sinew/runtime/clip_error.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "sinew/runtime/sampler.hpp"
#include "transform_double.hpp"

namespace sinew {
namespace {

using detail::dmatrix_from_transform;

void model_from_local(std::span<const JointIndex> parents, std::span<const Transform> local,
                      std::vector<glm::dmat4>& out) {
  for (std::size_t j = 0; j < parents.size(); ++j) {
    const glm::dmat4 m = dmatrix_from_transform(local[j]);
    out[j] = parents[j] == kNoJoint ? m : out[static_cast<std::size_t>(parents[j])] * m;
  }
}

}  // namespace

std::vector<float> error_sample_times(const Clip& clip) {
  std::vector<float> keys;
  for (const JointTrack& t : clip.joint_tracks()) {
    const auto times = clip.times().subspan(t.times_offset, t.key_count);
    keys.insert(keys.end(), times.begin(), times.end());
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<float> out;
  out.reserve(keys.size() * 2);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    out.push_back(keys[i]);
    if (i + 1 < keys.size()) {
      const float mid = keys[i] + (keys[i + 1] - keys[i]) * 0.5f;
      if (mid > keys[i] && mid < keys[i + 1]) out.push_back(mid);  // adjacent floats have none
    }
  }
  return out;
}

LocalPoseSampler clip_pose_sampler(const Clip& clip, std::span<const Transform> rest_local) {
  auto cache = std::make_shared<SamplingCache>(clip);
  return [&clip, rest_local, cache](float time_s, std::span<Transform> out_local) {
    sample_clip(clip, rest_local, time_s, *cache, out_local);
  };
}

ClipError measure_clip_error(const Skeleton& skeleton, std::span<const Transform> rest_local,
                             const Clip& reference, const LocalPoseSampler& test,
                             float virtual_vertex_distance_m, std::span<const float> times_s) {
  ClipError result;
  const std::size_t joints = skeleton.joint_count();
  if (joints == 0 || times_s.empty() || rest_local.size() != joints) return result;
  const double d = static_cast<double>(virtual_vertex_distance_m);

  SamplingCache cache(reference);
  std::vector<Transform> ref_local(joints), test_local(joints);
  std::vector<glm::dmat4> ref_model(joints), test_model(joints);
  std::vector<float> errors;
  errors.reserve(times_s.size() * joints);
  double worst = -1.0;
  for (const float t : times_s) {
    sample_clip(reference, rest_local, t, cache, ref_local);
    std::copy(rest_local.begin(), rest_local.end(), test_local.begin());
    test(t, test_local);
    model_from_local(skeleton.parents(), ref_local, ref_model);
    model_from_local(skeleton.parents(), test_local, test_model);
    for (std::size_t j = 0; j < joints; ++j) {
      double e = 0;
      for (int axis = 0; axis < 3; ++axis) {
        // M * (d e_axis, 1) = origin + d * column(axis)
        const glm::dvec3 a = glm::dvec3(ref_model[j][3]) + d * glm::dvec3(ref_model[j][axis]);
        const glm::dvec3 b = glm::dvec3(test_model[j][3]) + d * glm::dvec3(test_model[j][axis]);
        const double dist = glm::length(a - b);
        // NaN in the test pose is the worst error there is, not one that compares false.
        e = std::isnan(dist) ? HUGE_VAL : std::max(e, dist);
        if (std::isinf(e)) break;
      }
      errors.push_back(static_cast<float>(e));
      if (e > worst) {
        worst = e;
        result.worst_joint = static_cast<JointIndex>(j);
        result.worst_time_s = t;
      }
    }
  }
  result.sample_count = errors.size();
  result.max_m = static_cast<float>(worst);
  // Nearest rank: the smallest error that at least 99% of the samples do not exceed.
  const std::size_t rank = (errors.size() * 99 + 99) / 100;  // ceil(0.99 n), >= 1
  auto nth = errors.begin() + static_cast<std::ptrdiff_t>(rank - 1);
  std::nth_element(errors.begin(), nth, errors.end());
  result.p99_m = *nth;
  return result;
}

}  // namespace sinew
