// Clip: keyframed tracks for joints (translation, rotation, scale) and morph weights.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew {

// How values between two keys are found (glTF 2.0 §3.11).
enum class Interpolation : std::uint8_t {
  kStep,         // hold the value of the last key at or before the time
  kLinear,       // lerp (translation, scale, weights) or shortest-path slerp (rotation)
  kCubicSpline,  // Hermite; each key stores (in-tangent, value, out-tangent)
};

enum class TrackTarget : std::uint8_t { kTranslation, kRotation, kScale };

// One animated property of one joint. Key times are seconds since clip start, strictly
// increasing. Values hold one element per key, or three (in, value, out) for kCubicSpline.
struct JointTrack {
  JointIndex joint = kNoJoint;
  TrackTarget target = TrackTarget::kTranslation;
  Interpolation interpolation = Interpolation::kLinear;
  std::uint32_t key_count = 0;
  std::uint32_t times_offset = 0;   // into Clip::times()
  std::uint32_t values_offset = 0;  // into Clip::vec3_values() or Clip::quat_values(), in elements
};

// Morph-target weights of one mesh: `weight_count` weights per key (times three for cubic).
struct WeightsTrack {
  std::uint32_t mesh = 0;  // the importer's index of the morphed mesh
  std::uint32_t weight_count = 0;
  Interpolation interpolation = Interpolation::kLinear;
  std::uint32_t key_count = 0;
  std::uint32_t times_offset = 0;
  std::uint32_t values_offset = 0;  // into Clip::weight_values(), in floats
};

// The value of one constant track (every key the same) where sampling writes it: the float
// offset of its first component in an array of Transforms (joint * 10, plus 0 for the
// translation, 3 for the rotation's x, y, z, w, 7 for the scale) and its three or four floats.
struct ConstantTrackValue {
  std::uint32_t float_offset = 0;
  float value[4] = {0, 0, 0, 0};
};

// Immutable animation clip. Unanimated joint properties keep the skeleton's rest values when
// sampled. Build it with ClipBuilder.
class Clip {
 public:
  const std::string& name() const { return name_; }
  // Largest key time over all tracks (weights included), in seconds. Clip time 0 is time 0, not
  // the first key.
  float duration_s() const { return duration_s_; }
  // All joint tracks in the order sampling wants them: the constant ones (every key the same
  // value), then the animated LINEAR rotations, the animated LINEAR translations and scales, and
  // last the rest (STEP, CUBICSPLINE); each group sorted by (joint, target).
  std::span<const JointTrack> joint_tracks() const { return joint_tracks_; }
  // Sizes of the first three groups of joint_tracks().
  std::size_t constant_track_count() const { return constant_track_count_; }
  std::size_t linear_rotation_track_count() const { return linear_rotation_track_count_; }
  std::size_t linear_vec3_track_count() const { return linear_vec3_track_count_; }
  // The constant tracks' values as sampling writes them, rotations first (four floats each), then
  // translations and scales (three): constant_track_count() in all.
  std::span<const ConstantTrackValue> constant_rotation_values() const {
    return std::span<const ConstantTrackValue>(constant_values_).first(constant_rotation_count_);
  }
  std::span<const ConstantTrackValue> constant_vec3_values() const {
    return std::span<const ConstantTrackValue>(constant_values_).subspan(constant_rotation_count_);
  }
  std::span<const WeightsTrack> weights_tracks() const { return weights_tracks_; }
  std::span<const float> times() const { return times_; }
  std::span<const glm::vec3> vec3_values() const {
    return std::span<const glm::vec3>(vec3_values_).first(vec3_values_.empty() ? 0 : vec3_values_.size() - 1);
  }
  std::span<const glm::quat> quat_values() const { return quat_values_; }
  std::span<const float> weight_values() const { return weight_values_; }
  // Number of keys over all tracks (for tools).
  std::size_t key_count() const;

 private:
  friend class ClipBuilder;
  std::string name_;
  float duration_s_ = 0.0f;
  std::vector<JointTrack> joint_tracks_;
  std::size_t constant_track_count_ = 0;
  std::size_t linear_rotation_track_count_ = 0;
  std::size_t linear_vec3_track_count_ = 0;
  std::vector<ConstantTrackValue> constant_values_;
  std::size_t constant_rotation_count_ = 0;
  std::vector<WeightsTrack> weights_tracks_;
  std::vector<float> times_;
  std::vector<glm::vec3> vec3_values_;  // and one zero past the end: 16-byte loads of any value stay inside
  std::vector<glm::quat> quat_values_;
  std::vector<float> weight_values_;
};

// Assembles a Clip and checks it: finite values, increasing times, one track per joint property,
// value counts matching the interpolation. Quaternion keys are normalised (tangents are not), and
// LINEAR rotation keys are sign-aligned with the key before them (the same rotations).
class ClipBuilder {
 public:
  explicit ClipBuilder(std::string name);

  void add_translation(JointIndex joint, Interpolation interp, std::span<const float> times_s,
                       std::span<const glm::vec3> values);
  void add_scale(JointIndex joint, Interpolation interp, std::span<const float> times_s,
                 std::span<const glm::vec3> values);
  void add_rotation(JointIndex joint, Interpolation interp, std::span<const float> times_s,
                    std::span<const glm::quat> values);
  void add_weights(std::uint32_t mesh, std::uint32_t weight_count, Interpolation interp,
                   std::span<const float> times_s, std::span<const float> values);

  // Makes the duration at least `duration_s` (for keys on properties the skeleton does not keep,
  // which still count toward the clip's length).
  void extend_duration(float duration_s) { min_duration_s_ = duration_s > min_duration_s_ ? duration_s : min_duration_s_; }

  // Rotation keys added from now on are unit already (keys of a built Clip: read back from a
  // .sinew file, kept by key reduction) and are not divided by their length again, which would
  // change the last bit of a third of them; they must be within 1e-3 of unit length. LINEAR keys
  // are still sign-aligned (negation is exact), and zero components keep their sign.
  void assume_unit_rotations() { assume_unit_rotations_ = true; }

  // Fails with a message naming the clip, track and key at fault. `joint_count` bounds joints.
  Result<Clip> build(std::size_t joint_count) &&;

 private:
  void add_vec3(TrackTarget target, JointIndex joint, Interpolation interp,
                std::span<const float> times_s, std::span<const glm::vec3> values);
  void add_times(JointTrack& track, std::span<const float> times_s);
  Clip clip_;
  std::string first_error_;
  float min_duration_s_ = 0.0f;
  bool assume_unit_rotations_ = false;
};

}  // namespace sinew
