// World: handles, tick order, enabling, attachment, scene motion.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "scene_rig.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/scene_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

constexpr float kPositionTolerance_m = 1e-5f;

using Calls = std::vector<std::string>;

// Records "actor/tag/phase" for every phase it ticks in.
class Recorder final : public Component {
 public:
  Recorder(Calls& calls, std::string tag, PhaseMask phases) : Component(phases), calls_(&calls), tag_(std::move(tag)) {}
  const char* kind_name() const override { return "recorder"; }
  void tick(TickPhase phase, double) override {
    calls_->push_back(owner().name() + "/" + tag_ + "/" + phase_name(phase));
  }

 private:
  Calls* calls_;
  std::string tag_;
};

constexpr PhaseMask kAllPhases = 0x1F;

class ListenerLog final : public TickListener {
 public:
  void before_tick(const Actor& actor, const Component& component, TickPhase phase) override {
    calls.push_back(actor.name() + "/" + component.kind_name() + "/" + phase_name(phase));
  }
  Calls calls;
};

TEST(WorldHandles, StaleHandlesFindNothingAfterSlotReuse) {
  World world;
  const ActorId a = world.spawn("a").id();
  const ActorId b = world.spawn("b").id();
  EXPECT_EQ(world.actor_count(), 2u);
  EXPECT_EQ(world.find(a)->name(), "a");
  EXPECT_FALSE(world.find(ActorId{}));
  EXPECT_TRUE(world.destroy(a));
  EXPECT_FALSE(world.destroy(a));
  EXPECT_EQ(world.find(a), nullptr);
  const ActorId c = world.spawn("c").id();
  EXPECT_EQ(c.index, a.index);  // slot reused
  EXPECT_NE(c, a);
  EXPECT_EQ(world.find(a), nullptr);
  EXPECT_EQ(world.find(c)->name(), "c");
  EXPECT_EQ(world.find(b)->name(), "b");
  EXPECT_EQ(world.actor_count(), 2u);
}

TEST(WorldTick, PhasesRunInOrderAcrossActorsThenComponentsInAddOrder) {
  World world;
  Calls calls;
  Actor& first = world.spawn("first");
  first.add<Recorder>(calls, "x", kAllPhases);
  first.add<Recorder>(calls, "y", phase_bit(TickPhase::kInput) | phase_bit(TickPhase::kSkinning));
  Actor& second = world.spawn("second");
  second.add<Recorder>(calls, "z", phase_bit(TickPhase::kTransform));
  world.tick(1.0 / 60.0);
  const Calls expected = {
      "first/x/input",           "first/y/input",
      "first/x/animation_update", "first/x/animation_evaluate",
      "first/x/transform",       "second/z/transform",
      "first/x/skinning",        "first/y/skinning",
  };
  EXPECT_EQ(calls, expected);
  EXPECT_EQ(world.frame(), 1u);
  EXPECT_DOUBLE_EQ(world.time_s(), 1.0 / 60.0);
}

TEST(WorldTick, BuiltInComponentsOfTwoCharactersTickInTheDocumentedOrder) {
  const Rig rig = make_rig();
  World world;
  ASSERT_TRUE(spawn_character(world, "p", rig.assets(), toggle_graph()).ok());
  ASSERT_TRUE(spawn_character(world, "q", rig.assets(), toggle_graph()).ok());
  ListenerLog log;
  world.set_tick_listener(&log);
  world.tick(0.01);
  const Calls expected = {
      "p/input/input",
      "q/input/input",
      "p/animation/animation_update",
      "q/animation/animation_update",
      "p/animation/animation_evaluate",
      "q/animation/animation_evaluate",
      "p/scene/transform",
      "q/scene/transform",
      "p/skeletal_mesh/skinning",
      "q/skeletal_mesh/skinning",
  };
  EXPECT_EQ(log.calls, expected);
  world.set_tick_listener(nullptr);
  world.tick(0.01);
  EXPECT_EQ(log.calls.size(), expected.size());
}

TEST(WorldTick, DisabledComponentsAreSkipped) {
  World world;
  Calls calls;
  Actor& actor = world.spawn("a");
  Recorder& r = actor.add<Recorder>(calls, "r", phase_bit(TickPhase::kInput));
  r.set_enabled(false);
  world.tick(0.1);
  EXPECT_TRUE(calls.empty());
  r.set_enabled(true);
  world.tick(0.1);
  EXPECT_EQ(calls, Calls{"a/r/input"});
}

