// Sampling per glTF 2.0 §3.11 / Appendix C, with values computed by hand.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "sinew/runtime/sampler.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;
using test::kFloatTol;

const std::vector<Transform> kRest(2);

Clip make_clip(const std::function<void(ClipBuilder&)>& add, std::size_t joints = 2) {
  ClipBuilder b("test");
  add(b);
  auto clip = std::move(b).build(joints);
  EXPECT_TRUE(clip) << clip.error().message;
  return std::move(clip.value());
}

std::vector<Transform> sample(const Clip& clip, float t) {
  SamplingCache cache(clip);
  std::vector<Transform> out(kRest.size());
  sample_clip(clip, kRest, t, cache, out);
  return out;
}

const std::vector<float> kTimes = {1.0f, 2.0f, 4.0f};
const std::vector<glm::vec3> kPoints = {glm::vec3(0, 0, 0), glm::vec3(10, 0, 0), glm::vec3(10, 20, 0)};

TEST(Sampler, LinearTranslationLerpsAndClampsAtBothEnds) {
  const Clip clip = make_clip([](ClipBuilder& b) { b.add_translation(1, Interpolation::kLinear, kTimes, kPoints); });
  EXPECT_FLOAT_EQ(clip.duration_s(), 4.0f);
  EXPECT_EQ(sample(clip, 0.0f)[1].translation, glm::vec3(0));    // before the first key (t=1)
  EXPECT_EQ(sample(clip, -3.0f)[1].translation, glm::vec3(0));   // clamped time
  EXPECT_NEAR(sample(clip, 1.25f)[1].translation.x, 2.5f, kFloatTol);
  EXPECT_NEAR(sample(clip, 3.0f)[1].translation.y, 10.0f, kFloatTol);  // halfway 2..4
  EXPECT_EQ(sample(clip, 9.0f)[1].translation, glm::vec3(10, 20, 0));
  // Joint 0 is not animated: keeps the rest pose.
  EXPECT_EQ(sample(clip, 1.5f)[0].translation, glm::vec3(0));
}

TEST(Sampler, StepHoldsTheLastKeyAtOrBeforeTheTime) {
  const Clip clip = make_clip([](ClipBuilder& b) { b.add_scale(0, Interpolation::kStep, kTimes, kPoints); });
  EXPECT_EQ(sample(clip, 1.999f)[0].scale, kPoints[0]);
  EXPECT_EQ(sample(clip, 2.0f)[0].scale, kPoints[1]);
  EXPECT_EQ(sample(clip, 3.99f)[0].scale, kPoints[1]);
  EXPECT_EQ(sample(clip, 4.0f)[0].scale, kPoints[2]);
}

TEST(Sampler, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
  // Two keys 2 s apart: p0 = 0, p1 = 1, out-tangent of key 0 m0 = 1 /s, in-tangent of key 1
  // m1 = -1 /s. At s = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125, dt = 2:
  // p = 0.5*0 + 0.125*2*1 + 0.5*1 + (-0.125)*2*(-1) = 1.0.
  const std::vector<float> times = {0.0f, 2.0f};
  const std::vector<glm::vec3> keys = {glm::vec3(9), glm::vec3(0), glm::vec3(1),    // in, value, out
                                       glm::vec3(-1), glm::vec3(1), glm::vec3(9)};
  const Clip clip = make_clip([&](ClipBuilder& b) { b.add_translation(0, Interpolation::kCubicSpline, times, keys); });
  EXPECT_NEAR(sample(clip, 1.0f)[0].translation.x, 1.0f, kFloatTol);
  // s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875
  // p = 0.140625*2 + 0.15625 + 0.046875*2 = 0.53125
  EXPECT_NEAR(sample(clip, 0.5f)[0].translation.x, 0.53125f, kFloatTol);
  EXPECT_EQ(sample(clip, 5.0f)[0].translation, glm::vec3(1));  // the value, not a tangent
  EXPECT_EQ(sample(clip, 0.0f)[0].translation, glm::vec3(0));
}

