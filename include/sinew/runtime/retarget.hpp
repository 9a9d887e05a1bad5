// Retargeting one pose from a source skeleton onto a target skeleton of other proportions and rest
// orientations: per chain of joints, the source's model-space rotation offsets from its reference
// pose are applied to the target's reference pose (FK), the pelvis moves by the source's offset
// scaled by the ratio of hip heights, then two-bone IK brings feet and hands to goals derived from
// the source, and a source foot that is planted keeps the target's foot where it planted. Every
// rule with its numbers: docs/retargeting.md. Set-up allocates once; retarget() allocates nothing.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// What a chain is to the humanoid: legs and arms get IK goals, legs contacts; the legs and the
// root define each skeleton's frame (up, left, forward) and hip height.
enum class RetargetChainRole : std::uint8_t { kSpine, kNeck, kArmLeft, kArmRight, kLegLeft, kLegRight, kOther };

// How target joints take the source chain's rotation offsets.
enum class RetargetFk : std::uint8_t {
  kOneToOne,      // target joint i takes source joint i (the chains have as many joints)
  kInterpolated,  // by normalised length along the chain at the reference pose (any joint counts)
};

// Where a chain's IK goal comes from (the source chain end's model position).
enum class RetargetGoal : std::uint8_t {
  kNone,        // FK only
  kGround,      // relative to the ground point under the pelvis, scaled like the pelvis (legs)
  kChainStart,  // relative to the chain's start, scaled by the ratio of chain lengths (arms)
};

// One chain on both skeletons: each a path of joints from its start down to its end, parents first
// (start, ..., end; a single joint is a chain too).
struct RetargetChainPair {
  std::string name;  // for errors and reports ("leg_left")
  RetargetChainRole role = RetargetChainRole::kOther;
  std::vector<JointIndex> source_joints;
  std::vector<JointIndex> target_joints;
  RetargetFk fk = RetargetFk::kInterpolated;
  RetargetGoal goal = RetargetGoal::kNone;
  float ik_weight = 1.0f;   // 0 = FK only, 1 = the goal reached (where it can be)
  bool contacts = false;    // keep the target's end where it planted while the source's is planted
};

struct RetargetSettings {
  // Pelvis offset and ground goals: horizontal and vertical scale factors; 0 = the hip height ratio
  // (target hip height / source hip height).
  float horizontal_scale = 0.0f;
  float vertical_scale = 0.0f;
  // A source chain end is planted while its height above the source ground is at most
  // plant_height x source hip height and its horizontal speed at most plant_speed x source hip
  // height per second.
  float plant_height = 0.1f;
  float plant_speed = 0.15f;
  // After a plant ends, the locked goal's offset from the live goal fades out over this (seconds)
  // with a smoothstep.
  float release_s = 0.2f;
};

struct RetargetDesc {
  const Skeleton* source = nullptr;
  const Skeleton* target = nullptr;
  // Each skeleton's reference pose (its rest, a clip frame, a T-pose alignment), local, one per joint.
  std::vector<Transform> source_reference_local;
  std::vector<Transform> target_reference_local;
  JointIndex source_root = kNoJoint;  // the pelvis: the retarget root
  JointIndex target_root = kNoJoint;
  std::vector<RetargetChainPair> chains;  // kLegLeft and kLegRight required, at most one of each role but kOther
  RetargetSettings settings;
};

// A skeleton's frame at its reference pose (docs/retargeting.md, "Frames"): model-space unit axes,
// the hip height along `up` and the ground point under the pelvis, in model units.
struct RetargetFrame {
  glm::vec3 left{1, 0, 0};
  glm::vec3 up{0, 1, 0};
  glm::vec3 forward{0, 0, 1};
  float hip_height = 0.0f;
  glm::vec3 ground{0.0f};
  glm::quat model_from_canonical{1, 0, 0, 0};  // canonical x = left, y = up, z = forward
};

