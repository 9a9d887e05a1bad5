#include "sinew/runtime/additive_clip.hpp"

#include <vector>

#include "rotation_math.hpp"

namespace sinew {
namespace {

std::size_t stride(Interpolation interp) { return interp == Interpolation::kCubicSpline ? 3 : 1; }

glm::vec3 divide(const glm::vec3& v, const glm::vec3& by) { return {v.x / by.x, v.y / by.y, v.z / by.z}; }

}  // namespace

// Per track, each stored value v (values, and for CUBICSPLINE the in/out tangents too) becomes
//   translation  v - t_ref            (tangents unchanged: the derivative of v - c is v')
//   rotation     q_ref^-1 * v         (a constant left factor commutes with slerp, the Hermite
//                                      sum and normalisation: |q_ref^-1 x| = |x|)
//   scale        v / s_ref            (componentwise; linear, so tangents divide too)
// which is exactly make_additive(kLocal) of the sampled value.
Result<Clip> make_additive_clip(const Clip& clip, std::span<const Transform> rest_local,
                                std::span<const Transform> reference_local, std::string name) {
  const std::size_t n = rest_local.size();
  if (reference_local.size() != n)
    return Error{"additive clip '" + name + "' from '" + clip.name() + "': reference pose has " +
                 std::to_string(reference_local.size()) + " joints, the skeleton " + std::to_string(n)};
  for (std::size_t j = 0; j < n; ++j) {
    const glm::vec3& s = reference_local[j].scale;
    if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f)
      return Error{"additive clip '" + name + "' from '" + clip.name() + "': reference scale of joint " +
                   std::to_string(j) + " has a zero component"};
  }
  ClipBuilder builder(name);
  builder.extend_duration(clip.duration_s());
  std::vector<bool> has_t(n, false), has_r(n, false), has_s(n, false);
  std::vector<glm::vec3> vec3_values;
  std::vector<glm::quat> quat_values;
  for (const JointTrack& track : clip.joint_tracks()) {
    const auto j = static_cast<std::size_t>(track.joint);
    if (j >= n)
      return Error{"additive clip '" + name + "' from '" + clip.name() + "': track of joint " + std::to_string(j) +
                   " beyond the skeleton's " + std::to_string(n) + " joints"};
    const Transform& ref = reference_local[j];
    const std::size_t count = track.key_count * stride(track.interpolation);
    const std::span<const float> times = clip.times().subspan(track.times_offset, track.key_count);
    if (track.target == TrackTarget::kRotation) {
      has_r[j] = true;
      const glm::quat ref_inv = rotation::inverse(ref.rotation);
      quat_values.assign(count, glm::quat());
      for (std::size_t k = 0; k < count; ++k) quat_values[k] = ref_inv * clip.quat_values()[track.values_offset + k];
      builder.add_rotation(track.joint, track.interpolation, times, quat_values);
      continue;
    }
    vec3_values.assign(count, glm::vec3(0.0f));
    const bool cubic = track.interpolation == Interpolation::kCubicSpline;
    for (std::size_t k = 0; k < count; ++k) {
      const glm::vec3 v = clip.vec3_values()[track.values_offset + k];
      const bool tangent = cubic && k % 3 != 1;
      if (track.target == TrackTarget::kTranslation) {
        vec3_values[k] = tangent ? v : v - ref.translation;
      } else {
        vec3_values[k] = divide(v, ref.scale);
      }
    }
    if (track.target == TrackTarget::kTranslation) {
      has_t[j] = true;
      builder.add_translation(track.joint, track.interpolation, times, vec3_values);
    } else {
      has_s[j] = true;
      builder.add_scale(track.joint, track.interpolation, times, vec3_values);
    }
  }
  // Unanimated properties: the rest value's delta, as one key, where it is not the identity delta.
  const float zero_time[] = {0.0f};
  for (std::size_t j = 0; j < n; ++j) {
    const auto joint = static_cast<JointIndex>(j);
    const Transform& rest = rest_local[j];
    const Transform& ref = reference_local[j];
    if (!has_t[j] && rest.translation != ref.translation) {
      const glm::vec3 v[] = {rest.translation - ref.translation};
      builder.add_translation(joint, Interpolation::kStep, zero_time, v);
    }
    if (!has_r[j] && rest.rotation != ref.rotation) {
      const glm::quat v[] = {rotation::inverse(ref.rotation) * rest.rotation};
      builder.add_rotation(joint, Interpolation::kStep, zero_time, v);
    }
    if (!has_s[j] && rest.scale != ref.scale) {
      const glm::vec3 v[] = {divide(rest.scale, ref.scale)};
      builder.add_scale(joint, Interpolation::kStep, zero_time, v);
    }
  }
  return std::move(builder).build(n);
}

}  // namespace sinew
