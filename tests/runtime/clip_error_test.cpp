// The virtual-vertex error metric on hand-computed cases: a two-joint chain (root at the origin,
// child one metre along x) whose test pose differs from the reference by a known rotation,
// translation or scale.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sinew/runtime/clip_error.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

constexpr float kTol = 1e-6f;  // double-precision metric, results rounded to float

Skeleton chain() {
  std::vector<Transform> rest(2);
  rest[1].translation = glm::vec3(1, 0, 0);
  return std::move(Skeleton::create({kNoJoint, 0}, {"root", "child"}, rest)).value();
}

// A reference clip that holds the rest pose: identity rotation keys on the root at 0 and 1 s.
Clip still_clip() {
  ClipBuilder b("still");
  const std::vector<float> t = {0.0f, 1.0f};
  const std::vector<glm::quat> q = {glm::quat(1, 0, 0, 0), glm::quat(1, 0, 0, 0)};
  b.add_rotation(0, Interpolation::kLinear, t, q);
  return std::move(b).build(2).value();
}

TEST(ErrorSampleTimes, KeysAndMidpointsOfConsecutiveDistinctKeysSortedUnique) {
  ClipBuilder b("c");
  const std::vector<float> t0 = {0.0f, 1.0f, 2.0f};
  const std::vector<float> t1 = {0.5f, 1.0f};
  const std::vector<glm::vec3> v3 = {glm::vec3(0), glm::vec3(1), glm::vec3(2)};
  const std::vector<glm::vec3> v2 = {glm::vec3(0), glm::vec3(1)};
  b.add_translation(0, Interpolation::kLinear, t0, v3);
  b.add_scale(1, Interpolation::kStep, t1, v2);
  const std::vector<float> wt = {3.0f, 4.0f};  // weights do not move joints: not sampled
  const std::vector<float> w = {0, 1};
  b.add_weights(0, 1, Interpolation::kLinear, wt, w);
  const Clip clip = std::move(b).build(2).value();
  const std::vector<float> expected = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f, 1.5f, 2.0f};
  EXPECT_EQ(error_sample_times(clip), expected);
}

TEST(ClipError, IdenticalPosesHaveZeroError) {
  const Skeleton s = chain();
  const Clip ref = still_clip();
  const std::vector<float> times = {0.0f, 0.5f, 1.0f};
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, clip_pose_sampler(ref, s.rest_local()), 0.1f, times);
  EXPECT_EQ(e.max_m, 0.0f);
  EXPECT_EQ(e.p99_m, 0.0f);
  EXPECT_EQ(e.sample_count, 6u);
}

TEST(ClipError, RootRotationMovesTheChildsFarthestVertexByTheChord) {
  // Root rotated by theta about z: a point at distance r from the z axis moves by the chord
  // 2 r sin(theta / 2). The child's vertex (1 + d, 0, 0) is the farthest (r = 1 + d); the root's
  // own vertices (d, 0, 0) and (0, d, 0) move by 2 d sin(theta / 2), (0, 0, d) not at all.
  const Skeleton s = chain();
  const Clip ref = still_clip();
  const float theta = 0.3f, d = 0.1f;
  auto test = [&](float, std::span<Transform> out) { out[0].rotation = test::axis_angle(theta, 0, 0, 1); };
  const std::vector<float> times = {0.25f};
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, test, d, times);
  const double chord = 2.0 * std::sin(theta / 2.0);
  EXPECT_NEAR(e.max_m, (1.0 + d) * chord, kTol);
  EXPECT_EQ(e.worst_joint, 1);
  EXPECT_FLOAT_EQ(e.worst_time_s, 0.25f);
  EXPECT_EQ(e.sample_count, 2u);
  // Two samples: the 99th percentile by nearest rank is the larger.
  EXPECT_NEAR(e.p99_m, (1.0 + d) * chord, kTol);
}

TEST(ClipError, ChildRotationLeavesTheRootAndMovesOnlyTheChildsVertices) {
  const Skeleton s = chain();
  const Clip ref = still_clip();
  const float theta = 0.05f, d = 0.1f;
  auto test = [&](float, std::span<Transform> out) { out[1].rotation = test::axis_angle(theta, 0, 1, 0); };
  const std::vector<float> times = {0.0f};
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, test, d, times);
  // About y through the child's origin: (d, 0, 0) and (0, 0, d) move by 2 d sin(theta / 2).
  EXPECT_NEAR(e.max_m, 2.0 * d * std::sin(theta / 2.0), kTol);
  EXPECT_EQ(e.worst_joint, 1);
}

