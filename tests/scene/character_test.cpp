// spawn_character and the animation / skeletal mesh components on the code-built rig.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "scene_rig.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skin.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

void expect_same_matrices(std::span<const glm::mat4> a, std::span<const glm::mat4> b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) EXPECT_EQ(a[i][c][r], b[i][c][r]) << "matrix " << i;
    }
  }
}

TEST(SpawnCharacter, ErrorsSpawnNothing) {
  const Rig rig = make_rig();
  World world;
  graph::GraphBuilder g;
  g.parameter("speed", graph::ParamType::kFloat).parameter("jump", graph::ParamType::kTrigger);
  graph::MachineDesc& m = g.machine("m");
  graph::add_state(m, "a", graph::clip_motion("Missing"));
  g.root(graph::machine_motion("m"));
  Result<Character> c = spawn_character(world, "x", rig.assets(), compile_or_throw(g.desc()));
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("unknown clip 'Missing'"), std::string::npos) << c.error().message;
  EXPECT_EQ(world.actor_count(), 0u);

  CharacterOptions options;
  options.input.speed_parameter = "velocity";
  c = spawn_character(world, "x", rig.assets(), toggle_graph(), options);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, "test-graph: input: no float parameter 'velocity'");
  EXPECT_EQ(world.actor_count(), 0u);

  c = spawn_character(world, "x", CharacterAssets{}, toggle_graph());
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, "spawn_character 'x': no skeleton");
}

TEST(AnimationComponent, RestPoseBeforeTheFirstTick) {
  const Rig rig = make_rig();
  World world;
  Result<Character> c = spawn_character(world, "c", rig.assets(), toggle_graph());
  ASSERT_TRUE(c.ok()) << c.error().message;
  std::vector<glm::mat4> rest(rig.skeleton.joint_count());
  local_to_model(rig.skeleton.parents(), rig.skeleton.rest_local(), rest);
  expect_same_matrices(c->animation->model_pose(), rest);
  // Inverse binds are the rest pose's inverses: the palette starts as identities.
  for (const glm::mat4& m : c->mesh->palette(0)) EXPECT_EQ(m, glm::mat4(1.0f));
}

TEST(AnimationComponent, PosesAndPalettesEqualTheRuntimePipelineOnTheGraphsPose) {
  const Rig rig = make_rig();
  World world;
  const auto def = toggle_graph();
  Result<Character> c = spawn_character(world, "c", rig.assets(), def);
  ASSERT_TRUE(c.ok()) << c.error().message;

  // An independent instance of the same graph, driven with the parameters the input wrote.
  auto binding = graph::Binding::bind(def, rig.skeleton, rig.clips);
  ASSERT_TRUE(binding.ok());
  graph::Instance reference(std::make_shared<const graph::Binding>(std::move(binding).value()));
  std::vector<Transform> local(rig.skeleton.joint_count());
  std::vector<glm::mat4> model(rig.skeleton.joint_count());
  std::vector<glm::mat4> palette(rig.skins[0].joints.size());
  const graph::ParamIndex speed = *def->find_parameter("speed");
  const graph::ParamIndex jump = *def->find_parameter("jump");

  constexpr double kDt_s = 1.0 / 60.0;
  std::size_t jumps = 0;
  for (int frame = 0; frame < 300; ++frame) {
    InputState keys;
    keys.forward = frame < 200;
    keys.jump = frame % 70 < 3;
    c->input->set_state(keys);
    world.tick(kDt_s);

    reference.set_number(speed, c->input->speed_mps());
    if (c->input->jumps_fired() != jumps) reference.fire(jump);
    jumps = c->input->jumps_fired();
    reference.update(kDt_s);
    reference.evaluate(local);
    local_to_model(rig.skeleton.parents(), local, model);
    compute_skinning_palette(rig.skins[0], model, palette);

    SCOPED_TRACE("frame " + std::to_string(frame));
    expect_same_matrices(c->animation->model_pose(), model);
    expect_same_matrices(c->mesh->palette(0), palette);
    expect_same_matrices(c->mesh->model_from_joint(), model);
    ASSERT_EQ(c->animation->local_pose().size(), local.size());
    EXPECT_EQ(c->animation->local_pose()[0].translation, local[0].translation);
  }
  EXPECT_EQ(jumps, 5u);  // frames 0, 70, 140, 210, 280
}

TEST(AnimationComponent, RootMotionMovesTheActorInItsOwnSpace) {
  // Clip A moves the root along +X at 1 unit/s; extracted, it moves the actor instead. The actor
  // faces +X turned 90 degrees about +Y and is scaled by 2: 0.5 s moves it by (0, 0, -1).
  const Rig rig = make_rig();
  graph::GraphBuilder g;
  g.parameter("speed", graph::ParamType::kFloat).parameter("jump", graph::ParamType::kTrigger);
  g.root(graph::clip_motion("A"));
  g.clip_settings("A").root_motion = graph::RootMotionMode::kExtract;
  World world;
  CharacterOptions options;
  options.world_from_actor.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  options.world_from_actor.scale = glm::vec3(2.0f);
  Result<Character> c = spawn_character(world, "c", rig.assets(), compile_or_throw(g.desc()), options);
  ASSERT_TRUE(c.ok()) << c.error().message;
  for (int i = 0; i < 5; ++i) world.tick(0.1);
  const glm::vec3 at = c->scene->transform().translation;
  EXPECT_NEAR(at.x, 0.0f, 1e-5f);
  EXPECT_NEAR(at.z, -1.0f, 1e-5f);
  EXPECT_NEAR(c->animation->local_pose()[0].translation.x, 0.0f, 1e-6f);  // the pose stays in place
}

