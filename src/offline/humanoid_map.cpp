// The humanoid auto map: chains from joint names (Mixamo, CMU/BVH, 3ds Max Biped, Unreal, Rigify,
// Quaternius and numbered rigs), rules in docs/retargeting.md, "Humanoid auto map".
#include <algorithm>
#include <cctype>
#include <set>

#include "sinew/offline/retarget_profile.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace sinew::offline {
namespace {

enum class Side { kNone, kLeft, kRight };

struct JointWords {
  Side side = Side::kNone;
  std::set<std::string> words;  // without side words, digits and filler words
};

bool has(const JointWords& w, const char* word) { return w.words.count(word) != 0; }

// Words that say nothing about the role.
const std::set<std::string> kFiller = {"b", "bip", "bn", "bone", "def", "drv", "j", "jnt", "joint", "mch",
                                       "mixamorig", "org", "skeleton"};
// Words that make a joint something other than a limb, pelvis, neck or head joint.
const std::set<std::string> kExcluded = {"end", "finger", "fingers", "index", "middle", "nub", "pinky", "ring",
                                         "thumb", "toe", "toes", "top", "twist", "roll", "pole", "target", "ik"};

JointWords classify(std::string_view name) {
  JointWords out;
  for (const std::string& w : joint_name_words(name)) {
    if (w == "l" || w == "left") {
      out.side = Side::kLeft;
    } else if (w == "r" || w == "right") {
      out.side = Side::kRight;
    } else if (!std::isdigit(static_cast<unsigned char>(w[0])) && !kFiller.count(w)) {
      out.words.insert(w);
    }
  }
  return out;
}

bool excluded(const JointWords& w) {
  return std::any_of(w.words.begin(), w.words.end(), [](const std::string& x) { return kExcluded.count(x) != 0; });
}

enum Role { kHips, kUpperLeg, kLowerLeg, kFoot, kShoulder, kUpperArm, kForeArm, kHand, kNeck, kHead, kNone };

Role role_of(const JointWords& w) {
  if (excluded(w)) return kNone;
  const bool sided = w.side != Side::kNone;
  if (!sided && (has(w, "hips") || has(w, "pelvis") || (has(w, "hip") && w.words.size() == 1))) return kHips;
  if (!sided && has(w, "neck")) return kNeck;
  if (!sided && has(w, "head")) return kHead;
  if (!sided) return kNone;
  if (has(w, "thigh") || has(w, "upleg") || (has(w, "leg") && (has(w, "up") || has(w, "upper")))) return kUpperLeg;
  if (has(w, "calf") || has(w, "shin") || has(w, "knee") || has(w, "leg")) return kLowerLeg;
  if (has(w, "foot") || has(w, "ankle")) return kFoot;
  if (has(w, "clavicle") || has(w, "collar") || has(w, "shoulder")) return kShoulder;
  if (has(w, "forearm") || has(w, "lowerarm") || has(w, "elbow") || (has(w, "arm") && (has(w, "fore") || has(w, "lower"))))
    return kForeArm;
  if (has(w, "upperarm") || has(w, "arm")) return kUpperArm;
  if (has(w, "hand") || has(w, "wrist")) return kHand;
  return kNone;
}

std::size_t depth(const Skeleton& s, JointIndex j) {
  std::size_t d = 0;
  for (JointIndex p = s.parents()[static_cast<std::size_t>(j)]; p != kNoJoint; p = s.parents()[static_cast<std::size_t>(p)]) ++d;
  return d;
}

bool is_below(const Skeleton& s, JointIndex joint, JointIndex ancestor) {
  for (JointIndex p = s.parents()[static_cast<std::size_t>(joint)]; p != kNoJoint; p = s.parents()[static_cast<std::size_t>(p)])
    if (p == ancestor) return true;
  return false;
}

const std::string& name_of(const Skeleton& s, JointIndex j) { return s.names()[static_cast<std::size_t>(j)]; }

// Per side and role, the matching joints shallowest first (index order breaks ties).
struct Candidates {
  std::vector<JointIndex> of[3][kNone];
  const std::vector<JointIndex>& get(Side side, Role role) const { return of[static_cast<int>(side)][role]; }
};

JointIndex first_or_none(const std::vector<JointIndex>& v) { return v.empty() ? kNoJoint : v.front(); }

// The shallowest joint of `v` below `ancestor` (kNoJoint if none).
JointIndex first_below(const Skeleton& s, const std::vector<JointIndex>& v, JointIndex ancestor) {
  for (JointIndex j : v)
    if (ancestor == kNoJoint || is_below(s, j, ancestor)) return j;
  return kNoJoint;
}

struct Limb {
  JointIndex start = kNoJoint, end = kNoJoint, shoulder = kNoJoint;
};

// A leg: upper leg (or, with none, the shallowest "leg" joint), foot below it (or the third joint
// of the "leg" run).
Limb find_leg(const Skeleton& s, const Candidates& c, Side side) {
  Limb leg;
  const auto& lower = c.get(side, kLowerLeg);
  leg.start = first_or_none(c.get(side, kUpperLeg));
  if (leg.start == kNoJoint && lower.size() >= 2) leg.start = lower.front();
  if (leg.start == kNoJoint) return leg;
  leg.end = first_below(s, c.get(side, kFoot), leg.start);
  if (leg.end == kNoJoint) {
    // No foot below: the lower-leg joints below the start, by depth. Numbered rigs ("leg_joint_L_1",
    // _2, _3: every one a "leg" joint, the start among them) end at the run's third joint; a rig
    // with an upper leg ends at the run's deepest joint (Quaternius: the knee, then a node at the ankle).
    std::vector<JointIndex> run;
    for (JointIndex j : lower)
      if (j == leg.start || is_below(s, j, leg.start)) run.push_back(j);
    const bool numbered = !run.empty() && run.front() == leg.start;
    if (numbered && run.size() >= 3) leg.end = run[2];
    if (!numbered && run.size() >= 2) leg.end = run.back();
  }
  return leg;
}

// An arm: upper arm, hand below it (or the forearm's first child); a run of "arm" joints with no
// other names: shoulder, upper arm, forearm, hand by depth (three: upper arm, forearm, hand).
Limb find_arm(const Skeleton& s, const Candidates& c, Side side) {
  Limb arm;
  const auto& upper = c.get(side, kUpperArm);
  if (upper.size() >= 3 && c.get(side, kForeArm).empty()) {
    const std::size_t o = upper.size() >= 4 ? 1 : 0;
    if (o == 1) arm.shoulder = upper[0];
    arm.start = upper[o];
    arm.end = upper[o + 2];
  } else {
    arm.start = first_or_none(upper);
    if (arm.start == kNoJoint) return arm;
    arm.end = first_below(s, c.get(side, kHand), arm.start);
    if (arm.end == kNoJoint) {
      const JointIndex fore = first_below(s, c.get(side, kForeArm), arm.start);
      if (fore != kNoJoint && !s.children(fore).empty()) arm.end = s.children(fore).front();
    }
  }
  if (arm.shoulder == kNoJoint) {
    const JointIndex p = s.parents()[static_cast<std::size_t>(arm.start)];
    for (JointIndex j : c.get(side, kShoulder))
      if (j == p) arm.shoulder = j;
  }
  return arm;
}

JointIndex common_ancestor(const Skeleton& s, JointIndex a, JointIndex b) {
  for (JointIndex p = s.parents()[static_cast<std::size_t>(a)]; p != kNoJoint; p = s.parents()[static_cast<std::size_t>(p)])
    if (is_below(s, b, p)) return p;
  return kNoJoint;
}

}  // namespace

