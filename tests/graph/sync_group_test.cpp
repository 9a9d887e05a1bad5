// Named sync groups ("sync_group" on clip motions), worked out by hand from docs/graph-format.md,
// "Sync groups". Ramp clips (test_rig.hpp): A (1 s) puts the joint at (t, 1, 0), B (2 s) at
// (t, 2, 0); movers (locomotion_rig.hpp): Walk 1 m per 1 s, Run 4 m per 2 s.
#include <gtest/gtest.h>

#include <cmath>

#include "locomotion_rig.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::graph::test {
namespace {

MotionDesc grouped(std::string clip, std::string group, double start_time_s = 0.0) {
  MotionDesc m = clip_motion(std::move(clip), PlayMode::kLoop, 1.0, start_time_s);
  m.sync_group = std::move(group);
  return m;
}

// Blend "ab" of A and B by `w` (the weight of B), both in group "g".
GraphBuilder blend_builder(double a_start_s = 0.0, double b_start_s = 0.0) {
  GraphBuilder g;
  g.parameter("w", ParamType::kFloat);
  g.blend("ab", "w", 0.0, 1.0, grouped("A", "g", a_start_s), grouped("B", "g", b_start_s));
  g.root(blend_motion("ab"));
  return g;
}

TEST(SyncGroup, OnePhaseAtTheWeightBlendedCycleLength) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(blend_builder().desc(), rig));
  ASSERT_EQ(instance.definition().sync_groups().size(), 1u);
  instance.set_number(0, 0.25);
  // T = 0.75 * 1 s + 0.25 * 2 s = 1.25 s; 0.5 s advances the phase by 0.4.
  instance.update(0.5);
  const SyncGroupRuntime& g = instance.sync_group(0);
  EXPECT_NEAR(g.phase, 0.4, 1e-12);
  EXPECT_NEAR(g.cycle_s, 1.25, 1e-12);
  EXPECT_EQ(g.leader, 0u);  // A, weight 0.75
  EXPECT_EQ(g.members, 2u);
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.4, 1e-12);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 0.8, 1e-12);
  glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.75f * 0.4f + 0.25f * 0.8f, kPoseTolerance);
  EXPECT_NEAR(t.y, 1.25f, kPoseTolerance);
  // Two more: 1.2 -> one wrap, phase 0.2 (A 0.2 s, B 0.4 s).
  instance.update(0.5);
  instance.update(0.5);
  EXPECT_NEAR(instance.sync_group(0).phase, 0.2, 1e-12);
  EXPECT_EQ(instance.sync_group(0).cycles, 1);
  EXPECT_EQ(instance.clip(0).events.looped, 1u);
  EXPECT_EQ(instance.clip(1).events.looped, 1u);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 0.4, 1e-12);
}

TEST(SyncGroup, AStartingGroupTakesItsLeadersTime) {
  const Rig rig = make_rig();
  {  // A leads (w = 0.25) from 0.3 s: B jumps to 0.3 of its cycle, 0.6 s, then both advance.
    Instance instance(bind_or_die(blend_builder(0.3, 0.0).desc(), rig));
    instance.set_number(0, 0.25);
    instance.update(0.125);  // T = 1.25 s: + 0.1
    EXPECT_NEAR(instance.sync_group(0).phase_before, 0.3, 1e-12);
    EXPECT_NEAR(instance.clip(0).player.time_s(), 0.4, 1e-12);
    EXPECT_NEAR(instance.clip(1).player.time_s(), 0.8, 1e-12);
  }
  {  // B leads (w = 0.75) from 0: A's 0.3 s start gives way to phase 0.
    Instance instance(bind_or_die(blend_builder(0.3, 0.0).desc(), rig));
    instance.set_number(0, 0.75);
    instance.update(0.175);  // T = 0.25 + 1.5 = 1.75 s: + 0.1
    EXPECT_EQ(instance.sync_group(0).leader, 1u);
    EXPECT_NEAR(instance.clip(0).player.time_s(), 0.1, 1e-12);
    EXPECT_NEAR(instance.clip(1).player.time_s(), 0.2, 1e-12);
  }
}

TEST(SyncGroup, AZeroWeightClipKeepsItsOwnClockAndJoinsAtTheGroupPhase) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(blend_builder().desc(), rig));
  instance.set_number(0, 0.0);  // B has no weight: not a member, it plays on its own
  instance.update(0.25);
  instance.update(0.25);
  EXPECT_EQ(instance.sync_group(0).members, 1u);
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.5, 1e-12);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 0.5, 1e-12);
  instance.set_number(0, 0.5);  // B joins: jumps to phase 0.5 (1.0 s), then T = 1.5 s
  instance.update(0.3);
  EXPECT_NEAR(instance.sync_group(0).phase, 0.7, 1e-12);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 1.4, 1e-12);
}

