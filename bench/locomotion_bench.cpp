// Locomotion cost per character-frame on the PAB biped (assets/PabLocomotion/locomotions.fbx,
// 69 joints): a synced 1D blend space over walk / jog / run with marker sync and extracted root
// motion (update + evaluate), next to sampling the same three clips plainly (three sample_clip
// calls, forward cursors), and two clips plus one blend_two (what the space evaluates between two
// samples). One iteration = one character-frame.
// Run: locomotion_bench --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace {

constexpr double kFrame_s = 1.0 / 60.0;
const char* const kClips[] = {"walk", "jog", "run"};

struct Pab {
  sinew::Asset asset;
  std::shared_ptr<const sinew::graph::Binding> binding;
  std::shared_ptr<const sinew::graph::Binding> with_events;  // the same graph, two footsteps per clip
  std::vector<const sinew::Clip*> clips;
};

[[noreturn]] void die(const std::string& message) {
  std::cerr << "locomotion_bench: " << message << "\n";
  std::exit(1);
}

const Pab& pab() {
  static const Pab* loaded = [] {
    auto* p = new Pab;
    auto asset = sinew::import_asset(std::string(SINEW_SOURCE_DIR) + "/assets/PabLocomotion/locomotions.fbx");
    if (!asset) die(asset.error().message);
    p->asset = std::move(asset).value();
    using namespace sinew::graph;
    GraphBuilder g;
    g.parameter("speed", ParamType::kFloat, 1.0);
    BlendSpaceDesc& space = g.blend_space("move", {"speed"});
    for (const char* clip : kClips) {
      add_sample(space, clip_motion(clip), {0.0}).position[0].source = AxisValueDesc::Source::kSpeed;
      ClipSettingsDesc& settings = g.clip_settings(clip);
      settings.root_motion = RootMotionMode::kExtract;
      settings.root_joint = "Hips";
      settings.extract_yaw = false;
      settings.markers_from_joints = {{"foot_l_down", "LeftFoot"}, {"foot_r_down", "RightFoot"}};
    }
    GraphDesc desc = std::move(g).take();
    desc.meters_per_unit = 0.01;
    desc.root = blend_space_motion("move");
    const auto bind = [&](const GraphDesc& d) {
      auto def = compile(d, "locomotion_bench");
      if (!def) die(def.error().message);
      auto binding = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), p->asset.skeleton,
                                   p->asset.clips);
      if (!binding) die(binding.error().message);
      return std::make_shared<const Binding>(std::move(binding).value());
    };
    p->binding = bind(desc);
    for (ClipSettingsDesc& settings : desc.clip_settings) {
      settings.events = {{"footstep_r", 0.27, std::nullopt}, {"footstep_l", 0.6, std::nullopt}};
    }
    p->with_events = bind(desc);
    for (const char* name : kClips) {
      const long index = find_clip_index(p->asset.clips, name);
      if (index < 0) die(std::string("no clip ") + name);
      p->clips.push_back(&p->asset.clips[static_cast<std::size_t>(index)]);
    }
    return p;
  }();
  return *loaded;
}

// Speeds sweep 1 -> 5 -> 1 m/s over 8 s, so the weights move between walk, jog and run.
double speed_at(long frame) {
  const double t = static_cast<double>(frame % 480) / 480.0;
  return 1.0 + 4.0 * (t < 0.5 ? 2.0 * t : 2.0 - 2.0 * t);
}

void BM_PabBlendSpaceSyncedRootMotion(benchmark::State& state) {
  const Pab& p = pab();
  sinew::graph::Instance instance(p.binding);
  std::vector<sinew::Transform> local(p.asset.skeleton.joint_count());
  long frame = 0;
  double distance = 0.0;
  for (auto _ : state) {
    instance.set_number(0, speed_at(frame++));
    instance.update(kFrame_s);
    distance += static_cast<double>(instance.root_motion().translation.z);
    instance.evaluate(local);
    benchmark::DoNotOptimize(local.data());
  }
  benchmark::DoNotOptimize(distance);
}
BENCHMARK(BM_PabBlendSpaceSyncedRootMotion);

// update() alone (the clocks, weights, root motion and events), without and with footstep events.
void update_only(benchmark::State& state, const std::shared_ptr<const sinew::graph::Binding>& binding) {
  sinew::graph::Instance instance(binding);
  long frame = 0;
  std::size_t events = 0;
  for (auto _ : state) {
    instance.set_number(0, speed_at(frame++));
    instance.update(kFrame_s);
    events += instance.events().size();
  }
  benchmark::DoNotOptimize(events);
  state.counters["events_per_frame"] = static_cast<double>(events) / static_cast<double>(frame);
}
void BM_PabUpdateOnly(benchmark::State& state) { update_only(state, pab().binding); }
BENCHMARK(BM_PabUpdateOnly);
void BM_PabUpdateOnlyWithEvents(benchmark::State& state) { update_only(state, pab().with_events); }
BENCHMARK(BM_PabUpdateOnlyWithEvents);

void BM_PabSampleThreeClips(benchmark::State& state) {
  const Pab& p = pab();
  std::vector<sinew::SamplingCache> caches;
  for (const sinew::Clip* clip : p.clips) caches.emplace_back(*clip);
  std::vector<sinew::Transform> local(p.asset.skeleton.joint_count());
  double t = 0.0;
  for (auto _ : state) {
    t += kFrame_s;
    for (std::size_t c = 0; c < p.clips.size(); ++c) {
      const double d = static_cast<double>(p.clips[c]->duration_s());
      sinew::sample_clip(*p.clips[c], p.asset.skeleton.rest_local(), static_cast<float>(t - d * static_cast<long>(t / d)),
                         caches[c], local);
      benchmark::DoNotOptimize(local.data());
    }
  }
}
BENCHMARK(BM_PabSampleThreeClips);

void BM_PabSampleTwoClipsAndBlend(benchmark::State& state) {
  const Pab& p = pab();
  std::vector<sinew::SamplingCache> caches;
  for (std::size_t c = 0; c < 2; ++c) caches.emplace_back(*p.clips[c]);
  std::vector<sinew::Transform> a(p.asset.skeleton.joint_count()), b(a.size());
  double t = 0.0;
  for (auto _ : state) {
    t += kFrame_s;
    const double d0 = static_cast<double>(p.clips[0]->duration_s()), d1 = static_cast<double>(p.clips[1]->duration_s());
    sinew::sample_clip(*p.clips[0], p.asset.skeleton.rest_local(), static_cast<float>(t - d0 * static_cast<long>(t / d0)), caches[0], a);
    sinew::sample_clip(*p.clips[1], p.asset.skeleton.rest_local(), static_cast<float>(t - d1 * static_cast<long>(t / d1)), caches[1], b);
    sinew::blend_two(a, b, 0.5f, a);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_PabSampleTwoClipsAndBlend);

}  // namespace

BENCHMARK_MAIN();
