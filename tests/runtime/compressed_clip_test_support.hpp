// The rig and clip both compressed-clip test files use: a three-joint chain and smooth motion on it.
#pragma once

#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::compressed_clip_test {

inline Skeleton single_joint() { return std::move(Skeleton::create({kNoJoint}, {"j"}, {Transform{}})).value(); }

// A three-joint chain, each child 0.5 along x, with its rest pose.
inline Skeleton chain() {
  std::vector<Transform> rest(3);
  rest[1].translation = glm::vec3(0.5f, 0, 0);
  rest[2].translation = glm::vec3(0.5f, 0, 0);
  return std::move(Skeleton::create({kNoJoint, 0, 1}, {"a", "b", "c"}, rest)).value();
}

// Smooth motion on the chain at 30 Hz for 2 s: both rotations animated, the root translated, the
// last joint's translation constant but off its rest value, the middle joint's scale at rest, and
// a morph-weights track.
inline Clip chain_clip() {
  ClipBuilder b("wave");
  std::vector<float> t;
  std::vector<glm::quat> r0, r1;
  std::vector<glm::vec3> tr, c, s;
  for (int k = 0; k <= 60; ++k) {
    const float time = static_cast<float>(k) / 30.0f;
    t.push_back(time);
    r0.push_back(glm::angleAxis(0.8f * std::sin(2.0f * time), glm::normalize(glm::vec3(0, 0.3f, 1))));
    r1.push_back(glm::angleAxis(1.2f * std::sin(3.0f * time + 0.5f), glm::vec3(0, 1, 0)));
    tr.push_back(glm::vec3(0.1f * time, 0.05f * std::sin(5.0f * time), 0));
    c.push_back(glm::vec3(0.5f, 0.25f, 0));
    s.push_back(glm::vec3(1));
  }
  b.add_rotation(0, Interpolation::kLinear, t, r0);
  b.add_rotation(1, Interpolation::kLinear, t, r1);
  b.add_translation(0, Interpolation::kLinear, t, tr);
  b.add_translation(2, Interpolation::kLinear, t, c);
  b.add_scale(1, Interpolation::kLinear, t, s);
  const std::vector<float> wt = {0.0f, 1.0f, 2.0f};
  const std::vector<float> w = {0.0f, 1.0f, 0.5f, 0.25f, 1.0f, 0.0f};
  b.add_weights(0, 2, Interpolation::kLinear, wt, w);
  return std::move(b).build(3).value();
}

// Motion that interpolation reproduces: over 1.5 s at 30 Hz, the root translated at a constant
// velocity and turned at a constant angular velocity (slerp between any two of its keys gives
// the keys between), the middle joint turned likewise.
// With `irregular`, the keys lie on no uniform grid (k + 0.3 sin k thirtieths of a second), so
// the blob keeps a table of sample times.
inline Clip linear_clip(bool irregular = false) {
  ClipBuilder b("glide");
  std::vector<float> t;
  std::vector<glm::quat> r0, r1;
  std::vector<glm::vec3> tr;
  for (int k = 0; k <= 45; ++k) {
    const float time = (static_cast<float>(k) + (irregular ? 0.3f * std::sin(static_cast<float>(k)) : 0.0f)) / 30.0f;
    t.push_back(time);
    r0.push_back(glm::angleAxis(0.6f * time, glm::vec3(0, 0, 1)));
    r1.push_back(glm::angleAxis(-0.4f * time, glm::normalize(glm::vec3(0, 1, 1))));
    tr.push_back(glm::vec3(0.1f * time, 0.02f * time, 0));
  }
  b.add_rotation(0, Interpolation::kLinear, t, r0);
  b.add_rotation(1, Interpolation::kLinear, t, r1);
  b.add_translation(0, Interpolation::kLinear, t, tr);
  return std::move(b).build(3).value();
}

inline float rotation_distance(const glm::quat& a, const glm::quat& b) {
  return 1.0f - std::abs(a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w);
}

}  // namespace sinew::compressed_clip_test
