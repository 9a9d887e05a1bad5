// The aim node kind (docs/graph-format.md, "Aim"): a joint's axis turned toward a target within
// a cone, spread over a chain (runtime aim.hpp). Authored as top-level "aims" entries of a version
// 2 file, referenced as {"aim": "name"}.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sinew/graph/ik_definition.hpp"
#include "sinew/graph/ik_desc.hpp"
#include "sinew/runtime/aim.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::graph {

// Authored.
struct AimDesc {
  std::string name;
  std::vector<MotionDesc> input;  // exactly one
  std::vector<std::string> chain;  // highest ancestor first; the last joint aims
  std::vector<double> shares;      // empty = all on the last joint
  std::array<double, 3> axis{0.0, 0.0, 1.0};  // the aiming joint's axis, its own frame
  Vec3InputDesc target;
  double max_angle_deg = 180.0;    // cone half-angle around the input direction; >= 180 = none
  NumberInputDesc weight;
};

// Compiled: one per use in the expanded tree.
struct AimNode {
  std::string name;
  std::string json_path;  // "/aims/N"
  std::uint32_t input = 0;
  std::vector<std::string> chain;
  std::vector<float> shares;
  std::array<double, 3> axis{0.0, 0.0, 1.0};  // unit
  Vec3Input target;
  double max_angle_rad = 3.14159265358979323846;
  NumberInput weight;
};

// Bound to a skeleton.
struct BoundAim {
  std::array<JointIndex, kMaxAimChainJoints> joints{};  // highest ancestor first
  std::size_t joint_count = 0;
};

}  // namespace sinew::graph
