// The IK node kinds' joints, resolved against a skeleton by Binding::bind (bind_ik.cpp).
#pragma once

#include <array>
#include <cstddef>

#include "sinew/runtime/aim.hpp"
#include "sinew/runtime/foot_placement.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

namespace sinew::graph {

struct BoundTwoBoneIk {
  TwoBoneChain chain;
};

struct BoundAim {
  std::array<JointIndex, kMaxAimChainJoints> joints{};  // highest ancestor first
  std::size_t joint_count = 0;
};

struct BoundFootPlacement {
  JointIndex pelvis = kNoJoint;
  std::array<FootLeg, kMaxFeet> legs{};  // chain and ankle height; IK bend kPlane, soft limit
  std::size_t leg_count = 0;
};

}  // namespace sinew::graph
