// The joints a pose report lists: `sinew pose` and Python's Asset.pose_joints share this choice
// (the contract of tests/data/golden/CONTRACT.md).
#pragma once

#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew {

// The skins' joints in skeleton order (parents first), or every joint when `every_joint` or when
// no skin lists any (BVH, a skeleton-only FBX).
std::vector<JointIndex> pose_joints(const Asset& asset, bool every_joint = false);

}  // namespace sinew
