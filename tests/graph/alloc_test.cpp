// Proves that update + evaluate never allocate, by counting global operator new in this binary.
#include <gtest/gtest.h>

#include <cmath>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "sinew/runtime/pose_ops.hpp"
#include "layer_rig.hpp"
#include "ik_rig.hpp"
#include "locomotion_rig.hpp"
#include "test_rig.hpp"

#include "count_allocations.hpp"

using sinew::test::g_allocations;

namespace sinew::graph::test {
namespace {

TEST(GraphAllocation, NoAllocationPerFrameAndOneBlockPerInstance) {
  // A graph using every node kind, interruption, both fade sources and an inertialized transition.
  GraphBuilder g;
  g.parameter("speed", ParamType::kFloat).parameter("hit", ParamType::kTrigger);
  g.blend("ab", "speed", 0.0, 2.0, clip_motion("A"), clip_motion("B"));
  MachineDesc& inner = g.machine("inner");
  add_state(inner, "c", clip_motion("C", PlayMode::kPingPong));
  add_state(inner, "a", clip_motion("A", PlayMode::kOnce));
  add_transition(inner, "c", "a", "state_time > 0.3", 0.2).source = FadeSource::kPlay;
  add_transition(inner, "a", "c", "finished", 0.2);
  MachineDesc& m = g.machine("m");
  add_state(m, "move", blend_motion("ab"));
  add_state(m, "sub", machine_motion("inner"));
  add_transition(m, "move", "sub", "hit", 0.3);
  add_transition(m, "sub", "move", "hit", 0.3).blend = TransitionBlend::kInertialize;
  g.root(machine_motion("m"));
  g.clip_settings("A").events = {{"a", 0.25, std::nullopt}, {"a_end", 1.0, 0.0}};
  g.clip_settings("C").events = {{"c", 0.0, std::nullopt}, {"c_mid", 0.3, 0.1}};
  const Rig rig = make_rig();
  const auto binding = bind_or_die(g.desc(), rig);
  ASSERT_NE(binding, nullptr);
  ASSERT_EQ(binding->definition().inertial_machine_count(), 1u);

  const long before_create = g_allocations.load();
  Instance instance(binding);
  const long creation = g_allocations.load() - before_create;
  // One block, plus the caches vector and each clip node's SamplingCache cursors.
  EXPECT_EQ(creation, 1);  // the instance's block, cursors included

  std::vector<Transform> local(rig.skeleton.joint_count());
  std::vector<glm::mat4> model(rig.skeleton.joint_count());
  std::size_t events = 0;
  const long before_frames = g_allocations.load();
  for (int frame = 0; frame < 2000; ++frame) {
    instance.set_number(0, (frame % 300) / 100.0);
    if (frame % 37 == 0) instance.fire(1);
    instance.update(1.0 / 60.0);
    events += instance.events().size();
    instance.evaluate(local);
    local_to_model(rig.skeleton.parents(), local, model);
  }
  EXPECT_EQ(g_allocations.load() - before_frames, 0);
  EXPECT_GT(events, 50u);  // events fired all along
}

TEST(GraphAllocation, BlendSpacesSyncAndRootMotionAllocateNothingPerFrame) {
  GraphBuilder g;
  g.parameter("x", ParamType::kFloat).parameter("y", ParamType::kFloat).parameter("go", ParamType::kBool);
  BlendSpaceDesc& line = g.blend_space("line", {"x"});
  add_sample(line, clip_motion("Walk"), {0.0});
  add_sample(line, clip_motion("Run"), {1.0});
  add_sample(line, clip_motion("Sprint"), {2.0});
  line.smoothing_s = 0.2;
  BlendSpaceDesc& plane = g.blend_space("plane", {"x", "y"});
  add_sample(plane, clip_motion("Walk"), {0.0, 0.0});
  add_sample(plane, clip_motion("Run"), {2.0, 0.0});
  add_sample(plane, clip_motion("Turn"), {0.0, 2.0});
  add_sample(plane, clip_motion("Sprint"), {2.0, 2.0});
  MotionDesc walk = clip_motion("Walk"), run = clip_motion("Run");
  walk.sync_group = run.sync_group = "feet";  // a named sync group across a blend's inputs
  g.blend("grouped", "x", 0.0, 2.0, walk, run);
  MachineDesc& m = g.machine("m");
  add_state(m, "line", blend_space_motion("line"));
  add_state(m, "plane", blend_space_motion("plane"));
  add_state(m, "grouped", blend_motion("grouped"));
  add_transition(m, "line", "plane", "go", 0.3).sync = true;
  add_transition(m, "plane", "grouped", "go && state_time > 1", 0.3).source = FadeSource::kPlay;
  add_transition(m, "grouped", "line", "!go", 0.3);
  add_transition(m, "plane", "line", "!go", 0.3).source = FadeSource::kPlay;
  g.root(machine_motion("m"));
  for (const char* clip : {"Walk", "Run", "Sprint", "Turn"}) {
    ClipSettingsDesc& c = extract(g, clip);
    c.markers = {{"L", 0.05}, {"R", 0.3}};
    c.events = {{"step_l", 0.05, std::nullopt}, {"step_r", 0.3, 0.0}};
  }
  const Rig rig = make_locomotion_rig();
  const auto binding = bind_or_die(g.desc(), rig);
  const long before_create = g_allocations.load();
  Instance instance(binding);
  EXPECT_EQ(g_allocations.load() - before_create, 1);
  std::vector<Transform> local(rig.skeleton.joint_count());
  ActorMotion actor;
  std::size_t events = 0;
  const long before_frames = g_allocations.load();
  for (int frame = 0; frame < 2000; ++frame) {
    instance.set_number(0, (frame % 300) / 100.0 - 0.5);
    instance.set_number(1, (frame % 170) / 60.0 - 0.3);
    instance.set_bool(2, (frame / 97) % 2 == 1);
    instance.update(1.0 / 60.0);
    events += instance.events().size();
    actor.apply(instance.root_motion());
    instance.evaluate(local);
  }
  EXPECT_EQ(g_allocations.load() - before_frames, 0);
  EXPECT_GT(std::hypot(actor.position.x, actor.position.z), 1.0);  // it went somewhere (Turn turns it)
  EXPECT_GT(events, 50u);
}

TEST(GraphAllocation, LayersAndAdditivesAllocateNothingPerFrame) {
  // Two layers (local and model space, one taking root motion) and two additives (local and model
  // space, one masked) inside a machine whose fades blend them.
  GraphBuilder g;
  g.parameter("wave", ParamType::kFloat).parameter("nod", ParamType::kFloat).parameter("go", ParamType::kBool);
  g.mask("upper", "spine", 2);
  g.clip_settings("Walk").root_motion = RootMotionMode::kExtract;
  LayerDesc& l = g.layer("ww", clip_motion("Walk"));
  add_layer(l, clip_motion("Wave"), weight_parameter("wave"), LayerSpace::kModel).mask = named_mask("upper");
  LayerEntryDesc& second = add_layer(l, clip_motion("Walk", PlayMode::kPingPong), weight_value(0.5));
  second.root_motion = true;
  AdditiveDesc& local = g.additive("nod", layer_motion("ww"), clip_motion("Nod"), weight_parameter("nod"));
  local.mask = named_mask("upper");
  AdditiveDesc& model = g.additive("nod_model", additive_motion("nod"), clip_motion("Nod", PlayMode::kPingPong),
                                   weight_value(1.5));
  model.rotation_space = LayerSpace::kModel;
  model.reference.kind = AdditiveReferenceDesc::Kind::kClipFrame;
  model.reference.clip = "Ref";
  MachineDesc& m = g.machine("m");
  add_state(m, "all", additive_motion("nod_model"));
  add_state(m, "walk", clip_motion("Walk"));
  add_transition(m, "all", "walk", "go", 0.3).source = FadeSource::kPlay;
  add_transition(m, "walk", "all", "!go", 0.3);
  g.root(machine_motion("m"));
  const Rig rig = make_body_rig();
  const auto binding = bind_or_die(g.desc(), rig);
  const long before_create = g_allocations.load();
  Instance instance(binding);
  EXPECT_EQ(g_allocations.load() - before_create, 1);
  std::vector<Transform> local_pose(rig.skeleton.joint_count());
  const long before_frames = g_allocations.load();
  for (int frame = 0; frame < 2000; ++frame) {
    instance.set_number(0, (frame % 300) / 150.0 - 0.5);
    instance.set_number(1, (frame % 170) / 50.0 - 1.0);
    instance.set_bool(2, (frame / 97) % 2 == 1);
    instance.update(1.0 / 60.0);
    instance.evaluate(local_pose);
  }
  EXPECT_EQ(g_allocations.load() - before_frames, 0);
}

TEST(GraphAllocation, IkNodesAllocateNothingPerFrame) {
  // Two-bone IK over aim over foot placement over a blend, every target a vec3 parameter (the arm
  // last: the pelvis and spine turns before it move the shoulder).
  GraphBuilder g;
  g.parameter("sway", ParamType::kFloat).parameter("w", ParamType::kFloat, 1.0);
  g.vec3_parameter("hand", {0.5, 1.4, 0.2}).vec3_parameter("look", {0.5, 2.0, 2.0});
  g.vec3_parameter("ground", {0.0, -0.05, 0.0}).vec3_parameter("normal", {-0.2, 1.0, 0.0});
  g.blend("stand_sway", "sway", 0.0, 1.0, clip_motion("Stand"), clip_motion("Sway"));
  TwoBoneIkDesc& arm = g.two_bone_ik("reach", ik_motion(MotionDesc::Kind::kAim, "look_at"));
  arm.root = "shoulder";
  arm.mid = "elbow";
  arm.end = "wrist";
  arm.target.parameter = "hand";
  arm.pole.value = {0.3, 1.6, -1.0};
  arm.weight.parameter = "w";
  AimDesc& aim = g.aim("look_at", ik_motion(MotionDesc::Kind::kFootPlacement, "feet"));
  aim.chain = {"spine", "neck", "head"};
  aim.shares = {1.0, 1.0, 2.0};
  aim.target.parameter = "look";
  aim.max_angle_deg = 50.0;
  FootPlacementDesc& feet = g.foot_placement("feet", blend_motion("stand_sway"));
  feet.pelvis = "pelvis";
  for (const char* side : {"L", "R"}) {
    FootLegDesc& leg = feet.legs.emplace_back();
    leg.hip = std::string("hip.") + side;
    leg.knee = std::string("knee.") + side;
    leg.ankle = std::string("ankle.") + side;
    leg.ankle_height = 0.1;
    leg.ground_point.parameter = "ground";
    leg.ground_normal.parameter = "normal";
  }
  g.root(ik_motion(MotionDesc::Kind::kTwoBoneIk, "reach"));
  const ikrig::IkRig rig = ikrig::make_ik_rig();
  Result<Definition> def = compile(g.desc(), "ik");
  ASSERT_TRUE(def.ok()) << def.error().message;
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  Result<Binding> bound = Binding::bind(shared, rig.skeleton, rig.clips);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const auto binding = std::make_shared<const Binding>(std::move(bound).value());
  const long before_create = g_allocations.load();
  Instance instance(binding);
  EXPECT_EQ(g_allocations.load() - before_create, 1);
  std::vector<Transform> local(rig.skeleton.joint_count());
  const long before_frames = g_allocations.load();
  for (int frame = 0; frame < 2000; ++frame) {
    instance.set_number(0, (frame % 120) / 120.0);
    instance.set_number(1, (frame % 50) / 40.0);
    instance.set_vec3(2, glm::dvec3(0.4 + 0.1 * std::sin(frame * 0.05), 1.4, 0.2));
    instance.set_vec3(3, glm::dvec3(2.0 * std::cos(frame * 0.02), 2.0, 2.0 * std::sin(frame * 0.02)));
    instance.update(1.0 / 60.0);
    instance.evaluate(local);
  }
  EXPECT_EQ(g_allocations.load() - before_frames, 0);
  const auto model = ikrig::model_pose(instance);
  EXPECT_LT(glm::length(ikrig::position(model, ikrig::kWrist) - glm::vec3(instance.vec3(2))), 1e-3f);  // it reached
}

}  // namespace
}  // namespace sinew::graph::test