TEST(Sampler, LinearRotationSlerpsAlongTheShortestPath) {
  // Keys 10 deg and 350 deg about z, the second stored with a flipped sign: the short way
  // passes through 0 deg, not through 180 deg.
  const std::vector<float> times = {0.0f, 1.0f};
  const glm::quat a = axis_angle(static_cast<float>(10 * test::kPi / 180), 0, 0, 1);
  const glm::quat b = -axis_angle(static_cast<float>(350 * test::kPi / 180), 0, 0, 1);
  const std::vector<glm::quat> keys = {a, b};
  const Clip clip = make_clip([&](ClipBuilder& bb) { bb.add_rotation(0, Interpolation::kLinear, times, keys); });
  const glm::quat mid = sample(clip, 0.5f)[0].rotation;
  EXPECT_LT(test::rotation_between(mid, glm::quat(1, 0, 0, 0)), 1e-6);
  const glm::quat quarter = sample(clip, 0.25f)[0].rotation;  // 5 deg
  EXPECT_NEAR(test::rotation_between(quarter, axis_angle(static_cast<float>(5 * test::kPi / 180), 0, 0, 1)), 0.0, 1e-6);
}

TEST(Sampler, SlerpMatchesTheTrigonometricFormulaToFloatPrecision) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::quat a = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
    const glm::quat b = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
    const float t = (u(rng) + 1.0f) / 2.0f;
    const glm::dquat da(a), db0(b);
    const glm::dquat db = glm::dot(da, db0) < 0 ? -db0 : db0;
    const double theta = std::acos(std::min(1.0, glm::dot(da, db)));
    const glm::dquat expected = theta < 1e-9 ? da : (std::sin((1 - t) * theta) * da + std::sin(t * theta) * db) / std::sin(theta);
    worst = std::max(worst, test::rotation_between(slerp_shortest(a, b, t), glm::quat(expected)));
  }
  // Random pairs reach 180 deg apart; float precision is ~1e-7 rad per operation.
  EXPECT_LT(worst, 2e-6) << "radians";
}

TEST(Sampler, SlerpIsFloatPreciseAtEveryAngleAndBranch) {
  // 1..179 degrees crosses every branch: 3 terms (<= 30), 5 terms (<= 60), 8 terms (<= 120),
  // trigonometric beyond.
  double worst = 0;
  for (int deg = 1; deg < 180; deg += 2) {
    const double theta = deg * test::kPi / 180.0;
    const glm::quat a = axis_angle(0.3f, 1, 0, 0);
    const glm::quat b = a * axis_angle(static_cast<float>(theta), 0, 0.6f, 0.8f);
    for (int i = 0; i <= 16; ++i) {
      const float t = static_cast<float>(i) / 16.0f;
      const glm::quat expected = a * axis_angle(static_cast<float>(theta * t), 0, 0.6f, 0.8f);
      worst = std::max(worst, test::rotation_between(slerp_shortest(a, b, t), expected));
    }
  }
  EXPECT_LT(worst, 1e-6) << "radians";
}

TEST(Sampler, ForwardCursorAndRandomAccessAgree) {
  std::vector<float> times;
  std::vector<glm::vec3> values;
  for (int k = 0; k < 50; ++k) {
    times.push_back(0.1f * static_cast<float>(k));
    values.emplace_back(static_cast<float>(k * k), 0, 0);
  }
  const Clip clip = make_clip([&](ClipBuilder& b) { b.add_translation(0, Interpolation::kLinear, times, values); });
  SamplingCache forward(clip);
  std::vector<Transform> a(2), b(2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.5f, 5.5f);
  float t = 0.0f;
  for (int i = 0; i < 500; ++i) {
    // Mostly forward small steps, sometimes a jump back or far ahead.
    t = (i % 17 == 0) ? u(rng) : t + 0.013f;
    sample_clip(clip, kRest, t, forward, a);
    SamplingCache fresh(clip);
    sample_clip(clip, kRest, t, fresh, b);
    ASSERT_EQ(a[0].translation, b[0].translation) << "t=" << t;
  }
}

TEST(Sampler, ConstantTracksHoldTheirValueNotTheRestPose) {
  const std::vector<float> times = {0.0f, 1.0f, 2.0f};
  const std::vector<glm::vec3> same = {glm::vec3(3, 4, 5), glm::vec3(3, 4, 5), glm::vec3(3, 4, 5)};
  const std::vector<glm::vec3> cubic = {glm::vec3(0), glm::vec3(7), glm::vec3(0), glm::vec3(0), glm::vec3(7), glm::vec3(0)};
  const std::vector<float> two = {0.0f, 2.0f};
  const Clip clip = make_clip([&](ClipBuilder& b) {
    b.add_translation(1, Interpolation::kLinear, times, same);
    b.add_scale(0, Interpolation::kCubicSpline, two, cubic);
  });
  EXPECT_EQ(clip.constant_track_count(), 2u);
  const auto pose = sample(clip, 1.3f);
  EXPECT_EQ(pose[1].translation, glm::vec3(3, 4, 5));
  EXPECT_EQ(pose[0].scale, glm::vec3(7));
}

