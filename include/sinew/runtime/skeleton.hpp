// Skeleton: the joint hierarchy as flat arrays, parents before children.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew {

// Index of a joint in a Skeleton. `kNoJoint` marks "no parent" (a root).
using JointIndex = std::int16_t;
inline constexpr JointIndex kNoJoint = -1;
inline constexpr std::size_t kMaxJoints = 32767;

// Immutable joint hierarchy. Joint i's parent index is smaller than i, so a single forward loop
// visits every parent before its children (local_to_model relies on it). Names are for lookup
// and tools only; they may be empty or repeat.
class Skeleton {
 public:
  Skeleton() = default;

  // Validates and builds. `parents[i]` must be kNoJoint or < i; all spans the same length.
  // Rest components closer to zero than kFlushToZero are stored as zero.
  static Result<Skeleton> create(std::vector<JointIndex> parents, std::vector<std::string> names,
                                 std::vector<Transform> rest_local);

  std::size_t joint_count() const { return parents_.size(); }
  std::span<const JointIndex> parents() const { return parents_; }
  std::span<const std::string> names() const { return names_; }
  // Rest (reference) pose, each joint in its parent's space.
  std::span<const Transform> rest_local() const { return rest_local_; }

  // Children of `joint`, in increasing index order (for tools; not used in hot loops).
  std::span<const JointIndex> children(JointIndex joint) const;
  // Joints without a parent.
  std::span<const JointIndex> roots() const { return roots_; }
  // First joint named `name`, or kNoJoint.
  JointIndex find(std::string_view name) const;

 private:
  std::vector<JointIndex> parents_;
  std::vector<std::string> names_;
  std::vector<Transform> rest_local_;
  std::vector<std::uint32_t> child_begin_;  // joint_count + 1 offsets into child_list_
  std::vector<JointIndex> child_list_;
  std::vector<JointIndex> roots_;
};

}  // namespace sinew
