// Binding the IK node kinds: joint names resolved against the skeleton, chains checked
// (docs/graph-format.md, "Two-bone IK", "Aim", "Foot placement").
#include <string>

#include "bind_steps.hpp"

namespace sinew::graph {
namespace {

// Thrown inside this file only; BindSteps::ik turns it into an Error.
struct IkBindError {
  std::string path;
  std::string message;
};

JointIndex joint(const Skeleton& skeleton, const std::string& name, const std::string& path) {
  const JointIndex j = skeleton.find(name);
  if (j == kNoJoint) throw IkBindError{path, "unknown joint '" + name + "'"};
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
  throw IkBindError{path, std::string(what) + ": joint '" + skeleton.names()[lower] + "' is not below '" +
                              skeleton.names()[upper] + "'"};
}

TwoBoneChain chain(const Skeleton& skeleton, const std::string& root, const std::string& mid, const std::string& end,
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

}  // namespace

std::optional<Error> BindSteps::ik(Binding& b) {
  const Definition& def = *b.definition_;
  const Skeleton& skeleton = *b.skeleton_;
  try {
    for (const TwoBoneIkNode& n : def.two_bone_iks()) {
      b.two_bone_iks_.push_back({chain(skeleton, n.root, n.mid, n.end, n.json_path, "root", "mid", "end", "two-bone IK")});
    }
    for (const AimNode& n : def.aims()) {
      BoundAim aim;
      for (std::size_t k = 0; k < n.chain.size(); ++k) {
        const std::string path = n.json_path + "/chain/" + std::to_string(k);
        aim.joints[k] = joint(skeleton, n.chain[k], path);
        if (k > 0) require_below(skeleton, aim.joints[k], aim.joints[k - 1], path, "aim chain");
      }
      aim.joint_count = n.chain.size();
      b.aims_.push_back(aim);
    }
    for (const FootPlacementNode& n : def.foot_placements()) {
      BoundFootPlacement feet;
      feet.pelvis = joint(skeleton, n.pelvis, n.json_path + "/pelvis");
      for (std::size_t l = 0; l < n.legs.size(); ++l) {
        const FootLegNode& leg = n.legs[l];
        const std::string path = n.json_path + "/legs/" + std::to_string(l);
        FootLeg& out = feet.legs[l];
        out.chain = chain(skeleton, leg.hip, leg.knee, leg.ankle, path, "hip", "knee", "ankle", "foot placement leg");
        require_below(skeleton, out.chain.root, feet.pelvis, path + "/hip", "foot placement leg");
        for (std::size_t o = 0; o < l; ++o) {
          const TwoBoneChain& other = feet.legs[o].chain;
          if (out.chain.root == other.root || out.chain.mid == other.mid || out.chain.end == other.end) {
            throw IkBindError{path, "legs " + std::to_string(o) + " and " + std::to_string(l) + " share a joint"};
          }
        }
        out.ankle_height = static_cast<float>(leg.ankle_height);
        out.ik.bend = TwoBoneBend::kPlane;
        out.ik.soft_start = static_cast<float>(leg.soft_start);
      }
      feet.leg_count = n.legs.size();
      b.foot_placements_.push_back(feet);
    }
  } catch (const IkBindError& e) {
    return Error{def.source() + ": " + e.path + ": " + e.message};
  }
  return std::nullopt;
}

}  // namespace sinew::graph
