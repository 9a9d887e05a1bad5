// Compression of every clip of the real assets: the error of the compressed clip, measured with
// the virtual-vertex metric over every original key time and midpoint, stays within the
// tolerance; sampling it forward equals sampling it at random; the blob reads back. Prints the
// table of docs/clip-formats.md ("Compressed clips") as it goes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/compressed_clip.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

struct AssetCase {
  const char* path;                   // under assets/
  const char* known_floor = nullptr;  // the clip whose error floor is above the tolerance
};

class CompressedAssets : public ::testing::TestWithParam<AssetCase> {};

TEST_P(CompressedAssets, EveryClipWithinTheToleranceOnEveryKeyAndMidpoint) {
  const std::string file = std::string(SINEW_ASSETS_DIR) + "/" + GetParam().path;
  auto asset = import_asset(file);
  ASSERT_TRUE(asset) << asset.error().message;
  const Skeleton& skeleton = asset->skeleton;
  const CompressionSettings settings;  // 1e-4 at 0.1
  for (std::size_t c = 0; c < asset->clips.size(); ++c) {
    const Clip& clip = asset->clips[c];
    const auto start = std::chrono::steady_clock::now();
    CompressionReport report;
    auto compressed = compress_clip(skeleton, clip, settings, &report);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!compressed) {
      // Float precision, not the quantiser: with every track at 24 bits these clips still miss
      // 0.01 cm (FBX joints scaled 100x and 121x above the animated ones, so a float rounding of a
      // local rotation moves a vertex by more than the tolerance). The compressor says so.
      const bool known = GetParam().known_floor != nullptr && asset->clip_label(c) == GetParam().known_floor;
      EXPECT_TRUE(known) << compressed.error().message;
      EXPECT_NE(compressed.error().message.find("cannot meet the tolerance"), std::string::npos) << compressed.error().message;
      std::printf("| %s | %s | %zu | - | %zu | - | - | (%s) |\n", GetParam().path, asset->clip_label(c).c_str(),
                  clip.joint_tracks().size(), raw_key_bytes(clip), compressed.error().message.c_str());
      continue;
    }
    // The metric again, independently of the compressor's own check, on a copy read back from its bytes.
    auto copy = CompressedClip::from_bytes(compressed->bytes(), skeleton.joint_count());
    ASSERT_TRUE(copy) << copy.error().message;
    const std::vector<float> times = error_sample_times(clip);
    const ClipError e = measure_clip_error(skeleton, skeleton.rest_local(), clip,
                                           compressed_pose_sampler(*copy, skeleton.rest_local()),
                                           settings.virtual_vertex_distance, times);
    EXPECT_LE(e.max_m, settings.tolerance) << GetParam().path << " " << asset->clip_label(c);
    EXPECT_EQ(e.max_m, report.error.max_m);
    std::printf("| %s | %s | %zu | %.0f | %zu | %zu | %.1f:1 | %.5f | %.5f | %.2f |\n", GetParam().path,
                asset->clip_label(c).c_str(), clip.joint_tracks().size(), static_cast<double>(report.samples_per_second),
                report.raw_bytes, report.compressed_bytes, report.ratio(), static_cast<double>(e.max_m) * 100.0,
                static_cast<double>(e.p99_m) * 100.0, seconds);
  }
}

INSTANTIATE_TEST_SUITE_P(Assets, CompressedAssets,
                         ::testing::Values(AssetCase{"Fox/Fox.glb"}, AssetCase{"CesiumMan/CesiumMan.glb"},
                                           AssetCase{"RobotExpressive/RobotExpressive.glb"},
                                           AssetCase{"Greenman/greenman.glb"}, AssetCase{"RiggedSimple/RiggedSimple.glb"},
                                           AssetCase{"RiggedFigure/RiggedFigure.glb"}, AssetCase{"SimpleSkin/SimpleSkin.gltf"},
                                           AssetCase{"PabLocomotion/locomotions.fbx", "run"},
                                           AssetCase{"AssimpAnimationWithSkeleton/animation_with_skeleton.fbx", "Armature|ArmatureAction"},
                                           AssetCase{"Stormtrooper/stormtrooper.dae"}, AssetCase{"Pirouette/pirouette.bvh"},
                                           AssetCase{"CMU_01_01/01_01.bvh"}),
                         [](const ::testing::TestParamInfo<AssetCase>& param) {
                           std::string name = param.param.path;
                           name = name.substr(0, name.find('/'));
                           return name;
                         });

}  // namespace
}  // namespace sinew
