// Every asset through .sinew and back: the same skeleton, skins, meshes, materials and images,
// clips that sample bit-identically, and a second encoding byte-identical to the first.
#include <gtest/gtest.h>

#include <cstring>

#include "sinew/import/native.hpp"
#include "sinew/runtime/clip_error.hpp"
#include "sinew/runtime/sampler.hpp"
#include "temp_dir_test.hpp"

namespace sinew {
namespace {

bool same_bits(const Transform& a, const Transform& b) { return std::memcmp(&a, &b, sizeof(Transform)) == 0; }

void expect_same_skeleton(const Asset& a, const Asset& b) {
  ASSERT_EQ(a.skeleton.joint_count(), b.skeleton.joint_count());
  for (std::size_t j = 0; j < a.skeleton.joint_count(); ++j) {
    EXPECT_EQ(a.skeleton.parents()[j], b.skeleton.parents()[j]);
    EXPECT_EQ(a.skeleton.names()[j], b.skeleton.names()[j]);
    EXPECT_TRUE(same_bits(a.skeleton.rest_local()[j], b.skeleton.rest_local()[j])) << "joint " << j;
    EXPECT_EQ(a.joint_node.empty() ? -1 : a.joint_node[j], b.joint_node[j]);
    EXPECT_EQ(a.is_skin_joint[j], b.is_skin_joint[j]);
  }
}

void expect_same_meshes(const Asset& a, const Asset& b) {
  ASSERT_EQ(a.skins.size(), b.skins.size());
  for (std::size_t s = 0; s < a.skins.size(); ++s) {
    EXPECT_EQ(a.skins[s].name, b.skins[s].name);
    EXPECT_EQ(a.skins[s].joints, b.skins[s].joints);
    EXPECT_EQ(a.skins[s].inverse_bind, b.skins[s].inverse_bind);
  }
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t m = 0; m < a.meshes.size(); ++m) {
    const Mesh& x = a.meshes[m];
    const Mesh& y = b.meshes[m];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.positions, y.positions);
    EXPECT_EQ(x.normals, y.normals);
    EXPECT_EQ(x.uv0, y.uv0);
    ASSERT_EQ(x.influences.size(), y.influences.size());
    for (std::size_t i = 0; i < x.influences.size(); ++i) {
      EXPECT_EQ(x.influences[i].joints, y.influences[i].joints);
      EXPECT_EQ(x.influences[i].weights, y.influences[i].weights);
    }
    EXPECT_EQ(x.indices, y.indices);
    ASSERT_EQ(x.submeshes.size(), y.submeshes.size());
    for (std::size_t i = 0; i < x.submeshes.size(); ++i) {
      EXPECT_EQ(x.submeshes[i].first_index, y.submeshes[i].first_index);
      EXPECT_EQ(x.submeshes[i].index_count, y.submeshes[i].index_count);
      EXPECT_EQ(x.submeshes[i].material, y.submeshes[i].material);
    }
    EXPECT_EQ(x.skin, y.skin);
    EXPECT_EQ(x.rigid_joint, y.rigid_joint);
    ASSERT_EQ(x.morph_targets.size(), y.morph_targets.size());
    for (std::size_t t = 0; t < x.morph_targets.size(); ++t) {
      EXPECT_EQ(x.morph_targets[t].name, y.morph_targets[t].name);
      EXPECT_EQ(x.morph_targets[t].position_deltas, y.morph_targets[t].position_deltas);
      EXPECT_EQ(x.morph_targets[t].normal_deltas, y.morph_targets[t].normal_deltas);
    }
    EXPECT_EQ(x.morph_weights, y.morph_weights);
    EXPECT_EQ(x.morph_track, y.morph_track);
  }
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t m = 0; m < a.materials.size(); ++m) {
    EXPECT_EQ(a.materials[m].name, b.materials[m].name);
    EXPECT_EQ(a.materials[m].base_color_factor, b.materials[m].base_color_factor);
    EXPECT_EQ(a.materials[m].base_color_texture, b.materials[m].base_color_texture);
    EXPECT_EQ(a.materials[m].double_sided, b.materials[m].double_sided);
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (std::size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_EQ(a.images[i].name, b.images[i].name);
    EXPECT_EQ(a.images[i].width, b.images[i].width);
    EXPECT_EQ(a.images[i].height, b.images[i].height);
    EXPECT_TRUE(a.images[i].rgba8 == b.images[i].rgba8);
  }
}

// Local poses (and morph weights) of every clip, bit for bit, at every key time, every midpoint,
// beyond both ends and on a 100 Hz grid.
void expect_same_clips(const Asset& a, const Asset& b) {
  ASSERT_EQ(a.clips.size(), b.clips.size());
  const std::size_t n = a.skeleton.joint_count();
  std::vector<Transform> pa(n), pb(n);
  for (std::size_t c = 0; c < a.clips.size(); ++c) {
    const Clip& x = a.clips[c];
    const Clip& y = b.clips[c];
    EXPECT_EQ(x.name(), y.name());
    EXPECT_EQ(x.duration_s(), y.duration_s());
    EXPECT_EQ(x.key_count(), y.key_count());
    EXPECT_EQ(x.constant_track_count(), y.constant_track_count());
    EXPECT_EQ(x.linear_rotation_track_count(), y.linear_rotation_track_count());
    std::vector<float> times = error_sample_times(x);
    for (float t = -0.5f; t <= x.duration_s() + 0.5f; t += 0.01f) times.push_back(t);
    SamplingCache ca(x), cb(y);
    std::size_t weights = 0;
    for (const WeightsTrack& w : x.weights_tracks()) weights += w.weight_count;
    std::vector<float> wa(weights), wb(weights);
    for (float t : times) {
      sample_clip(x, a.skeleton.rest_local(), t, ca, pa);
      sample_clip(y, b.skeleton.rest_local(), t, cb, pb);
      for (std::size_t j = 0; j < n; ++j) {
        ASSERT_TRUE(same_bits(pa[j], pb[j])) << "clip " << c << " joint " << j << " at " << t << " s";
      }
      sample_weights(x, t, wa);
      sample_weights(y, t, wb);
      ASSERT_EQ(wa, wb) << "clip " << c << " at " << t << " s";
    }
  }
}