// Unanimated properties are the rest pose's, bit for bit, at every pose size: small poses are
// copied inline (16 bytes at a time, the last 8 bytes of an odd joint count apart), larger ones
// by memcpy; nothing past the pose is written.
TEST(Sampler, UnanimatedPropertiesAreTheRestPoseAtEveryPoseSize) {
  for (std::size_t joints = 1; joints <= 12; ++joints) {
    SCOPED_TRACE(testing::Message() << joints << " joints");
    std::vector<Transform> rest(joints);
    for (std::size_t j = 0; j < joints; ++j) {
      const float f = static_cast<float>(j + 1);
      rest[j] = {glm::vec3(f, -f, 0.5f * f), glm::normalize(glm::quat(1.0f, 0.1f * f, -0.2f, 0.3f)), glm::vec3(1.0f + f)};
    }
    const std::vector<float> times = {0.0f, 1.0f};
    const std::vector<glm::quat> keys = {glm::quat(1, 0, 0, 0), axis_angle(1.0f, 0, 0, 1)};
    ClipBuilder b("rest");
    b.add_rotation(static_cast<JointIndex>(joints - 1), Interpolation::kLinear, times, keys);
    auto clip = std::move(b).build(joints);
    ASSERT_TRUE(clip) << clip.error().message;
    SamplingCache cache(*clip);
    std::vector<Transform> out(joints + 1);
    const Transform sentinel{glm::vec3(-7.0f), glm::quat(0.0f, 1.0f, 0.0f, 0.0f), glm::vec3(-9.0f)};
    for (Transform& t : out) t = sentinel;
    sample_clip(*clip, rest, 0.5f, cache, std::span<Transform>(out).first(joints));
    for (std::size_t j = 0; j < joints; ++j) {
      EXPECT_EQ(out[j].translation, rest[j].translation) << j;
      EXPECT_EQ(out[j].scale, rest[j].scale) << j;
      if (j + 1 < joints) {
        EXPECT_EQ(out[j].rotation, rest[j].rotation) << j;
      }
    }
    const glm::quat half = axis_angle(0.5f, 0, 0, 1);
    EXPECT_NEAR(glm::abs(glm::dot(out[joints - 1].rotation, half)), 1.0f, 1e-6f);
    EXPECT_EQ(out[joints].translation, sentinel.translation);
    EXPECT_EQ(out[joints].rotation, sentinel.rotation);
    EXPECT_EQ(out[joints].scale, sentinel.scale);
  }
}

// A double-precision reference for one LINEAR or STEP track: the interval by linear scan, slerp
// along the shortest path, clamping at both ends (glTF 2.0 Appendix C).
struct ReferenceTrack {
  std::vector<float> times;
  std::vector<glm::dquat> rotations;  // normalised keys
  std::vector<glm::dvec3> points;
  bool step = false;

  std::pair<std::size_t, double> locate(float t) const {
    if (t <= times.front()) return {0, 0.0};
    if (t >= times.back()) return {times.size() - 1, 0.0};
    std::size_t k = 0;
    while (!(times[k] <= t && t < times[k + 1])) ++k;
    return {k, step ? 0.0 : (double(t) - times[k]) / (double(times[k + 1]) - times[k])};
  }
  glm::dquat rotation(float t) const {
    const auto [k, a] = locate(t);
    if (a == 0.0) return rotations[k];
    const glm::dquat p = rotations[k];
    const glm::dquat q = glm::dot(p, rotations[k + 1]) < 0 ? -rotations[k + 1] : rotations[k + 1];
    const double theta = std::acos(std::min(1.0, glm::dot(p, q)));
    if (theta < 1e-12) return p;
    return (std::sin((1 - a) * theta) * p + std::sin(a * theta) * q) / std::sin(theta);
  }
  glm::dvec3 point(float t) const {
    const auto [k, a] = locate(t);
    return a == 0.0 ? points[k] : points[k] + (points[k + 1] - points[k]) * a;
  }
};

