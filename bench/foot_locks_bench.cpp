// Foot locks' cost per character-frame on the PAB biped (examples/pab-foot-locks.json: contacts on
// both toes, two locked legs over the locomotion machine and its walk / jog / run blend space),
// against the same graph rooted at the machine (no lock, no contacts), at 2 m/s (a walk/jog blend)
// and 4 m/s (jog/run); and the whole chain of examples/pab-locomotion-warped.json (contacts, two
// foot locks, a stride warp asked for 1.25x the blend's speed, an orientation warp at 45 degrees)
// against the same machine. One iteration = update(1/60 s) + evaluate. The global operator new is
// counted: "allocs" is the allocations per frame after the first (it must read 0).
// Run: foot_locks_bench --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/import/asset.hpp"

#include "count_allocations.hpp"  // tests/support: the global operator new, counted

using sinew::test::g_allocations;

namespace {

using namespace sinew;
using namespace sinew::graph;

[[noreturn]] void die(const std::string& message) {
  std::cerr << "foot_locks_bench: " << message << "\n";
  std::exit(1);
}

struct Pab {
  Asset asset;
  std::shared_ptr<const Binding> locked, unlocked, warped;
};

const Pab& pab() {
  static const Pab* loaded = [] {
    auto* p = new Pab;
    const std::string root = SINEW_SOURCE_DIR;
    auto asset = import_asset(root + "/assets/PabLocomotion/skeleton.fbx");
    if (!asset) die(asset.error().message);
    auto clips = import_asset(root + "/assets/PabLocomotion/locomotions.fbx");
    if (!clips) die(clips.error().message);
    if (auto error = add_clips_from(*asset, *clips)) die(error->message);
    p->asset = std::move(asset).value();
    std::ifstream file(root + "/examples/pab-foot-locks.json");
    std::stringstream text;
    text << file.rdbuf();
    const auto bind = [&](const std::string& graph) {
      auto def = load_definition_from_string(graph, "pab-foot-locks.json");
      if (!def) die(def.error().message);
      auto b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), p->asset.skeleton, p->asset.clips);
      if (!b) die(b.error().message);
      return std::make_shared<const Binding>(std::move(b).value());
    };
    p->locked = bind(text.str());
    // The same graph without the lock and without contacts: the machine at the root.
    nlohmann::json plain = nlohmann::json::parse(text.str());
    plain["root"] = {{"machine", "ground"}};
    plain.erase("foot_locks");
    plain.erase("contacts");
    p->unlocked = bind(plain.dump());
    std::ifstream warped_file(root + "/examples/pab-locomotion-warped.json");
    std::stringstream warped;
    warped << warped_file.rdbuf();
    p->warped = bind(warped.str());
    return p;
  }();
  return *loaded;
}

void run(benchmark::State& state, const std::shared_ptr<const Binding>& binding) {
  Instance instance(binding);
  const Definition& def = binding->definition();
  instance.set_number(*def.find_parameter("speed"), static_cast<double>(state.range(0)));
  if (auto requested = def.find_parameter("requested_speed")) instance.set_number(*requested, 1.25 * static_cast<double>(state.range(0)));
  if (auto angle = def.find_parameter("travel_angle")) instance.set_number(*angle, 45.0);
  std::vector<Transform> pose(binding->skeleton().joint_count());
  for (int i = 0; i < 120; ++i) {  // past the start transition
    instance.update(1.0 / 60.0);
    instance.evaluate(pose);
  }
  const long before = g_allocations.load();
  std::size_t frames = 0;
  for (auto _ : state) {
    instance.update(1.0 / 60.0);
    instance.evaluate(pose);
    benchmark::DoNotOptimize(pose.data());
    ++frames;
  }
  state.counters["allocs"] = static_cast<double>(g_allocations.load() - before) / static_cast<double>(frames);
}

void BM_BlendSpaceMachine(benchmark::State& state) { run(state, pab().unlocked); }
void BM_FootLocks(benchmark::State& state) { run(state, pab().locked); }

BENCHMARK(BM_BlendSpaceMachine)->Arg(2)->Arg(4);
void BM_WarpedChain(benchmark::State& state) { run(state, pab().warped); }

BENCHMARK(BM_FootLocks)->Arg(2)->Arg(4);
BENCHMARK(BM_WarpedChain)->Arg(2)->Arg(4);

}  // namespace

BENCHMARK_MAIN();
