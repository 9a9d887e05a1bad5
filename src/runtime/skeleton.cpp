#include "sinew/runtime/skeleton.hpp"

#include <string>

namespace sinew {

Result<Skeleton> Skeleton::create(std::vector<JointIndex> parents, std::vector<std::string> names,
                                  std::vector<Transform> rest_local) {
  const std::size_t n = parents.size();
  if (n > kMaxJoints) {
    return Error{"skeleton has " + std::to_string(n) + " joints; at most " +
                 std::to_string(kMaxJoints) + " are supported"};
  }
  if (names.size() != n || rest_local.size() != n) {
    return Error{"skeleton arrays differ in length: " + std::to_string(n) + " parents, " +
                 std::to_string(names.size()) + " names, " + std::to_string(rest_local.size()) +
                 " rest transforms"};
  }
  Skeleton s;
  s.child_begin_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const JointIndex p = parents[i];
    if (p != kNoJoint && (p < 0 || static_cast<std::size_t>(p) >= i)) {
      return Error{"joint " + std::to_string(i) + " ('" + names[i] + "') has parent " +
                   std::to_string(p) + "; parents must come before their children"};
    }
    if (p == kNoJoint) {
      s.roots_.push_back(static_cast<JointIndex>(i));
    } else {
      ++s.child_begin_[static_cast<std::size_t>(p) + 1];
    }
  }
  for (std::size_t i = 0; i < n; ++i) s.child_begin_[i + 1] += s.child_begin_[i];
  s.child_list_.resize(s.child_begin_[n]);
  std::vector<std::uint32_t> fill(s.child_begin_.begin(), s.child_begin_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (parents[i] != kNoJoint) s.child_list_[fill[parents[i]]++] = static_cast<JointIndex>(i);
  }
  s.parents_ = std::move(parents);
  s.names_ = std::move(names);
  for (Transform& t : rest_local) t = flush_tiny(t);  // see kFlushToZero
  s.rest_local_ = std::move(rest_local);
  return s;
}

std::span<const JointIndex> Skeleton::children(JointIndex joint) const {
  const auto j = static_cast<std::size_t>(joint);
  return std::span<const JointIndex>(child_list_).subspan(child_begin_[j],
                                                          child_begin_[j + 1] - child_begin_[j]);
}

JointIndex Skeleton::find(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<JointIndex>(i);
  }
  return kNoJoint;
}

}  // namespace sinew