TEST(Sampler, FourWideLanesMatchADoubleReferenceForwardBackwardAndAfterJumps) {
  // Eleven LINEAR rotation tracks (three groups of four lanes, the last one padded), with key
  // steps from 1 to 170 degrees (59.9 needs five terms) (every slerp branch, mixed within one group), sign-flipped keys,
  // first keys after 0 and last keys before the end; five LINEAR translations and a scale; a
  // STEP rotation. Sampled with one cache through forward playback, a loop, backward steps,
  // jumps, exact key times and out-of-range times.
  constexpr int kRotations = 11, kPointTracks = 6, kJoints = 12;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<ReferenceTrack> rotation_refs, point_refs;
  ReferenceTrack step_ref;
  ClipBuilder builder("lanes");
  for (int j = 0; j < kRotations; ++j) {
    ReferenceTrack ref;
    const int keys = 2 + (j * 5) % 17;
    const float first = j % 3 == 0 ? 0.25f : 0.0f;
    const float step_deg = j == 4 ? 170.0f : j == 7 ? 95.0f : j == 9 ? 59.9f : 1.0f + 3.0f * static_cast<float>(j);
    glm::quat q = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
    std::vector<glm::quat> keys_q;
    for (int k = 0; k < keys; ++k) {
      ref.times.push_back(first + 0.1f * static_cast<float>(k) * (1.0f + 0.05f * static_cast<float>(j)));
      keys_q.push_back(k % 4 == 3 ? -q : q);  // the same rotation with the other sign
      ref.rotations.emplace_back(glm::normalize(glm::dquat(q)));
      const glm::vec3 axis = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
      q = glm::normalize(q * axis_angle(static_cast<float>(step_deg * test::kPi / 180), axis.x, axis.y, axis.z));
    }
    builder.add_rotation(j, Interpolation::kLinear, ref.times, keys_q);
    rotation_refs.push_back(std::move(ref));
  }
  for (int j = 0; j < kPointTracks; ++j) {
    ReferenceTrack ref;
    std::vector<glm::vec3> values;
    for (int k = 0; k < 3 + j; ++k) {
      ref.times.push_back(0.05f + 0.23f * static_cast<float>(k));
      values.emplace_back(10.0f * u(rng), 10.0f * u(rng), 10.0f * u(rng));
      ref.points.emplace_back(values.back());
    }
    if (j < 5) builder.add_translation(j, Interpolation::kLinear, ref.times, values);
    else builder.add_scale(j, Interpolation::kLinear, ref.times, values);
    point_refs.push_back(std::move(ref));
  }
  step_ref.step = true;
  std::vector<glm::quat> step_keys;
  for (int k = 0; k < 4; ++k) {
    step_ref.times.push_back(0.3f * static_cast<float>(k));
    step_keys.push_back(glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng))));
    step_ref.rotations.emplace_back(glm::dquat(step_keys.back()));
  }
  builder.add_rotation(kJoints - 1, Interpolation::kStep, step_ref.times, step_keys);
  auto built = std::move(builder).build(kJoints);
  ASSERT_TRUE(built) << built.error().message;
  const Clip& clip = *built;
  EXPECT_EQ(clip.linear_rotation_track_count(), static_cast<std::size_t>(kRotations));
  EXPECT_EQ(clip.linear_vec3_track_count(), static_cast<std::size_t>(kPointTracks));

  std::vector<float> times;
  for (int f = 0; f <= 200; ++f) times.push_back(static_cast<float>(f) / 60.0f);       // forward, past the end
  for (int f = 0; f <= 100; ++f) times.push_back(static_cast<float>(f) / 60.0f);       // loop back to 0
  for (int f = 0; f <= 60; ++f) times.push_back(1.5f - static_cast<float>(f) / 45.0f);  // backward
  for (int f = 0; f < 60; ++f) times.push_back((u(rng) + 1.0f) * 1.2f);               // jumps
  for (const ReferenceTrack& r : rotation_refs) times.insert(times.end(), r.times.begin(), r.times.end());
  times.push_back(-1.0f);
  times.push_back(100.0f);

  const std::vector<Transform> rest(kJoints);
  std::vector<Transform> pose(kJoints);
  SamplingCache cache(clip);
  double worst_rad = 0, worst_point = 0;
  for (const float t : times) {
    sample_clip(clip, rest, t, cache, pose);
    const float tc = std::clamp(t, 0.0f, clip.duration_s());
    for (int j = 0; j < kRotations; ++j) {
      const double err = test::rotation_between(pose[j].rotation, glm::quat(rotation_refs[j].rotation(tc)));
      ASSERT_LT(err, 1e-6) << "joint " << j << " t=" << t;
      worst_rad = std::max(worst_rad, err);
    }
    for (int j = 0; j < kPointTracks; ++j) {
      const glm::dvec3 expected = point_refs[j].point(tc);
      const glm::dvec3 got(j < 5 ? pose[j].translation : pose[j].scale);
      const double err = glm::length(got - expected);
      ASSERT_LT(err, 1e-5) << "joint " << j << " t=" << t;
      worst_point = std::max(worst_point, err);
    }
    EXPECT_LT(test::rotation_between(pose[kJoints - 1].rotation, glm::quat(step_ref.rotation(tc))), 1e-7) << t;
  }
  EXPECT_LT(worst_rad, 5e-7);  // float rounding; a series one tier too short is 2e-6
  EXPECT_LT(worst_point, 1e-5);
}

