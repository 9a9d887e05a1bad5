// Clips from another file on the same skeleton (remap_clips, add_clips_from,
// docs/clips-from-files.md): the name rule, then the PAB pair (mesh in skeleton.fbx, clips in
// locomotions.fbx) against the clips sampled on their own skeleton, then the errors and the
// rules for names, ambiguity and morph weights on skeletons built here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

const std::filesystem::path kAssets = SINEW_ASSETS_DIR;
constexpr float kPoseTolerance = 1e-6f;  // relative to the larger magnitude, and absolute below 1

Asset load(const std::filesystem::path& file) {
  auto asset = import_asset(file);
  EXPECT_TRUE(asset.ok()) << (asset.ok() ? "" : asset.error().message);
  return asset.ok() ? std::move(asset.value()) : Asset{};
}

const Asset& pab_model() {
  static const Asset a = load(kAssets / "PabLocomotion/skeleton.fbx");
  return a;
}
const Asset& pab_clips() {
  static const Asset a = load(kAssets / "PabLocomotion/locomotions.fbx");
  return a;
}

std::vector<Transform> sampled(const Clip& clip, const Skeleton& skeleton, float time_s) {
  std::vector<Transform> local(skeleton.joint_count());
  SamplingCache cache(clip);
  sample_clip(clip, skeleton.rest_local(), time_s, cache, local);
  return local;
}

bool near(float a, float b) { return std::abs(a - b) <= kPoseTolerance * std::max({1.0f, std::abs(a), std::abs(b)}); }
bool near(const glm::vec3& a, const glm::vec3& b) { return near(a.x, b.x) && near(a.y, b.y) && near(a.z, b.z); }
bool near(const glm::quat& a, const glm::quat& b) {  // q and -q are the same rotation
  const float d = std::abs(glm::dot(a, b));
  return near(d, 1.0f);
}

// The diagonal of the rest pose's joint positions (model space).
float skeleton_extent(const Skeleton& skeleton) {
  std::vector<glm::mat4> model(skeleton.joint_count());
  local_to_model(skeleton.parents(), skeleton.rest_local(), model);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::mat4& m : model) {
    lo = glm::min(lo, glm::vec3(m[3]));
    hi = glm::max(hi, glm::vec3(m[3]));
  }
  return glm::length(hi - lo);
}

// A skeleton of named joints, each the child of the one before when `chain`, else all roots.
Skeleton skeleton_of(const std::vector<std::string>& names, bool chain = true) {
  std::vector<JointIndex> parents;
  std::vector<Transform> rest(names.size());
  for (std::size_t j = 0; j < names.size(); ++j) {
    parents.push_back(chain && j > 0 ? static_cast<JointIndex>(j - 1) : kNoJoint);
    rest[j].translation = glm::vec3(0.0f, 1.0f, 0.0f);
  }
  auto s = Skeleton::create(parents, names, rest);
  EXPECT_TRUE(s.ok());
  return s.ok() ? std::move(s.value()) : Skeleton{};
}

// An asset named `source` whose clip "bend" rotates every joint listed in `animated` (by index)
// about z, 90 degrees at t = 1 s.
Asset asset_of(const std::string& source, const std::vector<std::string>& names, const std::vector<JointIndex>& animated) {
  Asset a;
  a.source = source;
  a.skeleton = skeleton_of(names);
  a.is_skin_joint.assign(names.size(), true);
  if (!animated.empty()) {
    ClipBuilder b("bend");
    const float times[] = {0.0f, 1.0f};
    const glm::quat values[] = {glm::quat(1, 0, 0, 0), glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1))};
    for (JointIndex j : animated) b.add_rotation(j, Interpolation::kLinear, times, values);
    auto clip = std::move(b).build(names.size());
    EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().message);
    if (clip.ok()) a.clips.push_back(std::move(clip.value()));
  }
  return a;
}

TEST(JointMatchKey, FoldsCaseDropsSeparatorsAndNamespace) {
  EXPECT_EQ(joint_match_key("Bip01 L Finger0Nub"), "bip01lfinger0nub");
  EXPECT_EQ(joint_match_key("Bip01LFinger0Nub"), "bip01lfinger0nub");
  EXPECT_EQ(joint_match_key("Bip01 HeadNub"), joint_match_key("Bip01HeadNub"));
  EXPECT_EQ(joint_match_key("mixamorig:LeftArm"), "leftarm");
  EXPECT_EQ(joint_match_key("rig:mixamorig:Left_Fore-Arm.001"), "leftforearm001");
  EXPECT_EQ(joint_match_key("Hips:"), "");
  EXPECT_EQ(joint_match_key(" _-. "), "");
  // Only ASCII letters fold; other bytes stay as they are.
  EXPECT_EQ(joint_match_key("\xC3\x89paule"), "\xC3\x89paule");
  EXPECT_NE(joint_match_key("LeftArm"), joint_match_key("LeftArm1"));
}

