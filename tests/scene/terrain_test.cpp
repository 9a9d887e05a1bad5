// Terrain: a floor with steps and ramps (scene::TerrainGround), and keeping a character on a
// ground (scene::GroundFollower): the rules of docs/scene.md, "Terrain", with hand-computed numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../graph/ik_rig.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/ground_follower.hpp"
#include "sinew/scene/scene_component.hpp"
#include "sinew/scene/terrain_ground.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

using graph::test::ikrig::IkRig;

// A step 0.2 high over x in [0, 1), and beside it a ramp from 0.2 at x = 1 to 0 at x = 3 (over
// z in [-1, 1)), on a floor at -0.05.
TerrainGround steps_and_ramp() {
  TerrainPatch step{0.0, 1.0, -1.0, 1.0, 0.2, 0.2, TerrainPatch::Axis::kX};
  TerrainPatch ramp{1.0, 3.0, -1.0, 1.0, 0.2, 0.0, TerrainPatch::Axis::kX};
  return TerrainGround(-0.05, {step, ramp});
}

TEST(Terrain, TheHighestSurfaceUnderAPointWithItsNormal) {
  const TerrainGround ground = steps_and_ramp();
  const GroundSample floor = ground.sample(-0.5, 0.0);
  EXPECT_DOUBLE_EQ(floor.point.y, -0.05);
  EXPECT_EQ(floor.normal, glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_DOUBLE_EQ(ground.sample(0.0, 0.0).point.y, 0.2);  // min edges belong to the patch
  EXPECT_DOUBLE_EQ(ground.sample(0.5, 0.99).point.y, 0.2);
  EXPECT_DOUBLE_EQ(ground.sample(0.5, 1.0).point.y, -0.05);  // max edges do not
  // The ramp: 0.2 - 0.1 (x - 1); its normal (0.1, 1, 0) normalised, leaning toward +x (down).
  const GroundSample ramp = ground.sample(2.0, 0.5);
  EXPECT_NEAR(ramp.point.y, 0.1, 1e-12);
  EXPECT_NEAR(glm::length(ramp.normal - glm::normalize(glm::dvec3(0.1, 1.0, 0.0))), 0.0, 1e-12);
  // Below the floor the floor wins: the ramp's end is at 0 > -0.05, so it still wins at x = 2.99.
  EXPECT_NEAR(ground.sample(2.99, 0.0).point.y, 0.001, 1e-12);
  // Along z, and a tie goes to the first patch.
  const TerrainGround z_ramp(0.0, {{0.0, 1.0, 0.0, 4.0, 0.0, 1.0, TerrainPatch::Axis::kZ},
                                   {0.0, 1.0, 0.0, 4.0, 0.0, 1.0, TerrainPatch::Axis::kX}});
  const GroundSample z = z_ramp.sample(0.5, 2.0);
  EXPECT_NEAR(z.point.y, 0.5, 1e-12);
  EXPECT_NEAR(glm::length(z.normal - glm::normalize(glm::dvec3(0.0, 1.0, -0.25))), 0.0, 1e-12);
}

TEST(Terrain, SmoothingIsAHalfLife) {
  EXPECT_DOUBLE_EQ(smoothing_factor(0.1, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(smoothing_factor(0.2, 0.1), 0.75);
  EXPECT_DOUBLE_EQ(smoothing_factor(0.1, 0.0), 1.0);  // no half-life: the sample itself
  EXPECT_DOUBLE_EQ(smoothing_factor(0.0, 0.1), 0.0);  // no time: no change
  const TerrainGround ground = steps_and_ramp();
  GroundFollower follower(nullptr, {0.0, 0.1});
  EXPECT_TRUE(follower.legs().empty());
  EXPECT_DOUBLE_EQ(follower.actor_height(ground, -0.5, 0.0, 1.0 / 60.0), -0.05);  // the first sample
  EXPECT_NEAR(follower.actor_height(ground, 0.5, 0.0, 0.1), -0.05 + 0.5 * 0.25, 1e-12);  // half way up the step
  EXPECT_NEAR(follower.actor_height(ground, 0.5, 0.0, 0.1), -0.05 + 0.75 * 0.25, 1e-12);
  follower.reset();
  EXPECT_DOUBLE_EQ(follower.actor_height(ground, 0.5, 0.0, 0.1), 0.2);
}

constexpr const char* kFeet = R"({"format": "sinew-graph", "version": 2,
  "parameters": [{"name": "left", "type": "vec3"}, {"name": "left_normal", "type": "vec3", "default": [0, 1, 0]},
                 {"name": "right", "type": "vec3"}],
  "foot_placements": [{"name": "feet", "input": {"clip": "Stand"}, "pelvis": "pelvis", "max_pelvis_drop": 0.5,
    "legs": [{"hip": "hip.L", "knee": "knee.L", "ankle": "ankle.L", "ankle_height": 0.1,
              "ground_point": "left", "ground_normal": "left_normal"},
             {"hip": "hip.R", "knee": "knee.R", "ankle": "ankle.R", "ankle_height": 0.1, "ground_point": "right"}]}],
  "root": {"foot_placement": "feet"}})";

// The IK rig's ankles are at x = +-0.1 (model), 0.1 above the floor. An actor at (0.2, 0, 0.5)
// turned 90 degrees about +Y puts model +x along world -z, so both ankles stand at world
// x = 0.2, over the step; the ramp is not under them.
TEST(Terrain, TheFollowerWritesTheGroundUnderEachAnkleInModelSpace) {
  const IkRig rig = graph::test::ikrig::make_ik_rig();
  auto binding = graph::test::ikrig::load_ik_binding(kFeet, rig);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  GroundFollower follower(binding->get());
  ASSERT_EQ(follower.legs().size(), 2u);
  EXPECT_EQ(follower.legs()[0].ankle, JointIndex{graph::test::ikrig::kAnkleL});
  EXPECT_EQ(follower.legs()[1].normal, graph::kNoParameter);
  EXPECT_EQ(follower.legs()[0].toes_begin, follower.legs()[0].toes_end);  // the rig's ankles have no children
  graph::Instance instance(*binding);
  std::vector<glm::mat4> model(rig.skeleton.joint_count());
  local_to_model(rig.skeleton.parents(), rig.skeleton.rest_local(), model);
  // A ramp along z under the actor: rising 0.5 per unit toward +z, so the normal is turned into model space.
  const TerrainGround ground(0.0, {{-1.0, 1.0, -1.0, 3.0, 0.0, 2.0, TerrainPatch::Axis::kZ}});
  const glm::dmat4 world_from_model =
      glm::translate(glm::dmat4(1.0), glm::dvec3(0.2, 0.0, 0.5)) * glm::dmat4(glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 1, 0)));
  follower.write_legs(ground, model, world_from_model, 1.0 / 60.0, instance);
  const graph::Definition& def = instance.definition();
  for (const char* name : {"left", "right"}) {
    const glm::dvec3 ankle_model(model[name == std::string("left") ? graph::test::ikrig::kAnkleL : graph::test::ikrig::kAnkleR][3]);
    const glm::dvec3 ankle_world(world_from_model * glm::dvec4(ankle_model, 1.0));
    const glm::dvec3 point = instance.vec3(*def.find_parameter(name));
    // Straight under the ankle in model space, at the ramp's height there (0.5 (z + 1)) minus the actor's 0.
    EXPECT_NEAR(point.x, ankle_model.x, 1e-9) << name;
    EXPECT_NEAR(point.z, ankle_model.z, 1e-9) << name;
    EXPECT_NEAR(point.y, 0.5 * (ankle_world.z + 1.0), 1e-9) << name;
  }
  // World normal (0, 1, -0.5)/|.|; model = R^-1 world: world -z is model +x.
  const glm::dvec3 normal = instance.vec3(*def.find_parameter("left_normal"));
  EXPECT_NEAR(glm::length(normal - glm::normalize(glm::dvec3(0.5, 1.0, 0.0))), 0.0, 1e-9);
}

