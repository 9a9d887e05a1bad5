// Proves that World::tick never allocates, by counting global operator new in this binary: three
// robots driven through walks, runs, turns, jumps and gestures for 2000 frames.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "robot_support.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/world.hpp"

#include "count_allocations.hpp"

using sinew::test::g_allocations;

namespace sinew::scene::test {
namespace {

TEST(SceneAllocation, NoAllocationPerTick) {
  const Robot robot = load_robot();
  World world;
  std::vector<Character> characters;
  for (int i = 0; i < 3; ++i) {
    CharacterOptions options;
    options.world_from_actor.translation = {2.0f * static_cast<float>(i), 0.0f, 0.0f};
    Result<Character> c = spawn_character(world, "robot", robot.assets(), robot.graph, options);
    ASSERT_TRUE(c.ok()) << c.error().message;
    characters.push_back(*c);
  }

  const long before = g_allocations.load();
  for (int frame = 0; frame < 2000; ++frame) {
    for (std::size_t i = 0; i < characters.size(); ++i) {
      const int f = frame + 97 * static_cast<int>(i);
      InputState keys;
      keys.forward = f % 600 < 400;
      keys.run = f % 600 > 200;
      keys.left = f % 300 < 40;
      keys.back = f % 600 > 560;
      keys.jump = f % 250 < 5;
      keys.action[0] = f % 700 == 650;
      keys.action[1] = f % 900 == 880;
      characters[i].input->set_state(keys);
    }
    world.tick(1.0 / 60.0);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace sinew::scene::test
