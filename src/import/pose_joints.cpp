#include "sinew/import/pose_joints.hpp"

#include <algorithm>
#include <cstddef>

namespace sinew {

std::vector<JointIndex> pose_joints(const Asset& asset, bool every_joint) {
  const std::vector<bool>& skin_joint = asset.is_skin_joint;
  const bool all = every_joint || std::find(skin_joint.begin(), skin_joint.end(), true) == skin_joint.end();
  std::vector<JointIndex> out;
  for (std::size_t j = 0; j < asset.skeleton.joint_count(); ++j) {
    if (all || skin_joint[j]) out.push_back(static_cast<JointIndex>(j));
  }
  return out;
}

}  // namespace sinew