TEST(Sampler, TimesOutsideTheKeysGiveTheEndKeysExactly) {
  const std::vector<float> times = {0.5f, 1.0f, 1.5f};
  const std::vector<glm::quat> keys = {axis_angle(0.1f, 1, 0, 0), axis_angle(0.7f, 0, 1, 0), axis_angle(1.3f, 0, 0, 1)};
  const Clip clip = make_clip([&](ClipBuilder& b) {
    b.add_rotation(0, Interpolation::kLinear, times, keys);
    b.add_translation(1, Interpolation::kLinear, times, kPoints);
  });
  SamplingCache cache(clip);
  std::vector<Transform> out(2);
  for (const float t : {0.0f, 0.2f, 0.5f, 1.5f, 1.0f, 0.1f, 1.5f}) {
    sample_clip(clip, kRest, t, cache, out);
    if (t <= 0.5f) {
      EXPECT_EQ(out[0].rotation, keys[0]) << t;
      EXPECT_EQ(out[1].translation, kPoints[0]) << t;
    } else if (t >= 1.5f) {
      EXPECT_EQ(out[0].rotation, keys[2]) << t;
      EXPECT_EQ(out[1].translation, kPoints[2]) << t;
    }
  }
  // NaN time reads as 0, not as a NaN pose.
  sample_clip(clip, kRest, std::nanf(""), cache, out);
  EXPECT_EQ(out[0].rotation, keys[0]);
}

// A clip may end at the float maximum (the .sinew fuzzer writes 3.4e38 into key times). At
// t = 3.4e38 every lane must still hold its interval: the group's lanes past its last track were
// bounded by 3.4e38 once, went stale there and refilled from tracks past the span (an ASan
// read overflow, found by fuzz_native_numbers).
TEST(Sampler, AClipEndingAtTheFloatMaximumSamplesItsLastKeys) {
  constexpr float kMax = std::numeric_limits<float>::max();
  const std::vector<float> times = {0.0f, kMax};
  const std::vector<glm::quat> keys = {axis_angle(0.1f, 1, 0, 0), axis_angle(0.7f, 0, 1, 0)};
  const std::vector<glm::vec3> points = {glm::vec3(1, 2, 3), glm::vec3(4, 5, 6)};
  const Clip clip = make_clip([&](ClipBuilder& b) {
    b.add_rotation(0, Interpolation::kLinear, times, keys);     // one lane of four: three pad lanes
    b.add_translation(1, Interpolation::kLinear, times, points);
  });
  EXPECT_EQ(clip.duration_s(), kMax);
  SamplingCache cache(clip);
  std::vector<Transform> out(2);
  for (const float t : {kMax, 0.0f, kMax, kMax}) {
    sample_clip(clip, kRest, t, cache, out);
    EXPECT_EQ(out[0].rotation, t == 0.0f ? keys[0] : keys[1]) << t;
    EXPECT_EQ(out[1].translation, t == 0.0f ? points[0] : points[1]) << t;
  }
}

TEST(Sampler, MorphWeights) {
  const std::vector<float> times = {0.0f, 1.0f};
  const std::vector<float> w = {0.0f, 1.0f, 1.0f, 0.0f};  // two weights per key
  const Clip clip = make_clip([&](ClipBuilder& b) { b.add_weights(3, 2, Interpolation::kLinear, times, w); });
  float out[2];
  sample_weights(clip, 0.25f, out);
  EXPECT_NEAR(out[0], 0.25f, kFloatTol);
  EXPECT_NEAR(out[1], 0.75f, kFloatTol);
}

}  // namespace
}  // namespace sinew
