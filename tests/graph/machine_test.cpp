// State machine rules with hand-computed weights. Clips A, B, C are ramps (test_rig.hpp): the
// root translation reads x = blended clip time, y = blended clip height (A 1, B 2, C 3).
#include <gtest/gtest.h>

#include <cmath>

#include "test_rig.hpp"

namespace sinew::graph::test {
namespace {

constexpr double kDt_s = 0.1;

// Machine "m" with states a, b, c playing clips A, B, C (loops), parameters go (bool),
// hit (trigger), speed (float).
GraphBuilder abc_builder() {
  GraphBuilder g;
  g.parameter("go", ParamType::kBool).parameter("hit", ParamType::kTrigger).parameter("speed", ParamType::kFloat);
  MachineDesc& m = g.machine("m");
  add_state(m, "a", clip_motion("A"));
  add_state(m, "b", clip_motion("B"));
  add_state(m, "c", clip_motion("C"));
  // Never fire; they only keep every state reachable for the validator. Checked last.
  for (const char* to : {"a", "b", "c"}) add_transition(m, "*", to, "false").priority = 100;
  g.root(machine_motion("m"));
  return g;
}

MachineDesc& machine_of(GraphBuilder& g) { return const_cast<MachineDesc&>(g.desc().machines[0]); }

void step(Instance& instance, int frames, double dt_s = kDt_s) {
  for (int i = 0; i < frames; ++i) instance.update(dt_s);
}

TEST(Machine, StartsInTheInitialStateAndPlaysItsClip) {
  GraphBuilder g = abc_builder();
  machine_of(g).initial = "b";
  add_transition(machine_of(g), "b", "a", "go");
  add_transition(machine_of(g), "a", "c", "go");
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  EXPECT_EQ(state_name(instance), "b");
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kNormal);
  step(instance, 3);
  const glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.3f, kPoseTolerance);
  EXPECT_NEAR(t.y, kHeightB, kPoseTolerance);
}

TEST(Machine, CrossfadeFromTheFrozenPoseAtTheSwitch) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go", 0.5);
  add_transition(machine_of(g), "b", "a", "!go", 0.5);
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 3);  // a at 0.3 s
  instance.set_bool(0, true);
  step(instance, 1);  // a advances to 0.4 s, then the switch
  EXPECT_EQ(state_name(instance), "b");
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kTransitioning);
  EXPECT_FLOAT_EQ(instance.machine(0).weight, 0.0f);
  glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.4f, kPoseTolerance);  // all snapshot: a at 0.4
  EXPECT_NEAR(t.y, kHeightA, kPoseTolerance);

  step(instance, 2);  // 0.2 s into a 0.5 s linear fade: weight of b = 0.4, b at 0.2 s
  EXPECT_NEAR(instance.machine(0).weight, 0.4f, 1e-6f);
  t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.6f * 0.4f + 0.4f * 0.2f, kPoseTolerance);  // a frozen at 0.4
  EXPECT_NEAR(t.y, 0.6f * kHeightA + 0.4f * kHeightB, kPoseTolerance);
  std::vector<float> weights(3);
  EXPECT_FLOAT_EQ(instance.clip_weights(weights), 0.0f);  // the snapshot is a's own pose
  EXPECT_NEAR(weights[0], 0.6f, 1e-6f);
  EXPECT_NEAR(weights[1], 0.4f, 1e-6f);
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.4, 1e-12);  // a's clock stopped at the switch

  step(instance, 3);  // 0.5 s: the fade completes
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kFinished);
  EXPECT_EQ(instance.machine(0).transition, kNoIndex);
  t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.5f, kPoseTolerance);
  EXPECT_NEAR(t.y, kHeightB, kPoseTolerance);
  step(instance, 1);
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kNormal);
}

TEST(Machine, SmoothstepCurve) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go", 1.0).curve = Curve::kSmoothstep;
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  instance.set_bool(0, true);
  step(instance, 1);  // fires at 0.1 s
  step(instance, 2);  // x = 0.2: 3x^2 - 2x^3 = 0.104
  EXPECT_NEAR(instance.machine(0).weight, 0.104f, 1e-6f);
  step(instance, 3);  // x = 0.5 -> 0.5
  EXPECT_NEAR(instance.machine(0).weight, 0.5f, 1e-6f);
  const glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.y, 0.5f * kHeightA + 0.5f * kHeightB, kPoseTolerance);
}

TEST(Machine, PlayingSourceKeepsAdvancingDuringTheFade) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go", 0.5).source = FadeSource::kPlay;
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 2);
  instance.set_bool(0, true);
  step(instance, 1);  // switch at 0.3 s
  step(instance, 2);  // a at 0.5, b at 0.2, weight 0.4
  const glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.6f * 0.5f + 0.4f * 0.2f, kPoseTolerance);
  std::vector<float> weights(3);
  EXPECT_FLOAT_EQ(instance.clip_weights(weights), 0.0f);
  EXPECT_NEAR(weights[0], 0.6f, 1e-6f);
  EXPECT_NEAR(weights[1], 0.4f, 1e-6f);
}