// The legs' smoothing (GroundSmoothing::leg_half_life_s): the kept world height moves half way to a
// new sample per half-life; the first write takes the sample itself.
TEST(Terrain, TheLegsGroundHeightIsSmoothedInWorldSpace) {
  const IkRig rig = graph::test::ikrig::make_ik_rig();
  auto binding = graph::test::ikrig::load_ik_binding(kFeet, rig);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  GroundFollower follower(binding->get(), {0.1, 0.0});
  graph::Instance instance(*binding);
  std::vector<glm::mat4> model(rig.skeleton.joint_count());
  local_to_model(rig.skeleton.parents(), rig.skeleton.rest_local(), model);
  const graph::ParamIndex left = *instance.definition().find_parameter("left");
  const TerrainGround low(0.0, {});
  const TerrainGround high(0.2, {});
  follower.write_legs(low, model, glm::dmat4(1.0), 1.0 / 60.0, instance);
  EXPECT_NEAR(instance.vec3(left).y, 0.0, 1e-12);
  follower.write_legs(high, model, glm::dmat4(1.0), 0.1, instance);
  EXPECT_NEAR(instance.vec3(left).y, 0.1, 1e-12);
  follower.write_legs(high, model, glm::dmat4(1.0), 0.1, instance);
  EXPECT_NEAR(instance.vec3(left).y, 0.15, 1e-12);
  // Lifting the actor by 0.05 moves the model-space point down by as much (the world height is kept).
  follower.write_legs(high, model, glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.05, 0.0)), 0.0, instance);
  EXPECT_NEAR(instance.vec3(left).y, 0.1, 1e-12);
}

