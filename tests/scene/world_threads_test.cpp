// World::tick on several threads gives the one-thread result bit for bit: a crowd of robots, each
// on its own key script, every palette matrix compared with memcmp after every frame; and a
// non-concurrent component between concurrent actors still sees what it would on one thread.
// (The machine has 2 cores; a world asking for more gets no more than the hardware's threads.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot_support.hpp"
#include "sinew/parallel/pool.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

const Robot& robot() {
  static const Robot* loaded = new Robot(load_robot());
  return *loaded;
}

// Keys of actor `i` at `frame`: each actor walks, runs, turns, jumps and waves on its own phase.
InputState keys_of(std::size_t i, int frame) {
  const int f = frame + 37 * static_cast<int>(i);
  InputState keys;
  keys.forward = f % 300 > 20 + static_cast<int>(i % 5) * 10;
  keys.run = f % 300 > 120 + static_cast<int>(i % 3) * 20;
  keys.left = f % 170 < 15;
  keys.back = f % 300 > 280;
  keys.jump = f % 190 > 180;
  keys.action[0] = f % 230 == 100;
  return keys;
}

struct Crowd {
  explicit Crowd(std::size_t threads, std::size_t count) {
    world.set_threads(threads);
    for (std::size_t i = 0; i < count; ++i) {
      CharacterOptions options;
      options.world_from_actor.translation = {1.5f * static_cast<float>(i), 0.0f, 0.0f};
      Result<Character> c = spawn_character(world, "robot" + std::to_string(i), robot().assets(), robot().graph, options);
      if (!c) throw std::runtime_error(c.error().message);
      characters.push_back(*c);
    }
  }
  void tick(int frame) {
    for (std::size_t i = 0; i < characters.size(); ++i) characters[i].input->set_state(keys_of(i, frame));
    world.tick(1.0 / 60.0);
  }
  World world;
  std::vector<Character> characters;
};

bool same_bits(std::span<const glm::mat4> a, std::span<const glm::mat4> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

TEST(WorldThreads, CrowdPalettesAreBitIdenticalAtOneAndTwoThreadsAndEveryCore) {
  constexpr std::size_t kActors = 24;
  Crowd one(1, kActors), two(2, kActors), three(0, kActors);
  ASSERT_EQ(one.world.threads(), 1u);
  ASSERT_EQ(two.world.threads(), std::min<std::size_t>(2, parallel::hardware_threads()));
  ASSERT_EQ(three.world.threads(), parallel::hardware_threads());
  long compared = 0;
  for (int frame = 0; frame < 400; ++frame) {
    one.tick(frame);
    two.tick(frame);
    three.tick(frame);
    for (std::size_t i = 0; i < kActors; ++i) {
      const SkeletalMeshComponent& m1 = *one.characters[i].mesh;
      for (const Crowd* other : {&two, &three}) {
        const SkeletalMeshComponent& mn = *other->characters[i].mesh;
        ASSERT_EQ(m1.skin_count(), mn.skin_count());
        for (std::size_t s = 0; s < m1.skin_count(); ++s) {
          ASSERT_TRUE(same_bits(m1.palette(s), mn.palette(s)))
              << "actor " << i << " skin " << s << " frame " << frame << " threads " << other->world.threads();
          compared += static_cast<long>(m1.palette(s).size());
        }
        ASSERT_TRUE(same_bits(one.characters[i].animation->model_pose(), other->characters[i].animation->model_pose()));
      }
    }
  }
  std::size_t palette_size = 0;
  for (const Skin& skin : robot().asset.skins) palette_size += skin.joints.size();
  EXPECT_EQ(compared, 400L * kActors * 2 * static_cast<long>(palette_size));
  // The actors really differ from each other (the comparison is not of identical rest poses).
  const AnimationComponent& a0 = *one.characters[0].animation;
  const AnimationComponent& a5 = *one.characters[5].animation;
  EXPECT_FALSE(same_bits(a0.model_pose(), a5.model_pose()));
  EXPECT_NE(a0.machine_view(a0.root_machine_index()).state, std::string_view("Idle"));
}

// Ticks in kAnimationEvaluate, not concurrently, and copies two other actors' root-most model
// matrix as it finds them: the one before it in slot order (already evaluated this frame) and the
// one after it (not yet).
class PoseReader final : public Component {
 public:
  PoseReader(const AnimationComponent& before, const AnimationComponent& after)
      : Component(phase_bit(TickPhase::kAnimationEvaluate)), before_(&before), after_(&after) {}
  const char* kind_name() const override { return "pose_reader"; }
  void tick(TickPhase, double) override {
    seen.push_back(before_->model_pose().back());
    seen.push_back(after_->model_pose().back());
  }
  std::vector<glm::mat4> seen;

 private:
  const AnimationComponent* before_;
  const AnimationComponent* after_;
};

std::vector<glm::mat4> run_with_reader(std::size_t threads) {
  Crowd crowd(threads, 9);
  // The reader sits in actor 4's own slot order position: actors 0-3 form a run, 4 ticks alone
  // (a non-concurrent component), 5-8 form the next run.
  Actor& reader_actor = *crowd.characters[4].actor;
  PoseReader& reader = reader_actor.add<PoseReader>(*crowd.characters[3].animation, *crowd.characters[5].animation);
  for (int frame = 0; frame < 90; ++frame) crowd.tick(frame);
  return reader.seen;
}

TEST(WorldThreads, NonConcurrentComponentSeesTheOneThreadOrder) {
  const std::vector<glm::mat4> one = run_with_reader(1);
  const std::vector<glm::mat4> two = run_with_reader(2);
  ASSERT_EQ(one.size(), 180u);
  ASSERT_EQ(two.size(), one.size());
  EXPECT_TRUE(same_bits(one, two));
  // It saw the actor before it evaluated this frame and the one after it not yet: at some frame
  // the two reads differ from what a one-frame-late read of the other would give.
  bool moving = false;
  for (std::size_t k = 2; k < one.size(); k += 2) moving = moving || one[k] != one[k - 2];
  EXPECT_TRUE(moving);
}

TEST(WorldThreads, ZeroMeansEveryHardwareThreadAndOneDropsThePool) {
  World world;
  world.set_threads(0);
  EXPECT_EQ(world.threads(), parallel::hardware_threads());
  world.set_threads(1000);
  EXPECT_EQ(world.threads(), parallel::hardware_threads());
  world.set_threads(1);
  EXPECT_EQ(world.threads(), 1u);
}

}  // namespace
}  // namespace sinew::scene::test
