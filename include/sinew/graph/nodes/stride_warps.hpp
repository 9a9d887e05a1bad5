// The stride warp node kind (docs/graph-format.md, "Stride warps"): the input played at a clamped
// rate, its strides scaled along the travel direction and its root motion with them, so that the
// character moves at a requested speed with planted feet that move with the ground. The pelvis
// lowers (within a limit) for longer strides and no leg goes past a fraction of its length.
// Authored as top-level "stride_warps" entries of a version 2 file, referenced as
// {"stride_warps": "name"}.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/definition.hpp"
#include "sinew/graph/desc.hpp"
#include "sinew/graph/ik_desc.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew::graph {

inline constexpr std::size_t kMaxStrideWarps = 1024;  // "stride_warps" entries
inline constexpr std::size_t kMaxStrideWarpLegs = 4;  // legs of one entry

struct StrideWarpLegDesc {
  std::string hip, knee, ankle;
  std::string foot;  // the joint whose distance along the travel is scaled (the ankle or below it); "" = the ankle
};

struct StrideWarpsDesc {
  std::string name;
  std::vector<MotionDesc> input;  // exactly one
  NumberInputDesc speed;          // the requested speed, m/s (a float parameter or a constant)
  std::string pelvis;
  std::vector<StrideWarpLegDesc> legs;            // 1..4
  std::array<double, 2> play_rate{0.75, 1.25};    // [min, max] of the input's clock rate
  std::array<double, 2> stride_scale{0.5, 2.0};   // [min, max] of the stride scale
  double speed_smoothing = 0.5;                   // s: half-life of the natural speed's smoothing
  double max_extension = 0.99;                    // of the leg's length
  double max_pelvis_drop = 0.0;                   // asset units
  NumberInputDesc weight;
};

struct StrideWarpsNode {
  std::string name;
  std::string json_path;  // "/stride_warps/N"
  NodeIndex node = 0;     // its own node (its per-character state)
  NodeIndex input = 0;
  NumberInput speed;
  std::string pelvis;
  std::vector<StrideWarpLegDesc> legs;
  std::array<double, 2> play_rate{0.75, 1.25};
  std::array<double, 2> stride_scale{0.5, 2.0};
  double speed_smoothing = 0.5;
  double max_extension = 0.99;
  double max_pelvis_drop = 0.0;
  NumberInput weight;
};

struct BoundStrideWarps {
  JointIndex pelvis = kNoJoint;
  std::array<TwoBoneChain, kMaxStrideWarpLegs> legs{};
  std::array<JointIndex, kMaxStrideWarpLegs> feet{};  // each leg's foot joint: the ankle or below it
  std::size_t leg_count = 0;
  // The joints whose model matrices evaluate reads (the pelvis's parent, each leg's hip, knee,
  // ankle and foot) with their ancestors, sorted: computed alone, not the whole skeleton.
  std::vector<JointIndex> model_joints;
  std::vector<JointIndex> below_pelvis;  // those at or below the pelvis: what lowering it moves
};

// Per character (the node's state slot): trivially copyable, zero at enter.
struct StrideWarpsState {
  glm::vec3 direction{0.0f};   // the travel direction, model space, unit in XZ (0: none yet)
  double natural_speed = 0.0;  // the input's root speed at rate 1, smoothed, asset units per second (0: unknown)
  float play_rate = 1.0f;      // the rate of the last update
  float root_scale = 1.0f;     // s_root of the last update: the requested over the input's speed
  float stride_scale = 1.0f;   // s_pose of the last update: s_root clamped to stride_scale
  float applied_root = 1.0f;   // 1 + weight * (s_root - 1): what the root motion got
  float applied_scale = 1.0f;  // 1 + weight * (s_pose - 1): what the pose got
  float pelvis_drop = 0.0f;    // asset units, last evaluate
  float max_extension = 0.0f;  // the largest leg extension of the last evaluate, of the leg's length
};

std::span<const StrideWarpsDesc> stride_warps(const GraphDesc& desc);
StrideWarpsDesc& add_stride_warps(GraphDesc& desc, std::string name, MotionDesc input);
MotionDesc stride_warps_motion(std::string name);
std::span<const StrideWarpsNode> stride_warps_nodes(const Definition& definition);
std::span<const BoundStrideWarps> stride_warps_bound(const Binding& binding);

}  // namespace sinew::graph