TEST(ClipsFrom, PabJointsMatchByNameIncludingTheNubs) {
  const Asset& model = pab_model();
  const Asset& clips = pab_clips();
  ASSERT_EQ(model.skeleton.joint_count(), 69u);
  ASSERT_EQ(clips.skeleton.joint_count(), 69u);
  auto remapped = remap_clips(model, clips);
  ASSERT_TRUE(remapped.ok()) << remapped.error().message;
  ASSERT_EQ(remapped->model_joint.size(), clips.skeleton.joint_count());
  std::size_t matched = 0;
  for (std::size_t j = 0; j < clips.skeleton.joint_count(); ++j) {
    const std::string& name = clips.skeleton.names()[j];
    const JointIndex m = remapped->model_joint[j];
    if (name == "Bip01 Footsteps") {
      EXPECT_EQ(m, kNoJoint);
      continue;
    }
    ASSERT_NE(m, kNoJoint) << name;
    ++matched;
    const std::string& model_name = model.skeleton.names()[static_cast<std::size_t>(m)];
    EXPECT_EQ(joint_match_key(model_name), joint_match_key(name));
    if (name.find("Nub") == std::string::npos) {
      EXPECT_EQ(model_name, name);  // the rest match exactly
    }
  }
  EXPECT_EQ(matched, 68u);
  // The nubs by their two spellings.
  auto model_joint_of = [&](const char* clip_name) {
    return remapped->model_joint[static_cast<std::size_t>(clips.skeleton.find(clip_name))];
  };
  EXPECT_EQ(model_joint_of("Bip01HeadNub"), model.skeleton.find("Bip01 HeadNub"));
  EXPECT_EQ(model_joint_of("Bip01LFinger0Nub"), model.skeleton.find("Bip01 L Finger0Nub"));
  EXPECT_EQ(model_joint_of("Bip01RToe0Nub"), model.skeleton.find("Bip01 R Toe0Nub"));
}

TEST(ClipsFrom, PabWarnsOnceAboutTheDroppedJoint) {
  auto remapped = remap_clips(pab_model(), pab_clips());
  ASSERT_TRUE(remapped.ok()) << remapped.error().message;
  const std::string clips = (kAssets / "PabLocomotion/locomotions.fbx").string();
  const std::string model = (kAssets / "PabLocomotion/skeleton.fbx").string();
  ASSERT_FALSE(remapped->warnings.empty());
  EXPECT_EQ(remapped->warnings[0], clips + ": 1 animated joint has no joint in " + model +
                                       " (matched by name, docs/clips-from-files.md); its tracks are dropped: "
                                       "'Bip01 Footsteps'");
  std::size_t naming_footsteps = 0;
  for (const std::string& w : remapped->warnings) naming_footsteps += w.find("Footsteps") != std::string::npos ? 1 : 0;
  EXPECT_EQ(naming_footsteps, 1u);
}

