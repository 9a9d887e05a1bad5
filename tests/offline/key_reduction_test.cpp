// Key reduction: hand-made tracks whose reducible keys are known, then the real clips of the
// assets, whose reduced versions are measured against the source with the virtual-vertex metric
// on the source's keys and midpoints and on a dense grid of times between them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/clip_error.hpp"
#include "sinew/offline/key_reduction.hpp"

namespace sinew {
namespace {

Skeleton chain() {
  std::vector<Transform> rest(2);
  rest[1].translation = glm::vec3(1, 0, 0);
  return std::move(Skeleton::create({kNoJoint, 0}, {"root", "child"}, rest)).value();
}

glm::quat about_z(float angle_rad) { return glm::quat(std::cos(angle_rad / 2), 0, 0, std::sin(angle_rad / 2)); }

TEST(KeyReduction, RejectsSettingsThatAreNotPositive) {
  const Skeleton s = chain();
  ClipBuilder b("c");
  const std::vector<float> t = {0.0f};
  const std::vector<glm::vec3> v = {glm::vec3(0)};
  b.add_translation(0, Interpolation::kLinear, t, v);
  const Clip clip = std::move(b).build(2).value();
  auto r = reduce_keys(s, s.rest_local(), clip, {0.0f, 0.1f});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("clip 'c'"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("tolerance"), std::string::npos) << r.error().message;
  r = reduce_keys(s, s.rest_local(), clip, {0.001f, std::nanf("")});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("virtual vertex distance"), std::string::npos) << r.error().message;
}

TEST(KeyReduction, CollinearTranslationKeysReduceToTheEnds) {
  // Eleven keys on a straight line at constant speed: the two ends reproduce all of them.
  const Skeleton s = chain();
  std::vector<float> t;
  std::vector<glm::vec3> v;
  for (int k = 0; k <= 10; ++k) {
    t.push_back(0.1f * static_cast<float>(k));
    v.push_back(glm::vec3(0.25f * static_cast<float>(k), 0, 0));
  }
  ClipBuilder b("line");
  b.add_translation(0, Interpolation::kLinear, t, v);
  const Clip clip = std::move(b).build(2).value();
  const auto r = reduce_keys(s, s.rest_local(), clip);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->keys_before, 11u);
  EXPECT_EQ(r->keys_after, 2u);
  EXPECT_LE(r->error.max_m, 1e-6f);
  EXPECT_FLOAT_EQ(r->clip.duration_s(), clip.duration_s());
  // The kept keys are the source's, bit for bit.
  EXPECT_EQ(r->clip.vec3_values()[0], v[0]);
  EXPECT_EQ(r->clip.vec3_values()[1], v[10]);
}

TEST(KeyReduction, KeepsARotationKeyWhoseRemovalMovesAVertexBeyondTheTolerance) {
  // The root turns about z: 0 at 0 s, a bump of `bump` at 0.5 s, 0 at 1 s. Dropping the middle
  // key moves the child's farthest vertex (1.1 m from the root) by 2 * 1.1 * sin(bump / 2):
  // 1.1 mm for bump = 1 mrad, just above the 1 mm tolerance; 0.55 mm for 0.5 mrad, below it.
  const Skeleton s = chain();
  auto reduce = [&](float bump) {
    ClipBuilder b("bump");
    const std::vector<float> t = {0.0f, 0.5f, 1.0f};
    const std::vector<glm::quat> q = {about_z(0), about_z(bump), about_z(0)};
    b.add_rotation(0, Interpolation::kLinear, t, q);
    return reduce_keys(s, s.rest_local(), std::move(b).build(2).value()).value();
  };
  const KeyReduction kept = reduce(0.001f);
  EXPECT_EQ(kept.keys_after, 3u);
  EXPECT_EQ(kept.error.max_m, 0.0f);
  const KeyReduction dropped = reduce(0.0005f);
  EXPECT_EQ(dropped.keys_after, 1u);  // within the tolerance of the first key everywhere: constant
  EXPECT_NEAR(dropped.error.max_m, 2 * 1.1 * std::sin(0.00025), 1e-6);
  EXPECT_FLOAT_EQ(dropped.clip.duration_s(), 1.0f);
}