TEST(Machine, PriorityThenFileOrder) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go").priority = 1;
  add_transition(machine_of(g), "a", "c", "go").priority = 0;  // checked first
  add_transition(machine_of(g), "c", "a", "go");                // first in file order ...
  add_transition(machine_of(g), "c", "b", "go");                // ... beats this one
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  instance.set_bool(0, true);
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "c");
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "a");
}

TEST(Machine, ExitTimeGatesTheTransition) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "").exit_time = 0.75;
  add_transition(machine_of(g), "b", "a", "go");
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 7);  // a at 0.7 / 1.0
  EXPECT_EQ(state_name(instance), "a");
  step(instance, 1);  // 0.8 >= 0.75
  EXPECT_EQ(state_name(instance), "b");
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kFinished);  // a 0 s transition is a cut
  EXPECT_NEAR(instance.machine(0).state_time_s, 0.0, 1e-12);
}

TEST(Machine, ExitTimeOnALoopIsAPositionInTheCurrentCycle) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go").exit_time = 0.5;
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 12);  // a loops: 1.2 s = cycle position 0.2
  instance.set_bool(0, true);
  step(instance, 2);  // 0.4: still before the exit time
  EXPECT_EQ(state_name(instance), "a");
  step(instance, 1);  // 0.5 (within rounding): fires in the second cycle
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "b");
}

TEST(Machine, BackwardsOnceClipFinishesAtZero) {
  GraphBuilder g = abc_builder();
  machine_of(g).states[2].motion = clip_motion("C", PlayMode::kOnce, -1.0, kDurationC);
  add_transition(machine_of(g), "a", "c", "go");
  add_transition(machine_of(g), "c", "b", "finished");
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  instance.set_bool(0, true);
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "c");
  EXPECT_NEAR(root_translation(instance).x, kDurationC, kPoseTolerance);  // starts at its end
  step(instance, 2);
  EXPECT_NEAR(root_translation(instance).x, 0.3f, kPoseTolerance);
  step(instance, 3);  // reaches 0 after 0.5 s
  EXPECT_EQ(state_name(instance), "b");
}

TEST(Machine, AnyStateTransitionAndSelfTransitionRule) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go");
  add_transition(machine_of(g), "*", "c", "hit");
  add_transition(machine_of(g), "c", "a", "finished && !go");
  machine_of(g).states[2].motion.mode = PlayMode::kOnce;
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  instance.set_bool(0, true);
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "b");
  instance.fire(1);
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "c");  // from b through "*"
  EXPECT_EQ(instance.param(1), 0.0);     // consumed
  instance.fire(1);
  step(instance, 2);                      // not allowed to re-enter itself
  EXPECT_EQ(state_name(instance), "c");
  EXPECT_NEAR(instance.machine(0).state_time_s, 0.2, 1e-12);
  EXPECT_EQ(instance.param(1), 1.0);  // still set: no transition consumed it
}

TEST(Machine, AnyStateSelfTransitionWhenAllowed) {
  GraphBuilder g = abc_builder();
  TransitionDesc& t = add_transition(machine_of(g), "*", "a", "hit");
  t.allow_self = true;
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 5);
  instance.fire(1);
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "a");
  EXPECT_EQ(instance.machine(0).from, 0u);
  EXPECT_NEAR(instance.machine(0).state_time_s, 0.0, 1e-12);  // re-entered
  EXPECT_NEAR(root_translation(instance).x, 0.0f, kPoseTolerance);
}

TEST(Machine, ExplicitSelfTransitionRestartsTheState) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "a", "hit", 0.2);
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 5);
  instance.fire(1);
  step(instance, 1);  // snapshot a at 0.6, a restarts at 0
  step(instance, 1);  // weight 0.5: x = 0.5 * 0.6 + 0.5 * 0.1
  EXPECT_NEAR(root_translation(instance).x, 0.35f, kPoseTolerance);
}

TEST(Machine, TriggerIsConsumedOnlyByTheTransitionThatFires) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "hit && go");
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  instance.fire(1);
  step(instance, 2);
  EXPECT_EQ(state_name(instance), "a");
  EXPECT_EQ(instance.param(1), 1.0);  // waits, like a latch
  instance.set_bool(0, true);
  step(instance, 1);
  EXPECT_EQ(state_name(instance), "b");
  EXPECT_EQ(instance.param(1), 0.0);
}

TEST(Machine, InterruptionFadesFromTheBlendedPose) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go", 1.0);
  add_transition(machine_of(g), "b", "c", "hit", 0.5);
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 2);
  instance.set_bool(0, true);
  step(instance, 1);  // a -> b at a = 0.3
  step(instance, 5);  // weight 0.5, b at 0.5: blend x = 0.4, y = 1.5
  instance.fire(1);
  step(instance, 1);  // b at 0.6, weight 0.6: x = 0.4*0.3 + 0.6*0.6 = 0.48, y = 1.6 -> snapshot
  EXPECT_EQ(state_name(instance), "c");
  EXPECT_EQ(instance.machine(0).from, 1u);
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kTransitioning);
  glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.48f, kPoseTolerance);
  EXPECT_NEAR(t.y, 1.6f, kPoseTolerance);
  step(instance, 2);  // weight 0.4 of c at 0.2
  t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.6f * 0.48f + 0.4f * 0.2f, kPoseTolerance);
  EXPECT_NEAR(t.y, 0.6f * 1.6f + 0.4f * kHeightC, kPoseTolerance);
  std::vector<float> weights(3);
  EXPECT_NEAR(instance.clip_weights(weights), 0.6f, 1e-6f);
  EXPECT_NEAR(weights[2], 0.4f, 1e-6f);
}

