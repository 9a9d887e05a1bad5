// The foot placement node kind (docs/graph-format.md, "Foot placement"): feet on ground planes,
// the pelvis lowered (runtime foot_placement.hpp). Authored as top-level "foot_placements"
// entries of a version 2 file, referenced as {"foot_placement": "name"}.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sinew/graph/ik_definition.hpp"
#include "sinew/graph/ik_desc.hpp"
#include "sinew/runtime/foot_placement.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::graph {

// Authored.
struct FootLegDesc {
  std::string hip, knee, ankle;
  double ankle_height = 0.0;    // ankle joint to sole, asset units
  Vec3InputDesc ground_point;   // a point of the ground plane under this foot, model space
  Vec3InputDesc ground_normal;  // its normal, model space (normalised at evaluation)
  double soft_start = 1.0;
};

struct FootPlacementDesc {
  std::string name;
  std::vector<MotionDesc> input;  // exactly one
  std::string pelvis;
  std::vector<FootLegDesc> legs;  // 1..4
  std::array<double, 3> up{0.0, 1.0, 0.0};
  double animation_ground_height = 0.0;
  double max_pelvis_drop = 0.5;
  double max_slope_deg = 40.0;
  double align_release_height = 0.0;
  NumberInputDesc weight;
};

// Compiled: one per use in the expanded tree.
struct FootLegNode {
  std::string hip, knee, ankle;
  double ankle_height = 0.0;
  Vec3Input ground_point;
  Vec3Input ground_normal;
  double soft_start = 1.0;
};

struct FootPlacementNode {
  std::string name;
  std::string json_path;  // "/foot_placements/N"
  std::uint32_t input = 0;
  std::string pelvis;
  std::vector<FootLegNode> legs;
  std::array<double, 3> up{0.0, 1.0, 0.0};  // unit
  double animation_ground_height = 0.0;
  double max_pelvis_drop = 0.5;
  double max_slope_rad = 0.7;
  double align_release_height = 0.0;
  NumberInput weight;
};

// Bound to a skeleton.
struct BoundFootPlacement {
  JointIndex pelvis = kNoJoint;
  std::array<FootLeg, kMaxFeet> legs{};  // chain and ankle height; IK bend kPlane, soft limit
  std::size_t leg_count = 0;
};

}  // namespace sinew::graph
