// Compression of every clip of the real assets: the error of the compressed clip, measured with
// the virtual-vertex metric over every original key time and midpoint, stays within the
// tolerance; sampling it forward equals sampling it at random; the blob reads back. Prints the
// table of docs/clip-formats.md ("Compressed clips") as it goes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>

#include "sinew/import/asset.hpp"
#include "sinew/offline/clip_compressor.hpp"
#include "sinew/runtime/compressed_clip.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

struct AssetCase {
  const char* path;                   // under assets/
  double unit_m;                      // the length of one of its units in metres (see below)
  const char* known_floor = nullptr;  // the clip whose error floor is above the tolerance
};

void PrintTo(const AssetCase& c, std::ostream* os) { *os << c.path << " (unit " << c.unit_m << " m)"; }

// The goal is 0.01 cm at 3 cm, so the settings are those metres in the file's unit. glTF's unit
// is the metre (spec, 3.4); COLLADA states its own (<unit meter="1"> in stormtrooper.dae); FBX
// gives UnitScaleFactor (1.0, centimetres, in both FBX files); BVH has no unit: pirouette.bvh is
// in centimetres (its spine 54 units, its forearm 28), and CMU's own capture unit is 1/0.45 inch
// (its ASF files' `length 0.45`), 0.0564444 m, with legs 14 units long.
CompressionSettings settings_in_unit(double unit_m) {
  CompressionSettings s;
  s.tolerance = static_cast<float>(1e-4 / unit_m);
  s.virtual_vertex_distance = static_cast<float>(0.03 / unit_m);
  return s;
}

class CompressedAssets : public ::testing::TestWithParam<AssetCase> {};

TEST_P(CompressedAssets, EveryClipWithinTheToleranceOnEveryKeyAndMidpoint) {
  const std::string file = std::string(SINEW_ASSETS_DIR) + "/" + GetParam().path;
  auto asset = import_asset(file);
  ASSERT_TRUE(asset) << asset.error().message;
  const Skeleton& skeleton = asset->skeleton;
  const CompressionSettings settings = settings_in_unit(GetParam().unit_m);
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
      std::printf("| %s | %s | %zu | - | - | %zu | - | - | - | - | (%s) |\n", GetParam().path, asset->clip_label(c).c_str(),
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
    // And where nobody chose the times: every 1/240 s, as a game samples it (normalised lerp
    // between samples, before slerp, gave 0.40 units here on the Fox's Run).
    std::vector<float> dense;
    for (int k = 0; static_cast<float>(k) / 240.0f <= clip.duration_s(); ++k) dense.push_back(static_cast<float>(k) / 240.0f);
    const ClipError d = measure_clip_error(skeleton, skeleton.rest_local(), clip,
                                           compressed_pose_sampler(*copy, skeleton.rest_local()),
                                           settings.virtual_vertex_distance, dense);
    // The compressor checks every key and seven points between each two (every 1/8 of a key
    // interval); between those the error may pass the tolerance by a little (the Fox's Walk:
    // 1.01x), never by more than 5%.
    EXPECT_LE(d.max_m, 1.05f * settings.tolerance) << GetParam().path << " " << asset->clip_label(c) << " every 1/240 s";
    EXPECT_LE(e.max_m, report.error.max_m);  // the compressor measures at these times and more
    EXPECT_EQ(report.raw_pose_bytes, raw_pose_bytes(skeleton, report.source_samples));
    // Mean bits per stored component of rotations and of translations/scales, over samples.
    double rot_bits = 0.0, vec_bits = 0.0, rot_n = 0.0, vec_n = 0.0;
    for (std::uint32_t seg = 0; seg < copy->segment_count(); ++seg) {
      const double samples = std::min<double>(copy->samples_per_segment(), copy->sample_count() - seg * copy->samples_per_segment());
      for (std::size_t t = 0; t < copy->animated_track_count(); ++t) {
        const bool rot = t < copy->rotation_track_count();
        for (std::size_t k = 0; k < 3; ++k) {
          (rot ? rot_bits : vec_bits) += samples * copy->bit_rate(seg, t, k);
          (rot ? rot_n : vec_n) += samples;
        }
      }
    }
    // Error in cm: the file's unit x unit_m x 100.
    const double to_cm = GetParam().unit_m * 100.0;
    std::string label = asset->clip_label(c);  // '|' escaped for the markdown table
    for (std::size_t at = label.find('|'); at != std::string::npos; at = label.find('|', at + 2)) label.replace(at, 1, "\\|");
    const std::string rate = copy->samples_per_second() > 0.0f ? std::to_string(static_cast<int>(std::lround(copy->samples_per_second())))
                             : copy->sample_count() > 1           ? std::string("key times")
                                                                  : std::string("-");
    std::printf("| %s | %s | %zu | %s | %.1f / %.1f | %zu | %zu | %zu | %.1f:1 | %.1f:1 | %.5f | %.5f | %.2f |\n", GetParam().path,
                label.c_str(), clip.joint_tracks().size(), rate.c_str(), rot_n > 0 ? rot_bits / rot_n : 0.0,
                vec_n > 0 ? vec_bits / vec_n : 0.0,
                report.raw_bytes, report.raw_pose_bytes, report.compressed_bytes, report.ratio(), report.pose_ratio(),
                static_cast<double>(e.max_m) * to_cm, static_cast<double>(e.p99_m) * to_cm, seconds);
    // Where the bytes go (the sections add up to the blob).
    const CompressedClip::SectionBytes b = copy->section_bytes();
    EXPECT_EQ(b.header + b.name + b.sample_times + b.tracks + b.constants + b.clip_ranges + b.stored_masks + b.segment_heads +
                  b.sample_bits + b.weights,
              copy->bytes().size());
    std::printf("|   bytes: header %zu, name %zu, times %zu, tracks %zu, constants %zu, clip ranges %zu, stored-sample masks %zu, segment heads %zu, "
                "sample bits %zu (%u of %u samples), weights %zu |\n",
                b.header, b.name, b.sample_times, b.tracks, b.constants, b.clip_ranges, b.stored_masks, b.segment_heads, b.sample_bits, copy->stored_sample_count(), copy->sample_count(), b.weights);
  }
}

INSTANTIATE_TEST_SUITE_P(Assets, CompressedAssets,
                         ::testing::Values(AssetCase{"Fox/Fox.glb", 1.0}, AssetCase{"CesiumMan/CesiumMan.glb", 1.0},
                                           AssetCase{"RobotExpressive/RobotExpressive.glb", 1.0},
                                           AssetCase{"Greenman/greenman.glb", 1.0}, AssetCase{"RiggedSimple/RiggedSimple.glb", 1.0},
                                           AssetCase{"RiggedFigure/RiggedFigure.glb", 1.0}, AssetCase{"SimpleSkin/SimpleSkin.gltf", 1.0},
                                           AssetCase{"PabLocomotion/locomotions.fbx", 0.01},
                                           AssetCase{"AssimpAnimationWithSkeleton/animation_with_skeleton.fbx", 0.01},
                                           AssetCase{"Stormtrooper/stormtrooper.dae", 1.0}, AssetCase{"Pirouette/pirouette.bvh", 0.01},
                                           AssetCase{"CMU_01_01/01_01.bvh", 0.0254 / 0.45}),
                         [](const ::testing::TestParamInfo<AssetCase>& param) {
                           std::string name = param.param.path;
                           name = name.substr(0, name.find('/'));
                           return name;
                         });

}  // namespace
}  // namespace sinew