TEST(Machine, NonInterruptibleTransitionRunsToTheEnd) {
  GraphBuilder g = abc_builder();
  add_transition(machine_of(g), "a", "b", "go", 0.5).interruptible = false;
  add_transition(machine_of(g), "b", "c", "hit", 0.5);
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  instance.set_bool(0, true);
  instance.fire(1);
  step(instance, 1);  // a -> b
  step(instance, 4);  // 0.4 s of 0.5: hit waits
  EXPECT_EQ(state_name(instance), "b");
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kTransitioning);
  step(instance, 1);  // fade completes, then b -> c fires in the same update
  EXPECT_EQ(state_name(instance), "c");
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kTransitioning);
}

TEST(Machine, NestedMachineRestartsOnEntryAndReportsFinished) {
  GraphBuilder g;
  g.parameter("go", ParamType::kBool).parameter("hit", ParamType::kTrigger);
  MachineDesc& inner = g.machine("inner");
  add_state(inner, "c", clip_motion("C", PlayMode::kOnce));
  add_state(inner, "b", clip_motion("B"));
  add_transition(inner, "c", "b", "go");
  MachineDesc& outer = g.machine("outer");
  add_state(outer, "a", clip_motion("A"));
  add_state(outer, "sub", machine_motion("inner"));
  add_transition(outer, "a", "sub", "hit");
  add_transition(outer, "sub", "a", "finished");  // inner's current state speaks for "sub"
  g.root(machine_motion("outer"));
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  const Definition& def = instance.definition();
  ASSERT_EQ(def.machines().size(), 2u);
  ASSERT_EQ(def.machines()[0].name, "outer");  // the root's machine comes first
  instance.fire(1);
  step(instance, 1);
  EXPECT_EQ(state_name(instance, 0), "sub");
  EXPECT_EQ(state_name(instance, 1), "c");
  step(instance, 5);  // C (0.5 s, once) finishes -> back to a
  EXPECT_EQ(state_name(instance, 0), "a");
  instance.set_bool(0, true);
  instance.fire(1);
  step(instance, 1);  // re-entering sub restarts inner at c, then inner takes c -> b next update
  EXPECT_EQ(state_name(instance, 0), "sub");
  EXPECT_EQ(state_name(instance, 1), "c");
  step(instance, 1);
  EXPECT_EQ(state_name(instance, 1), "b");
  EXPECT_NEAR(root_translation(instance).y, kHeightB, kPoseTolerance);
}

TEST(Machine, BlendByParameter) {
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat, 2.0);
  g.blend("ab", "speed", 1.0, 3.0, clip_motion("A"), clip_motion("B"));
  g.root(blend_motion("ab"));
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  step(instance, 3);
  glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.3f, kPoseTolerance);
  EXPECT_NEAR(t.y, 0.5f * kHeightA + 0.5f * kHeightB, kPoseTolerance);
  instance.set_number(0, 2.5);  // weight 0.75
  t = root_translation(instance);
  EXPECT_NEAR(t.y, 0.25f * kHeightA + 0.75f * kHeightB, kPoseTolerance);
  instance.set_number(0, 9.0);  // clamped to 1
  EXPECT_NEAR(root_translation(instance).y, kHeightB, kPoseTolerance);
}

// The same script at three frame rates: the switch happens in the frame that first reaches the
// condition, and the fade lasts duration_s whatever the step.
TEST(Machine, FrameRateIndependence) {
  for (const double fps : {30.0, 60.0, 144.0}) {
    GraphBuilder g = abc_builder();
    add_transition(machine_of(g), "a", "b", "state_time >= 0.5", 0.25);
    const Rig rig = make_rig();
    Instance instance(bind_or_die(g.desc(), rig));
    int start = -1;
    int end = -1;
    for (int frame = 1; frame <= static_cast<int>(fps); ++frame) {
      instance.update(1.0 / fps);
      const MachineStatus s = instance.machine(0).status;
      if (s == MachineStatus::kTransitioning && start < 0) start = frame;
      if (s == MachineStatus::kFinished) end = frame;
    }
    // One frame of slack either way (summed float steps land a hair before or after 0.5 s).
    const double frame_s = 1.0 / fps + 1e-9;
    EXPECT_NEAR(start / fps, 0.5, frame_s) << fps;
    EXPECT_NEAR((end - start) / fps, 0.25, frame_s) << fps;
  }
}

}  // namespace
}  // namespace sinew::graph::test
