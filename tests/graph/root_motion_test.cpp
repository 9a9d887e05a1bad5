// Root motion worked out by hand: deltas across loop wraps, backwards, ping-pong, through blends
// and crossfades, and the motion taken out of the pose.
#include <gtest/gtest.h>

#include "locomotion_rig.hpp"

namespace sinew::graph::test {
namespace {

constexpr float kTolerance = 2e-5f;

std::shared_ptr<const Binding> one_clip(const std::string& clip, PlayMode mode, double speed,
                                        RootMotionMode root_motion, const Rig& rig) {
  GraphBuilder g;
  g.root(clip_motion(clip, mode, speed));
  g.clip_settings(clip).root_motion = root_motion;
  return bind_or_die(g.desc(), rig);
}

TEST(RootMotion, ExactAcrossSeveralLoopWrapsInOneUpdate) {
  // The case: 1 m per 1 s cycle, speed 1.5, one update of 1.7 s: 2.55 m.
  const Rig rig = make_locomotion_rig();
  Instance instance(one_clip("Walk", PlayMode::kLoop, 1.5, RootMotionMode::kExtract, rig));
  instance.update(1.7);
  EXPECT_NEAR(instance.root_motion().translation.z, 2.55f, kTolerance);
  EXPECT_NEAR(instance.root_motion().translation.x, 0.0f, kTolerance);
  EXPECT_NEAR(instance.root_motion().translation.y, 0.0f, kTolerance);  // vertical stays in the pose
  EXPECT_NEAR(instance.root_motion().yaw_rad, 0.0f, kTolerance);
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.55, 1e-9);
  // Next update from mid-cycle: 0.55 -> 1.3 -> 0.3 (one wrap): 0.75 m.
  instance.update(0.5);
  EXPECT_NEAR(instance.root_motion().translation.z, 0.75f, kTolerance);
}

TEST(RootMotion, NegativeSpeedMovesBackwards) {
  const Rig rig = make_locomotion_rig();
  Instance instance(one_clip("Walk", PlayMode::kLoop, -1.5, RootMotionMode::kExtract, rig));
  instance.update(1.7);
  EXPECT_NEAR(instance.root_motion().translation.z, -2.55f, kTolerance);
}

TEST(RootMotion, PingPongRetracesItsPath) {
  const Rig rig = make_locomotion_rig();
  Instance instance(one_clip("Walk", PlayMode::kPingPong, 1.0, RootMotionMode::kExtract, rig));
  instance.update(1.5);  // 0 -> 1 -> 0.5 on the way back: net +0.5 m
  EXPECT_NEAR(instance.root_motion().translation.z, 0.5f, kTolerance);
  instance.update(1.0);  // 0.5 -> 0 -> 0.5: net 0
  EXPECT_NEAR(instance.root_motion().translation.z, 0.0f, kTolerance);
}

TEST(RootMotion, TurningClipComposesCyclesInTheCharactersSpace) {
  // Each cycle: 1 m forward while turning 90 degrees left. Two cycles from the start: the first
  // metre along +Z, the second along the turned +Z, i.e. +X: (1, 0, 1), and 180 degrees.
  const Rig rig = make_locomotion_rig();
  Instance instance(one_clip("Turn", PlayMode::kLoop, 1.0, RootMotionMode::kExtract, rig));
  instance.update(2.0);
  EXPECT_NEAR(instance.root_motion().translation.x, 1.0f, kTolerance);
  EXPECT_NEAR(instance.root_motion().translation.z, 1.0f, kTolerance);
  EXPECT_NEAR(std::fabs(instance.root_motion().yaw_rad), std::numbers::pi_v<float>, kTolerance);
  // The actor accumulates deltas in its own space: two updates of one cycle each give the same.
  Instance stepped(one_clip("Turn", PlayMode::kLoop, 1.0, RootMotionMode::kExtract, rig));
  ActorMotion actor;
  for (int i = 0; i < 2; ++i) {
    stepped.update(1.0);
    actor.apply(stepped.root_motion());
  }
  EXPECT_NEAR(actor.position.x, 1.0, 1e-5);
  EXPECT_NEAR(actor.position.z, 1.0, 1e-5);
  EXPECT_NEAR(actor.yaw_rad, std::numbers::pi, 1e-5);
}

TEST(RootMotion, ManySmallStepsSumToOneBigStep) {
  const Rig rig = make_locomotion_rig();
  Instance big(one_clip("Turn", PlayMode::kLoop, 1.0, RootMotionMode::kExtract, rig));
  Instance small(one_clip("Turn", PlayMode::kLoop, 1.0, RootMotionMode::kExtract, rig));
  big.update(2.3);
  ActorMotion by_one, by_many;
  by_one.apply(big.root_motion());
  for (int i = 0; i < 23; ++i) {
    small.update(0.1);
    by_many.apply(small.root_motion());
  }
  EXPECT_NEAR(by_many.position.x, by_one.position.x, 1e-4);
  EXPECT_NEAR(by_many.position.z, by_one.position.z, 1e-4);
  EXPECT_NEAR(wrap_angle(by_many.yaw_rad - by_one.yaw_rad), 0.0, 1e-5);
}

TEST(RootMotion, ExtractAndInPlaceTakeTheMotionOutOfThePose) {
  const Rig rig = make_locomotion_rig();
  for (const RootMotionMode mode : {RootMotionMode::kExtract, RootMotionMode::kInPlace}) {
    Instance instance(one_clip("Turn", PlayMode::kLoop, 1.0, mode, rig));
    instance.update(0.5);
    Transform pose[1];
    instance.evaluate(pose);
    EXPECT_NEAR(pose[0].translation.x, 0.0f, kTolerance);
    EXPECT_NEAR(pose[0].translation.y, 0.9f, kTolerance);  // vertical kept
    EXPECT_NEAR(pose[0].translation.z, 0.0f, kTolerance);
    EXPECT_NEAR(std::fabs(pose[0].rotation.w), 1.0f, kTolerance);  // yaw removed
    const float moved = mode == RootMotionMode::kExtract ? 0.5f : 0.0f;
    EXPECT_NEAR(instance.root_motion().translation.z, moved, 1e-3f);
  }
  Instance none(one_clip("Walk", PlayMode::kLoop, 1.0, RootMotionMode::kNone, rig));
  none.update(0.5);
  EXPECT_NEAR(root_translation(none).z, 0.5f, kTolerance);
  EXPECT_EQ(none.root_motion().translation.z, 0.0f);
}

TEST(RootMotion, ExtractVerticalAndKeepYaw) {
  Rig rig;
  rig.skeleton = std::move(Skeleton::create({kNoJoint}, {"root"}, {Transform{}})).value();
  ClipBuilder builder("Climb");
  const float times[] = {0.0f, 1.0f};
  const glm::vec3 positions[] = {{0.0f, 1.0f, 0.0f}, {0.0f, 3.0f, 2.0f}};
  builder.add_translation(0, Interpolation::kLinear, times, positions);
  rig.clips.push_back(std::move(std::move(builder).build(1)).value());
  GraphBuilder g;
  g.root(clip_motion("Climb"));
  ClipSettingsDesc& c = extract(g, "Climb");
  c.extract_vertical = true;
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.25);
  EXPECT_NEAR(instance.root_motion().translation.y, 0.5f, kTolerance);
  EXPECT_NEAR(instance.root_motion().translation.z, 0.5f, kTolerance);
  EXPECT_NEAR(root_translation(instance).y, 1.0f, kTolerance);  // the pose keeps its first height
}