std::vector<std::string> joint_name_words(std::string_view name) {
  const std::size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name = name.substr(colon + 1);
  std::vector<std::string> words;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) words.push_back(cur);
    cur.clear();
  };
  auto kind = [](char ch) {
    const auto u = static_cast<unsigned char>(ch);
    return std::isdigit(u) ? 0 : std::islower(u) ? 1 : std::isupper(u) ? 2 : 3;
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char ch = name[i];
    const int k = kind(ch);
    if (k == 3) {
      flush();
      continue;
    }
    if (!cur.empty()) {
      const int prev = kind(name[i - 1]);
      const bool next_lower = i + 1 < name.size() && kind(name[i + 1]) == 1;
      if ((prev == 0) != (k == 0) || (prev == 1 && k == 2) || (prev == 2 && k == 2 && next_lower)) flush();
    }
    cur.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
  }
  flush();
  // A side glued to the next word in lower case ("Lefthand"): split off.
  std::vector<std::string> out;
  for (const std::string& w : words) {
    bool split = false;
    for (const char* side : {"left", "right"}) {
      const std::size_t n = std::char_traits<char>::length(side);
      if (!split && w.size() > n && w.compare(0, n, side) == 0 && !std::isdigit(static_cast<unsigned char>(w[n]))) {
        out.emplace_back(side);
        out.push_back(w.substr(n));
        split = true;
      }
    }
    if (!split) out.push_back(w);
  }
  return out;
}

