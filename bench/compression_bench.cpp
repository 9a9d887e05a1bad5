// Raw against compressed clips, one character: sampling one clip forward at 1/60 s, sampling at
// random times, and the whole frame of `sinew bench` (two clips sampled forward, a 50/50 blend,
// local-to-model, the skinning palettes) on the Fox (Walk + Run), RobotExpressive (Walking +
// Running), the PAB biped (walk + jog) and CMU 01_01 (its one clip twice). Clips compressed with
// the default settings (0.01 cm at 3 cm) in each file's unit (metres for glTF, centimetres for
// the PAB's FBX, 1/0.45 inch for CMU's BVH: tests/runtime/compressed_clip_assets_test.cpp). Run:
//   build/dev/bench/compression_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <type_traits>

#include "sinew/import/asset.hpp"
#include "sinew/offline/clip_compressor.hpp"
#include "sinew/runtime/compressed_clip.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace {

struct Model {
  sinew::Asset asset;
  std::vector<sinew::CompressedClip> compressed;  // per clip of the asset (empty where it failed)
};

// The length of one unit of the file in metres.
double unit_m(const std::string& path) {
  if (path.find("PabLocomotion") != std::string::npos) return 0.01;
  if (path.find("CMU_01_01") != std::string::npos) return 0.0254 / 0.45;
  return 1.0;
}

const Model& model(const std::string& path) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto& slot = cache[path];
  if (!slot) {
    auto a = sinew::import_asset(std::string(SINEW_ASSETS_DIR) + "/" + path);
    if (!a) {
      std::cerr << a.error().message << "\n";
      std::exit(1);
    }
    slot = std::make_unique<Model>();
    slot->asset = std::move(a.value());
    sinew::CompressionSettings settings;
    settings.tolerance = static_cast<float>(static_cast<double>(settings.tolerance) / unit_m(path));
    settings.virtual_vertex_distance = static_cast<float>(static_cast<double>(settings.virtual_vertex_distance) / unit_m(path));
    for (const sinew::Clip& clip : slot->asset.clips) {
      auto c = sinew::compress_clip(slot->asset.skeleton, clip, settings);
      slot->compressed.push_back(c ? std::move(c.value()) : sinew::CompressedClip{});
    }
  }
  return *slot;
}

std::size_t clip_index(const Model& m, const char* name) { return *m.asset.find_clip(name); }

float loop_time(double t, float duration) {
  const double d = duration;
  return d <= 0.0 ? 0.0f : static_cast<float>(t - d * static_cast<double>(static_cast<long long>(t / d)));
}

// The sampler and cache of a clip kind: sinew::Clip with SamplingCache, or CompressedClip with
// CompressedSamplingCache.
template <typename ClipT>
using CacheOf = std::conditional_t<std::is_same_v<ClipT, sinew::Clip>, sinew::SamplingCache, sinew::CompressedSamplingCache>;

template <typename ClipT>
const ClipT& pick(const Model& m, std::size_t clip) {
  if constexpr (std::is_same_v<ClipT, sinew::Clip>) {
    return m.asset.clips[clip];
  } else {
    return m.compressed[clip];
  }
}

template <typename ClipT>
void sample_forward(benchmark::State& state, const char* path, const char* clip_name) {
  const Model& m = model(path);
  const ClipT& clip = pick<ClipT>(m, clip_index(m, clip_name));
  CacheOf<ClipT> cache(clip);
  std::vector<sinew::Transform> local(m.asset.skeleton.joint_count());
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0 / 60.0;
    sinew::sample_clip(clip, m.asset.skeleton.rest_local(), loop_time(t, clip.duration_s()), cache, local);
    benchmark::DoNotOptimize(local.data());
  }
}

template <typename ClipT>
void sample_random(benchmark::State& state, const char* path, const char* clip_name) {
  const Model& m = model(path);
  const ClipT& clip = pick<ClipT>(m, clip_index(m, clip_name));
  CacheOf<ClipT> cache(clip);
  std::vector<sinew::Transform> local(m.asset.skeleton.joint_count());
  unsigned seed = 1;
  for (auto _ : state) {
    seed = seed * 1664525u + 1013904223u;
    const float t = static_cast<float>(seed >> 8) / static_cast<float>(1u << 24) * clip.duration_s();
    sinew::sample_clip(clip, m.asset.skeleton.rest_local(), t, cache, local);
    benchmark::DoNotOptimize(local.data());
  }
}

