// A retargeted pose against sampling the source clip, on the real rigs: CMU 01_01 (38 joints) on
// the PAB biped (69 joints), PAB walk (69) on RobotExpressive and on CesiumMan, RobotExpressive
// Walking on the PAB biped. One iteration = one pose at 120 Hz, looping the clip:
//   sample/<case>            sample_clip of the source (what playing the source costs)
//   sample_retarget/<case>   the same sample, then Retargeter::retarget (FK + pelvis + IK goals +
//                            contacts + two-bone IK) into the target pose
// and, after the run, the ratio of the CPU-time medians (or means without repetitions) of the two, and the
// retarget's own cost (their difference), measured in this one run. Run:
//   build/dev/bench/retarget_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "sinew/import/asset.hpp"
#include "sinew/offline/retarget_profile.hpp"
#include "sinew/runtime/sampler.hpp"

namespace {

const sinew::Asset& asset(const std::string& path) {
  static std::map<std::string, std::unique_ptr<sinew::Asset>> cache;
  auto& slot = cache[path];
  if (!slot) {
    auto a = sinew::import_asset(std::string(SINEW_ASSETS_DIR) + "/" + path);
    if (!a) {
      std::cerr << a.error().message << "\n";
      std::exit(1);
    }
    slot = std::make_unique<sinew::Asset>(std::move(a.value()));
  }
  return *slot;
}

struct Case {
  const char* name;
  const char* source;
  const char* clip;
  const char* target;
};

// Not inlined, so that callgrind counts one pose per call (callgrind_annotate --inclusive=yes).
[[gnu::noinline]] void retarget_step(sinew::Retargeter& r, std::span<const sinew::Transform> s, float dt, std::span<sinew::Transform> t) {
  r.retarget(s, dt, t);
}

void run(benchmark::State& state, Case c, bool retarget) {
  const sinew::Asset& src = asset(c.source);
  const sinew::Asset& tgt = asset(c.target);
  auto r = sinew::offline::make_retargeter({&src.skeleton, c.source, nullptr}, {&tgt.skeleton, c.target, nullptr},
                                           sinew::offline::ReferencePose::kTPose);
  if (!r) {
    state.SkipWithError(r.error().message.c_str());
    return;
  }
  const sinew::Clip& clip = src.clips[*src.find_clip(c.clip)];
  sinew::SamplingCache cache(clip);
  std::vector<sinew::Transform> s(src.skeleton.joint_count()), t(tgt.skeleton.joint_count());
  double time = 0.0;
  const double d = clip.duration_s();
  for (auto _ : state) {
    time += 1.0 / 120.0;
    if (time >= d) time -= d;
    sinew::sample_clip(clip, src.skeleton.rest_local(), static_cast<float>(time), cache, s);
    if (retarget) retarget_step(*r, s, 1.0f / 120.0f, t);
    benchmark::DoNotOptimize(t.data());
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["target_joints"] = static_cast<double>(tgt.skeleton.joint_count());
  state.counters["source_joints"] = static_cast<double>(src.skeleton.joint_count());
}

const Case kCases[] = {
    {"cmu_on_pab", "CMU_01_01/01_01.bvh", "Motion", "PabLocomotion/locomotions.fbx"},
    {"pab_walk_on_robot", "PabLocomotion/locomotions.fbx", "walk", "RobotExpressive/RobotExpressive.glb"},
    {"pab_walk_on_cesium", "PabLocomotion/locomotions.fbx", "walk", "CesiumMan/CesiumMan.glb"},
    {"robot_walking_on_pab", "RobotExpressive/RobotExpressive.glb", "Walking", "PabLocomotion/locomotions.fbx"},
};

// The console output, and each run's median (else mean, else the single run) CPU time per name (CPU,
// not wall: the machine is shared, and one core is what is measured).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const std::string name = run.run_name.str();
      const int rank = run.run_type == Run::RT_Aggregate ? (run.aggregate_name == "median" ? 3 : run.aggregate_name == "mean" ? 2 : 0) : 1;
      if (rank == 0) continue;
      auto& slot = times_[name];
      if (rank >= slot.first) slot = {rank, run.GetAdjustedCPUTime()};
    }
  }
  double time(const std::string& name) const {
    auto it = times_.find(name);
    return it == times_.end() ? 0.0 : it->second.second;
  }

 private:
  std::map<std::string, std::pair<int, double>> times_;
};

}  // namespace

int main(int argc, char** argv) {
  for (const Case& c : kCases) {
    benchmark::RegisterBenchmark((std::string("sample/") + c.name).c_str(), run, c, false);
    benchmark::RegisterBenchmark((std::string("sample_retarget/") + c.name).c_str(), run, c, true);
  }
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n%-22s %12s %18s %12s %8s\n", "case", "sample (ns)", "sample+retarget", "retarget", "ratio");
  for (const Case& c : kCases) {
    const double a = reporter.time(std::string("sample/") + c.name), b = reporter.time(std::string("sample_retarget/") + c.name);
    if (a > 0.0 && b > 0.0) std::printf("%-22s %12.0f %18.0f %12.0f %7.2fx\n", c.name, a, b, b - a, b / a);
  }
  benchmark::Shutdown();
  return 0;
}
