// The robot actor driven through a scripted key sequence: idle -> walk -> run -> jump -> run ->
// walk -> idle with the graph's transitions, at the frames the input's documented rates predict,
// at 30, 60 and 144 fps; its palettes equal the runtime's on an independent instance of the graph.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "robot_support.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skin.hpp"
#include "sinew/scene/animation_component.hpp"
#include "sinew/scene/input_component.hpp"
#include "sinew/scene/scene_component.hpp"
#include "sinew/scene/skeletal_mesh_component.hpp"
#include "sinew/scene/world.hpp"

namespace sinew::scene::test {
namespace {

const Robot& robot() {
  static const Robot* loaded = new Robot(load_robot());
  return *loaded;
}

// The script, in seconds. Default InputMap: walk 1.5 m/s, run 3 m/s, 3 m/s² up and down.
constexpr double kWalkAt_s = 1.0;   // forward
constexpr double kRunAt_s = 3.0;    // forward + Shift
constexpr double kJumpAt_s = 4.5;   // Space held for 0.1 s
constexpr double kJumpHeld_s = 0.1;
constexpr double kAfterJump_s = 0.6;   // keep running this long after the jump's clip ends
constexpr double kTail_s = 1.5;        // keys released until the end

struct Change {
  std::string state;
  double t_s;  // end of the tick in which the machine switched to `state`
};

struct ScriptRun {
  std::vector<Change> changes;
  double release_s = 0.0;
  double jump_duration_s = 0.0;
  glm::vec3 final_position{0.0f};
  std::size_t jumps_fired = 0;
  long frames = 0;
  long palette_frames_checked = 0;
};

ScriptRun run_script(int fps, bool check_palettes) {
  const Robot& r = robot();
  World world;
  Result<Character> spawned = spawn_character(world, "robot", r.assets(), r.graph);
  if (!spawned) throw std::runtime_error(spawned.error().message);
  const Character c = *spawned;
  const AnimationComponent& anim = *c.animation;
  const std::size_t machine = anim.root_machine_index();

  ScriptRun run;
  const auto jump_clip = r.asset.find_clip("Jump");
  if (!jump_clip) throw std::runtime_error("no Jump clip");
  run.jump_duration_s = r.asset.clips[*jump_clip].duration_s();
  run.release_s = kJumpAt_s + run.jump_duration_s + kAfterJump_s;
  const double end_s = run.release_s + kTail_s;

  // The reference: the same pipeline by hand on a second instance of the graph.
  auto binding = graph::Binding::bind(r.graph, r.asset.skeleton, r.asset.clips);
  if (!binding) throw std::runtime_error(binding.error().message);
  graph::Instance reference(std::make_shared<const graph::Binding>(std::move(binding).value()));
  const std::size_t joints = r.asset.skeleton.joint_count();
  std::vector<Transform> local(joints);
  std::vector<glm::mat4> model(joints);
  std::vector<std::vector<glm::mat4>> palettes;
  for (const Skin& skin : r.asset.skins) palettes.emplace_back(skin.joints.size());
  const graph::ParamIndex speed = *r.graph->find_parameter("speed");
  const graph::ParamIndex jump = *r.graph->find_parameter("jump");

  run.changes.push_back({std::string(anim.machine_view(machine).state), 0.0});
  const double dt_s = 1.0 / fps;
  const long frames = std::lround(end_s * fps);
  std::size_t jumps = 0;
  for (long frame = 0; frame < frames; ++frame) {
    const double t = static_cast<double>(frame) / fps;
    InputState keys;
    keys.forward = t >= kWalkAt_s && t < run.release_s;
    keys.run = t >= kRunAt_s && t < run.release_s;
    keys.jump = t >= kJumpAt_s && t < kJumpAt_s + kJumpHeld_s;
    c.input->set_state(keys);
    world.tick(dt_s);
    const std::string_view state = anim.machine_view(machine).state;
    if (state != run.changes.back().state) run.changes.push_back({std::string(state), world.time_s()});

    if (check_palettes) {
      reference.set_number(speed, c.input->speed_mps());
      if (c.input->jumps_fired() != jumps) reference.fire(jump);
      jumps = c.input->jumps_fired();
      reference.update(dt_s);
      reference.evaluate(local);
      local_to_model(r.asset.skeleton.parents(), local, model);
      for (std::size_t s = 0; s < r.asset.skins.size(); ++s) {
        compute_skinning_palette(r.asset.skins[s], model, palettes[s]);
        const std::span<const glm::mat4> actual = c.mesh->palette(s);
        bool same = actual.size() == palettes[s].size();
        for (std::size_t k = 0; same && k < actual.size(); ++k) same = actual[k] == palettes[s][k];
        EXPECT_TRUE(same) << "skin " << s << " frame " << frame;
        if (!same) check_palettes = false;  // one failure is enough
      }
      ++run.palette_frames_checked;
    }
  }
  run.frames = frames;
  run.final_position = c.scene->transform().translation;
  run.jumps_fired = c.input->jumps_fired();
  return run;
}

class RobotScript : public ::testing::TestWithParam<int> {};

TEST_P(RobotScript, GoesIdleWalkRunJumpRunWalkIdleAtThePredictedFrames) {
  const int fps = GetParam();
  const ScriptRun run = run_script(fps, fps == 60);
  const double frame_s = 1.0 / fps;
  // Keys change at the first frame at or after their script time; the speed after t seconds of
  // a key is rate * t, so the graph's thresholds (0.1 and 2.0 m/s) are crossed at these times.
  // The jump fires in the tick of the press and ends when its clip finishes, D seconds later.
  const double release_s = std::ceil(run.release_s * fps - 1e-9) / fps;
  const double jump_end_s = kJumpAt_s + frame_s + run.jump_duration_s;
  const std::vector<Change> expected = {
      {"idle", 0.0},
      {"walk", kWalkAt_s + 0.1 / 3.0},
      {"run", kRunAt_s + (2.0 - 1.5) / 3.0},
      {"jump", kJumpAt_s + frame_s},
      {"run", jump_end_s},
      {"walk", release_s + (3.0 - 2.0) / 3.0},
      {"idle", release_s + (3.0 - 0.1) / 3.0},
  };
  ASSERT_EQ(run.changes.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE("change " + std::to_string(i) + " to " + expected[i].state);
    EXPECT_EQ(run.changes[i].state, expected[i].state);
    EXPECT_NEAR(run.changes[i].t_s, expected[i].t_s, frame_s + 1e-6);  // ±1 frame
  }
  EXPECT_EQ(run.jumps_fired, 1u);
  if (fps == 60) {
    EXPECT_EQ(run.palette_frames_checked, run.frames);
  }
  // It walked and ran forward (+Z), never sideways.
  EXPECT_GT(run.final_position.z, 5.0f);
  EXPECT_NEAR(run.final_position.x, 0.0f, 1e-4f);
  EXPECT_EQ(run.final_position.y, 0.0f);
}

INSTANTIATE_TEST_SUITE_P(FrameRates, RobotScript, ::testing::Values(30, 60, 144));

TEST(RobotCharacter, HasFourComponentsAndTheGesturesOnTheActionButtons) {
  const Robot& r = robot();
  World world;
  Result<Character> c = spawn_character(world, "robot", r.assets(), r.graph);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->actor->components().size(), 4u);
  EXPECT_EQ(c->input->map().action_triggers[0], "wave");
  EXPECT_EQ(c->input->map().action_triggers[1], "punch");
  EXPECT_EQ(c->mesh->skin_count(), r.asset.skins.size());
  const std::size_t machine = c->animation->root_machine_index();
  InputState wave;
  wave.action[0] = true;
  c->input->set_state(wave);
  world.tick(1.0 / 60.0);
  EXPECT_EQ(c->animation->machine_view(machine).state, "wave");
}

}  // namespace
}  // namespace sinew::scene::test