// One character-frame, not inlined so that callgrind counts its instructions per call
// (callgrind_annotate --inclusive=yes: Ir of frame_step<...> over its calls).
template <typename ClipT>
[[gnu::noinline]] void frame_step(const Model& m, const ClipT& a, const ClipT& b, double t, CacheOf<ClipT>& cache_a,
                                  CacheOf<ClipT>& cache_b, std::vector<sinew::Transform>& local_a,
                                  std::vector<sinew::Transform>& local_b, std::vector<sinew::Transform>& local,
                                  std::vector<glm::mat4>& model_space, std::vector<std::vector<glm::mat4>>& palettes) {
  const sinew::Skeleton& s = m.asset.skeleton;
  sinew::sample_clip(a, s.rest_local(), loop_time(t, a.duration_s()), cache_a, local_a);
  sinew::sample_clip(b, s.rest_local(), loop_time(t, b.duration_s()), cache_b, local_b);
  sinew::blend_two(local_a, local_b, 0.5f, local);
  sinew::local_to_model(s.parents(), local, model_space);
  for (std::size_t k = 0; k < palettes.size(); ++k) sinew::compute_skinning_palette(m.asset.skins[k], model_space, palettes[k]);
}

template <typename ClipT>
void character_frame(benchmark::State& state, const char* path, const char* a_name, const char* b_name) {
  const Model& m = model(path);
  const sinew::Skeleton& s = m.asset.skeleton;
  const ClipT& a = pick<ClipT>(m, clip_index(m, a_name));
  const ClipT& b = pick<ClipT>(m, clip_index(m, b_name));
  CacheOf<ClipT> cache_a(a), cache_b(b);
  const std::size_t n = s.joint_count();
  std::vector<sinew::Transform> local_a(n), local_b(n), local(n);
  std::vector<glm::mat4> model_space(n);
  std::vector<std::vector<glm::mat4>> palettes;
  for (const sinew::Skin& skin : m.asset.skins) palettes.emplace_back(skin.joints.size());
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0 / 60.0;
    frame_step(m, a, b, t, cache_a, cache_b, local_a, local_b, local, model_space, palettes);
    benchmark::DoNotOptimize(model_space.data());
  }
}

constexpr const char* kFox = "Fox/Fox.glb";
constexpr const char* kRobot = "RobotExpressive/RobotExpressive.glb";
constexpr const char* kPab = "PabLocomotion/locomotions.fbx";
constexpr const char* kCmu = "CMU_01_01/01_01.bvh";

void register_all() {
  using sinew::Clip;
  using sinew::CompressedClip;
  benchmark::RegisterBenchmark("sample_forward/fox_run/raw", sample_forward<Clip>, kFox, "Run");
  benchmark::RegisterBenchmark("sample_forward/fox_run/compressed", sample_forward<CompressedClip>, kFox, "Run");
  benchmark::RegisterBenchmark("sample_random/fox_run/raw", sample_random<Clip>, kFox, "Run");
  benchmark::RegisterBenchmark("sample_random/fox_run/compressed", sample_random<CompressedClip>, kFox, "Run");
  benchmark::RegisterBenchmark("sample_forward/cmu/raw", sample_forward<Clip>, kCmu, "Motion");
  benchmark::RegisterBenchmark("sample_forward/cmu/compressed", sample_forward<CompressedClip>, kCmu, "Motion");
  benchmark::RegisterBenchmark("frame/fox/raw", character_frame<Clip>, kFox, "Walk", "Run");
  benchmark::RegisterBenchmark("frame/fox/compressed", character_frame<CompressedClip>, kFox, "Walk", "Run");
  benchmark::RegisterBenchmark("frame/robot/raw", character_frame<Clip>, kRobot, "Walking", "Running");
  benchmark::RegisterBenchmark("frame/robot/compressed", character_frame<CompressedClip>, kRobot, "Walking", "Running");
  benchmark::RegisterBenchmark("frame/pab/raw", character_frame<Clip>, kPab, "walk", "jog");
  benchmark::RegisterBenchmark("frame/pab/compressed", character_frame<CompressedClip>, kPab, "walk", "jog");
  benchmark::RegisterBenchmark("frame/cmu/raw", character_frame<Clip>, kCmu, "Motion", "Motion");
  benchmark::RegisterBenchmark("frame/cmu/compressed", character_frame<CompressedClip>, kCmu, "Motion", "Motion");
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