TEST(SyncGroup, StatesOfAPlayingCrossfadeStayInPhase) {
  GraphBuilder g;
  g.parameter("go", ParamType::kBool);
  MachineDesc& m = g.machine("m");
  add_state(m, "a", grouped("A", "feet"));
  add_state(m, "b", grouped("B", "feet"));
  add_transition(m, "a", "b", "go", 1.0).source = FadeSource::kPlay;
  add_transition(m, "b", "a", "!go", 1.0);
  g.root(machine_motion("m"));
  const Rig rig = make_rig();
  Instance instance(bind_or_die(g.desc(), rig));
  for (int i = 0; i < 3; ++i) instance.update(0.1);  // A alone: phase 0.3
  instance.set_bool(0, true);
  instance.update(0.1);  // A to 0.4, then the switch: b entered at 0, weight 0
  EXPECT_NEAR(instance.sync_group(0).phase, 0.4, 1e-12);
  // Fade weight 0.1: B (0.1) and A (0.9) play; T = 0.9 + 0.2 = 1.1 s; A leads.
  // (Weights are floats: 0.1f, so 1e-7 here.)
  instance.update(0.1);
  const double phase = 0.4 + 0.1 / 1.1;
  EXPECT_NEAR(instance.sync_group(0).phase, phase, 1e-7);
  EXPECT_EQ(instance.sync_group(0).leader, 0u);
  EXPECT_NEAR(instance.clip(0).player.time_s(), phase, 1e-7);
  EXPECT_NEAR(instance.clip(1).player.time_s(), 2.0 * phase, 2e-7);
  const glm::vec3 t = root_translation(instance);
  EXPECT_NEAR(t.x, 0.9 * phase + 0.1 * 2.0 * phase, kPoseTolerance);
  EXPECT_NEAR(t.y, 0.9f * 1.0f + 0.1f * 2.0f, kPoseTolerance);
}

TEST(SyncGroup, RootMotionAcrossWrapsFollowsTheGroup) {
  // Walk and Run half and half: T = 1.5 s, 2.5 m per cycle (0.5 x 1 m + 0.5 x 4 m).
  const Rig rig = make_locomotion_rig();
  for (const double dt : {0.3, 3.0}) {
    GraphBuilder g;
    g.parameter("w", ParamType::kFloat, 0.5);
    g.blend("wr", "w", 0.0, 1.0, grouped("Walk", "loco"), grouped("Run", "loco"));
    g.root(blend_motion("wr"));
    extract(g, "Walk");
    extract(g, "Run");
    Instance instance(bind_or_die(g.desc(), rig));
    double z = 0.0;
    for (double t = 0.0; t < 3.0 - 1e-9; t += dt) {
      instance.update(dt);
      z += instance.root_motion().translation.z;
    }
    EXPECT_NEAR(z, 5.0, 1e-5) << "dt " << dt;  // two cycles
  }
}

std::string load_error(const std::string& state) {
  const std::string text = R"({"format":"sinew-graph","version":2,"parameters":[],
    "machines":[{"name":"m","states":[)" + state + R"(]}],"root":{"machine":"m"}})";
  Result<GraphDesc> desc = parse_graph_json(text, "g.json");
  if (!desc.ok()) return desc.error().message;
  Result<Definition> def = compile(*desc, "g.json");
  return def.ok() ? std::string("OK") : def.error().message;
}

TEST(SyncGroup, FileFieldAndItsErrors) {
  EXPECT_EQ(load_error(R"({"name":"a","clip":"A","sync_group":"g"})"), "OK");
  EXPECT_NE(load_error(R"({"name":"a","clip":"A","mode":"once","sync_group":"g"})")
                .find("/machines/0/states/0/sync_group: the clips of a sync group loop"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"name":"a","clip":"A","speed":0,"sync_group":"g"})").find("non-zero speed"), std::string::npos);
  EXPECT_NE(load_error(R"({"name":"a","machine":"m","sync_group":"g"})").find("/machines/0/states/0/sync_group: 'sync_group' applies to clips only"),
            std::string::npos);
  const std::string v1 = R"({"format":"sinew-graph","version":1,"parameters":[],
    "machines":[{"name":"m","states":[{"name":"a","clip":"A","sync_group":"g"}]}],"root":{"machine":"m"}})";
  Result<GraphDesc> desc = parse_graph_json(v1, "g.json");
  ASSERT_FALSE(desc.ok());
  EXPECT_NE(desc.error().message.find("needs \"version\": 2"), std::string::npos);
}

}  // namespace
}  // namespace sinew::graph::test
