#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "sinew/runtime/clip.hpp"

namespace sinew {
namespace {

const std::vector<float> kTimes = {0.0f, 0.5f, 2.0f};
const std::vector<glm::vec3> kValues = {glm::vec3(0), glm::vec3(1), glm::vec3(2)};

TEST(ClipBuilder, DurationIsTheLastKeyOverAllTracks) {
  ClipBuilder b("walk");
  b.add_translation(0, Interpolation::kLinear, kTimes, kValues);
  const std::vector<float> later = {0.25f, 3.5f};
  const std::vector<float> weights = {0, 1, 1, 0};
  b.add_weights(7, 2, Interpolation::kStep, later, weights);
  auto clip = std::move(b).build(1);
  ASSERT_TRUE(clip) << clip.error().message;
  EXPECT_FLOAT_EQ(clip->duration_s(), 3.5f);
  EXPECT_EQ(clip->key_count(), 5u);
  EXPECT_EQ(clip->name(), "walk");
}

TEST(ClipBuilder, ExtendDurationCountsKeysOfDroppedProperties) {
  ClipBuilder b("c");
  b.add_translation(0, Interpolation::kLinear, kTimes, kValues);
  b.extend_duration(4.0f);
  EXPECT_FLOAT_EQ(std::move(b).build(1)->duration_s(), 4.0f);
}

TEST(ClipBuilder, OrdersTracksConstantThenLinearRotationsThenLinearVec3ThenTheRest) {
  ClipBuilder b("c");
  const std::vector<glm::quat> q = {glm::quat(1, 0, 0, 0), glm::quat(0, 1, 0, 0)};
  const std::vector<float> t = {0.0f, 1.0f};
  const std::vector<glm::vec3> v = {glm::vec3(0), glm::vec3(1)};
  const std::vector<glm::vec3> same = {glm::vec3(2), glm::vec3(2)};
  b.add_scale(2, Interpolation::kLinear, t, v);
  b.add_rotation(0, Interpolation::kLinear, t, q);
  b.add_translation(2, Interpolation::kLinear, t, v);
  b.add_translation(1, Interpolation::kLinear, t, same);
  b.add_rotation(1, Interpolation::kStep, t, q);
  b.add_rotation(2, Interpolation::kLinear, t, q);
  b.add_translation(0, Interpolation::kStep, t, v);
  auto clip = std::move(b).build(3);
  ASSERT_TRUE(clip) << clip.error().message;
  ASSERT_EQ(clip->constant_track_count(), 1u);
  ASSERT_EQ(clip->linear_rotation_track_count(), 2u);
  ASSERT_EQ(clip->linear_vec3_track_count(), 2u);
  const auto tr = clip->joint_tracks();
  ASSERT_EQ(tr.size(), 7u);
  EXPECT_EQ(tr[0].joint, 1);  // constant
  EXPECT_EQ(tr[1].joint, 0);  // LINEAR rotations by joint
  EXPECT_EQ(tr[2].joint, 2);
  EXPECT_EQ(tr[3].target, TrackTarget::kTranslation);  // LINEAR translation, then scale of joint 2
  EXPECT_EQ(tr[4].target, TrackTarget::kScale);
  EXPECT_EQ(tr[5].interpolation, Interpolation::kStep);  // the rest, by (joint, target)
  EXPECT_EQ(tr[5].target, TrackTarget::kTranslation);
  EXPECT_EQ(tr[6].target, TrackTarget::kRotation);
}

// Sampling writes constant tracks as floats at their place in a Transform array: joint * 10 plus
// 0 (translation), 3 (rotation x y z w) or 7 (scale); rotations first. A constant CUBICSPLINE
// track's value is the middle of its (in-tangent, value, out-tangent) triple.
TEST(ClipBuilder, ListsConstantValuesAtTheirFloatOffsets) {
  ClipBuilder b("c");
  const std::vector<float> t = {0.0f, 1.0f};
  const glm::quat r = glm::normalize(glm::quat(0.5f, 0.1f, -0.2f, 0.3f));
  b.add_rotation(3, Interpolation::kLinear, t, std::vector<glm::quat>{r, r});
  b.add_scale(1, Interpolation::kStep, t, std::vector<glm::vec3>{glm::vec3(2, 3, 4), glm::vec3(2, 3, 4)});
  b.add_translation(2, Interpolation::kCubicSpline, t,
                    std::vector<glm::vec3>{glm::vec3(0), glm::vec3(5, 6, 7), glm::vec3(0), glm::vec3(0), glm::vec3(5, 6, 7),
                                           glm::vec3(0)});
  b.add_translation(0, Interpolation::kLinear, t, std::vector<glm::vec3>{glm::vec3(0), glm::vec3(1)});  // animated
  auto clip = std::move(b).build(4);
  ASSERT_TRUE(clip) << clip.error().message;
  ASSERT_EQ(clip->constant_track_count(), 3u);
  const auto rotations = clip->constant_rotation_values();
  ASSERT_EQ(rotations.size(), 1u);
  EXPECT_EQ(rotations[0].float_offset, 33u);
  const glm::quat stored = clip->quat_values()[clip->joint_tracks()[2].values_offset];  // constants by joint: 1, 2, 3
  EXPECT_EQ(rotations[0].value[0], stored.x);
  EXPECT_EQ(rotations[0].value[3], stored.w);
  const auto vec3s = clip->constant_vec3_values();
  ASSERT_EQ(vec3s.size(), 2u);
  EXPECT_EQ(vec3s[0].float_offset, 17u);  // joint 1's scale (tracks by joint)
  EXPECT_EQ(vec3s[0].value[1], 3.0f);
  EXPECT_EQ(vec3s[1].float_offset, 20u);  // joint 2's translation, the cubic triple's middle
  EXPECT_EQ(vec3s[1].value[0], 5.0f);
  EXPECT_EQ(vec3s[1].value[2], 7.0f);
}

TEST(ClipBuilder, FlushesComponentsTooSmallToMatterToZero) {
  // Exporter noise like 3e-25 makes subnormal products (a hundred cycles each on x86).
  ClipBuilder b("c");
  const std::vector<float> t = {0.0f, 1.0f};
  const std::vector<glm::quat> q = {glm::quat(1, 3e-25f, 0, 0), glm::quat(0.9f, 0.1f, -2e-20f, 0)};
  const std::vector<glm::vec3> v = {glm::vec3(1e-30f, 1e-14f, 2), glm::vec3(0, 0, 0)};
  b.add_rotation(0, Interpolation::kLinear, t, q);
  b.add_translation(0, Interpolation::kLinear, t, v);
  auto clip = std::move(b).build(1);
  ASSERT_TRUE(clip);
  EXPECT_EQ(clip->quat_values()[0].x, 0.0f);
  EXPECT_EQ(clip->quat_values()[1].y, 0.0f);
  EXPECT_EQ(clip->vec3_values()[0].x, 0.0f);
  EXPECT_EQ(clip->vec3_values()[0].y, 1e-14f);  // above the threshold: kept
}

TEST(ClipBuilder, RotationKeysAreNormalised) {
  ClipBuilder b("c");
  const std::vector<float> t = {0.0f};
  const std::vector<glm::quat> q = {glm::quat(0.707f, 0, 0, 0.707f)};
  b.add_rotation(0, Interpolation::kLinear, t, q);
  auto clip = std::move(b).build(1);
  EXPECT_NEAR(glm::length(clip->quat_values()[0]), 1.0f, 1e-7f);
}

struct BadCase {
  const char* what;
  std::function<void(ClipBuilder&)> add;
  const char* message;
};

TEST(ClipBuilder, RejectsBadTracksWithAMessageNamingThem) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<BadCase> cases = {
      {"no keys", [](ClipBuilder& b) { b.add_translation(0, Interpolation::kLinear, {}, {}); }, "has no keys"},
      {"decreasing", [](ClipBuilder& b) {
         const std::vector<float> t = {0.0f, 1.0f, 0.5f};
         b.add_translation(0, Interpolation::kLinear, t, kValues);
       }, "decrease at key 2"},
      {"nan time", [&](ClipBuilder& b) {
         const std::vector<float> t = {0.0f, nan, 1.0f};
         b.add_scale(0, Interpolation::kLinear, t, kValues);
       }, "scale track key 1 has a non-finite time"},
      {"nan value", [&](ClipBuilder& b) {
         const std::vector<glm::vec3> v = {glm::vec3(0), glm::vec3(nan), glm::vec3(1)};
         b.add_translation(0, Interpolation::kLinear, kTimes, v);
       }, "value 1 is not finite"},
      {"cubic count", [](ClipBuilder& b) { b.add_translation(0, Interpolation::kCubicSpline, kTimes, kValues); },
       "expected 9"},
      {"zero quat", [](ClipBuilder& b) {
         const std::vector<float> t = {0.0f};
         const std::vector<glm::quat> q = {glm::quat(0, 0, 0, 0)};
         b.add_rotation(0, Interpolation::kLinear, t, q);
       }, "zero quaternion"},
      {"joint range", [](ClipBuilder& b) { b.add_translation(5, Interpolation::kLinear, kTimes, kValues); },
       "targets joint 5 of a 1-joint"},
      {"duplicate", [](ClipBuilder& b) {
         b.add_translation(0, Interpolation::kLinear, kTimes, kValues);
         b.add_translation(0, Interpolation::kStep, kTimes, kValues);
       }, "two translation tracks"},
  };
  for (const BadCase& c : cases) {
    ClipBuilder b("bad");
    c.add(b);
    auto clip = std::move(b).build(1);
    ASSERT_FALSE(clip) << c.what;
    EXPECT_NE(clip.error().message.find("clip 'bad'"), std::string::npos) << clip.error().message;
    EXPECT_NE(clip.error().message.find(c.message), std::string::npos) << c.what << ": " << clip.error().message;
  }
}

TEST(ClipBuilder, AssumeUnitRotationsKeepsBuiltKeysBitForBitAndRejectsOthers) {
  // Built keys (normalised, sign-aligned: the second is negated, with a -0 component) go in
  // again unchanged; renormalising would change the last bit of about a third of such keys.
  const std::vector<float> t = {0.0f, 1.0f};
  const std::vector<glm::quat> q = {glm::quat(0.3f, 0.1f, 0.9f, 0.2f), glm::quat(-0.6f, 0.0f, -0.5f, 0.4f)};
  ClipBuilder first("c");
  first.add_rotation(0, Interpolation::kLinear, t, q);
  const Clip built = std::move(first).build(1).value();
  const auto keys = built.quat_values();
  ASSERT_TRUE(std::signbit(keys[1].x));  // the -0 sign alignment made of x = +0
  ClipBuilder again("c");
  again.assume_unit_rotations();
  again.add_rotation(0, Interpolation::kLinear, t, std::vector<glm::quat>(keys.begin(), keys.end()));
  const Clip rebuilt = std::move(again).build(1).value();
  ASSERT_EQ(rebuilt.quat_values().size(), 2u);
  EXPECT_EQ(std::memcmp(rebuilt.quat_values().data(), keys.data(), 2 * sizeof(glm::quat)), 0);
  ClipBuilder bad("c");
  bad.assume_unit_rotations();
  const std::vector<glm::quat> long_key = {glm::quat(2, 0, 0, 0)};
  bad.add_rotation(0, Interpolation::kLinear, std::vector<float>{0.0f}, long_key);
  const auto r = std::move(bad).build(1);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("is not a unit quaternion"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace sinew
