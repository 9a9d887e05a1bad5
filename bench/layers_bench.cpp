// Layer and additive cost per character-frame on RobotExpressive (examples/robot-layers.json):
// walking with the upper-body Wave layer (model-space rotations) and the additive Yes nod, against
// the same graph with both weights 0 (the walk alone through the same nodes) and against the
// locomotion example walking. One iteration = update + evaluate + local_to_model + palettes.
// Run: layers_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skin.hpp"

namespace {

constexpr double kFrame_s = 1.0 / 60.0;

[[noreturn]] void die(const std::string& message) {
  std::cerr << "layers_bench: " << message << "\n";
  std::exit(1);
}

const sinew::Asset& robot() {
  static const sinew::Asset* loaded = [] {
    auto asset = sinew::import_asset(std::string(SINEW_SOURCE_DIR) + "/assets/RobotExpressive/RobotExpressive.glb");
    if (!asset) die(asset.error().message);
    return new sinew::Asset(std::move(asset).value());
  }();
  return *loaded;
}

std::shared_ptr<const sinew::graph::Binding> bind(const std::string& example) {
  auto def = sinew::graph::load_definition(std::string(SINEW_SOURCE_DIR) + "/examples/" + example);
  if (!def) die(def.error().message);
  auto shared = std::make_shared<const sinew::graph::Definition>(std::move(def).value());
  auto binding = sinew::graph::Binding::bind(shared, robot().skeleton, robot().clips);
  if (!binding) die(binding.error().message);
  return std::make_shared<const sinew::graph::Binding>(std::move(binding).value());
}

void run(benchmark::State& state, const std::string& example, double wave, double nod) {
  const sinew::Asset& asset = robot();
  sinew::graph::Instance instance(bind(example));
  const sinew::graph::Definition& def = instance.definition();
  instance.set_number(*def.find_parameter("speed"), 1.5);
  if (auto p = def.find_parameter("wave")) instance.set_number(*p, wave);
  if (auto p = def.find_parameter("nod")) instance.set_number(*p, nod);
  for (int i = 0; i < 60; ++i) instance.update(kFrame_s);  // past the idle -> walk fade
  std::vector<sinew::Transform> local(asset.skeleton.joint_count());
  std::vector<glm::mat4> model(asset.skeleton.joint_count());
  std::vector<std::vector<glm::mat4>> palettes;
  for (const sinew::Skin& skin : asset.skins) palettes.emplace_back(skin.joints.size());
  for (auto _ : state) {
    instance.update(kFrame_s);
    instance.evaluate(local);
    sinew::local_to_model(asset.skeleton.parents(), local, model);
    for (std::size_t s = 0; s < asset.skins.size(); ++s) sinew::compute_skinning_palette(asset.skins[s], model, palettes[s]);
    benchmark::DoNotOptimize(palettes.front().data());
  }
}

void BM_Locomotion_Walking(benchmark::State& state) { run(state, "robot-locomotion.json", 0.0, 0.0); }
void BM_Layers_WalkingOnly(benchmark::State& state) { run(state, "robot-layers.json", 0.0, 0.0); }
void BM_Layers_WaveModelSpace(benchmark::State& state) { run(state, "robot-layers.json", 1.0, 0.0); }
void BM_Layers_WaveModelSpaceAndNod(benchmark::State& state) { run(state, "robot-layers.json", 1.0, 1.0); }
BENCHMARK(BM_Locomotion_Walking);
BENCHMARK(BM_Layers_WalkingOnly);
BENCHMARK(BM_Layers_WaveModelSpace);
BENCHMARK(BM_Layers_WaveModelSpaceAndNod);

}  // namespace

BENCHMARK_MAIN();
