// Foot placement: given the ground under each foot, lower the pelvis, solve each leg's two-bone IK
// onto the ground and align each sole with the ground's normal. A graph foot-IK node only queries
// the ground and calls place_feet. Rules: docs/pose-operations.md, "Foot placement".
#pragma once

#include <array>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew {

inline constexpr std::size_t kMaxFeet = 4;

struct FootLeg {
  TwoBoneChain chain;        // hip -> knee -> ankle
  float ankle_height = 0.1f; // metres from the ankle joint down to the sole, foot flat
  TwoBoneIkSettings ik;      // bend mode, pole, soft limit (its weight is replaced by the placement's)
};

// The ground below one foot, model space: its height along `up` at the animated ankle's
// horizontal position, and its unit normal there.
struct FootGround {
  float height = 0.0f;
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
};

struct FootPlacementSettings {
  glm::vec3 up{0.0f, 1.0f, 0.0f};         // model-space up, unit
  float animation_ground_height = 0.0f;   // height along `up` of the floor the clips were made on
  float max_pelvis_drop = 0.5f;           // metres the pelvis may go down, >= 0
  float max_slope_rad = 0.7f;             // normals further than this from `up` are clamped to it
  // Height of the animated foot lift above which the sole no longer aligns with the ground
  // (linear release from lift 0 to this). 0 = always align.
  float align_release_height = 0.0f;
  float weight = 1.0f;                    // 0 = the input pose, 1 = fully placed
};

struct FootPlacementResult {
  glm::vec3 pelvis_offset_model{0.0f};         // applied to the pelvis, model space, metres
  std::array<glm::vec3, kMaxFeet> ankle_target_model{};  // each ankle's target, model space
  std::array<TwoBoneIkResult, kMaxFeet> ik{};  // each leg's IK result
};

// `model` holds local_to_model(parents, local, model_from_root) on entry and is recomputed on exit.
// `legs` and `ground` have the same size (<= kMaxFeet). Writes local[pelvis].translation and the
// legs' hip, knee and ankle rotations. Allocation-free.
FootPlacementResult place_feet(std::span<const JointIndex> parents, JointIndex pelvis,
                               std::span<const FootLeg> legs, std::span<const FootGround> ground,
                               const FootPlacementSettings& settings, std::span<Transform> local,
                               std::span<glm::mat4> model, const glm::mat4& model_from_root = glm::mat4(1.0f));

}  // namespace sinew
