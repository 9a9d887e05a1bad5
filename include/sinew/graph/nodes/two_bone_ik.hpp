// The two-bone IK node kind (docs/graph-format.md, "Two-bone IK"): a root -> mid -> end chain
// solved toward a target over one input motion (runtime two_bone_ik.hpp). Authored as top-level
// "two_bone_iks" entries of a version 2 file, referenced as {"two_bone_ik": "name"}; joint names
// are kept by the compiled node and resolved by Binding::bind.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sinew/graph/ik_definition.hpp"
#include "sinew/graph/ik_desc.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew::graph {

// Authored.
struct TwoBoneIkDesc {
  std::string name;
  std::vector<MotionDesc> input;  // exactly one (a vector: MotionDesc is incomplete here)
  std::string root, mid, end;     // joint names: mid below root, end below mid
  Vec3InputDesc target;
  IkBend bend = IkBend::kPole;
  Vec3InputDesc pole;                              // kPole: a point, model space
  std::array<double, 3> hinge_axis{1.0, 0.0, 0.0};  // kHinge: the mid joint's own frame
  double soft_start = 1.0;                         // (0, 1]; 1 = hard clamp at full reach
  NumberInputDesc weight;                          // clamped to [0, 1]
};

// Compiled: one per use in the expanded tree.
struct TwoBoneIkNode {
  std::string name;
  std::string json_path;  // "/two_bone_iks/N"
  std::uint32_t input = 0;  // NodeIndex
  std::string root, mid, end;
  Vec3Input target;
  IkBend bend = IkBend::kPole;
  Vec3Input pole;
  std::array<double, 3> hinge_axis{1.0, 0.0, 0.0};  // unit
  double soft_start = 1.0;
  NumberInput weight;
};

// Bound to a skeleton.
struct BoundTwoBoneIk {
  TwoBoneChain chain;
};

}  // namespace sinew::graph
