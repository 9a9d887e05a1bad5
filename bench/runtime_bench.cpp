// The runtime's per-frame stages on the Fox (24 joints + 1 non-joint root), one character:
// sampling one clip forward, a two-pose blend, local-to-model, the skinning palette, and the whole
// frame of `sinew bench`. Run: build/dev/bench/runtime_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true   (medians are what bench/README.md reports)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "blend_character.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/inertialization.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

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

// Two-bone IK on one of the Fox's legs (the first leaf three levels deep: a foot), from the Run pose,
// the locals restored each time (a 25-joint copy, part of the measured time).
void BM_TwoBoneIk(benchmark::State& state) {
  const sinew::Skeleton& skeleton = fox().skeleton;
  const std::size_t n = skeleton.joint_count();
  std::vector<sinew::Transform> input(n), local(n);
  sinew::SamplingCache cache(clip("Run"));
  sinew::sample_clip(clip("Run"), skeleton.rest_local(), 0.3f, cache, input);
  std::vector<glm::mat4> model(n);
  sinew::local_to_model(skeleton.parents(), input, model);
  sinew::TwoBoneChain chain;
  for (std::size_t j = 0; j < n && chain.root == sinew::kNoJoint; ++j) {
    const auto end = static_cast<sinew::JointIndex>(j);
    if (!skeleton.children(end).empty() || skeleton.parents()[j] == sinew::kNoJoint) continue;
    const sinew::JointIndex mid = skeleton.parents()[j];
    if (skeleton.parents()[static_cast<std::size_t>(mid)] != sinew::kNoJoint)
      chain = {skeleton.parents()[static_cast<std::size_t>(mid)], mid, end};
  }
  const glm::vec3 end = glm::vec3(model[static_cast<std::size_t>(chain.end)][3]);
  const glm::vec3 root = glm::vec3(model[static_cast<std::size_t>(chain.root)][3]);
  const glm::vec3 target = root + (end - root) * 0.8f + glm::vec3(0.0f, 0.0f, 0.1f * glm::length(end - root));
  sinew::TwoBoneIkSettings settings;
  settings.pole_model = root + glm::vec3(0.0f, 0.0f, 10.0f);
  for (auto _ : state) {
    local = input;
    benchmark::DoNotOptimize(sinew::solve_two_bone_ik(chain, target, settings, model, local));
    benchmark::DoNotOptimize(local.data());
  }
}
BENCHMARK(BM_TwoBoneIk);

// Inertialization on the whole Fox: the switch (from Walk to Run at 60 Hz) and one frame's apply.
struct InertialFox {
  std::vector<sinew::Transform> walk_prev, walk, run_prev, run;
  std::vector<sinew::InertialJoint> state;
  InertialFox() {
    const std::size_t n = fox().skeleton.joint_count();
    walk_prev.resize(n), walk.resize(n), run_prev.resize(n), run.resize(n), state.resize(n);
    sinew::SamplingCache cw(clip("Walk")), cr(clip("Run"));
    const auto rest = fox().skeleton.rest_local();
    sinew::sample_clip(clip("Walk"), rest, 0.3f - 1.0f / 60.0f, cw, walk_prev);
    sinew::sample_clip(clip("Walk"), rest, 0.3f, cw, walk);
    sinew::sample_clip(clip("Run"), rest, 0.1f - 1.0f / 60.0f, cr, run_prev);
    sinew::sample_clip(clip("Run"), rest, 0.1f, cr, run);
    sinew::start_inertialization(walk_prev, walk, run_prev, run, 1.0f / 60.0f, 0.3f, state);
  }
};

void BM_InertializationStart(benchmark::State& state) {
  InertialFox f;
  for (auto _ : state) {
    sinew::start_inertialization(f.walk_prev, f.walk, f.run_prev, f.run, 1.0f / 60.0f, 0.3f, f.state);
    benchmark::DoNotOptimize(f.state.data());
  }
}
BENCHMARK(BM_InertializationStart);

void BM_InertializationApply(benchmark::State& state) {
  InertialFox f;
  std::vector<sinew::Transform> out(f.run.size());
  float t = 0.0f;
  for (auto _ : state) {
    t = t >= 0.29f ? 0.0f : t + 1.0f / 600.0f;
    sinew::apply_inertialization(f.state, t, f.run, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_InertializationApply);

}  // namespace

BENCHMARK_MAIN();
