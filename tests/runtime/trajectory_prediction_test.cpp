// Trajectory prediction (docs/motion-matching.md, "Trajectory prediction"): the spring-damper's
// closed form against hand-computed values and against a fine numerical integration of its
// differential equation, its exactness for any step (one step of t equals many small ones), the
// facing's shorter way round, the root history's interpolation and reach, and the checks.
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/runtime/trajectory_prediction.hpp"

namespace sinew {
namespace {

constexpr double kLn2 = 0.69314718055994530942;
constexpr double kPi = 3.14159265358979323846;

// A halflife of 2 ln 2 s gives y = 1.
TrajectorySprings unit_springs() {
  TrajectorySprings s;
  s.velocity_halflife_s = static_cast<float>(2.0 * kLn2);
  s.facing_halflife_s = static_cast<float>(2.0 * kLn2);
  return s;
}

TEST(TrajectoryPrediction, FromRestTowardsAVelocityByHand) {
  // y = 1, v0 = a0 = 0, vg = 100 along x: j0 = -100, j1 = -100, so at t = 1
  // v = 100 (1 - 2/e), a = 100/e, x = 100 (3/e - 1) (the integral of v).
  TrajectoryGoal goal;
  goal.velocity = {100.0f, 0.0f};
  const TrajectoryState s = predict_trajectory(TrajectoryState{}, goal, unit_springs(), 1.0);
  EXPECT_NEAR(s.velocity.x, 100.0 * (1.0 - 2.0 / std::exp(1.0)), 1e-4);
  EXPECT_NEAR(s.acceleration.x, 100.0 / std::exp(1.0), 1e-4);
  EXPECT_NEAR(s.position.x, 100.0 * (3.0 / std::exp(1.0) - 1.0), 1e-4);
  EXPECT_EQ(s.position.y, 0.0f);
  EXPECT_EQ(s.velocity.y, 0.0f);
  // Long after: the goal velocity, and the position lags a constant vg t by j0 / y + j1 / y^2 = -200.
  const TrajectoryState late = predict_trajectory(TrajectoryState{}, goal, unit_springs(), 40.0);
  EXPECT_NEAR(late.velocity.x, 100.0, 1e-3);
  EXPECT_NEAR(late.position.x, 100.0 * 40.0 - 200.0, 1e-2);
}

TEST(TrajectoryPrediction, HalflifeByHand) {
  // Standing still (vg = v0 = 0) with a0 = 0 nothing moves; a facing 1 rad off the goal with no
  // turn rate follows fg + e (j0 + y j0 t): at t = halflife, y t = 2 ln 2 and e = 1/4:
  // 0.25 (1 + 2 ln 2).
  TrajectorySprings springs;
  springs.facing_halflife_s = 0.5f;
  TrajectoryState s;
  s.facing_rad = 1.0f;
  const TrajectoryState out = predict_trajectory(s, TrajectoryGoal{}, springs, 0.5);
  EXPECT_NEAR(out.facing_rad, 0.25 * (1.0 + 2.0 * kLn2), 1e-6);
  EXPECT_EQ(out.position, glm::vec2(0.0f));
}

// The ODE the closed form solves, per axis: v' = a, a' = -y^2 (v - vg) - 2 y a, x' = v
// (critically damped: stiffness y^2, damping 2 y), integrated by RK4 in steps of 1e-4 s.
TEST(TrajectoryPrediction, ClosedFormEqualsTheIntegratedEquation) {
  TrajectorySprings springs;
  springs.velocity_halflife_s = 0.3f;
  const double y = 2.0 * kLn2 / 0.3;
  TrajectoryState s;
  s.position = {5.0f, -3.0f};
  s.velocity = {-40.0f, 120.0f};
  s.acceleration = {300.0f, -50.0f};
  TrajectoryGoal goal;
  goal.velocity = {250.0f, 20.0f};
  for (int axis = 0; axis < 2; ++axis) {
    double x = s.position[axis], v = s.velocity[axis], a = s.acceleration[axis];
    const double vg = goal.velocity[axis];
    auto f = [&](double vv, double aa, double out[3]) {
      out[0] = vv;
      out[1] = aa;
      out[2] = -y * y * (vv - vg) - 2.0 * y * aa;
    };
    const double h = 1e-4;
    for (int i = 0; i < 10000; ++i) {  // 1 s
      double k1[3], k2[3], k3[3], k4[3];
      f(v, a, k1);
      f(v + 0.5 * h * k1[1], a + 0.5 * h * k1[2], k2);
      f(v + 0.5 * h * k2[1], a + 0.5 * h * k2[2], k3);
      f(v + h * k3[1], a + h * k3[2], k4);
      x += h / 6.0 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
      v += h / 6.0 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
      a += h / 6.0 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
    }
    const TrajectoryState out = predict_trajectory(s, goal, springs, 1.0);
    EXPECT_NEAR(out.position[axis], x, 1e-3) << axis;
    EXPECT_NEAR(out.velocity[axis], v, 1e-3) << axis;
    EXPECT_NEAR(out.acceleration[axis], a, 1e-2) << axis;
  }
}

TEST(TrajectoryPrediction, OneStepEqualsManySteps) {
  TrajectorySprings springs;
  springs.velocity_halflife_s = 0.2f;
  springs.facing_halflife_s = 0.4f;
  TrajectoryState s;
  s.velocity = {30.0f, -10.0f};
  s.facing_rad = 0.3f;
  s.turn_rate_rad_s = 2.0f;
  TrajectoryGoal goal;
  goal.velocity = {-200.0f, 400.0f};
  goal.facing_rad = 2.5f;
  const TrajectoryState once = predict_trajectory(s, goal, springs, 0.75);
  TrajectoryState stepped = s;
  for (int i = 0; i < 45; ++i) stepped = predict_trajectory(stepped, goal, springs, 1.0 / 60.0);
  EXPECT_NEAR(stepped.position.x, once.position.x, 2e-3);
  EXPECT_NEAR(stepped.position.y, once.position.y, 2e-3);
  EXPECT_NEAR(stepped.velocity.x, once.velocity.x, 2e-3);
  EXPECT_NEAR(stepped.facing_rad, once.facing_rad, 1e-5);
  EXPECT_NEAR(stepped.turn_rate_rad_s, once.turn_rate_rad_s, 1e-4);
  // dt = 0 changes nothing.
  const TrajectoryState none = predict_trajectory(s, goal, springs, 0.0);
  EXPECT_EQ(none.position, s.position);
  EXPECT_EQ(none.velocity, s.velocity);
  EXPECT_FLOAT_EQ(none.facing_rad, s.facing_rad);
}

TEST(TrajectoryPrediction, FacingTurnsTheShorterWay) {
  // From 170 degrees to -170: 20 degrees through 180, never through 0.
  TrajectoryState s;
  s.facing_rad = static_cast<float>(170.0 * kPi / 180.0);
  TrajectoryGoal goal;
  goal.facing_rad = static_cast<float>(-170.0 * kPi / 180.0);
  for (double t = 0.05; t < 3.0; t += 0.05) {
    const double f = predict_trajectory(s, goal, unit_springs(), t).facing_rad;
    EXPECT_GT(std::abs(f), 169.9 * kPi / 180.0) << t;
  }
  EXPECT_NEAR(predict_trajectory(s, goal, unit_springs(), 30.0).facing_rad, goal.facing_rad, 1e-5);
  EXPECT_NEAR(wrap_angle_rad(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(-7.0), -7.0 + 2.0 * kPi, 1e-12);
}

TEST(TrajectoryPrediction, ChecksNameTheField) {
  TrajectoryGoal goal;
  goal.velocity.y = std::nanf("");
  ASSERT_TRUE(check_trajectory_goal(goal, "goal.").has_value());
  EXPECT_EQ(check_trajectory_goal(goal, "goal.")->message, "goal.velocity.z: not a finite number");
  goal = {};
  goal.facing_rad = INFINITY;
  EXPECT_EQ(check_trajectory_goal(goal, "")->message, "facing: not a finite number");
  EXPECT_FALSE(check_trajectory_goal(TrajectoryGoal{}, "").has_value());
  TrajectorySprings springs;
  springs.facing_halflife_s = 0.0f;
  ASSERT_TRUE(check_trajectory_springs(springs, "s.").has_value());
  EXPECT_NE(check_trajectory_springs(springs, "s.")->message.find("s.facing_halflife_s: halflife 0"), std::string::npos);
  springs = {};
  springs.velocity_halflife_s = std::nanf("");
  EXPECT_TRUE(check_trajectory_springs(springs, "").has_value());
}

TEST(RootHistory, InterpolatesAndClampsToItsReach) {
  RootHistory h(4, 0.1);  // 4 samples, one per 0.1 s
  h.reset(0.0, {{0.0f, 0.0f}, 0.0f});
  // Updates every 0.05 s, moving 1 unit along x per update and turning 0.1 rad.
  for (int i = 1; i <= 10; ++i) h.record(0.05 * i, {{static_cast<float>(i), 0.0f}, 0.1f * static_cast<float>(i)});
  // Stored: t = 0.2, 0.3, 0.4, 0.5 (every second update; the ring holds the newest 4), now 0.5.
  EXPECT_EQ(h.size(), 4u);
  EXPECT_FLOAT_EQ(h.at(0.5).position.x, 10.0f);
  EXPECT_FLOAT_EQ(h.at(0.45).position.x, 9.0f);   // between 0.4 (x 8) and 0.5 (x 10)
  EXPECT_FLOAT_EQ(h.at(0.25).position.x, 5.0f);   // between 0.2 (x 4) and 0.3 (x 6)
  EXPECT_NEAR(h.at(0.25).facing_rad, 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(h.at(0.1).position.x, 4.0f);    // before the oldest: the oldest
  EXPECT_FLOAT_EQ(h.at(9.0).position.x, 10.0f);   // the future reads now
  // Facing across +-pi interpolates the shorter way.
  RootHistory w(8, 0.1);
  w.reset(0.0, {{0.0f, 0.0f}, 3.0f});
  w.record(0.1, {{0.0f, 0.0f}, -3.0f});
  EXPECT_NEAR(std::cos(w.at(0.05).facing_rad), -1.0, 1e-6);  // pi (or -pi), not 0
}

}  // namespace
}  // namespace sinew