TEST(RootMotion, BlendsByWeight) {
  // Walk 1 m/s and Run 2 m/s at weight 0.25 on Run: 1.25 m/s.
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("w", ParamType::kFloat, 0.25);
  g.blend("b", "w", 0.0, 1.0, clip_motion("Walk"), clip_motion("Run"));
  g.root(blend_motion("b"));
  extract(g, "Walk");
  extract(g, "Run");
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.4);
  EXPECT_NEAR(instance.root_motion().translation.z, 0.4f * 1.25f, kTolerance);
}

TEST(RootMotion, FrozenFadeSourceContributesNothing) {
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.parameter("go", ParamType::kBool);
  MachineDesc& m = g.machine("m");
  add_state(m, "walk", clip_motion("Walk"));
  add_state(m, "run", clip_motion("Run"));
  add_transition(m, "walk", "run", "go", 1.0);
  g.root(machine_motion("m"));
  extract(g, "Walk");
  extract(g, "Run");
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.3);
  EXPECT_NEAR(instance.root_motion().translation.z, 0.3f, kTolerance);
  instance.set_bool(0, true);
  instance.update(0.2);  // walk advances 0.2 s (weight 1), then the switch: run has not moved
  EXPECT_NEAR(instance.root_motion().translation.z, 0.2f, kTolerance);
  instance.update(0.5);  // fade weight 0.5: run moved 1 m, walk is a snapshot
  EXPECT_NEAR(instance.root_motion().translation.z, 0.5f * 1.0f, kTolerance);
  // A playing source keeps contributing by its weight.
  MachineDesc& pm = const_cast<MachineDesc&>(g.desc().machines[0]);
  pm.transitions[0].source = FadeSource::kPlay;
  Instance played(bind_or_die(g.desc(), rig));
  played.update(0.3);
  played.set_bool(0, true);
  played.update(0.2);
  played.update(0.5);  // 0.5 * 1 m (run) + 0.5 * 0.5 m (walk)
  EXPECT_NEAR(played.root_motion().translation.z, 0.75f, kTolerance);
}

TEST(RootMotion, BindErrorsNameTheField) {
  const Rig rig = make_locomotion_rig();
  GraphBuilder g;
  g.root(clip_motion("Walk"));
  extract(g, "Walk").root_joint = "pelvis";
  Result<Definition> def = compile(g.desc(), "loco.json");
  ASSERT_TRUE(def.ok());
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  Result<Binding> b = Binding::bind(shared, rig.skeleton, rig.clips);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().message, "loco.json: /clips/0/root_joint: the skeleton has no joint 'pelvis'");
  GraphBuilder unknown;
  unknown.root(clip_motion("Walk"));
  extract(unknown, "Wlak");
  Result<Definition> def2 = compile(unknown.desc(), "loco.json");
  ASSERT_TRUE(def2.ok());
  Result<Binding> b2 = Binding::bind(std::make_shared<const Definition>(std::move(def2).value()), rig.skeleton, rig.clips);
  ASSERT_FALSE(b2.ok());
  EXPECT_EQ(b2.error().message, "loco.json: /clips/0/clip: unknown clip 'Wlak'");
}

}  // namespace
}  // namespace sinew::graph::test