TEST(AnimationComponent, TimeScaleZeroPausesTheGraph) {
  const Rig rig = make_rig();
  World world;
  Result<Character> c = spawn_character(world, "c", rig.assets(), toggle_graph());
  ASSERT_TRUE(c.ok());
  world.tick(0.25);
  const float x = c->animation->local_pose()[0].translation.x;
  EXPECT_NEAR(x, 0.25f, 1e-6f);  // clip A: root x = clip time
  c->animation->set_time_scale(0.0);
  world.tick(0.25);
  EXPECT_EQ(c->animation->local_pose()[0].translation.x, x);
  c->animation->set_time_scale(2.0);
  world.tick(0.125);
  EXPECT_NEAR(c->animation->local_pose()[0].translation.x, 0.5f, 1e-6f);
}

TEST(AnimationComponent, MachineViewShowsTheLiveState) {
  const Rig rig = make_rig();
  World world;
  graph::GraphBuilder g;
  g.parameter("speed", graph::ParamType::kFloat).parameter("jump", graph::ParamType::kTrigger);
  graph::MachineDesc& m = g.machine("loco");
  graph::add_state(m, "a", graph::clip_motion("A"));
  graph::add_state(m, "b", graph::clip_motion("B"));
  graph::add_transition(m, "a", "b", "jump", 0.5);
  g.root(graph::machine_motion("loco"));
  Result<Character> c = spawn_character(world, "c", rig.assets(), compile_or_throw(g.desc()));
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_NE(c->animation->root_machine(), nullptr);
  const std::size_t root = c->animation->root_machine_index();

  world.tick(0.1);
  MachineView v = c->animation->machine_view(root);
  EXPECT_EQ(v.machine, "loco");
  EXPECT_EQ(v.state, "a");
  EXPECT_TRUE(v.from.empty());
  EXPECT_EQ(v.status, graph::MachineStatus::kNormal);

  InputState keys;
  keys.jump = true;
  c->input->set_state(keys);
  world.tick(0.1);  // fires: b fades in over 0.5 s
  world.tick(0.1);
  v = c->animation->machine_view(root);
  EXPECT_EQ(v.state, "b");
  EXPECT_EQ(v.from, "a");
  EXPECT_EQ(v.status, graph::MachineStatus::kTransitioning);
  EXPECT_NEAR(v.fade_elapsed_s, 0.1, 1e-9);
  EXPECT_NEAR(v.weight, 0.2f, 1e-6f);
  EXPECT_DOUBLE_EQ(v.fade_duration_s, 0.5);
}

}  // namespace
}  // namespace sinew::scene::test

namespace sinew::scene::test {
namespace {

// Records every event it hears, as (name, clip time, weight).
struct EventLog final : AnimationEventListener {
  struct Entry {
    std::string name;
    double clip_time_s;
    float weight;
    const AnimationComponent* source;
  };
  std::vector<Entry> heard;
  void on_animation_event(const AnimationComponent& source, std::string_view name,
                          const graph::FiredEvent& event) override {
    heard.push_back({std::string(name), event.clip_time_s, event.weight, &source});
  }
};

TEST(AnimationComponent, EventListenersHearEachCrossingOnceInOrder) {
  // Clip A (1 s, loops) with "step" at 0.25 and "land" at 0.75. Ticks of 0.5 s: (0, 0.5] crosses
  // step, (0.5, 1.0] land, (1.0, 1.5] step again.
  const Rig rig = make_rig();
  graph::GraphBuilder g;
  g.parameter("speed", graph::ParamType::kFloat).parameter("jump", graph::ParamType::kTrigger);  // the input map's
  g.root(graph::clip_motion("A"));
  g.clip_settings("A").events = {{"step", 0.25, std::nullopt}, {"land", 0.75, std::nullopt}};
  World world;
  Result<Character> c = spawn_character(world, "c", rig.assets(), compile_or_throw(g.desc()));
  ASSERT_TRUE(c.ok()) << c.error().message;
  EventLog log, second;
  c->animation->add_event_listener(log);
  c->animation->add_event_listener(second);
  world.tick(0.5);
  ASSERT_EQ(log.heard.size(), 1u);
  EXPECT_EQ(log.heard[0].name, "step");
  EXPECT_DOUBLE_EQ(log.heard[0].clip_time_s, 0.25);
  EXPECT_FLOAT_EQ(log.heard[0].weight, 1.0f);
  EXPECT_EQ(log.heard[0].source, c->animation);
  world.tick(0.5);
  c->animation->remove_event_listener(second);
  world.tick(0.5);
  ASSERT_EQ(log.heard.size(), 3u);
  EXPECT_EQ(log.heard[1].name, "land");
  EXPECT_EQ(log.heard[2].name, "step");
  EXPECT_EQ(second.heard.size(), 2u);  // removed before the third tick
  world.tick(0.1);                     // (1.5, 1.6]: nothing
  EXPECT_EQ(log.heard.size(), 3u);
}

}  // namespace
}  // namespace sinew::scene::test
