#include "sinew/graph/player.hpp"

#include <gtest/gtest.h>

namespace sinew::graph {
namespace {

constexpr double kTimeTolerance_s = 1e-12;

TEST(Player, StartTimeIsClampedIntoTheClip) {
  Player p;
  p.reset(2.0, PlayMode::kLoop, 1.0, 0.5);
  EXPECT_DOUBLE_EQ(p.time_s(), 0.5);
  p.reset(2.0, PlayMode::kLoop, 1.0, 7.0);
  EXPECT_DOUBLE_EQ(p.time_s(), 2.0);
  EXPECT_DOUBLE_EQ(p.normalized_time(), 1.0);
}

TEST(Player, LoopWrapsAndCountsEachWrap) {
  Player p;
  p.reset(1.0, PlayMode::kLoop, 1.0, 0.0);
  PlayerEvents e = p.advance(0.75);
  EXPECT_EQ(e.looped, 0u);
  EXPECT_NEAR(p.time_s(), 0.75, kTimeTolerance_s);
  e = p.advance(0.5);
  EXPECT_EQ(e.looped, 1u);
  EXPECT_NEAR(p.time_s(), 0.25, kTimeTolerance_s);
  e = p.advance(2.0);  // two whole cycles in one step
  EXPECT_EQ(e.looped, 2u);
  EXPECT_NEAR(p.time_s(), 0.25, kTimeTolerance_s);
  EXPECT_EQ(p.loop_count(), 3u);
  EXPECT_FALSE(p.finished());
}

TEST(Player, SpeedScalesAndNegativeSpeedLoopsBackwards) {
  Player p;
  p.reset(1.0, PlayMode::kLoop, 2.0, 0.0);
  p.advance(0.25);
  EXPECT_NEAR(p.time_s(), 0.5, kTimeTolerance_s);
  p.reset(1.0, PlayMode::kLoop, -1.0, 0.25);
  const PlayerEvents e = p.advance(0.5);
  EXPECT_EQ(e.looped, 1u);
  EXPECT_NEAR(p.time_s(), 0.75, kTimeTolerance_s);
}

TEST(Player, OnceClampsAtTheEndAndReportsFinishedOnce) {
  Player p;
  p.reset(1.0, PlayMode::kOnce, 1.0, 0.0);
  EXPECT_FALSE(p.advance(0.9).finished);
  EXPECT_TRUE(p.advance(0.2).finished);
  EXPECT_TRUE(p.finished());
  EXPECT_DOUBLE_EQ(p.time_s(), 1.0);
  EXPECT_FALSE(p.advance(0.2).finished);  // reported once
  EXPECT_DOUBLE_EQ(p.time_s(), 1.0);
}

TEST(Player, OnceBackwardsFinishesAtZero) {
  Player p;
  p.reset(1.0, PlayMode::kOnce, -1.0, 1.0);
  EXPECT_FALSE(p.advance(0.5).finished);
  EXPECT_NEAR(p.time_s(), 0.5, kTimeTolerance_s);
  EXPECT_TRUE(p.advance(0.6).finished);
  EXPECT_DOUBLE_EQ(p.time_s(), 0.0);
}

TEST(Player, PingPongReflectsAtBothEnds) {
  Player p;
  p.reset(1.0, PlayMode::kPingPong, 1.0, 0.0);
  PlayerEvents e = p.advance(1.25);  // up to 1, back to 0.75
  EXPECT_EQ(e.looped, 1u);
  EXPECT_NEAR(p.time_s(), 0.75, kTimeTolerance_s);
  EXPECT_TRUE(p.reflected());
  e = p.advance(1.0);  // down to 0, up to 0.25
  EXPECT_EQ(e.looped, 1u);
  EXPECT_NEAR(p.time_s(), 0.25, kTimeTolerance_s);
  EXPECT_FALSE(p.reflected());
  e = p.advance(2.0);  // a whole period: two bounces, same place
  EXPECT_EQ(e.looped, 2u);
  EXPECT_NEAR(p.time_s(), 0.25, kTimeTolerance_s);
  EXPECT_EQ(p.loop_count(), 4u);
}

TEST(Player, EmptyClipStaysAtZero) {
  Player p;
  p.reset(0.0, PlayMode::kLoop, 1.0, 0.0);
  EXPECT_EQ(p.advance(1.0).looped, 0u);
  EXPECT_DOUBLE_EQ(p.time_s(), 0.0);
  p.reset(0.0, PlayMode::kOnce, 1.0, 0.0);
  EXPECT_TRUE(p.advance(0.1).finished);
}

TEST(Player, HugeStepSaturatesTheEventCount) {
  Player p;
  p.reset(1e-3, PlayMode::kLoop, 1.0, 0.0);
  const PlayerEvents e = p.advance(1e12);  // 1e15 wraps
  EXPECT_EQ(e.looped, 0xFFFFFFFFu);
  EXPECT_GE(p.time_s(), 0.0);
  EXPECT_LT(p.time_s(), 1e-3);
}

TEST(Player, ExtremeStepsKeepTheClockInsideTheClip) {
  // Issue 25: t - floor(t / d) * d at t = -2.5e47 left the clock near -2e31; fmod keeps it in
  // [0, d) exactly for every finite step, both ways, in loop and ping-pong.
  for (PlayMode mode : {PlayMode::kLoop, PlayMode::kPingPong}) {
    for (double speed : {-2.5e47, 2.5e47, -1e300, 1e300}) {
      Player p;
      p.reset(0.7, mode, speed, 0.3);
      for (int i = 0; i < 4; ++i) {
        p.advance(1.0 / 60.0);
        EXPECT_GE(p.time_s(), 0.0) << speed;
        EXPECT_LE(p.time_s(), 0.7) << speed;
      }
    }
  }
  // A step that is not finite (1e300 * 1e300) moves nothing.
  Player p;
  p.reset(1.0, PlayMode::kLoop, 1e300, 0.25);
  EXPECT_EQ(p.advance(1e300).looped, 0u);
  EXPECT_DOUBLE_EQ(p.time_s(), 0.25);
  // fmod is exact: 1e6 + 0.25 s on a 1 s loop lands on 0.5.
  p.reset(1.0, PlayMode::kLoop, 1.0, 0.25);
  p.advance(1e6 + 0.25);
  EXPECT_DOUBLE_EQ(p.time_s(), 0.5);
}

TEST(Player, LongPlayDoesNotDrift) {
  // An hour of 1/60 s steps on a 1 s loop: double time keeps the phase to well under a microsecond.
  Player p;
  p.reset(1.0, PlayMode::kLoop, 1.0, 0.0);
  for (int i = 0; i < 60 * 3600; ++i) p.advance(1.0 / 60.0);
  EXPECT_EQ(p.loop_count(), 3600u);
  const double phase = p.time_s() > 0.5 ? p.time_s() - 1.0 : p.time_s();
  EXPECT_NEAR(phase, 0.0, 1e-6);
}

}  // namespace
}  // namespace sinew::graph
