// The runtime's per-frame stages on the Fox (24 joints + 1 non-joint root), one character:
// sampling one clip forward, a two-pose blend, local-to-model, the skinning palette, and the whole
// frame of `sinew bench`. Run: build/dev/bench/runtime_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true   (medians are what bench/README.md reports)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "blend_character.hpp"
#include "sinew/import/asset.hpp"

namespace {

const sinew::Asset& fox() {
  static const sinew::Asset asset = [] {
    auto a = sinew::import_asset(std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb");
    if (!a) {
      std::cerr << a.error().message << "\n";
      std::exit(1);
    }
    return std::move(a.value());
  }();
  return asset;
}

const sinew::Clip& clip(const char* name) { return fox().clips[*fox().find_clip(name)]; }

void BM_SampleForward(benchmark::State& state) {
  const sinew::Clip& run = clip("Run");
  sinew::SamplingCache cache(run);
  std::vector<sinew::Transform> local(fox().skeleton.joint_count());
  float t = 0.0f;
  for (auto _ : state) {
    t += 1.0f / 60.0f;
    if (t > run.duration_s()) t -= run.duration_s();
    sinew::sample_clip(run, fox().skeleton.rest_local(), t, cache, local);
    benchmark::DoNotOptimize(local.data());
  }
}
BENCHMARK(BM_SampleForward);

void BM_SampleRandomAccess(benchmark::State& state) {
  const sinew::Clip& run = clip("Run");
  sinew::SamplingCache cache(run);
  std::vector<sinew::Transform> local(fox().skeleton.joint_count());
  unsigned seed = 1;
  for (auto _ : state) {
    seed = seed * 1664525u + 1013904223u;
    const float t = static_cast<float>(seed >> 8) / static_cast<float>(1u << 24) * run.duration_s();
    sinew::sample_clip(run, fox().skeleton.rest_local(), t, cache, local);
    benchmark::DoNotOptimize(local.data());
  }
}
BENCHMARK(BM_SampleRandomAccess);

void BM_BlendTwo(benchmark::State& state) {
  const std::size_t n = fox().skeleton.joint_count();
  std::vector<sinew::Transform> a(n), b(n), out(n);
  sinew::SamplingCache ca(clip("Walk")), cb(clip("Run"));
  sinew::sample_clip(clip("Walk"), fox().skeleton.rest_local(), 0.3f, ca, a);
  sinew::sample_clip(clip("Run"), fox().skeleton.rest_local(), 0.3f, cb, b);
  for (auto _ : state) {
    sinew::blend_two(a, b, 0.5f, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_BlendTwo);

void BM_LocalToModel(benchmark::State& state) {
  const std::size_t n = fox().skeleton.joint_count();
  std::vector<glm::mat4> model(n);
  for (auto _ : state) {
    sinew::local_to_model(fox().skeleton.parents(), fox().skeleton.rest_local(), model);
    benchmark::DoNotOptimize(model.data());
  }
}
BENCHMARK(BM_LocalToModel);

void BM_SkinningPalette(benchmark::State& state) {
  const std::size_t n = fox().skeleton.joint_count();
  std::vector<glm::mat4> model(n), palette(fox().skins[0].joints.size());
  sinew::local_to_model(fox().skeleton.parents(), fox().skeleton.rest_local(), model);
  for (auto _ : state) {
    sinew::compute_skinning_palette(fox().skins[0], model, palette);
    benchmark::DoNotOptimize(palette.data());
  }
}
BENCHMARK(BM_SkinningPalette);

void BM_CharacterFrame(benchmark::State& state) {
  sinew::cli::BlendCharacter character(fox(), clip("Walk"), clip("Run"), 0.5f, 0.0);
  sinew::cli::BlendScratch scratch(fox().skeleton);
  for (auto _ : state) {
    character.update(1.0 / 60.0, scratch);
    benchmark::DoNotOptimize(character.palettes().data());
  }
}
BENCHMARK(BM_CharacterFrame);

}  // namespace

BENCHMARK_MAIN();
