// CPU skinning of 10,000 vertices with four influences each over a 64-joint palette: linear blend
// (skin_vertices) against dual quaternions (compute_dual_quat_palette + skin_vertices_dqs), with
// and without normals, rigid joints and scaled ones (issue 22 item 5: DQS <= 1.5x LBS).
// Run: build/dev/bench/skinning_bench --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
// (bench/README.md, "Dual-quaternion skinning", reports the medians and their ratio).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/skin_dqs.hpp"

namespace {

constexpr std::size_t kVertices = 10000;
constexpr std::size_t kJoints = 64;

struct Workload {
  std::vector<glm::vec3> positions, normals, out_positions, out_normals;
  std::vector<sinew::InfluenceSet> sets;
  std::vector<glm::mat4> palette;
  std::vector<sinew::DualQuatJoint> dual_quat;
};

// Four distinct joints per vertex, weights descending and summing to 1; joints turned up to 90
// degrees about random axes and moved up to 1 unit (scaled 0.8-1.25 per axis when `scaled`).
Workload make_workload(bool scaled) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::uniform_int_distribution<int> joint(0, kJoints - 1);
  Workload w;
  w.sets.resize(1);
  for (std::size_t v = 0; v < kVertices; ++v) {
    w.positions.emplace_back(u(rng), u(rng), u(rng));
    w.normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.0f, 0.0f, 2.0f)));
    glm::u16vec4 j;
    for (int c = 0; c < 4; ++c) {
      bool repeated = true;
      while (repeated) {
        j[c] = static_cast<std::uint16_t>(joint(rng));
        repeated = false;
        for (int d = 0; d < c; ++d) repeated = repeated || j[d] == j[c];
      }
    }
    glm::vec4 weight(0.5f + 0.5f * std::abs(u(rng)), 0.3f * std::abs(u(rng)), 0.2f * std::abs(u(rng)), 0.1f * std::abs(u(rng)));
    weight /= weight.x + weight.y + weight.z + weight.w;
    w.sets[0].joints.push_back(j);
    w.sets[0].weights.push_back(weight);
  }
  for (std::size_t k = 0; k < kJoints; ++k) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng))) *
                  glm::rotate(glm::mat4(1.0f), 1.5707964f * u(rng), glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 0.01f));
    if (scaled) m = m * glm::scale(glm::mat4(1.0f), glm::vec3(1.0f + 0.25f * u(rng), 1.0f + 0.2f * u(rng), 1.0f + 0.2f * u(rng)));
    w.palette.push_back(m);
  }
  w.out_positions.resize(kVertices);
  w.out_normals.resize(kVertices);
  w.dual_quat.resize(kJoints);
  return w;
}

void BM_SkinLinear(benchmark::State& state) {
  Workload w = make_workload(state.range(1) != 0);
  const bool normals = state.range(0) != 0;
  for (auto _ : state) {
    sinew::skin_vertices(w.positions, normals ? std::span<const glm::vec3>(w.normals) : std::span<const glm::vec3>{}, w.sets,
                         w.palette, w.out_positions, normals ? std::span<glm::vec3>(w.out_normals) : std::span<glm::vec3>{});
    benchmark::DoNotOptimize(w.out_positions.data());
    benchmark::DoNotOptimize(w.out_normals.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kVertices));
}

// The palette's dual quaternions are computed inside the loop: what a frame pays.
void BM_SkinDualQuat(benchmark::State& state) {
  Workload w = make_workload(state.range(1) != 0);
  const bool normals = state.range(0) != 0;
  for (auto _ : state) {
    sinew::compute_dual_quat_palette(w.palette, w.dual_quat);
    sinew::skin_vertices_dqs(w.positions, normals ? std::span<const glm::vec3>(w.normals) : std::span<const glm::vec3>{},
                             w.sets, w.dual_quat, w.out_positions,
                             normals ? std::span<glm::vec3>(w.out_normals) : std::span<glm::vec3>{});
    benchmark::DoNotOptimize(w.out_positions.data());
    benchmark::DoNotOptimize(w.out_normals.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kVertices));
}

void BM_DualQuatPalette(benchmark::State& state) {
  Workload w = make_workload(state.range(0) != 0);
  for (auto _ : state) {
    sinew::compute_dual_quat_palette(w.palette, w.dual_quat);
    benchmark::DoNotOptimize(w.dual_quat.data());
  }
}

// Args: {normals, scaled joints}.
BENCHMARK(BM_SkinLinear)->ArgNames({"normals", "scaled"})->Args({0, 0})->Args({1, 0})->Args({1, 1});
BENCHMARK(BM_SkinDualQuat)->ArgNames({"normals", "scaled"})->Args({0, 0})->Args({1, 0})->Args({1, 1});
BENCHMARK(BM_DualQuatPalette)->ArgNames({"scaled"})->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
