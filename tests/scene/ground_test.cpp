// The World's ground reaches foot placement: AnimationComponent samples it under each ankle and
// writes the graph's ground parameters in model space (docs/scene.md, "Ground").
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "../graph/ik_rig.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/ground.hpp"
#include "sinew/scene/scene_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

using graph::test::ikrig::IkRig;

constexpr const char* kFeet = R"({"format": "sinew-graph", "version": 2,
  "parameters": [{"name": "ground", "type": "vec3"}, {"name": "normal", "type": "vec3", "default": [0, 1, 0]}],
  "foot_placements": [{"name": "feet", "input": {"clip": "Stand"}, "pelvis": "pelvis",
    "legs": [{"hip": "hip.L", "knee": "knee.L", "ankle": "ankle.L", "ankle_height": 0.1,
              "ground_point": "ground", "ground_normal": "normal"},
             {"hip": "hip.R", "knee": "knee.R", "ankle": "ankle.R", "ankle_height": 0.1,
              "ground_point": "ground", "ground_normal": "normal"}]}],
  "root": {"foot_placement": "feet"}})";

TEST(SceneGround, PlaneAndHeightFieldSamples) {
  const PlaneGround plane(glm::dvec3(1.0, 0.5, 0.0), glm::dvec3(-1.0, 2.0, 0.0));
  const GroundSample s = plane.sample(3.0, 7.0);
  EXPECT_NEAR(s.point.y, 1.5, 1e-12);  // slope 1/2 along x
  EXPECT_NEAR(s.point.z, 7.0, 1e-12);
  EXPECT_NEAR(glm::length(s.normal - glm::normalize(glm::dvec3(-1.0, 2.0, 0.0))), 0.0, 1e-12);
  const HeightFieldGround bowl([](double x, double z) { return 0.1 * x * x + 0.2 * z; });
  const GroundSample b = bowl.sample(1.0, 2.0);
  EXPECT_NEAR(b.point.y, 0.5, 1e-12);
  EXPECT_NEAR(glm::length(b.normal - glm::normalize(glm::dvec3(-0.2, 1.0, -0.2))), 0.0, 1e-8);
}

TEST(SceneGround, FeetOfAMovedTurnedActorLandOnTheWorldSlope) {
  const IkRig rig = graph::test::ikrig::make_ik_rig();
  auto binding = graph::test::ikrig::load_ik_binding(kFeet, rig);
  ASSERT_TRUE(binding.ok()) << binding.error().message;
  const double slope = 15.0 * 3.14159265358979323846 / 180.0;
  const glm::dvec3 normal(-std::sin(slope), std::cos(slope), 0.0);  // rising toward world +x
  World world;
  world.set_ground(std::make_shared<PlaneGround>(glm::dvec3(3.0, -0.05, 1.0), normal));
  Actor& actor = world.spawn("biped");
  Transform placement;
  placement.translation = {3.0f, 0.0f, 1.0f};
  placement.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));  // model +x -> world -z
  SceneComponent& scene = actor.add<SceneComponent>(placement);
  AnimationComponent& animation = actor.add<AnimationComponent>(*binding);
  EXPECT_EQ(animation.ground_legs().size(), 2u);
  for (int frame = 0; frame < 3; ++frame) world.tick(1.0 / 60.0);
  const glm::mat4 world_from_model = scene.world_from_actor();
  for (const JointIndex ankle : {JointIndex{graph::test::ikrig::kAnkleL}, JointIndex{graph::test::ikrig::kAnkleR}}) {
    const glm::mat4 m = world_from_model * animation.model_pose()[ankle];
    const glm::dvec3 at{glm::vec3(m[3])};
    // 0.1 (the ankle height) from the plane along its normal, the sole along the normal.
    EXPECT_NEAR(glm::dot(at - glm::dvec3(3.0, -0.05, 1.0), normal), 0.1, 1e-4) << ankle;
    const glm::dvec3 sole(glm::normalize(glm::mat3(m) * glm::vec3(0, 1, 0)));
    EXPECT_GT(glm::dot(sole, normal), std::cos(1e-3)) << ankle;
  }
  // The parameters hold the ground in model space: the normal turned by the inverse yaw.
  const graph::Instance& instance = animation.instance();
  const glm::dvec3 model_normal = instance.vec3(*instance.definition().find_parameter("normal"));
  EXPECT_NEAR(glm::length(model_normal - glm::dvec3(0.0, std::cos(slope), -std::sin(slope))), 0.0, 1e-6);
}

}  // namespace
}  // namespace sinew::scene::test