TEST(KeyReduction, ErrorsOfAncestorsAddUpAndTheBudgetShrinksUntilTheClipMeetsTheTolerance) {
  // Root and child both bump by 0.85 mrad at 0.5 s: each alone moves the child's farthest
  // vertex by less than 1 mm (2 * 1.1 * sin(0.425 mrad) = 0.935 mm for the root, 0.085 mm for the
  // child's own 0.1 m lever), both together by 1.02 mm. The result must meet the tolerance as measured, whatever it keeps.
  const Skeleton s = chain();
  ClipBuilder b("two");
  const std::vector<float> t = {0.0f, 0.5f, 1.0f};
  const std::vector<glm::quat> q = {about_z(0), about_z(0.00085f), about_z(0)};
  b.add_rotation(0, Interpolation::kLinear, t, q);
  b.add_rotation(1, Interpolation::kLinear, t, q);
  const Clip clip = std::move(b).build(2).value();
  const KeyReduction r = reduce_keys(s, s.rest_local(), clip).value();
  EXPECT_GT(r.passes, 1);
  EXPECT_LE(r.error.max_m, 0.001f);
  EXPECT_LT(r.keys_after, r.keys_before);
}

TEST(KeyReduction, StepKeysRepeatingTheHeldValueAreDroppedAndCubicTracksCopied) {
  const Skeleton s = chain();
  ClipBuilder b("mixed");
  const std::vector<float> t = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
  const std::vector<glm::vec3> step = {glm::vec3(0), glm::vec3(0), glm::vec3(1), glm::vec3(1), glm::vec3(0)};
  b.add_translation(1, Interpolation::kStep, t, step);
  std::vector<glm::vec3> cubic;  // (in, value, out) per key, values collinear
  for (int k = 0; k < 5; ++k) {
    cubic.push_back(glm::vec3(0));
    cubic.push_back(glm::vec3(static_cast<float>(k), 0, 0));
    cubic.push_back(glm::vec3(0));
  }
  b.add_translation(0, Interpolation::kCubicSpline, t, cubic);
  const Clip clip = std::move(b).build(2).value();
  const KeyReduction r = reduce_keys(s, s.rest_local(), clip).value();
  EXPECT_EQ(r.keys_after, 3u + 5u);  // STEP keeps keys 0, 2 and 4
  EXPECT_EQ(r.error.max_m, 0.0f);
}

// The clips of the assets: the result meets the tolerance on the source's keys and midpoints (as
// reduce_keys promises) and, within 10%, on a grid of 240 times per second between them.
// `min_dropped`: the share of keys at least dropped (below what this reduction reaches, so that
// a reduction that stops dropping keys fails).
void check_asset(const char* relative_path, double min_dropped) {
  const std::string path = std::string(SINEW_ASSETS_DIR) + "/" + relative_path;
  const auto asset = import_asset(path);
  ASSERT_TRUE(asset) << asset.error().message;
  const KeyReductionSettings settings;
  std::size_t before = 0, after = 0;
  for (const Clip& clip : asset->clips) {
    const auto r = reduce_keys(asset->skeleton, asset->skeleton.rest_local(), clip, settings);
    ASSERT_TRUE(r) << r.error().message;
    before += r->keys_before;
    after += r->keys_after;
    const std::vector<float> times = error_sample_times(clip);
    const ClipError on_keys = measure_clip_error(asset->skeleton, asset->skeleton.rest_local(), clip,
                                                 clip_pose_sampler(r->clip, asset->skeleton.rest_local()),
                                                 settings.virtual_vertex_distance_m, times);
    EXPECT_LE(on_keys.max_m, settings.tolerance_m) << path << " clip " << clip.name();
    std::vector<float> grid;
    for (float t = 0; t <= clip.duration_s(); t += 1.0f / 240.0f) grid.push_back(t);
    const ClipError between = measure_clip_error(asset->skeleton, asset->skeleton.rest_local(), clip,
                                                 clip_pose_sampler(r->clip, asset->skeleton.rest_local()),
                                                 settings.virtual_vertex_distance_m, grid);
    EXPECT_LE(between.max_m, 1.1f * settings.tolerance_m) << path << " clip " << clip.name();
    std::printf("%s %s: keys %zu -> %zu, max %.3g m (keys+midpoints), %.3g m (240 Hz), p99 %.3g m, passes %d\n",
                relative_path, clip.name().c_str(), r->keys_before, r->keys_after, on_keys.max_m, between.max_m,
                on_keys.p99_m, r->passes);
  }
  EXPECT_LE(static_cast<double>(after), (1.0 - min_dropped) * static_cast<double>(before)) << path;
}

TEST(KeyReductionAssets, Fox) { check_asset("Fox/Fox.glb", 0.2); }
TEST(KeyReductionAssets, CesiumMan) { check_asset("CesiumMan/CesiumMan.glb", 0.5); }
TEST(KeyReductionAssets, RobotExpressive) { check_asset("RobotExpressive/RobotExpressive.glb", 0.2); }
TEST(KeyReductionAssets, CmuBvh) { check_asset("CMU_01_01/01_01.bvh", 0.15); }

}  // namespace
}  // namespace sinew
