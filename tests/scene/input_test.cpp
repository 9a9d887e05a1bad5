// InputComponent: keys -> speed parameter (documented acceleration), run, brake, turn, triggers
// once per press, frame-rate independence; bind_input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "scene_rig.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/scene_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

// Speeds are piecewise linear in time; at key changes on frame boundaries they are exact up to
// rounding of the per-frame steps.
constexpr double kSpeedTolerance_mps = 1e-9;

struct Driven {
  Rig rig = make_rig();
  World world;
  Character c;

  explicit Driven(const InputMap& map = {}, bool strafes = false, bool velocity = false) {
    CharacterOptions options;
    options.input = map;
    Result<Character> spawned = spawn_character(world, "driven", rig.assets(), toggle_graph(strafes, velocity), options);
    if (!spawned) throw std::runtime_error(spawned.error().message);
    c = *spawned;
  }
  // Holds `keys` for `seconds` (a whole number of frames at `fps`).
  void hold(const InputState& keys, double seconds, int fps) {
    c.input->set_state(keys);
    const long frames = std::lround(seconds * fps);
    for (long f = 0; f < frames; ++f) world.tick(1.0 / fps);
  }
  double speed_param() const {
    const graph::Instance& instance = c.animation->instance();
    return instance.param(*instance.definition().find_parameter("speed"));
  }
  std::string state() const {
    const AnimationComponent& a = *c.animation;
    return std::string(a.machine_view(a.root_machine_index()).state);
  }
};

InputState forward(bool run = false) {
  InputState s;
  s.forward = true;
  s.run = run;
  return s;
}

TEST(InputMapping, ForwardReachesWalkSpeedAtTheDocumentedAcceleration) {
  const InputMap map;  // walk 1.5 m/s, acceleration 3 m/s²: walk speed after 0.5 s
  Driven d(map);
  d.hold(forward(), 0.25, 60);
  EXPECT_NEAR(d.speed_param(), 0.75, kSpeedTolerance_mps);
  EXPECT_NEAR(d.c.input->speed_mps(), 0.75, kSpeedTolerance_mps);
  EXPECT_DOUBLE_EQ(d.c.input->target_speed_mps(), map.walk_speed_mps);
  d.hold(forward(), 0.25, 60);
  EXPECT_NEAR(d.speed_param(), map.walk_speed_mps, kSpeedTolerance_mps);
  d.hold(forward(), 1.0, 60);  // stays at walk speed
  EXPECT_DOUBLE_EQ(d.speed_param(), map.walk_speed_mps);
  EXPECT_DOUBLE_EQ(d.c.scene->forward_speed_mps(), map.walk_speed_mps);
}

TEST(InputMapping, TravelPerSpeedScalesTheMotionNotTheParameter) {
  InputMap map;
  map.travel_per_speed = 2.0;
  Driven d(map);
  d.hold(forward(), 1.0, 60);
  EXPECT_DOUBLE_EQ(d.speed_param(), 1.5);
  EXPECT_DOUBLE_EQ(d.c.scene->forward_speed_mps(), 3.0);
}

TEST(InputMapping, ShiftReachesRunSpeedAboveTwo) {
  const InputMap map;
  Driven d(map);
  d.hold(forward(true), 0.5, 60);
  EXPECT_NEAR(d.speed_param(), 1.5, kSpeedTolerance_mps);
  d.hold(forward(true), 0.5, 60);
  EXPECT_NEAR(d.speed_param(), map.run_speed_mps, kSpeedTolerance_mps);
  EXPECT_GT(d.speed_param(), 2.0);
  // Letting Shift go slows down to walk at the deceleration (3 m/s²: 1.5 m/s in 0.5 s).
  d.hold(forward(false), 0.25, 60);
  EXPECT_NEAR(d.speed_param(), 3.0 - 0.75, kSpeedTolerance_mps);
  d.hold(forward(false), 0.5, 60);
  EXPECT_NEAR(d.speed_param(), 1.5, kSpeedTolerance_mps);
}

TEST(InputMapping, ReleaseDeceleratesAndBackBrakes) {
  InputMap map;
  map.deceleration_mps2 = 2.0;
  map.brake_mps2 = 6.0;
  Driven d(map);
  d.hold(forward(true), 1.0, 60);
  ASSERT_NEAR(d.speed_param(), 3.0, kSpeedTolerance_mps);
  d.hold(InputState{}, 0.5, 60);  // 2 m/s² for 0.5 s
  EXPECT_NEAR(d.speed_param(), 2.0, kSpeedTolerance_mps);
  InputState brake;
  brake.back = true;
  brake.forward = true;  // back wins
  d.hold(brake, 0.25, 60);  // 6 m/s² for 0.25 s
  EXPECT_NEAR(d.speed_param(), 0.5, kSpeedTolerance_mps);
  d.hold(brake, 0.25, 60);
  EXPECT_DOUBLE_EQ(d.speed_param(), 0.0);  // never below zero
}

