// Soak: one hour of graph time at 60 fps (216,000 updates, each followed by an evaluate) on
// examples/robot-locomotion.json with seeded random speed changes and triggers. Memory stays flat
// (no allocation in any frame), and time does not drift: each frame, the root machine's
// state_time equals (frames since the state was entered) * dt and the current state's clip time
// equals that time wrapped (loop) or clamped (once), within 1e-6 s; a Player run for ten hours of
// 1/60 s steps sits within 1e-6 s of 10 h wrapped, and the clip sampled there equals the clip
// sampled at the exact wrapped time.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

#include "count_allocations.hpp"

using sinew::test::g_allocations;

namespace sinew::graph::test {
namespace {

constexpr double kDt_s = 1.0 / 60.0;
constexpr long kHourFrames = 216000;           // 3600 s at 60 fps
constexpr long kSettleFrames = 72000;          // the last 20 minutes: walking, no input
constexpr double kTimeTolerance_s = 1e-6;
constexpr float kPoseTolerance = 1e-5f;        // robot units / quaternion components, for 1e-6 s

struct Robot {
  Asset asset;
  std::shared_ptr<const Binding> binding;
};

const Robot& robot() {
  static const Robot* loaded = [] {
    auto* r = new Robot;
    Result<Asset> asset = import_asset(std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb");
    if (!asset) throw std::runtime_error(asset.error().message);
    r->asset = std::move(asset).value();
    Result<Definition> def = load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/robot-locomotion.json");
    if (!def) throw std::runtime_error(def.error().message);
    auto shared = std::make_shared<const Definition>(std::move(def).value());
    Result<Binding> binding = Binding::bind(shared, r->asset.skeleton, r->asset.clips);
    if (!binding) throw std::runtime_error(binding.error().message);
    r->binding = std::make_shared<const Binding>(std::move(binding).value());
    return r;
  }();
  return *loaded;
}

// Distance between two clip times on a loop of `duration_s` (0 and duration_s are the same time).
double loop_distance(double a, double b, double duration_s) {
  const double d = std::fabs(a - b);
  return std::min(d, duration_s - d);
}

TEST(GraphSoak, OneHourAtSixtyFpsAllocatesNothingAndDoesNotDrift) {
  const Robot& r = robot();
  const Definition& def = r.binding->definition();
  const ParamIndex speed = *def.find_parameter("speed");
  const ParamIndex triggers[] = {*def.find_parameter("jump"), *def.find_parameter("wave"),
                                 *def.find_parameter("punch")};
  ASSERT_EQ(def.nodes()[0].kind, NodeKind::kMachine);
  const std::uint32_t root_machine = def.nodes()[0].index;

  Instance instance(r.binding);
  std::vector<Transform> local(r.asset.skeleton.joint_count());
  std::vector<glm::mat4> model(r.asset.skeleton.joint_count());
  std::mt19937 random(20261216u);
  std::uniform_real_distribution<double> speed_of(0.0, 3.5);
  std::uniform_int_distribution<int> one_in(0, 599);

  // Frame 1 outside the count: whatever is lazily sized on first use may allocate then.
  instance.update(kDt_s);
  instance.evaluate(local);
  long entered_frame = 0;  // the frame at whose update the current state was entered
  long transitions = 0;
  long triggers_fired = 0;
  double worst_state_time_error_s = 0.0;
  double worst_clip_time_error_s = 0.0;
  const long allocations_before = g_allocations.load();
  for (long frame = 2; frame <= kHourFrames; ++frame) {
    if (frame <= kHourFrames - kSettleFrames) {
      const int roll = one_in(random);
      if (roll < 5) instance.set_number(speed, speed_of(random));  // about every 2 s
      if (roll == 5 || roll == 6) {
        instance.fire(triggers[static_cast<std::size_t>(frame) % 3]);  // about every 5 s
        ++triggers_fired;
      }
    } else if (frame == kHourFrames - kSettleFrames + 1) {
      instance.set_number(speed, 1.0);  // walk from here to the end
    }
    instance.update(kDt_s);
    instance.evaluate(local);
    local_to_model(r.asset.skeleton.parents(), local, model);

    const MachineRuntime& rt = instance.machine(root_machine);
    if (rt.state_time_s == 0.0) {  // a transition fired in this update and entered `current`
      entered_frame = frame;
      ++transitions;
    }
    const double in_state_s = static_cast<double>(frame - entered_frame) * kDt_s;
    worst_state_time_error_s = std::max(worst_state_time_error_s, std::fabs(rt.state_time_s - in_state_s));
    const Node& state_node = def.nodes()[def.state(def.machines()[root_machine], rt.current).node];
    ASSERT_EQ(state_node.kind, NodeKind::kClip);
    const Player& player = instance.clip(state_node.index).player;
    const double d = player.duration_s();
    const double error_s = player.mode() == PlayMode::kLoop
                               ? loop_distance(player.time_s(), std::fmod(in_state_s, d), d)
                               : std::fabs(player.time_s() - std::min(in_state_s, d));
    worst_clip_time_error_s = std::max(worst_clip_time_error_s, error_s);
  }
  EXPECT_EQ(g_allocations.load() - allocations_before, 0) << "allocations in " << kHourFrames - 1 << " frames";
  EXPECT_LE(worst_state_time_error_s, kTimeTolerance_s);
  EXPECT_LE(worst_clip_time_error_s, kTimeTolerance_s);
  // The run exercised the machine, and ended walking for the whole settle phase (20 minutes in
  // one state: the long-run case of the drift checks above).
  EXPECT_GT(transitions, 500);
  EXPECT_GT(triggers_fired, 400);
  EXPECT_EQ(def.state(def.machines()[root_machine], instance.machine(root_machine).current).name, "walk");
  EXPECT_GT(kHourFrames - entered_frame, kSettleFrames - 600);
}

TEST(GraphSoak, ClipTimeAfterTenHoursIsTheWrappedTime) {
  const Robot& r = robot();
  const auto running = r.asset.find_clip("Running");
  ASSERT_TRUE(running);
  const Clip& clip = r.asset.clips[*running];
  const double duration_s = clip.duration_s();
  constexpr long kTenHourFrames = 10 * kHourFrames;
  const double ten_hours_s = 36000.0;

  Player player;
  player.reset(duration_s, PlayMode::kLoop, 1.0, 0.0);
  for (long frame = 0; frame < kTenHourFrames; ++frame) player.advance(kDt_s);
  const double wrapped_s = std::fmod(ten_hours_s, duration_s);  // exact: fmod does not round
  EXPECT_LE(loop_distance(player.time_s(), wrapped_s, duration_s), kTimeTolerance_s)
      << player.time_s() << " vs " << wrapped_s;
  EXPECT_EQ(player.loop_count(), static_cast<std::uint64_t>(std::floor(ten_hours_s / duration_s)));

  SamplingCache cache;
  std::vector<Transform> at_player(r.asset.skeleton.joint_count());
  std::vector<Transform> at_exact(r.asset.skeleton.joint_count());
  sample_clip(clip, r.asset.skeleton.rest_local(), static_cast<float>(player.time_s()), cache, at_player);
  sample_clip(clip, r.asset.skeleton.rest_local(), static_cast<float>(wrapped_s), cache, at_exact);
  for (std::size_t j = 0; j < at_player.size(); ++j) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(at_player[j].translation[c], at_exact[j].translation[c], kPoseTolerance) << "joint " << j;
    }
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(at_player[j].rotation[c], at_exact[j].rotation[c], kPoseTolerance) << j;
  }
}

}  // namespace
}  // namespace sinew::graph::test
