// Graph cost per character-frame for examples/robot-locomotion.json on RobotExpressive:
// update + evaluate + local_to_model + skinning palettes, next to bare clip sampling.
// One iteration = one character-frame, so the reported time is ns per character-frame.
// Run: graph_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/script.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace {

constexpr double kFrame_s = 1.0 / 60.0;

struct Demo {
  sinew::Asset asset;
  std::shared_ptr<const sinew::graph::Binding> binding;
  sinew::graph::Script script;
};

[[noreturn]] void die(const std::string& message) {
  std::cerr << "graph_bench: " << message << "\n";
  std::exit(1);
}

const Demo& demo() {
  static const Demo* loaded = [] {
    auto* d = new Demo;
    const std::string root = SINEW_SOURCE_DIR;
    auto asset = sinew::import_asset(root + "/assets/RobotExpressive/RobotExpressive.glb");
    if (!asset) die(asset.error().message);
    d->asset = std::move(asset).value();
    auto def = sinew::graph::load_definition(root + "/examples/robot-locomotion.json");
    if (!def) die(def.error().message);
    auto shared = std::make_shared<const sinew::graph::Definition>(std::move(def).value());
    auto binding = sinew::graph::Binding::bind(shared, d->asset.skeleton, d->asset.clips);
    if (!binding) die(binding.error().message);
    d->binding = std::make_shared<const sinew::graph::Binding>(std::move(binding).value());
    std::ifstream in(root + "/examples/scripts/robot-demo.json");
    std::ostringstream text;
    text << in.rdbuf();
    auto script = sinew::graph::parse_script(text.str(), "robot-demo.json", *shared);
    if (!script) die(script.error().message);
    d->script = std::move(script).value();
    return d;
  }();
  return *loaded;
}

// Buffers of one character: local and model pose, one palette per skin.
struct Character {
  explicit Character(const sinew::Asset& asset)
      : local(asset.skeleton.joint_count()), model(asset.skeleton.joint_count()) {
    for (const sinew::Skin& skin : asset.skins) palettes.emplace_back(skin.joints.size());
  }
  void pose_to_palettes(const sinew::Asset& asset) {
    sinew::local_to_model(asset.skeleton.parents(), local, model);
    for (std::size_t s = 0; s < asset.skins.size(); ++s) {
      sinew::compute_skinning_palette(asset.skins[s], model, palettes[s]);
    }
  }
  std::vector<sinew::Transform> local;
  std::vector<glm::mat4> model;
  std::vector<std::vector<glm::mat4>> palettes;
};

// The demo script on a 10 s loop: idle, walk, run, jump, idle, wave (about 12% of frames fade).
void BM_GraphFrame_DemoScript(benchmark::State& state) {
  const Demo& d = demo();
  sinew::graph::Instance instance(d.binding);
  Character character(d.asset);
  double t = 0.0;
  std::size_t next = 0;
  for (auto _ : state) {
    t += kFrame_s;
    if (t > 10.0) {
      t = 0.0;
      next = 0;
      instance.reset();
    }
    next = sinew::graph::apply_script(d.script, next, t, instance);
    instance.update(kFrame_s);
    instance.evaluate(character.local);
    character.pose_to_palettes(d.asset);
    benchmark::DoNotOptimize(character.palettes.front().data());
  }
}
BENCHMARK(BM_GraphFrame_DemoScript);

// Walking steadily: one clip sampled per frame, no fade.
void BM_GraphFrame_Walking(benchmark::State& state) {
  const Demo& d = demo();
  sinew::graph::Instance instance(d.binding);
  Character character(d.asset);
  instance.set_number(*instance.definition().find_parameter("speed"), 1.5);
  for (int i = 0; i < 60; ++i) instance.update(kFrame_s);  // past the idle -> walk fade
  for (auto _ : state) {
    instance.update(kFrame_s);
    instance.evaluate(character.local);
    character.pose_to_palettes(d.asset);
    benchmark::DoNotOptimize(character.palettes.front().data());
  }
}
BENCHMARK(BM_GraphFrame_Walking);

// Always mid-fade (walk <-> run toggled every 0.1 s, fades of 0.2 s interrupt each other).
void BM_GraphFrame_Crossfading(benchmark::State& state) {
  const Demo& d = demo();
  sinew::graph::Instance instance(d.binding);
  Character character(d.asset);
  const auto speed = *instance.definition().find_parameter("speed");
  int frame = 0;
  for (auto _ : state) {
    instance.set_number(speed, (frame++ / 6) % 2 == 0 ? 1.5 : 3.0);
    instance.update(kFrame_s);
    instance.evaluate(character.local);
    character.pose_to_palettes(d.asset);
    benchmark::DoNotOptimize(character.palettes.front().data());
  }
}
BENCHMARK(BM_GraphFrame_Crossfading);

