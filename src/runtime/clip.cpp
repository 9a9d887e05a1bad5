#include "sinew/runtime/clip.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>

#include "sinew/runtime/transform.hpp"

namespace sinew {
namespace {

const char* target_name(TrackTarget t) {
  switch (t) {
    case TrackTarget::kTranslation: return "translation";
    case TrackTarget::kRotation: return "rotation";
    case TrackTarget::kScale: return "scale";
  }
  return "?";
}

std::size_t values_per_key(Interpolation interp) {
  return interp == Interpolation::kCubicSpline ? 3 : 1;
}

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

// True when every key of `t` holds the same value (and, for cubic splines, zero tangents).
bool track_is_constant(const Clip& clip, const JointTrack& t) {
  const bool cubic = t.interpolation == Interpolation::kCubicSpline;
  const std::size_t stride = cubic ? 3 : 1;
  auto check = [&](auto values) {
    const auto first = values[t.values_offset + (cubic ? 1 : 0)];
    const decltype(first) zero{};
    for (std::size_t k = 0; k < t.key_count; ++k) {
      const std::size_t base = t.values_offset + k * stride;
      if (values[base + (cubic ? 1 : 0)] != first) return false;
      if (cubic && (values[base] != zero || values[base + 2] != zero)) return false;
    }
    return true;
  };
  if (t.target == TrackTarget::kRotation) {
    if (cubic) {  // a zero tangent quaternion: all components 0
      for (std::size_t k = 0; k < t.key_count; ++k) {
        const glm::quat& a = clip.quat_values()[t.values_offset + 3 * k];
        const glm::quat& b = clip.quat_values()[t.values_offset + 3 * k + 2];
        if (a.x != 0 || a.y != 0 || a.z != 0 || a.w != 0 || b.x != 0 || b.y != 0 || b.z != 0 || b.w != 0) return false;
      }
    }
    const glm::quat first = clip.quat_values()[t.values_offset + (cubic ? 1 : 0)];
    for (std::size_t k = 0; k < t.key_count; ++k) {
      if (clip.quat_values()[t.values_offset + k * stride + (cubic ? 1 : 0)] != first) return false;
    }
    return true;
  }
  return check(clip.vec3_values());
}

}  // namespace

std::size_t Clip::key_count() const {
  std::size_t n = 0;
  for (const JointTrack& t : joint_tracks_) n += t.key_count;
  for (const WeightsTrack& t : weights_tracks_) n += t.key_count;
  return n;
}

ClipBuilder::ClipBuilder(std::string name) { clip_.name_ = std::move(name); }

void ClipBuilder::add_times(JointTrack& track, std::span<const float> times_s) {
  track.key_count = static_cast<std::uint32_t>(times_s.size());
  track.times_offset = static_cast<std::uint32_t>(clip_.times_.size());
  clip_.times_.insert(clip_.times_.end(), times_s.begin(), times_s.end());
}

namespace {

// Checks key times and value count; returns an empty string when they are fine.
std::string check_keys(std::span<const float> times_s, std::size_t value_count,
                       std::size_t values_expected_per_key) {
  if (times_s.empty()) return "has no keys";
  for (std::size_t k = 0; k < times_s.size(); ++k) {
    if (!std::isfinite(times_s[k])) return "key " + std::to_string(k) + " has a non-finite time";
    if (k > 0 && times_s[k] < times_s[k - 1]) {
      return "key times decrease at key " + std::to_string(k) + " (" +
             std::to_string(times_s[k - 1]) + " s then " + std::to_string(times_s[k]) + " s)";
    }
  }
  if (value_count != times_s.size() * values_expected_per_key) {
    return "has " + std::to_string(times_s.size()) + " key times but " +
           std::to_string(value_count) + " values (expected " +
           std::to_string(times_s.size() * values_expected_per_key) + ")";
  }
  return {};
}

}  // namespace

void ClipBuilder::add_vec3(TrackTarget target, JointIndex joint, Interpolation interp,
                           std::span<const float> times_s, std::span<const glm::vec3> values) {
  JointTrack t{joint, target, interp, 0, 0, static_cast<std::uint32_t>(clip_.vec3_values_.size())};
  std::string err = check_keys(times_s, values.size(), values_per_key(interp));
  for (std::size_t i = 0; err.empty() && i < values.size(); ++i) {
    if (!finite(values[i])) err = "value " + std::to_string(i) + " is not finite";
  }
  if (!err.empty() && first_error_.empty()) {
    first_error_ = "joint " + std::to_string(joint) + " " + target_name(target) + " track " + err;
  }
  add_times(t, times_s);
  for (const glm::vec3& v : values) clip_.vec3_values_.push_back(flush_tiny(v));
  clip_.joint_tracks_.push_back(t);
}

void ClipBuilder::add_translation(JointIndex joint, Interpolation interp,
                                  std::span<const float> times_s,
                                  std::span<const glm::vec3> values) {
  add_vec3(TrackTarget::kTranslation, joint, interp, times_s, values);
}

void ClipBuilder::add_scale(JointIndex joint, Interpolation interp, std::span<const float> times_s,
                            std::span<const glm::vec3> values) {
  add_vec3(TrackTarget::kScale, joint, interp, times_s, values);
}

void ClipBuilder::add_rotation(JointIndex joint, Interpolation interp,
                               std::span<const float> times_s, std::span<const glm::quat> values) {
  JointTrack t{joint, TrackTarget::kRotation, interp, 0, 0,
               static_cast<std::uint32_t>(clip_.quat_values_.size())};
  std::string err = check_keys(times_s, values.size(), values_per_key(interp));
  const std::size_t stride = values_per_key(interp);
  for (std::size_t i = 0; i < values.size(); ++i) {
    // Keys of a built clip keep the sign of their zeros (a sign-aligned key's -0 must stay -0 for
    // the rebuilt clip to sample bit-identically); other tiny components are flushed as always.
    auto flush = [&](float x) { return assume_unit_rotations_ && x == 0.0f ? x : flush_tiny(x); };
    glm::quat q(flush(values[i].w), flush(values[i].x), flush(values[i].y), flush(values[i].z));
    if (!finite(q)) {
      if (err.empty()) err = "value " + std::to_string(i) + " is not finite";
    } else if (stride == 1 || i % 3 == 1) {
      // Components near the float range (3.4e38) square past it: then the length in double.
      const glm::dquat qd(q);
      const double len_d = std::sqrt(qd.x * qd.x + qd.y * qd.y + qd.z * qd.z + qd.w * qd.w);
      const float len_f = glm::length(q);
      const bool overflowed = !std::isfinite(len_f);
      const float len = overflowed ? static_cast<float>(len_d) : len_f;
      if (len < 1e-8f) {
        if (err.empty()) err = "value " + std::to_string(i) + " is a zero quaternion";
      } else if (assume_unit_rotations_ && std::abs(len - 1.0f) > 1e-3f) {
        if (err.empty()) err = "value " + std::to_string(i) + " is not a unit quaternion (length " + std::to_string(len) + ")";
      } else {
        if (!assume_unit_rotations_ && !overflowed) {
          q /= len;
        } else if (!assume_unit_rotations_) {
          q = glm::quat(qd / len_d);
        }
        // LINEAR keys take the hemisphere of their predecessor (q and -q are one rotation), so
        // that sampling takes the shortest path without a sign test.
        if (interp == Interpolation::kLinear && i > 0) {
          const glm::quat& prev = clip_.quat_values_.back();
          if (prev.x * q.x + prev.y * q.y + prev.z * q.z + prev.w * q.w < 0.0f) q = -q;
        }
      }
    }
    clip_.quat_values_.push_back(q);
  }
  if (!err.empty() && first_error_.empty()) {
    first_error_ = "joint " + std::to_string(joint) + " rotation track " + err;
  }
  add_times(t, times_s);
  clip_.joint_tracks_.push_back(t);
}

void ClipBuilder::add_weights(std::uint32_t mesh, std::uint32_t weight_count, Interpolation interp,
                              std::span<const float> times_s, std::span<const float> values) {
  WeightsTrack t{mesh, weight_count, interp, static_cast<std::uint32_t>(times_s.size()),
                 static_cast<std::uint32_t>(clip_.times_.size()),
                 static_cast<std::uint32_t>(clip_.weight_values_.size())};
  std::string err =
      weight_count == 0 ? "has no weights per key"
                        : check_keys(times_s, values.size(), values_per_key(interp) * weight_count);
  for (std::size_t i = 0; err.empty() && i < values.size(); ++i) {
    if (!std::isfinite(values[i])) err = "value " + std::to_string(i) + " is not finite";
  }
  if (!err.empty() && first_error_.empty()) {
    first_error_ = "mesh " + std::to_string(mesh) + " weights track " + err;
  }
  clip_.times_.insert(clip_.times_.end(), times_s.begin(), times_s.end());
  for (float v : values) clip_.weight_values_.push_back(flush_tiny(v));
  clip_.weights_tracks_.push_back(t);
}

Result<Clip> ClipBuilder::build(std::size_t joint_count) && {
  const std::string where = "clip '" + clip_.name_ + "': ";
  if (!first_error_.empty()) return Error{where + first_error_};
  auto key = [](const JointTrack& t) { return std::tuple(t.joint, t.target); };
  std::sort(clip_.joint_tracks_.begin(), clip_.joint_tracks_.end(),
            [&](const JointTrack& a, const JointTrack& b) { return key(a) < key(b); });
  float duration = min_duration_s_;
  for (std::size_t i = 0; i < clip_.joint_tracks_.size(); ++i) {
    const JointTrack& t = clip_.joint_tracks_[i];
    if (t.joint < 0 || static_cast<std::size_t>(t.joint) >= joint_count) {
      return Error{where + "track targets joint " + std::to_string(t.joint) + " of a " +
                   std::to_string(joint_count) + "-joint skeleton"};
    }
    if (i > 0 && key(clip_.joint_tracks_[i - 1]) == key(t)) {
      return Error{where + "joint " + std::to_string(t.joint) + " has two " +
                   target_name(t.target) + " tracks"};
    }
    duration = std::max(duration, clip_.times_[t.times_offset + t.key_count - 1]);
  }
  for (const WeightsTrack& t : clip_.weights_tracks_) {
    duration = std::max(duration, clip_.times_[t.times_offset + t.key_count - 1]);
  }
  clip_.duration_s_ = duration;
  clip_.vec3_values_.emplace_back(0.0f);  // the padding vec3_values() leaves out
  // Constant tracks first (sampling copies them without searching keys), then the LINEAR
  // rotations and the LINEAR translations and scales (sampled four at a time), then the rest.
  auto& tracks = clip_.joint_tracks_;
  auto is_constant = [&](const JointTrack& t) { return track_is_constant(clip_, t); };
  auto is_linear_rotation = [](const JointTrack& t) {
    return t.interpolation == Interpolation::kLinear && t.target == TrackTarget::kRotation;
  };
  auto is_linear = [](const JointTrack& t) { return t.interpolation == Interpolation::kLinear; };
  const auto constants_end = std::stable_partition(tracks.begin(), tracks.end(), is_constant);
  const auto rotations_end = std::stable_partition(constants_end, tracks.end(), is_linear_rotation);
  const auto vec3_end = std::stable_partition(rotations_end, tracks.end(), is_linear);
  clip_.constant_track_count_ = static_cast<std::size_t>(constants_end - tracks.begin());
  clip_.linear_rotation_track_count_ = static_cast<std::size_t>(rotations_end - constants_end);
  clip_.linear_vec3_track_count_ = static_cast<std::size_t>(vec3_end - rotations_end);
  // The constants' values where sampling writes them, so that it copies floats without looking
  // at targets and interpolations: rotations, then translations and scales.
  static_assert(sizeof(Transform) == 10 * sizeof(float) && offsetof(Transform, rotation) == 3 * sizeof(float) &&
                offsetof(Transform, scale) == 7 * sizeof(float));
  clip_.constant_values_.clear();
  for (const bool rotations : {true, false}) {
    for (auto t = tracks.begin(); t != constants_end; ++t) {
      if ((t->target == TrackTarget::kRotation) != rotations) continue;
      const std::uint32_t value = t->values_offset + (t->interpolation == Interpolation::kCubicSpline ? 1 : 0);
      ConstantTrackValue c;
      c.float_offset = static_cast<std::uint32_t>(t->joint) * 10u +
                       (t->target == TrackTarget::kTranslation ? 0u : t->target == TrackTarget::kRotation ? 3u : 7u);
      if (rotations) {
        const glm::quat& q = clip_.quat_values_[value];
        c.value[0] = q.x, c.value[1] = q.y, c.value[2] = q.z, c.value[3] = q.w;
      } else {
        const glm::vec3& v = clip_.vec3_values_[value];
        c.value[0] = v.x, c.value[1] = v.y, c.value[2] = v.z;
      }
      clip_.constant_values_.push_back(c);
    }
    if (rotations) clip_.constant_rotation_count_ = clip_.constant_values_.size();
  }
  return std::move(clip_);
}

}  // namespace sinew