TEST(ClipError, RootTranslationMovesEveryVertexByItsLength) {
  const Skeleton s = chain();
  const Clip ref = still_clip();
  auto test = [&](float, std::span<Transform> out) { out[0].translation = glm::vec3(0, 0.003f, 0.004f); };
  const std::vector<float> times = {0.0f, 1.0f};
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, test, 0.1f, times);
  EXPECT_NEAR(e.max_m, 0.005, kTol);
  EXPECT_NEAR(e.p99_m, 0.005, kTol);
  EXPECT_EQ(e.sample_count, 4u);
}

TEST(ClipError, ScaleIsPartOfTheModelFrame) {
  // Root scaled by 2: its vertex (d, 0, 0) goes to (2d, 0, 0): error d. The child moves to
  // (2, 0, 0) and inherits the scale: (1 + d, 0, 0) goes to (2 + 2d, 0, 0): error 1 + d.
  const Skeleton s = chain();
  const Clip ref = still_clip();
  const float d = 0.1f;
  auto test = [&](float, std::span<Transform> out) { out[0].scale = glm::vec3(2.0f); };
  const std::vector<float> times = {0.0f};
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, test, d, times);
  EXPECT_NEAR(e.max_m, 1.0 + d, kTol);
  EXPECT_EQ(e.worst_joint, 1);
}

TEST(ClipError, ErrorsAgainstAMovingReference) {
  // The reference root turns from 0 to 90 degrees about z over one second; the test holds the
  // rest pose. At 0.5 s the angle is 45 degrees: the child's vertex (1 + d, 0, 0) is off by
  // 2 (1 + d) sin(22.5 deg); at 1 s by (1 + d) sqrt(2).
  const Skeleton s = chain();
  ClipBuilder b("turn");
  const std::vector<float> t = {0.0f, 1.0f};
  const std::vector<glm::quat> q = {glm::quat(1, 0, 0, 0), test::axis_angle(float(test::kPi / 2), 0, 0, 1)};
  b.add_rotation(0, Interpolation::kLinear, t, q);
  const Clip ref = std::move(b).build(2).value();
  auto rest = [](float, std::span<Transform>) {};
  const float d = 0.1f;
  const std::vector<float> half = {0.5f};
  EXPECT_NEAR(measure_clip_error(s, s.rest_local(), ref, rest, d, half).max_m, 2.0 * (1 + d) * std::sin(test::kPi / 8), 1e-5);
  const std::vector<float> end = {0.0f, 1.0f};
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, rest, d, end);
  EXPECT_NEAR(e.max_m, (1 + d) * std::sqrt(2.0), 1e-5);
  EXPECT_FLOAT_EQ(e.worst_time_s, 1.0f);
}

TEST(ClipError, NinetyNinthPercentileByNearestRank) {
  // 50 times x 2 joints = 100 samples, all zero but the two at t = 0.25 (root 2d sin, child
  // 2 (1 + d) sin): the 99th smallest of 100 is the root's error.
  const Skeleton s = chain();
  const Clip ref = still_clip();
  const float theta = 0.2f, d = 0.1f;
  auto test = [&](float t, std::span<Transform> out) {
    if (t == 0.25f) out[0].rotation = test::axis_angle(theta, 0, 0, 1);
  };
  std::vector<float> times;
  for (int i = 0; i < 50; ++i) times.push_back(static_cast<float>(i) / 100.0f);  // 0.25 exactly
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, test, d, times);
  EXPECT_EQ(e.sample_count, 100u);
  EXPECT_NEAR(e.p99_m, 2.0 * d * std::sin(theta / 2.0), kTol);
  EXPECT_NEAR(e.max_m, 2.0 * (1 + d) * std::sin(theta / 2.0), kTol);
  EXPECT_FLOAT_EQ(e.worst_time_s, 0.25f);
}

TEST(ClipError, NanInTheTestPoseIsAnInfiniteError) {
  const Skeleton s = chain();
  const Clip ref = still_clip();
  auto test = [](float, std::span<Transform> out) { out[1].translation.x = std::numeric_limits<float>::quiet_NaN(); };
  const std::vector<float> times = {0.0f};
  const ClipError e = measure_clip_error(s, s.rest_local(), ref, test, 0.1f, times);
  EXPECT_TRUE(std::isinf(e.max_m));
  EXPECT_EQ(e.worst_joint, 1);
}

TEST(ClipError, NoTimesOrAMismatchedRestPoseMeasuresNothing) {
  const Skeleton s = chain();
  const Clip ref = still_clip();
  const std::vector<Transform> short_rest(1);
  const std::vector<float> times = {0.0f};
  EXPECT_EQ(measure_clip_error(s, s.rest_local(), ref, clip_pose_sampler(ref, s.rest_local()), 0.1f, {}).sample_count, 0u);
  EXPECT_EQ(measure_clip_error(s, short_rest, ref, clip_pose_sampler(ref, s.rest_local()), 0.1f, times).sample_count, 0u);
}

}  // namespace
}  // namespace sinew
