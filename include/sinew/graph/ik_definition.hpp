// Compiled form of the IK node kinds (ik_desc.hpp): parameter names resolved to indices, joint
// names kept for bind() (binding.hpp resolves them against the skeleton).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sinew/graph/ik_desc.hpp"

namespace sinew::graph {

inline constexpr std::uint16_t kNoParameter = 0xFFFFu;

// A vec3 parameter, or the constant `value` when parameter == kNoParameter.
struct Vec3Input {
  std::uint16_t parameter = kNoParameter;
  std::array<double, 3> value{0.0, 0.0, 0.0};
};

// A float / int parameter, or the constant `value` when parameter == kNoParameter.
struct NumberInput {
  std::uint16_t parameter = kNoParameter;
  double value = 1.0;
};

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

}  // namespace sinew::graph
