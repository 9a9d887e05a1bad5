// Binding helpers the kinds share: joints by name, "is below" checks, two-bone chains.
#include <string>

#include "bind_steps.hpp"

namespace sinew::graph::detail {

JointIndex joint(const Skeleton& skeleton, const std::string& name, const std::string& path) {
  const JointIndex j = skeleton.find(name);
  if (j == kNoJoint) throw BindError{path, "unknown joint '" + name + "'"};
  return j;
}

bool is_below(const Skeleton& skeleton, JointIndex descendant, JointIndex ancestor) {
  for (JointIndex j = skeleton.parents()[descendant]; j != kNoJoint; j = skeleton.parents()[j]) {
    if (j == ancestor) return true;
  }
  return false;
}

void require_below(const Skeleton& skeleton, JointIndex lower, JointIndex upper, const std::string& path,
                   const char* what) {
  if (is_below(skeleton, lower, upper)) return;
  throw BindError{path, std::string(what) + ": joint '" + skeleton.names()[lower] + "' is not below '" +
                              skeleton.names()[upper] + "'"};
}

TwoBoneChain two_bone_chain(const Skeleton& skeleton, const std::string& root, const std::string& mid, const std::string& end,
                   const std::string& path, const char* root_key, const char* mid_key, const char* end_key,
                   const char* what) {
  TwoBoneChain c;
  c.root = joint(skeleton, root, path + "/" + root_key);
  c.mid = joint(skeleton, mid, path + "/" + mid_key);
  c.end = joint(skeleton, end, path + "/" + end_key);
  require_below(skeleton, c.mid, c.root, path + "/" + mid_key, what);
  require_below(skeleton, c.end, c.mid, path + "/" + end_key, what);
  return c;
}

}  // namespace sinew::graph::detail
