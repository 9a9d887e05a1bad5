// The orientation warp node kind (docs/graph-format.md, "Orientation warps"): the lower body
// turned toward a travel direction given in degrees from the facing, the spine turning back over
// its joints so the chest keeps the facing, and the root motion turned with the lower body. A
// forward clip set strafes with it. Authored as top-level "orientation_warps" entries of a
// version 2 file, referenced as {"orientation_warps": "name"}.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/graph/ik_desc.hpp"

namespace sinew::graph {

inline constexpr std::size_t kMaxOrientationWarps = 1024;  // "orientation_warps" entries
inline constexpr std::size_t kMaxOrientationWarpSpine = 16;  // spine joints of one entry

struct OrientationSpineDesc {
  std::string joint;
  double share = 0.0;  // of the counter-rotation; the shares of an entry sum to 1
};

struct OrientationWarpsDesc {
  std::string name;
  std::vector<MotionDesc> input;   // exactly one
  NumberInputDesc angle;           // the travel direction, degrees from the facing (+ counterclockwise from above)
  std::string pelvis;              // the joint turned toward the travel direction
  std::vector<OrientationSpineDesc> spine;  // 1..16, each below the one before, the first below the pelvis
  double max_angle = 90.0;         // degrees: the angle is clamped to [-max_angle, max_angle]
  double smoothing = 0.1;          // s: the half-life of the angle's smoothing (0: none)
  NumberInputDesc weight;
};

struct OrientationWarpsNode {
  std::string name;
  std::string json_path;  // "/orientation_warps/N"
  NodeIndex node = 0;
  NodeIndex input = 0;
  NumberInput angle;
  std::string pelvis;
  std::vector<OrientationSpineDesc> spine;
  double max_angle = 90.0;
  double smoothing = 0.1;
  NumberInput weight;
};

struct BoundOrientationWarps {
  JointIndex pelvis = kNoJoint;
  std::array<JointIndex, kMaxOrientationWarpSpine> spine{};
  std::array<float, kMaxOrientationWarpSpine> share{};
  std::size_t spine_count = 0;
  // The parents of the pelvis and of each spine joint with their ancestors, sorted: the joints
  // whose model rotations evaluate reads, computed alone.
  std::vector<JointIndex> model_joints;
};

// Per character (the node's state slot): trivially copyable, zero at enter.
struct OrientationWarpsState {
  double angle_deg = 0.0;    // the smoothed travel angle
  float applied_rad = 0.0f;  // weight * angle, in radians: what the pose and the root motion got
  std::uint8_t started = 0;  // 0 until the first update after enter (the angle starts at its target)
};

std::span<const OrientationWarpsDesc> orientation_warps(const GraphDesc& desc);
OrientationWarpsDesc& add_orientation_warps(GraphDesc& desc, std::string name, MotionDesc input);
MotionDesc orientation_warps_motion(std::string name);
std::span<const OrientationWarpsNode> orientation_warps_nodes(const Definition& definition);
std::span<const BoundOrientationWarps> orientation_warps_bound(const Binding& binding);

}  // namespace sinew::graph
