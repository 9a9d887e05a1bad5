// Proves that a retargeted pose allocates nothing after set-up (FK, pelvis, IK goals, contacts with
// plants and releases, two-bone IK), and neither does sampling the source clip into it, by counting
// global operator new in this binary, on the real rigs of the bench (bench/retarget_bench.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sinew/import/asset.hpp"
#include "sinew/offline/retarget_profile.hpp"
#include "sinew/runtime/sampler.hpp"

#include "count_allocations.hpp"

namespace sinew::offline {
namespace {

const std::filesystem::path kAssets = SINEW_ASSETS_DIR;

void expect_no_allocation_per_pose(const char* source_file, const char* clip_name, const char* target_file) {
  auto src = import_asset(kAssets / source_file);
  auto tgt = import_asset(kAssets / target_file);
  ASSERT_TRUE(src.ok() && tgt.ok());
  auto r = make_retargeter({&src->skeleton, source_file, nullptr}, {&tgt->skeleton, target_file, nullptr}, ReferencePose::kTPose);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Clip& clip = src->clips[*src->find_clip(clip_name)];
  std::vector<Transform> s(src->skeleton.joint_count()), t(tgt->skeleton.joint_count());
  SamplingCache cache(clip);
  int planted = 0, released = 0;
  bool was_locked[16] = {};
  const long before = test::g_allocations.load();
  for (int k = 0; k < 4 * 120; ++k) {  // four seconds at 120 Hz, looping the clip: plants, releases, wraps
    const float time = std::fmod(static_cast<float>(k) / 120.0f, clip.duration_s());
    sample_clip(clip, src->skeleton.rest_local(), time, cache, s);
    r->retarget(s, k == 0 ? 0.0f : 1.0f / 120.0f, t);
    for (std::size_t c = 0; c < r->chain_states().size() && c < 16; ++c) {
      const bool locked = r->chain_states()[c].locked;
      planted += locked && !was_locked[c];
      released += !locked && was_locked[c];
      was_locked[c] = locked;
    }
  }
  EXPECT_EQ(test::g_allocations.load(), before);
  EXPECT_GE(planted, 2);  // the contact path ran
  EXPECT_GE(released, 1);
}

TEST(RetargetAllocation, PabWalkOnRobot) { expect_no_allocation_per_pose("PabLocomotion/locomotions.fbx", "walk", "RobotExpressive/RobotExpressive.glb"); }
TEST(RetargetAllocation, PabWalkOnCesiumMan) { expect_no_allocation_per_pose("PabLocomotion/locomotions.fbx", "walk", "CesiumMan/CesiumMan.glb"); }
TEST(RetargetAllocation, RobotWalkingOnPab) { expect_no_allocation_per_pose("RobotExpressive/RobotExpressive.glb", "Walking", "PabLocomotion/locomotions.fbx"); }

}  // namespace
}  // namespace sinew::offline
