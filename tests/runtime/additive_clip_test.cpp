#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sinew/runtime/additive.hpp"
#include "sinew/runtime/additive_clip.hpp"
#include "sinew/runtime/sampler.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::rotation_between;

glm::quat random_rotation(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  return glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
}
glm::vec3 random_vec3(std::mt19937& rng, float lo, float hi) {
  std::uniform_real_distribution<float> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

// Four joints: 0 LINEAR translation and rotation; 1 CUBICSPLINE rotation, STEP scale;
// 2 CUBICSPLINE translation and LINEAR scale; 3 not animated.
Clip test_clip(std::mt19937& rng) {
  ClipBuilder b("wave");
  const float t3[] = {0.0f, 0.4f, 1.0f};
  const float t2[] = {0.1f, 0.9f};
  const glm::vec3 tr[] = {random_vec3(rng, -1, 1), random_vec3(rng, -1, 1), random_vec3(rng, -1, 1)};
  const glm::quat rot[] = {random_rotation(rng), random_rotation(rng), random_rotation(rng)};
  b.add_translation(0, Interpolation::kLinear, t3, tr);
  b.add_rotation(0, Interpolation::kLinear, t3, rot);
  const glm::quat cubic_rot[] = {glm::quat(0.1f, 0.2f, -0.1f, 0.3f), random_rotation(rng), glm::quat(0.2f, -0.3f, 0.1f, 0.0f),
                                 glm::quat(-0.1f, 0.1f, 0.2f, 0.1f), random_rotation(rng), glm::quat(0.0f, 0.2f, 0.1f, -0.2f)};
  b.add_rotation(1, Interpolation::kCubicSpline, t2, cubic_rot);
  const glm::vec3 step_scale[] = {random_vec3(rng, 0.5f, 2), random_vec3(rng, 0.5f, 2)};
  b.add_scale(1, Interpolation::kStep, t2, step_scale);
  const glm::vec3 cubic_tr[] = {random_vec3(rng, -1, 1), random_vec3(rng, -1, 1), random_vec3(rng, -1, 1),
                                random_vec3(rng, -1, 1), random_vec3(rng, -1, 1), random_vec3(rng, -1, 1)};
  b.add_translation(2, Interpolation::kCubicSpline, t2, cubic_tr);
  const glm::vec3 lin_scale[] = {random_vec3(rng, 0.5f, 2), random_vec3(rng, 0.5f, 2)};
  b.add_scale(2, Interpolation::kLinear, t2, lin_scale);
  auto clip = std::move(b).build(4);
  EXPECT_TRUE(clip.ok()) << clip.error().message;
  return std::move(clip).value();
}

TEST(AdditiveClip, ZeroReferenceScaleIsAnErrorNamingClipAndJoint) {
  std::mt19937 rng(3);
  const Clip clip = test_clip(rng);
  std::vector<Transform> rest(4), ref(4);
  ref[2].scale = {1, 0, 1};
  const auto add = make_additive_clip(clip, rest, ref, "wave_add");
  ASSERT_FALSE(add.ok());
  EXPECT_NE(add.error().message.find("'wave_add' from 'wave'"), std::string::npos) << add.error().message;
  EXPECT_NE(add.error().message.find("joint 2"), std::string::npos) << add.error().message;
  const std::vector<Transform> short_ref(3);
  EXPECT_FALSE(make_additive_clip(clip, rest, short_ref, "wave_add").ok());
}

TEST(AdditiveClip, SamplesEqualTheDeltaOfTheSampledClipAtEveryTime) {
  std::mt19937 rng(11);
  const Clip clip = test_clip(rng);
  std::vector<Transform> rest(4), ref(4);
  for (std::size_t j = 0; j < 4; ++j) {
    rest[j] = {random_vec3(rng, -1, 1), random_rotation(rng), random_vec3(rng, 0.5f, 2)};
    ref[j] = {random_vec3(rng, -1, 1), random_rotation(rng), random_vec3(rng, 0.5f, 2)};
  }
  const auto add = make_additive_clip(clip, rest, ref, "wave_add");
  ASSERT_TRUE(add.ok()) << add.error().message;
  EXPECT_EQ(add->duration_s(), clip.duration_s());
  const std::vector<Transform> identity(4, identity_delta());
  SamplingCache source_cache(clip), add_cache(*add);
  std::vector<Transform> pose(4), expected(4), got(4);
  const std::vector<JointIndex> parents = {kNoJoint, 0, 1, 2};
  for (int i = 0; i <= 40; ++i) {
    const float t = clip.duration_s() * static_cast<float>(i) / 40.0f;
    sample_clip(clip, rest, t, source_cache, pose);
    make_additive(parents, pose, ref, AdditiveSpace::kLocal, expected);
    sample_clip(*add, identity, t, add_cache, got);
    for (std::size_t j = 0; j < 4; ++j) {
      EXPECT_NEAR(glm::length(got[j].translation - expected[j].translation), 0.0f, 2e-6f) << "t " << t << " joint " << j;
      EXPECT_NEAR(glm::length(got[j].scale - expected[j].scale), 0.0f, 2e-6f) << "t " << t << " joint " << j;
      EXPECT_NEAR(rotation_between(got[j].rotation, expected[j].rotation), 0.0, 1e-5) << "t " << t << " joint " << j;
    }
  }
}

TEST(AdditiveClip, ReferenceEqualToTheRestGivesNoTracksForUnanimatedJoints) {
  std::mt19937 rng(5);
  const Clip clip = test_clip(rng);
  const std::vector<Transform> rest(4);
  const auto add = make_additive_clip(clip, rest, rest, "wave_add");
  ASSERT_TRUE(add.ok());
  for (const JointTrack& t : add->joint_tracks()) EXPECT_NE(t.joint, 3);
  EXPECT_EQ(add->joint_tracks().size(), clip.joint_tracks().size());
}

}  // namespace
}  // namespace sinew
