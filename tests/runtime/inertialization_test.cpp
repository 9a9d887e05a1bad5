#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sinew/runtime/inertialization.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;
using test::rotation_between;

// Derivatives of x(t) = a t^5 + b t^4 + c t^3 + d t^2 + e t + f, in double.
double x_at(const InertialChannel& ch, double t) {
  return ((((ch.a * t + ch.b) * t + ch.c) * t + ch.d) * t + ch.e) * t + ch.f;
}
double v_at(const InertialChannel& ch, double t) {
  return (((5 * ch.a * t + 4 * ch.b) * t + 3 * ch.c) * t + 2 * ch.d) * t + ch.e;
}
double acc_at(const InertialChannel& ch, double t) { return ((20 * ch.a * t + 12 * ch.b) * t + 6 * ch.c) * t + 2 * ch.d; }

TEST(Inertialization, ZeroVelocityQuinticIsOneMinusSmootherstep) {
  // x0 = 1, v0 = 0, t1 = 1: a0 = max(0, -20) = 0, so x = 1 - 10 t^3 + 15 t^4 - 6 t^5.
  const InertialChannel ch = make_inertial_channel(1.0f, 0.0f, 1.0f);
  EXPECT_FLOAT_EQ(ch.a, -6.0f);
  EXPECT_FLOAT_EQ(ch.b, 15.0f);
  EXPECT_FLOAT_EQ(ch.c, -10.0f);
  EXPECT_FLOAT_EQ(ch.d, 0.0f);
  EXPECT_FLOAT_EQ(ch.e, 0.0f);
  EXPECT_FLOAT_EQ(ch.f, 1.0f);
  EXPECT_NEAR(ch.value(0.5f), 0.5f, 1e-6f);
}

TEST(Inertialization, QuinticMeetsItsBoundaryConditions) {
  for (const float v0 : {-4.0f, -1.0f, 0.0f, 0.7f, 3.0f}) {
    const float x0 = 0.8f, t1 = 0.8f;
    const InertialChannel ch = make_inertial_channel(x0, v0, t1);
    ASSERT_EQ(ch.duration_s, t1);
    EXPECT_NEAR(x_at(ch, 0), x0, 1e-6);
    EXPECT_NEAR(v_at(ch, 0), v0, 1e-6);
    const double a0 = std::max(0.0, (-8.0 * v0 * t1 - 20.0 * x0) / (t1 * t1));
    EXPECT_NEAR(acc_at(ch, 0), a0, 1e-4);
    EXPECT_NEAR(x_at(ch, t1), 0.0, 1e-5) << "v0 " << v0;
    EXPECT_NEAR(v_at(ch, t1), 0.0, 1e-4) << "v0 " << v0;
    EXPECT_NEAR(acc_at(ch, t1), 0.0, 1e-3) << "v0 " << v0;
    EXPECT_EQ(ch.value(t1), 0.0f);
    EXPECT_EQ(ch.value(t1 + 5.0f), 0.0f);
  }
}

TEST(Inertialization, FastApproachShortensTheDurationOrClampsTheVelocity) {
  // x0 = 1, v0 = -10 over 1 s would cross zero (v0 < -5 x0 / t1).
  const InertialChannel shortened = make_inertial_channel(1.0f, -10.0f, 1.0f, InertialOvershoot::kShortenDuration);
  EXPECT_FLOAT_EQ(shortened.duration_s, 0.5f);
  EXPECT_FLOAT_EQ(shortened.e, -10.0f);
  const InertialChannel clamped = make_inertial_channel(1.0f, -10.0f, 1.0f, InertialOvershoot::kClampVelocity);
  EXPECT_FLOAT_EQ(clamped.duration_s, 1.0f);
  EXPECT_FLOAT_EQ(clamped.e, -5.0f);
}

TEST(Inertialization, TheOffsetNeverCrossesZero) {
  for (const InertialOvershoot mode : {InertialOvershoot::kShortenDuration, InertialOvershoot::kClampVelocity}) {
    for (float v0 = -40.0f; v0 <= 40.0f; v0 += 0.5f) {
      const InertialChannel ch = make_inertial_channel(1.0f, v0, 0.5f, mode);
      for (int i = 0; i <= 1000; ++i) {
        const float t = ch.duration_s * static_cast<float>(i) / 1000.0f;
        ASSERT_GE(ch.value(t), -1e-5f) << "v0 " << v0 << " t " << t;
      }
    }
  }
}