Result<HumanoidMap> map_humanoid(const Skeleton& s, std::string_view file) {
  const std::string where = std::string(file) + ": not a humanoid: ";
  std::vector<JointIndex> order(s.joint_count());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = static_cast<JointIndex>(j);
  std::stable_sort(order.begin(), order.end(), [&](JointIndex a, JointIndex b) { return depth(s, a) < depth(s, b); });
  Candidates c;
  for (JointIndex j : order) {
    const JointWords w = classify(name_of(s, j));
    const Role r = role_of(w);
    if (r != kNone) c.of[static_cast<int>(w.side)][r].push_back(j);
  }

  const Limb leg_l = find_leg(s, c, Side::kLeft), leg_r = find_leg(s, c, Side::kRight);
  for (const auto& [leg, side] : {std::pair{leg_l, "left"}, std::pair{leg_r, "right"}}) {
    if (leg.start == kNoJoint)
      return Error{where + "no " + std::string(side) + " upper leg (no joint named like LeftUpLeg, thigh_l, UpperLegL, Bip01 L Thigh)"};
    if (leg.end == kNoJoint)
      return Error{where + "no " + std::string(side) + " foot below '" + name_of(s, leg.start) + "'"};
  }
  // The deepest hips/pelvis joint above both legs ("Pelvis" under a "Hips" null).
  JointIndex root = kNoJoint;
  for (JointIndex h : c.get(Side::kNone, kHips))
    if (is_below(s, leg_l.start, h) && is_below(s, leg_r.start, h)) root = h;
  if (root == kNoJoint) root = common_ancestor(s, leg_l.start, leg_r.start);
  if (root == kNoJoint)
    return Error{where + "the legs '" + name_of(s, leg_l.start) + "' and '" + name_of(s, leg_r.start) + "' have no common ancestor (pelvis)"};

  HumanoidMap map;
  map.profile.root = name_of(s, root);
  auto add = [&](const std::string& chain, JointIndex start, JointIndex end, bool ik) {
    map.profile.chains.push_back({chain, name_of(s, start), name_of(s, end), ik, 1.0f});
    std::size_t n = 1;
    for (JointIndex j = end; j != start; j = s.parents()[static_cast<std::size_t>(j)]) ++n;
    map.mapped.push_back(chain + ": " + name_of(s, start) + " -> " + name_of(s, end) + " (" + std::to_string(n) + " joints)");
  };

  // Spine and neck: the neck below the root, the head below the neck (else the deepest neck joint
  // of the run); the spine is every joint strictly between the root and the neck.
  JointIndex neck = first_below(s, c.get(Side::kNone, kNeck), root);
  JointIndex head = first_below(s, c.get(Side::kNone, kHead), neck == kNoJoint ? root : neck);
  if (neck != kNoJoint && head == kNoJoint) {
    for (JointIndex j : c.get(Side::kNone, kNeck))
      if (is_below(s, j, neck)) head = j;
  }
  if (head == kNoJoint) return Error{where + "no head below the pelvis '" + map.profile.root + "' (no joint named Head or Neck)"};
  const JointIndex spine_top = s.parents()[static_cast<std::size_t>(neck != kNoJoint ? neck : head)];
  if (spine_top != root) {
    JointIndex spine_start = spine_top;
    while (s.parents()[static_cast<std::size_t>(spine_start)] != root) spine_start = s.parents()[static_cast<std::size_t>(spine_start)];
    add("spine", spine_start, spine_top, false);
  }
  if (neck != kNoJoint) add("neck", neck, head, false);
  add("leg_left", leg_l.start, leg_l.end, true);
  add("leg_right", leg_r.start, leg_r.end, true);
  for (const auto& [side, suffix] : {std::pair{Side::kLeft, "left"}, std::pair{Side::kRight, "right"}}) {
    const Limb arm = find_arm(s, c, side);
    if (arm.start == kNoJoint || arm.end == kNoJoint) continue;  // reported below as left out
    if (arm.shoulder != kNoJoint) add(std::string("shoulder_") + suffix, arm.shoulder, arm.shoulder, false);
    add(std::string("arm_") + suffix, arm.start, arm.end, true);
  }

  // The head must rise above the pelvis by at least half the path between them (a quadruped's
  // spine runs forward).
  std::vector<glm::mat4> model(s.joint_count());
  local_to_model(s.parents(), s.rest_local(), model);
  auto frame = retarget_frame(model, s, root, leg_l.start, leg_l.end, leg_r.start, leg_r.end);
  if (!frame) return Error{where + frame.error().message};
  float path = 0.0f;
  for (JointIndex j = head; j != root; j = s.parents()[static_cast<std::size_t>(j)])
    path += glm::length(glm::vec3(model[static_cast<std::size_t>(j)][3]) -
                        glm::vec3(model[static_cast<std::size_t>(s.parents()[static_cast<std::size_t>(j)])][3]));
  const float rise = glm::dot(glm::vec3(model[static_cast<std::size_t>(head)][3]) - glm::vec3(model[static_cast<std::size_t>(root)][3]), frame->up);
  if (!(rise >= 0.5f * path))
    return Error{where + "the head '" + name_of(s, head) + "' rises " + std::to_string(path > 0 ? rise / path : 0.0f).substr(0, 4) +
                 " of the path from the pelvis '" + map.profile.root + "' (a humanoid's at least 0.5: is the spine horizontal?)"};

  std::set<std::string> in_chain = {map.profile.root};
  auto profile = resolve_profile(map.profile, s, s.rest_local(), file);
  if (!profile) return Error{profile.error().message};
  for (const ResolvedChain& ch : profile->chains)
    for (JointIndex j : ch.joints) in_chain.insert(name_of(s, j));
  for (std::size_t j = 0; j < s.joint_count(); ++j)
    if (!in_chain.count(s.names()[j])) map.left_out.push_back(s.names()[j]);
  return map;
}

}  // namespace sinew::offline