// A chain end's state after the last retarget() (chains with a goal).
struct RetargetChainState {
  bool source_planted = false;  // the source end met the plant rule at this pose
  bool locked = false;          // the target goal is held at `lock_model`
  glm::vec3 goal_model{0.0f};   // the goal the IK was given, target model space
  glm::vec3 lock_model{0.0f};
  glm::vec3 release_offset{0.0f};  // goal - live goal when the lock ended, fading out
  float release_left_s = 0.0f;
  glm::vec3 previous_source_end{0.0f};
  bool has_previous = false;
};

class Retargeter {
 public:
  // Checks the description (joints in range, chains as parent paths, both legs, a pelvis above the
  // feet, chain lengths not zero; errors name the chain and the joint) and sizes every buffer.
  static Result<Retargeter> create(RetargetDesc desc);

  // The target's local pose (target joint count) from the source's (source joint count). `dt_s`:
  // seconds since the previous call (0 on the first, or after a jump: call reset() then). Joints
  // in no chain keep the target's reference local transform. No allocation.
  void retarget(std::span<const Transform> source_local, float dt_s, std::span<Transform> target_local);
  // Forgets plants and the previous pose (a cut, a loop wrap).
  void reset();

  const RetargetFrame& source_frame() const { return source_frame_; }
  const RetargetFrame& target_frame() const { return target_frame_; }
  float horizontal_scale() const { return horizontal_scale_; }
  float vertical_scale() const { return vertical_scale_; }
  const RetargetDesc& desc() const { return desc_; }
  std::span<const RetargetChainState> chain_states() const { return states_; }
  // Model matrices of the last retarget(): the source's, and the target's before the IK pass.
  std::span<const glm::mat4> source_model() const { return source_model_; }

 private:
  struct JointSource {  // a target joint's rotation offset: slerp(delta[a], delta[b], t)
    JointIndex a = kNoJoint;
    JointIndex b = kNoJoint;
    float t = 0.0f;
    float scale = 1.0f;  // the chain's length ratio, for translation offsets
  };
  struct IkChain {
    std::size_t chain = 0;
    JointIndex root = kNoJoint, mid = kNoJoint, end = kNoJoint;  // target
    JointIndex source_start = kNoJoint, source_end = kNoJoint;
    JointIndex target_start = kNoJoint;
    float length_ratio = 1.0f;  // target chain length / source chain length at reference
    float target_length = 0.0f;
    glm::vec3 bend_hint{0, 0, 1};  // target model space: forward for legs, backward for arms
    // Legs: the knee's forward at the reference pose in the frame of the chain's root joint (the
    // thigh), so that it turns with the thigh; zero for arms.
    glm::vec3 knee_forward_in_root{0, 0, 0};
  };
  glm::vec3 ik_goal(const IkChain& ik, RetargetChainState& state, float dt_s) const;

  RetargetDesc desc_;
  RetargetFrame source_frame_, target_frame_;
  glm::quat target_from_source_{1, 0, 0, 0};  // canonical-frame change, model to model
  float horizontal_scale_ = 1.0f, vertical_scale_ = 1.0f;
  std::vector<glm::quat> source_reference_inverse_;  // per source joint: inverse model rotation at reference
  std::vector<glm::quat> target_reference_model_;    // per target joint: model rotation at reference
  std::vector<JointSource> joint_source_;            // per target joint
  std::vector<float> target_parent_scale_;           // per target joint: model units per parent-local unit
  glm::mat4 target_root_parent_inverse_{1.0f};       // inverse model matrix of the target root's parent
  std::vector<IkChain> ik_chains_;
  std::vector<RetargetChainState> states_;
  // Scratch, sized once.
  std::vector<glm::mat4> source_model_;
  std::vector<glm::mat4> target_model_;
  std::vector<glm::quat> source_delta_;
  std::vector<glm::quat> target_model_rotation_;
};

// The frame rule alone (also used by tools): from a reference model pose, the pelvis and both leg
// chains' start and end joints. Fails when the pelvis is not above the feet.
Result<RetargetFrame> retarget_frame(std::span<const glm::mat4> reference_model, const Skeleton& skeleton,
                                     JointIndex root, JointIndex left_leg_start, JointIndex left_leg_end,
                                     JointIndex right_leg_start, JointIndex right_leg_end);

}  // namespace sinew