// Every clip, sampled on the model's skeleton after remapping, gives each shared joint the local
// transform (and model matrix) the clip gives it on its own skeleton.
TEST(ClipsFrom, PabPosesEqualTheClipsOnTheirOwnSkeleton) {
  const Asset& model = pab_model();
  const Asset& clips = pab_clips();
  auto remapped = remap_clips(model, clips);
  ASSERT_TRUE(remapped.ok()) << remapped.error().message;
  ASSERT_EQ(remapped->clips.size(), 3u);
  std::size_t compared = 0;
  // Model matrices: the rotation part directly, the translation relative to the skeleton's size.
  float largest_model_difference = 0.0f;
  const float size = skeleton_extent(clips.skeleton);
  ASSERT_GT(size, 100.0f);  // centimetres: the biped is about 1.8 m tall
  for (std::size_t c = 0; c < clips.clips.size(); ++c) {
    const Clip& original = clips.clips[c];
    const Clip& moved = remapped->clips[c];
    EXPECT_EQ(moved.name(), original.name());
    EXPECT_FLOAT_EQ(moved.duration_s(), original.duration_s());
    for (float t : {0.0f, 0.1f, 0.37f, 0.5f * original.duration_s(), original.duration_s()}) {
      const auto own = sampled(original, clips.skeleton, t);
      const auto on_model = sampled(moved, model.skeleton, t);
      std::vector<glm::mat4> own_model(own.size()), on_model_model(on_model.size());
      local_to_model(clips.skeleton.parents(), own, own_model);
      local_to_model(model.skeleton.parents(), on_model, on_model_model);
      for (std::size_t j = 0; j < own.size(); ++j) {
        const JointIndex m = remapped->model_joint[j];
        if (m == kNoJoint) continue;
        const auto mj = static_cast<std::size_t>(m);
        const std::string what = original.name() + " at " + std::to_string(t) + " s, joint " + clips.skeleton.names()[j];
        EXPECT_TRUE(near(own[j].translation, on_model[mj].translation)) << what;
        EXPECT_TRUE(near(own[j].rotation, on_model[mj].rotation)) << what;
        EXPECT_TRUE(near(own[j].scale, on_model[mj].scale)) << what;
        for (int col = 0; col < 4; ++col) {
          const float d = glm::length(glm::vec3(own_model[j][col]) - glm::vec3(on_model_model[mj][col]));
          largest_model_difference = std::max(largest_model_difference, col == 3 ? d / size : d);
        }
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 3u * 5u * 68u);
  EXPECT_LE(largest_model_difference, kPoseTolerance);
  std::printf("largest model-matrix difference: %g (translations relative to the size %g)\n", largest_model_difference, size);
}

TEST(ClipsFrom, AddedAfterTheModelsClipsWithTakenNamesRenamed) {
  Asset model = pab_model();
  ASSERT_EQ(model.clips.size(), 1u);
  const std::size_t warnings_before = model.warnings.size();
  ASSERT_FALSE(add_clips_from(model, pab_clips()).has_value());
  ASSERT_FALSE(add_clips_from(model, pab_clips()).has_value());
  std::vector<std::string> names;
  for (const Clip& c : model.clips) names.push_back(c.name());
  EXPECT_EQ(names, (std::vector<std::string>{"Take 001", "jog", "run", "walk", "jog (locomotions.fbx)",
                                             "run (locomotions.fbx)", "walk (locomotions.fbx)"}));
  ASSERT_FALSE(add_clips_from(model, pab_clips()).has_value());
  EXPECT_EQ(model.clips.back().name(), "walk (locomotions.fbx) 2");
  EXPECT_EQ(model.find_clip("#7"), 7u);
  const std::string& last = model.warnings.back();
  EXPECT_EQ(last, (kAssets / "PabLocomotion/locomotions.fbx").string() +
                      ": clip names already taken; added 'jog' as 'jog (locomotions.fbx) 2', 'run' as "
                      "'run (locomotions.fbx) 2', 'walk' as 'walk (locomotions.fbx) 2'");
  EXPECT_GT(model.warnings.size(), warnings_before);
}

TEST(ClipsFrom, NothingInCommonIsAnErrorNamingBothFiles) {
  const Asset fox = load(kAssets / "Fox/Fox.glb");
  auto remapped = remap_clips(pab_model(), fox);
  ASSERT_FALSE(remapped.ok());
  const std::string& message = remapped.error().message;
  EXPECT_NE(message.find((kAssets / "Fox/Fox.glb").string() + " (clips) and " +
                         (kAssets / "PabLocomotion/skeleton.fbx").string() + " (model) have no joint in common"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("'b_Root_00'"), std::string::npos) << message;
  EXPECT_NE(message.find("'Hips'"), std::string::npos) << message;
  Asset model = pab_model();
  const std::size_t clips_before = model.clips.size();
  EXPECT_TRUE(add_clips_from(model, fox).has_value());
  EXPECT_EQ(model.clips.size(), clips_before);  // nothing added on error
}

TEST(ClipsFrom, AFileWithoutClipsIsAnError) {
  const Asset model = asset_of("model.gltf", {"Hips", "Spine"}, {});
  const Asset empty = asset_of("empty.gltf", {"Hips", "Spine"}, {});
  auto remapped = remap_clips(model, empty);
  ASSERT_FALSE(remapped.ok());
  EXPECT_EQ(remapped.error().message, "empty.gltf: no clips to add to model.gltf");
}

TEST(ClipsFrom, ExactNameFirstThenAUniqueKey) {
  // "left_arm" matches exactly although "Left Arm" has the same key; "LEFTARM" matches neither
  // (two model joints share its key) and "Spine" takes the only "spine".
  const Asset model = asset_of("model.gltf", {"Left Arm", "left_arm", "spine"}, {});
  const Asset clips = asset_of("clips.gltf", {"left_arm", "LEFTARM", "Spine", "Tail"}, {0, 1, 2, 3});
  auto remapped = remap_clips(model, clips);
  ASSERT_TRUE(remapped.ok()) << remapped.error().message;
  EXPECT_EQ(remapped->model_joint, (std::vector<JointIndex>{1, kNoJoint, 2, kNoJoint}));
  ASSERT_EQ(remapped->warnings.size(), 1u);
  EXPECT_EQ(remapped->warnings[0],
            "clips.gltf: 2 animated joints have no joint in model.gltf (matched by name, "
            "docs/clips-from-files.md); their tracks are dropped: 'LEFTARM' (several model joints match it), 'Tail'");
  // The tracks went to the matched joints only: model joints 1 and 2 rotate, joint 0 keeps its rest.
  const Clip& clip = remapped->clips.at(0);
  std::vector<JointIndex> driven;
  for (const JointTrack& t : clip.joint_tracks()) driven.push_back(t.joint);
  std::sort(driven.begin(), driven.end());
  EXPECT_EQ(driven, (std::vector<JointIndex>{1, 2}));
  const auto local = sampled(clip, model.skeleton, 0.5f);
  EXPECT_TRUE(near(local[0].rotation, glm::quat(1, 0, 0, 0)));
  EXPECT_TRUE(near(local[1].rotation, glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 0, 1))));
}

TEST(ClipsFrom, AModelJointGoesToTheFirstClipJointMatchingIt) {
  const Asset model = asset_of("model.gltf", {"Hips"}, {});
  const Asset clips = asset_of("clips.gltf", {"hips", "HIPS"}, {0, 1});
  auto remapped = remap_clips(model, clips);
  ASSERT_TRUE(remapped.ok()) << remapped.error().message;
  EXPECT_EQ(remapped->model_joint, (std::vector<JointIndex>{0, kNoJoint}));
  ASSERT_EQ(remapped->warnings.size(), 1u);
  EXPECT_NE(remapped->warnings[0].find("dropped: 'HIPS'"), std::string::npos) << remapped->warnings[0];
}

TEST(ClipsFrom, DifferentRestTranslationsAreReportedAndTracksKeptAsAuthored) {
  Asset model = asset_of("model.gltf", {"Hips", "Spine"}, {});
  Asset clips = asset_of("clips.gltf", {"Hips", "Spine"}, {0});
  // The clip file's spine sits 2 units above the hips, the model's 1; the clip translates Hips.
  auto tall = Skeleton::create({kNoJoint, 0}, {"Hips", "Spine"},
                               {Transform{glm::vec3(0, 1, 0), glm::quat(1, 0, 0, 0), glm::vec3(1)}, Transform{glm::vec3(0, 2, 0), glm::quat(1, 0, 0, 0), glm::vec3(1)}});
  ASSERT_TRUE(tall.ok());
  clips.skeleton = std::move(tall.value());
  ClipBuilder b("move");
  const float times[] = {0.0f, 1.0f};
  const glm::vec3 values[] = {glm::vec3(0, 0, 0), glm::vec3(0, 0, 4)};
  b.add_translation(0, Interpolation::kLinear, times, values);
  clips.clips.clear();
  clips.clips.push_back(std::move(b).build(2).value());
  auto remapped = remap_clips(model, clips);
  ASSERT_TRUE(remapped.ok()) << remapped.error().message;
  ASSERT_EQ(remapped->warnings.size(), 1u);
  EXPECT_EQ(remapped->warnings[0],
            "clips.gltf: 1 joint is at another distance from the parent at rest than in model.gltf (the most: "
            "'Spine', 2.000000 vs 1.000000 units); the clips pose the matched joints as this file does, with its "
            "proportions, not the model's");
  const auto local = sampled(remapped->clips[0], model.skeleton, 0.5f);
  EXPECT_TRUE(near(local[0].translation, glm::vec3(0, 0, 2)));  // the track, as authored
  EXPECT_TRUE(near(local[1].translation, glm::vec3(0, 2, 0)));  // the clip file's rest, held by a one-key track
  // A model joint the clip file lacks keeps the model's rest.
  Asset longer = asset_of("model.gltf", {"Hips", "Spine", "Head"}, {});
  auto onto_longer = remap_clips(longer, clips);
  ASSERT_TRUE(onto_longer.ok()) << onto_longer.error().message;
  EXPECT_TRUE(near(sampled(onto_longer->clips[0], longer.skeleton, 0.5f)[2].translation, glm::vec3(0, 1, 0)));
  // Equal rests add nothing: one track, the authored one.
  clips.skeleton = skeleton_of({"Hips", "Spine"});
  auto same = remap_clips(model, clips);
  ASSERT_TRUE(same.ok());
  EXPECT_TRUE(same->warnings.empty());
  EXPECT_EQ(same->clips[0].joint_tracks().size(), 1u);
}

TEST(ClipsFrom, MorphWeightsFollowAMeshOfTheSameName) {
  const std::filesystem::path cube = kAssets / "AnimatedMorphCube/AnimatedMorphCube.glb";
  Asset model = load(cube);
  const Asset clips = load(cube);
  ASSERT_FALSE(clips.clips.empty());
  ASSERT_FALSE(clips.clips[0].weights_tracks().empty());
  auto kept = remap_clips(model, clips);
  ASSERT_TRUE(kept.ok()) << kept.error().message;
  EXPECT_TRUE(kept->warnings.empty()) << kept->warnings[0];
  ASSERT_EQ(kept->clips[0].weights_tracks().size(), clips.clips[0].weights_tracks().size());
  EXPECT_EQ(kept->clips[0].weights_tracks()[0].mesh, model.meshes[0].morph_track);
  // The same weights at any time.
  std::vector<float> a(model.meshes[0].morph_targets.size()), b(a.size());
  morph_weights_at(model.meshes[0], kept->clips[0], 0.4f, a);
  morph_weights_at(clips.meshes[0], clips.clips[0], 0.4f, b);
  EXPECT_EQ(a, b);
  // Another name: the weights track is dropped and reported.
  model.meshes[0].name = "another mesh";
  auto dropped = remap_clips(model, clips);
  ASSERT_TRUE(dropped.ok()) << dropped.error().message;
  EXPECT_TRUE(dropped->clips[0].weights_tracks().empty());
  ASSERT_EQ(dropped->warnings.size(), 1u);
  EXPECT_EQ(dropped->warnings[0], cube.string() + ": 1 morph-weight track animates no mesh of " + cube.string() +
                                      " (a mesh of the same name with as many morph targets); it is dropped");
}

TEST(ClipsFrom, EachDistinctFileOnceInOrder) {
  // The same file by another spelling ("./", "dir/../") and a symbolic link to it are one file.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sinew-distinct-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  for (const char* name : {"a.bvh", "b.bvh"}) std::ofstream(dir / name) << "HIERARCHY\n";
  std::filesystem::create_symlink(dir / "a.bvh", dir / "link.bvh");
  const std::vector<std::filesystem::path> files = {dir / "a.bvh", dir / "b.bvh", dir / "." / "a.bvh",
                                                    dir / "sub" / ".." / "b.bvh", dir / "link.bvh", dir / "missing.bvh",
                                                    dir / "missing.bvh"};
  EXPECT_EQ(distinct_files(files), (std::vector<std::size_t>{0, 1, 5}));
  std::filesystem::remove_all(dir);
}

TEST(AssimpChildLimits, GrowWithTheFileBetweenTheFloorAndTheCeiling) {
  const ImportOptions options;  // 128 bytes per file byte from 512 MiB to 8 GiB; 2 s per MiB from 10 s to 120 s
  const auto at = [&](std::uint64_t bytes) { return assimp_child_limits(options, bytes); };
  EXPECT_EQ(at(0).memory_limit_bytes, std::uint64_t{512} << 20);
  EXPECT_EQ(at(2'200'000).memory_limit_bytes, std::uint64_t{512} << 20);  // the campaign's 2.2 MB COLLADA
  EXPECT_EQ(at(std::uint64_t{8} << 20).memory_limit_bytes, std::uint64_t{1} << 30);
  EXPECT_EQ(at(std::uint64_t{1} << 30).memory_limit_bytes, std::uint64_t{8} << 30);
  EXPECT_EQ(at(UINT64_MAX).memory_limit_bytes, std::uint64_t{8} << 30);  // no overflow
  EXPECT_DOUBLE_EQ(at(2'200'000).time_limit_seconds, 10.0);
  EXPECT_DOUBLE_EQ(at(std::uint64_t{20} << 20).time_limit_seconds, 40.0);
  EXPECT_DOUBLE_EQ(at(std::uint64_t{1} << 30).time_limit_seconds, 120.0);
  ImportOptions unlimited;
  unlimited.assimp_memory_limit_bytes = 0;
  EXPECT_EQ(assimp_child_limits(unlimited, 100).memory_limit_bytes, 0u);  // 0 stays "no limit"
}

}  // namespace
}  // namespace sinew
