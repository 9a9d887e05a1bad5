// Retargeting across the real rigs of assets/ (docs/retargeting.md, "Quality across rigs"): CMU BVH
// -> PAB biped and -> RobotExpressive, PAB walk/run -> RobotExpressive and CesiumMan, RobotExpressive
// Walking -> PAB, and the Mixamo Stormtrooper to and from the biped (and onto CesiumMan). Asserted: no flips (no target joint turns more than 30 degrees in one 120 Hz frame
// unless the source does), feet that skate at most a bounded amount during source contacts, and
// bone directions that agree with the source's per chain.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "sinew/import/asset.hpp"
#include "sinew/offline/retarget_clip.hpp"
#include "sinew/offline/retarget_profile.hpp"

namespace sinew::offline {
namespace {

const std::filesystem::path kAssets = SINEW_ASSETS_DIR;

const Asset& asset(const std::string& rel) {
  static std::map<std::string, Asset> cache;
  auto it = cache.find(rel);
  if (it == cache.end()) {
    auto a = import_asset(kAssets / rel);
    if (!a) throw std::runtime_error(a.error().message);
    it = cache.emplace(rel, std::move(a.value())).first;
  }
  return it->second;
}

struct CrossCase {
  const char* source;
  const char* clip;
  const char* target;
  float ik_weight = 1.0f;
  // The largest per-frame turn allowed when the source has none above 30 degrees. (RobotExpressive
  // Walking -> PAB turned the left knee 54.3 degrees in one frame before legs kept their bend side
  // through straight: docs/retargeting.md, step 6; now 21.2.)
  float max_step_deg = 30.0f;
  // Frame steps each source foot must be planted for (so that the skate bound is not met by
  // detecting no contact): the biped's walk plants each foot for about 0.4-0.5 s.
  int min_planted = 0;
};

class CrossRig : public ::testing::TestWithParam<CrossCase> {};

TEST_P(CrossRig, NoFlipsBoundedSkateAgreeingDirections) {
  const CrossCase& cc = GetParam();
  const Asset& src = asset(cc.source);
  const Asset& tgt = asset(cc.target);
  auto r = make_retargeter({&src.skeleton, cc.source, nullptr}, {&tgt.skeleton, cc.target, nullptr}, ReferencePose::kTPose);
  ASSERT_TRUE(r.ok()) << r.error().message;
  std::vector<RetargetChainPair>& chains = const_cast<RetargetDesc&>(r->desc()).chains;
  for (auto& c : chains) {
    c.ik_weight = cc.ik_weight;
  }
  const auto clip = src.find_clip(cc.clip);
  ASSERT_TRUE(clip.has_value());
  const RetargetQuality q = measure_retarget(*r, src.clips[*clip]);
  std::printf("%s %s -> %s: ratio %.3f, step src %.1f tgt %.1f deg (%s)\n", cc.source, cc.clip, cc.target, q.hip_height_ratio,
              q.max_source_step_deg, q.max_target_step_deg, q.max_target_step_joint.c_str());
  for (const auto& f : q.feet)
    std::printf("  %s: %d planted steps, skate src %.3f tgt %.3f hip heights/s\n", f.chain.c_str(), f.planted_frames, f.source_speed_hips,
                f.target_speed_hips);
  for (const auto& c : q.chains) std::printf("  %s: direction mean %.1f max %.1f deg over %d bones\n", c.name.c_str(), c.mean_direction_deg, c.max_direction_deg, c.bones);

  // No flips: within the bound, or (where the source itself turns more than 30 degrees in a frame)
  // at most 25 degrees more than the source's largest.
  if (q.max_source_step_deg <= 30.0f) {
    EXPECT_LE(q.max_target_step_deg, cc.max_step_deg) << q.max_target_step_joint;
  } else {
    EXPECT_LE(q.max_target_step_deg, q.max_source_step_deg + 25.0f) << q.max_target_step_joint;
  }
  // Contacts kept: during source plants the target's feet move less than 0.02 hip heights per second.
  for (const auto& f : q.feet) {
    EXPECT_LE(f.target_speed_hips, 0.02f) << f.chain;
    EXPECT_GE(f.planted_frames, cc.min_planted) << f.chain;
  }
  // Bone directions agree: spine, neck and legs within 20 degrees on average, arms within 30.
  for (const auto& c : q.chains) {
    const bool arm = c.name.rfind("arm_", 0) == 0;
    EXPECT_LE(c.mean_direction_deg, arm ? 30.0f : 20.0f) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Assets, CrossRig,
    ::testing::Values(CrossCase{"CMU_01_01/01_01.bvh", "Motion", "PabLocomotion/skeleton.fbx"},
                      CrossCase{"CMU_01_01/01_01.bvh", "Motion", "RobotExpressive/RobotExpressive.glb"},
                      CrossCase{"PabLocomotion/locomotions.fbx", "walk", "RobotExpressive/RobotExpressive.glb", 1.0f, 30.0f, 40},
                      CrossCase{"PabLocomotion/locomotions.fbx", "run", "RobotExpressive/RobotExpressive.glb"},
                      CrossCase{"PabLocomotion/locomotions.fbx", "walk", "CesiumMan/CesiumMan.glb", 1.0f, 30.0f, 40},
                      CrossCase{"PabLocomotion/locomotions.fbx", "run", "CesiumMan/CesiumMan.glb"},
                      CrossCase{"RobotExpressive/RobotExpressive.glb", "Walking", "PabLocomotion/skeleton.fbx"},
                      // A Mixamo rig (mixamorig:*), as the independent checks use.
                      CrossCase{"PabLocomotion/locomotions.fbx", "walk", "Stormtrooper/stormtrooper.dae", 1.0f, 30.0f, 40},
                      CrossCase{"Stormtrooper/stormtrooper.dae", "animation", "PabLocomotion/skeleton.fbx", 1.0f, 30.0f, 200},
                      CrossCase{"Stormtrooper/stormtrooper.dae", "animation", "CesiumMan/CesiumMan.glb", 1.0f, 30.0f, 200}));

}  // namespace
}  // namespace sinew::offline
