// A one-joint skeleton and "ramp" clips whose pose encodes which clip plays and at what time:
// clip c translates the joint to (clip time, height_c, 0). A blend of two clips with weight w
// on the second then reads back as x = (1 - w) * t1 + w * t2 and y = (1 - w) * h1 + w * h2.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::graph::test {

// Clip heights (y) and durations (seconds).
inline constexpr float kHeightA = 1.0f, kDurationA = 1.0f;
inline constexpr float kHeightB = 2.0f, kDurationB = 2.0f;
inline constexpr float kHeightC = 3.0f, kDurationC = 0.5f;
inline constexpr float kPoseTolerance = 1e-5f;

inline Clip make_ramp(const std::string& name, float duration_s, float height) {
  ClipBuilder builder(name);
  const float times[] = {0.0f, duration_s};
  const glm::vec3 values[] = {{0.0f, height, 0.0f}, {duration_s, height, 0.0f}};
  builder.add_translation(0, Interpolation::kLinear, times, values);
  Result<Clip> clip = std::move(builder).build(1);
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().message);
  return std::move(clip).value();
}

struct Rig {
  Skeleton skeleton;
  std::vector<Clip> clips;
};

inline Rig make_rig() {
  Rig rig;
  rig.skeleton = std::move(Skeleton::create({kNoJoint}, {"root"}, {Transform{}})).value();
  rig.clips.push_back(make_ramp("A", kDurationA, kHeightA));
  rig.clips.push_back(make_ramp("B", kDurationB, kHeightB));
  rig.clips.push_back(make_ramp("C", kDurationC, kHeightC));
  return rig;
}

// Compiles and binds `desc`, failing the test on any error.
inline std::shared_ptr<const Binding> bind_or_die(const GraphDesc& desc, const Rig& rig) {
  Result<Definition> def = compile(desc, "test");
  if (!def.ok()) throw std::runtime_error(def.error().message);  // gtest reports it as a failure
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  Result<Binding> binding = Binding::bind(shared, rig.skeleton, rig.clips);
  if (!binding.ok()) throw std::runtime_error(binding.error().message);
  return std::make_shared<const Binding>(std::move(binding).value());
}

// The root joint's translation after evaluating `instance`.
inline glm::vec3 root_translation(Instance& instance) {
  Transform pose[1];
  instance.evaluate(pose);
  return pose[0].translation;
}

inline std::string state_name(const Instance& instance, std::size_t machine = 0) {
  const Definition& def = instance.definition();
  return def.state(def.machines()[machine], instance.machine(machine).current).name;
}

}  // namespace sinew::graph::test