TEST(WorldActor, FindReturnsTheComponentOfThatKind) {
  const Rig rig = make_rig();
  World world;
  Result<Character> c = spawn_character(world, "c", rig.assets(), toggle_graph());
  ASSERT_TRUE(c.ok()) << c.error().message;
  const Character found = character_of(*c->actor);
  EXPECT_EQ(found.scene, c->scene);
  EXPECT_EQ(found.input, c->input);
  EXPECT_EQ(found.animation, c->animation);
  EXPECT_EQ(found.mesh, c->mesh);
  EXPECT_EQ(c->actor->components().size(), 4u);
  EXPECT_EQ(&c->scene->owner(), c->actor);
  EXPECT_EQ(world.spawn("empty").find<SceneComponent>(), nullptr);
}

TEST(SceneComponentMotion, MovesAlongTheTurnedForwardAxis) {
  World world;
  Actor& actor = world.spawn("mover");
  SceneComponent& scene = actor.add<SceneComponent>();
  // A quarter turn left (counter-clockwise seen from +Y) in one second, then 2 m forward.
  scene.set_motion(0.0, std::numbers::pi / 2.0);
  for (int i = 0; i < 100; ++i) world.tick(0.01);
  scene.set_motion(2.0, 0.0);
  for (int i = 0; i < 100; ++i) world.tick(0.01);
  const glm::vec3 p = scene.transform().translation;
  // Turning +Z by +90 degrees about +Y gives +X.
  EXPECT_NEAR(p.x, 2.0f, 1e-4f);
  EXPECT_NEAR(p.y, 0.0f, kPositionTolerance_m);
  EXPECT_NEAR(p.z, 0.0f, 1e-4f);
}

TEST(SceneComponentAttachment, ChildFollowsParentAndCyclesAreRefused) {
  World world;
  Actor& parent_actor = world.spawn("parent");
  Actor& child_actor = world.spawn("child");
  SceneComponent& parent = parent_actor.add<SceneComponent>();
  Transform offset;
  offset.translation = {0.0f, 1.0f, 0.0f};
  SceneComponent& child = child_actor.add<SceneComponent>(offset);
  ASSERT_TRUE(child.attach_to(&parent));
  EXPECT_FALSE(parent.attach_to(&child));
  EXPECT_FALSE(child.attach_to(&child));
  EXPECT_EQ(parent.parent(), nullptr);

  parent.set_motion(1.0, 0.0);  // +Z
  for (int i = 0; i < 10; ++i) world.tick(0.1);
  const glm::vec4 child_origin = child.world_from_actor() * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(child_origin.y, 1.0f, kPositionTolerance_m);
  EXPECT_NEAR(child_origin.z, 1.0f, kPositionTolerance_m);

  // Destroying the parent detaches the child where it was.
  ASSERT_TRUE(world.destroy(parent_actor.id()));
  EXPECT_EQ(child.parent(), nullptr);
  EXPECT_NEAR(child.transform().translation.y, 1.0f, kPositionTolerance_m);
  EXPECT_NEAR(child.transform().translation.z, 1.0f, kPositionTolerance_m);
}

TEST(SkeletalMesh, WorldFromModelIsSceneTimesActorFromModel) {
  const Rig rig = make_rig();
  World world;
  CharacterOptions options;
  options.world_from_actor.translation = {5.0f, 0.0f, 0.0f};
  Result<Character> c = spawn_character(world, "c", rig.assets(), toggle_graph(), options);
  ASSERT_TRUE(c.ok()) << c.error().message;
  Transform lift;
  lift.translation = {0.0f, 2.0f, 0.0f};
  c->mesh->set_actor_from_model(lift);
  const glm::vec4 origin = c->mesh->world_from_model() * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(origin.x, 5.0f, kPositionTolerance_m);
  EXPECT_NEAR(origin.y, 2.0f, kPositionTolerance_m);
  EXPECT_EQ(c->mesh->render_model(), nullptr);
  EXPECT_EQ(c->mesh->skin_count(), 1u);
  EXPECT_EQ(c->mesh->palette(0).size(), 2u);
}

}  // namespace
}  // namespace sinew::scene::test
