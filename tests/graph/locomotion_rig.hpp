// Clips that move: a one-joint skeleton whose root walks along +Z, so root motion totals and
// blend space weights can be worked out by hand (tests/graph/root_motion_test.cpp,
// blend_space_test.cpp).
#pragma once

#include <cmath>
#include <numbers>

#include <glm/gtc/quaternion.hpp>

#include "test_rig.hpp"

namespace sinew::graph::test {

// A clip of `duration_s` moving the root from (0, height, 0) to (0, height, distance) linearly,
// turning by `turn_deg` about +Y on the way.
inline Clip make_mover(const std::string& name, float duration_s, float distance, float turn_deg = 0.0f,
                       float height = 0.9f) {
  ClipBuilder builder(name);
  const float times[] = {0.0f, duration_s};
  const glm::vec3 positions[] = {{0.0f, height, 0.0f}, {0.0f, height, distance}};
  builder.add_translation(0, Interpolation::kLinear, times, positions);
  if (turn_deg != 0.0f) {
    const glm::quat turns[] = {glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
                               glm::angleAxis(glm::radians(turn_deg), glm::vec3(0.0f, 1.0f, 0.0f))};
    builder.add_rotation(0, Interpolation::kLinear, times, turns);
  }
  Result<Clip> clip = std::move(builder).build(1);
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().message);
  return std::move(clip).value();
}

// Walk: 1 m per 1 s. Run: 4 m per 2 s. Turn: 1 m and 90 degrees per 1 s. Sprint: 3 m per 0.5 s.
inline Rig make_locomotion_rig() {
  Rig rig;
  rig.skeleton = std::move(Skeleton::create({kNoJoint}, {"root"}, {Transform{}})).value();
  rig.clips.push_back(make_mover("Walk", 1.0f, 1.0f));
  rig.clips.push_back(make_mover("Run", 2.0f, 4.0f));
  rig.clips.push_back(make_mover("Turn", 1.0f, 1.0f, 90.0f));
  rig.clips.push_back(make_mover("Sprint", 0.5f, 3.0f));
  return rig;
}

inline ClipSettingsDesc& extract(GraphBuilder& g, const std::string& clip) {
  ClipSettingsDesc& c = g.clip_settings(clip);
  c.root_motion = RootMotionMode::kExtract;
  return c;
}

}  // namespace sinew::graph::test