// Baseline: the Walking clip sampled directly, then the same local_to_model + palettes.
void BM_BareClip_Walking(benchmark::State& state) {
  const Demo& d = demo();
  const sinew::Clip& clip = d.asset.clips[*d.asset.find_clip("Walking")];
  sinew::SamplingCache cache(clip);
  Character character(d.asset);
  double t = 0.0;
  for (auto _ : state) {
    t += kFrame_s;
    if (t > static_cast<double>(clip.duration_s())) t = 0.0;
    sinew::sample_clip(clip, d.asset.skeleton.rest_local(), static_cast<float>(t), cache, character.local);
    character.pose_to_palettes(d.asset);
    benchmark::DoNotOptimize(character.palettes.front().data());
  }
}
BENCHMARK(BM_BareClip_Walking);

// Baseline without the pose-to-palette work: sample_clip alone.
void BM_BareClip_Walking_SampleOnly(benchmark::State& state) {
  const Demo& d = demo();
  const sinew::Clip& clip = d.asset.clips[*d.asset.find_clip("Walking")];
  sinew::SamplingCache cache(clip);
  std::vector<sinew::Transform> local(d.asset.skeleton.joint_count());
  double t = 0.0;
  for (auto _ : state) {
    t += kFrame_s;
    if (t > static_cast<double>(clip.duration_s())) t = 0.0;
    sinew::sample_clip(clip, d.asset.skeleton.rest_local(), static_cast<float>(t), cache, local);
    benchmark::DoNotOptimize(local.data());
  }
}
BENCHMARK(BM_BareClip_Walking_SampleOnly);

// examples/robot-inertialize.json: run -> punch over 0.3 s, the same switch as a crossfade from
// the frozen snapshot (Arg 0), a crossfade with the source still playing (Arg 1) or an
// inertialized transition (Arg 2). Every frame is inside the
// transition: 18 frames from the switch (0.283 s of 0.3 s), then a reset and the next switch, so
// the switch frame (the snapshot, or the source and target evaluated to start the decay) counts
// once in 18.
void BM_GraphFrame_PunchTransition(benchmark::State& state) {
  static const std::shared_ptr<const sinew::graph::Binding> binding = [] {
    const std::string root = SINEW_SOURCE_DIR;
    auto def = sinew::graph::load_definition(root + "/examples/robot-inertialize.json");
    if (!def) die(def.error().message);
    auto shared = std::make_shared<const sinew::graph::Definition>(std::move(def).value());
    auto bound = sinew::graph::Binding::bind(shared, demo().asset.skeleton, demo().asset.clips);
    if (!bound) die(bound.error().message);
    return std::make_shared<const sinew::graph::Binding>(std::move(bound).value());
  }();
  const Demo& d = demo();
  sinew::graph::Instance instance(binding);
  Character character(d.asset);
  const auto punch = *instance.definition().find_parameter("punch");
  const auto style = *instance.definition().find_parameter("style");
  const auto restart = [&] {
    instance.reset();
    instance.set_number(style, static_cast<double>(state.range(0)));
    instance.update(kFrame_s);
    instance.evaluate(character.local);
    instance.fire(punch);
  };
  restart();
  int frame = 0;
  for (auto _ : state) {
    instance.update(kFrame_s);
    instance.evaluate(character.local);
    character.pose_to_palettes(d.asset);
    benchmark::DoNotOptimize(character.palettes.front().data());
    if (++frame == 18) {
      state.PauseTiming();
      restart();
      frame = 0;
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_GraphFrame_PunchTransition)->Arg(0)->Arg(1)->Arg(2);

// The Fox on a graph: its Walk and Run blended 50/50 by a blend node (no curves: the Fox has no
// morph targets and the graph names none). The same source builds against older libraries, so
// bench/curves_cost.sh measures it before and after a change.
void BM_GraphFrame_FoxBlend(benchmark::State& state) {
  static const sinew::Asset* fox = [] {
    auto asset = sinew::import_asset(std::string(SINEW_SOURCE_DIR) + "/assets/Fox/Fox.glb");
    if (!asset) die(asset.error().message);
    return new sinew::Asset(std::move(asset).value());
  }();
  static const std::shared_ptr<const sinew::graph::Binding> binding = [] {
    auto def = sinew::graph::load_definition_from_string(R"({"format": "sinew-graph", "version": 1,
        "parameters": [{"name": "w", "type": "float", "default": 0.5}],
        "blends": [{"name": "walk_run", "parameter": "w", "range": [0, 1], "from": {"clip": "Walk"}, "to": {"clip": "Run"}}],
        "root": {"blend": "walk_run"}})", "fox.json");
    if (!def) die(def.error().message);
    auto shared = std::make_shared<const sinew::graph::Definition>(std::move(def).value());
    auto bound = sinew::graph::Binding::bind(shared, fox->skeleton, fox->clips);
    if (!bound) die(bound.error().message);
    return std::make_shared<const sinew::graph::Binding>(std::move(bound).value());
  }();
  sinew::graph::Instance instance(binding);
  Character character(*fox);
  for (auto _ : state) {
    instance.update(kFrame_s);
    instance.evaluate(character.local);
    character.pose_to_palettes(*fox);
    benchmark::DoNotOptimize(character.palettes.front().data());
  }
}
BENCHMARK(BM_GraphFrame_FoxBlend);

}  // namespace

BENCHMARK_MAIN();
