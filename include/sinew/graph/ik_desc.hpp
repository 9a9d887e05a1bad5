// Authored form of the IK node kinds (docs/graph-format.md, "Vector parameters", "Two-bone IK",
// "Aim", "Foot placement"): a two-bone IK, an aim / look-at and a foot placement node, each with
// one input motion, named at the top level of a version 2 file and referenced by name from
// motions like blends are. Positions and directions are in the model space of the graph's output
// pose (local_to_model of it, the skeleton's roots at identity), lengths in the asset's units.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sinew::graph {

struct MotionDesc;

// A vec3 input: a vec3 parameter's name, or (name empty) a constant.
struct Vec3InputDesc {
  std::string parameter;
  std::array<double, 3> value{0.0, 0.0, 0.0};
};

// A number input: a float / int parameter's name, or (name empty) a constant.
struct NumberInputDesc {
  std::string parameter;
  double value = 1.0;
};

enum class IkBend : std::uint8_t { kPole, kHinge, kPlane };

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

}  // namespace sinew::graph