struct Switch {
  static constexpr float kDt = 1.0f / 60.0f;
  static constexpr float kDuration = 0.3f;
  std::vector<Transform> source_prev = std::vector<Transform>(2), source = std::vector<Transform>(2),
                         target_prev = std::vector<Transform>(2), target = std::vector<Transform>(2);
  std::vector<InertialJoint> state = std::vector<InertialJoint>(2);
  Switch() {
    // Joint 0 moves at 2 m/s along x toward a target that moves at 1 m/s along y; joint 1 turns at
    // 1 rad/s about z, 0.5 rad away from a still target.
    source[0].translation = {0.2f, 0, 0};
    source_prev[0].translation = {0.2f - 2 * kDt, 0, 0};
    target[0].translation = {0, 0.1f, 0};
    target_prev[0].translation = {0, 0.1f - kDt, 0};
    source[1].rotation = axis_angle(0.5f, 0, 0, 1);
    source_prev[1].rotation = axis_angle(0.5f - kDt, 0, 0, 1);
    start_inertialization(source_prev, source, target_prev, target, kDt, kDuration, state);
  }
};

TEST(Inertialization, OutputStartsAtTheSourceWithTheSourceVelocity) {
  Switch s;
  std::vector<Transform> out(2);
  apply_inertialization(s.state, 0.0f, s.target, out);
  EXPECT_NEAR(glm::length(out[0].translation - s.source[0].translation), 0.0f, 1e-6f);
  EXPECT_NEAR(rotation_between(out[1].rotation, s.source[1].rotation), 0.0, 1e-6);
  // The target keeps moving after the switch (1 m/s along y); the output's velocity at the switch
  // is the source's: (2, 0, 0) m/s and 1 rad/s about z.
  const float h = 1e-3f;
  std::vector<Transform> moved_target = s.target;
  moved_target[0].translation.y += h;
  std::vector<Transform> later(2);
  apply_inertialization(s.state, h, moved_target, later);
  const glm::vec3 velocity = (later[0].translation - out[0].translation) / h;
  EXPECT_NEAR(velocity.x, 2.0f, 0.02f);
  EXPECT_NEAR(velocity.y, 0.0f, 0.02f);
  EXPECT_NEAR(rotation_between(later[1].rotation, out[1].rotation) / h, 1.0, 0.02);
  EXPECT_GT(later[1].rotation.z * out[1].rotation.w - later[1].rotation.w * out[1].rotation.z, 0.0f);  // still turning +z
}

TEST(Inertialization, OffsetIsExactlyZeroFromTheEndOfTheDuration) {
  Switch s;
  std::vector<Transform> out(2);
  for (const float t : {Switch::kDuration, Switch::kDuration + 0.01f, 10.0f}) {
    apply_inertialization(s.state, t, s.target, out);
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(out[j].translation, s.target[j].translation);
      EXPECT_EQ(out[j].rotation, s.target[j].rotation);
      EXPECT_EQ(out[j].scale, s.target[j].scale);
    }
  }
  // Just before the end the offset is tiny but not yet gone.
  apply_inertialization(s.state, Switch::kDuration - 0.01f, s.target, out);
  EXPECT_LT(glm::length(out[0].translation - s.target[0].translation), 1e-3f);
}

TEST(Inertialization, RotationOffsetIsProjectedOntoItsAxis) {
  Switch s;
  // Joint 1: x0 = 0.5 rad about +z, x_-1 = 0.5 - dt: v0 = 1 rad/s.
  EXPECT_NEAR(s.state[1].rotation.f, 0.5f, 1e-6f);
  EXPECT_NEAR(s.state[1].rotation.e, 1.0f, 1e-3f);
  EXPECT_NEAR(s.state[1].rotation.direction.z, 1.0f, 1e-6f);
  // Joint 0: offset (0.2, -0.1, 0), its velocity (2, -1, 0) projected on the offset's direction.
  const glm::vec3 dir = glm::normalize(glm::vec3(0.2f, -0.1f, 0));
  EXPECT_NEAR(s.state[0].translation.f, glm::length(glm::vec3(0.2f, -0.1f, 0)), 1e-6f);
  EXPECT_NEAR(s.state[0].translation.e, glm::dot(glm::vec3(2, -1, 0), dir), 1e-3f);
  EXPECT_EQ(s.state[0].rotation.duration_s, 0.0f);  // no rotation offset: an empty channel
}

}  // namespace
}  // namespace sinew