class NativeRoundTrip : public test::TempDirTest, public testing::WithParamInterface<const char*> {
 public:
  NativeRoundTrip() : TempDirTest("native") {}
};

TEST_P(NativeRoundTrip, EverythingComesBackAndSamplesBitIdentically) {
  const std::string path = std::string(SINEW_ASSETS_DIR) + "/" + GetParam();
  const auto source = import_asset(path);
  ASSERT_TRUE(source) << source.error().message;
  const std::filesystem::path file = dir_ / "asset.sinew";
  const auto written = write_native(file, *source);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(*written, std::filesystem::file_size(file));
  const auto loaded = import_asset(file);  // by extension, as every command reads it
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->source, file);
  EXPECT_TRUE(loaded->warnings.empty());
  expect_same_skeleton(*source, *loaded);
  expect_same_meshes(*source, *loaded);
  expect_same_clips(*source, *loaded);
  // Written again from what was read: the same bytes.
  const auto first = encode_native(*source);
  const auto second = encode_native(*loaded);
  ASSERT_TRUE(first && second);
  EXPECT_TRUE(*first == *second);
}

// Every asset that imports (AssimpLibraryAnimationClips/library_animation_clips.dae does not: Assimp
// rejects its numbers).
INSTANTIATE_TEST_SUITE_P(Assets, NativeRoundTrip,
                         testing::Values("Fox/Fox.glb", "CesiumMan/CesiumMan.glb", "RiggedSimple/RiggedSimple.glb",
                                         "RiggedFigure/RiggedFigure.glb", "SimpleSkin/SimpleSkin.gltf",
                                         "InterpolationTest/InterpolationTest.glb", "AnimatedMorphCube/AnimatedMorphCube.glb",
                                         "SimpleMorph/SimpleMorph.gltf", "MorphStressTest/MorphStressTest.glb",
                                         "BoxAnimated/BoxAnimated.glb", "RobotExpressive/RobotExpressive.glb",
                                         "Greenman/greenman.glb", "AssimpAnimationWithSkeleton/animation_with_skeleton.fbx",
                                         "PabLocomotion/skeleton.fbx", "PabLocomotion/locomotions.fbx",
                                         "Stormtrooper/stormtrooper.dae",
                                         "Pirouette/pirouette.bvh", "CMU_01_01/01_01.bvh"),
                         [](const testing::TestParamInfo<const char*>& param_info) {
                           std::string name = param_info.param;
                           name = name.substr(name.find('/') + 1);
                           for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

TEST(NativeFormat, ClipOriginsAndExtraSectionsAreWrittenAndSkippedOnRead) {
  const auto source = import_asset(std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb");
  ASSERT_TRUE(source) << source.error().message;
  NativeWriteOptions options;
  options.meshes = false;
  options.clip_origins.assign(source->clips.size(), {true, 0.001f, 0.1f});
  const std::vector<std::byte> blob = {std::byte{1}, std::byte{2}, std::byte{3}};
  options.extra_sections.push_back({static_cast<std::uint32_t>(NativeSectionKind::kCompressedClip), blob});
  options.extra_sections.push_back({99, blob});
  const auto bytes = encode_native(*source, options);
  ASSERT_TRUE(bytes) << bytes.error().message;
  const auto container = parse_native_container(*bytes, "fox.sinew");
  ASSERT_TRUE(container) << container.error().message;
  EXPECT_EQ(container->version_major, 1);
  ASSERT_EQ(container->sections.size(), 1 + source->clips.size() + 2);  // skeleton, clips, extras
  const NativeSection& compressed = container->sections[container->sections.size() - 2];
  EXPECT_EQ(compressed.kind, 7u);
  ASSERT_EQ(compressed.payload.size(), 3u);
  EXPECT_EQ(compressed.payload[2], std::byte{3});
  EXPECT_EQ(compressed.offset % 8, 0u);
  const auto asset = decode_native(*bytes, "fox.sinew");
  ASSERT_TRUE(asset) << asset.error().message;
  EXPECT_TRUE(asset->meshes.empty());
  EXPECT_EQ(asset->clips.size(), source->clips.size());
  ASSERT_EQ(asset->warnings.size(), 1u);  // the unknown kind, not the compressed clip
  EXPECT_NE(asset->warnings[0].find("unknown kind 99"), std::string::npos) << asset->warnings[0];
  // The reduced flag and settings sit after the clip's name: name "Survey" (4 + 8), duration.
  const NativeSection& clip = container->sections[1];
  std::uint32_t reduced = 0;
  float tolerance = 0;
  std::memcpy(&reduced, clip.payload.data() + 16, 4);
  std::memcpy(&tolerance, clip.payload.data() + 20, 4);
  EXPECT_EQ(reduced, 1u);
  EXPECT_EQ(tolerance, 0.001f);
}

}  // namespace
}  // namespace sinew