TEST(InputMapping, LeftAndRightTurnAtTheTurnRate) {
  InputMap map;
  map.turn_rate_deg_per_s = 90.0;
  Driven d(map);
  InputState left;
  left.left = true;
  d.hold(left, 1.0, 60);
  // +Z turned a quarter left about +Y is +X.
  const glm::vec3 facing = d.c.scene->transform().rotation * glm::vec3(0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(facing.x, 1.0f, 1e-5f);
  EXPECT_NEAR(facing.z, 0.0f, 1e-5f);
  InputState both = left;
  both.right = true;
  d.hold(both, 0.5, 60);
  EXPECT_DOUBLE_EQ(d.c.input->yaw_rate_rad_per_s(), 0.0);
}

// A graph with a float "travel_angle" strafes: A / D (strafe_left / strafe_right) move at the walk
// speed and set the angle to +90 / -90, with forward +45 / -45; both cancel; back brakes and sets 0.
TEST(InputMapping, StrafeKeysMoveAndSetTheTravelAngleInAGraphThatHasOne) {
  Driven d(InputMap{}, true);
  EXPECT_EQ(d.c.input->map().travel_angle_parameter, "travel_angle");
  const graph::Instance& instance = d.c.animation->instance();
  const auto angle = [&] { return instance.param(*instance.definition().find_parameter("travel_angle")); };
  InputState keys;
  keys.strafe_left = true;
  d.hold(keys, 1.0, 60);
  EXPECT_DOUBLE_EQ(angle(), 90.0);
  EXPECT_DOUBLE_EQ(d.speed_param(), 1.5);
  keys.forward = true;
  d.hold(keys, 0.1, 60);
  EXPECT_DOUBLE_EQ(angle(), 45.0);
  keys = InputState{};
  keys.forward = true;
  keys.strafe_right = true;
  d.hold(keys, 0.1, 60);
  EXPECT_DOUBLE_EQ(angle(), -45.0);
  keys.forward = false;
  d.hold(keys, 0.1, 60);
  EXPECT_DOUBLE_EQ(angle(), -90.0);
  keys.strafe_left = true;  // both: no strafe, and nothing pressed forward: slowing down
  d.hold(keys, 0.1, 60);
  EXPECT_DOUBLE_EQ(angle(), 0.0);
  EXPECT_DOUBLE_EQ(d.c.input->target_speed_mps(), 0.0);
  // Without the parameter the strafe keys do nothing (A and D turn: the viewer maps them to left/right).
  Driven plain;
  InputState only;
  only.strafe_left = true;
  plain.hold(only, 0.5, 60);
  EXPECT_DOUBLE_EQ(plain.speed_param(), 0.0);
}

// A motion-matching graph's velocity keys are relative to the view: at view yaw y, W is
// (-sin y, 0, -cos y) (away from the eye), D (cos y, 0, -sin y), diagonals normalised, S and A
// their opposites, at the walk speed (the run speed with Shift), whatever the key held before.
TEST(InputMapping, VelocityKeysAreRelativeToTheViewsYaw) {
  InputMap map;
  map.velocity_parameter = "velocity";
  map.walk_speed_mps = 1.5;
  map.run_speed_mps = 3.5;
  Driven d(map, false, true);
  const graph::Instance& instance = d.c.animation->instance();
  const graph::ParamIndex velocity = *instance.definition().find_parameter("velocity");
  const double pi = 3.14159265358979323846;
  for (const double yaw_deg : {0.0, 30.0, 90.0, 180.0, -135.0}) {
    const double y = yaw_deg * pi / 180.0;
    const glm::dvec3 f(-std::sin(y), 0.0, -std::cos(y)), r(std::cos(y), 0.0, -std::sin(y));
    struct Case {
      bool w, a, s, dk, run;
      glm::dvec3 want;
    };
    const double h = 1.0 / std::sqrt(2.0);
    const Case cases[] = {{true, false, false, false, false, 1.5 * f},      {false, false, true, false, false, -1.5 * f},
                          {false, false, false, true, false, 1.5 * r},      {false, true, false, false, false, -1.5 * r},
                          {true, false, false, true, false, 1.5 * h * (f + r)}, {false, true, true, false, false, -1.5 * h * (f + r)},
                          {true, false, false, false, true, 3.5 * f},       {false, false, false, false, false, glm::dvec3(0.0)}};
    for (const Case& k : cases) {
      InputState keys;
      keys.forward = k.w;
      keys.left = k.a;
      keys.back = k.s;
      keys.right = k.dk;
      keys.run = k.run;
      keys.view_yaw_deg = yaw_deg;
      d.hold(keys, 1.0 / 60.0, 60);
      const glm::dvec3 v = instance.vec3(velocity);
      EXPECT_NEAR(v.x, k.want.x, 1e-12) << "yaw " << yaw_deg << " W" << k.w << " A" << k.a << " S" << k.s << " D" << k.dk;
      EXPECT_NEAR(v.y, 0.0, 0.0);
      EXPECT_NEAR(v.z, k.want.z, 1e-12) << "yaw " << yaw_deg << " W" << k.w << " A" << k.a << " S" << k.s << " D" << k.dk;
      EXPECT_EQ(d.c.input->yaw_rate_rad_per_s(), 0.0);  // A and D move, they do not turn
    }
  }
}

TEST(InputMapping, JumpFiresItsTriggerOncePerPress) {
  Driven d;
  ASSERT_EQ(d.state(), "a");
  InputState jump;
  jump.jump = true;
  d.hold(jump, 1.0, 60);  // held for 60 frames: one press
  EXPECT_EQ(d.state(), "b");
  EXPECT_EQ(d.c.input->jumps_fired(), 1u);
  d.hold(InputState{}, 1.0 / 60.0, 60);
  d.hold(jump, 1.0 / 60.0, 60);  // a one-frame tap
  EXPECT_EQ(d.state(), "a");
  d.hold(InputState{}, 1.0 / 60.0, 60);
  d.hold(jump, 2.0 / 60.0, 60);
  EXPECT_EQ(d.state(), "b");
  EXPECT_EQ(d.c.input->jumps_fired(), 3u);
}

TEST(InputMapping, ActionButtonsFireTheirTriggersOncePerPress) {
  InputMap map;
  map.jump_trigger.clear();
  map.action_triggers[1] = "jump";  // any trigger may sit on an action button
  Driven d(map);
  InputState action;
  action.action[1] = true;
  d.hold(action, 0.5, 60);
  EXPECT_EQ(d.state(), "b");
  action.jump = true;  // unmapped here
  d.hold(InputState{}, 0.1, 60);
  action.action[1] = false;
  d.hold(action, 0.1, 60);
  EXPECT_EQ(d.state(), "b");
}

TEST(InputMapping, FollowsTheParameterWhenAToolEditsIt) {
  Driven d;
  d.hold(forward(), 0.5, 60);
  graph::Instance& instance = d.c.animation->instance();
  instance.set_number(*instance.definition().find_parameter("speed"), 0.3);
  d.hold(forward(), 0.1, 60);  // from 0.3 at 3 m/s²
  EXPECT_NEAR(d.speed_param(), 0.6, kSpeedTolerance_mps);
}

// Speed at time t of the script below, from the documented rates (walk 1.5, run 3.0, 3 m/s² up
// and down): forward 0-1 s, forward + run 1-2 s, nothing 2-3 s, brake 3-3.5 s.
double scripted_speed(double t) {
  if (t <= 1.0) return std::min(1.5, 3.0 * t);
  if (t <= 2.0) return std::min(3.0, 1.5 + 3.0 * (t - 1.0));
  if (t <= 3.0) return std::max(0.0, 3.0 - 3.0 * (t - 2.0));
  return 0.0;
}

InputState scripted_keys(double t) {
  InputState s;
  if (t < 2.0) s.forward = true;
  if (t >= 1.0 && t < 2.0) s.run = true;
  if (t >= 3.0) s.back = true;
  return s;
}

TEST(InputMapping, FrameRateIndependent) {
  // Samples every 1/6 s: a whole number of frames at 30, 60 and 144 fps.
  constexpr double kSample_s = 1.0 / 6.0;
  constexpr int kSamples = 21;
  std::vector<double> distance_m;
  for (const int fps : {30, 60, 144}) {
    SCOPED_TRACE("fps " + std::to_string(fps));
    Driven d;
    const long frames_per_sample = std::lround(kSample_s * fps);
    long frame = 0;
    for (int s = 1; s <= kSamples; ++s) {
      for (long f = 0; f < frames_per_sample; ++f, ++frame) {
        d.c.input->set_state(scripted_keys(static_cast<double>(frame) / fps));
        d.world.tick(1.0 / fps);
      }
      const double t = s * kSample_s;
      EXPECT_NEAR(d.speed_param(), scripted_speed(t), kSpeedTolerance_mps) << "t = " << t;
    }
    distance_m.push_back(d.c.scene->transform().translation.z);
  }
  // The distance is integrated explicitly (speed of the frame times dt): within a frame's worth.
  const double one_frame_at_30_m = 3.0 / 30.0;
  EXPECT_NEAR(distance_m[0], distance_m[2], one_frame_at_30_m);
  EXPECT_NEAR(distance_m[1], distance_m[2], one_frame_at_30_m);
}

TEST(BindInput, ErrorsNameTheGraphAndTheParameter) {
  const auto def = toggle_graph();
  InputMap map;
  map.speed_parameter = "sped";
  Result<InputBinding> b = bind_input(*def, map);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().message, "test-graph: input: no float parameter 'sped'");

  map = {};
  map.jump_trigger = "speed";
  b = bind_input(*def, map);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().message, "test-graph: input: 'speed' is a float, not a trigger");

  map = {};
  map.acceleration_mps2 = -1.0;
  b = bind_input(*def, map);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().message, "test-graph: input: acceleration_mps2 must be finite and >= 0");

  map = {};
  map.speed_parameter.clear();
  map.jump_trigger.clear();
  b = bind_input(*def, map);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->speed, kNoParam);
  EXPECT_EQ(b->jump, kNoParam);
}

}  // namespace
}  // namespace sinew::scene::test