// In the scene: the actor's height follows the ground under its origin over a half-life, and the
// feet stand on the step (the ankles 0.1 above it) once the actor has risen.
TEST(Terrain, AnActorWithGroundFollowingStandsOnAStep) {
  const IkRig rig = graph::test::ikrig::make_ik_rig();
  auto binding = graph::test::ikrig::load_ik_binding(kFeet, rig);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  World world;
  world.set_ground(std::make_shared<TerrainGround>(0.0, std::vector<TerrainPatch>{{-1.0, 1.0, -1.0, 1.0, 0.2, 0.2, TerrainPatch::Axis::kX}}));
  Actor& actor = world.spawn("biped");
  SceneComponent& scene = actor.add<SceneComponent>(Transform{});
  AnimationComponent& animation = actor.add<AnimationComponent>(*binding);
  animation.set_ground_following({0.0, 0.05}, true);
  world.tick(1.0 / 60.0);
  EXPECT_NEAR(scene.transform().translation.y, 0.2, 1e-6);  // the first sample: no smoothing from 0
  for (int frame = 0; frame < 30; ++frame) world.tick(1.0 / 60.0);
  for (const JointIndex ankle : {JointIndex{graph::test::ikrig::kAnkleL}, JointIndex{graph::test::ikrig::kAnkleR}}) {
    const glm::vec4 at = scene.world_from_actor() * animation.model_pose()[ankle][3];
    EXPECT_NEAR(at.y, 0.3, 1e-4) << ankle;
  }
  // Without following, the actor stays at 0 and the pelvis cannot rise: the ankles reach up (the
  // legs bend) to 0.3.
  World fixed;
  fixed.set_ground(std::make_shared<TerrainGround>(0.0, std::vector<TerrainPatch>{{-1.0, 1.0, -1.0, 1.0, 0.2, 0.2, TerrainPatch::Axis::kX}}));
  Actor& other = fixed.spawn("biped");
  SceneComponent& other_scene = other.add<SceneComponent>(Transform{});
  other.add<AnimationComponent>(*binding);
  for (int frame = 0; frame < 3; ++frame) fixed.tick(1.0 / 60.0);
  EXPECT_EQ(other_scene.transform().translation.y, 0.0f);
}

}  // namespace
}  // namespace sinew::scene::test
