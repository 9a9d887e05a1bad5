// Retarget profiles: JSON in and out, checked against a skeleton, and two paired into a runtime
// RetargetDesc (docs/retargeting.md, "Profile file" and "Pairing").
#include "sinew/offline/retarget_profile.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/runtime/pose_ops.hpp"

namespace sinew::offline {
namespace {

const char* const kRoleNames[] = {"spine", "neck", "arm_left", "arm_right", "leg_left", "leg_right"};

bool is_below(const Skeleton& s, JointIndex joint, JointIndex ancestor) {
  for (JointIndex p = s.parents()[static_cast<std::size_t>(joint)]; p != kNoJoint; p = s.parents()[static_cast<std::size_t>(p)])
    if (p == ancestor) return true;
  return false;
}

// The first (or last) joint named `name` that is `ancestor` or lies below it.
JointIndex find_at_or_below(const Skeleton& s, std::string_view name, JointIndex ancestor, bool last) {
  JointIndex found = kNoJoint;
  for (std::size_t j = 0; j < s.joint_count(); ++j) {
    const auto ji = static_cast<JointIndex>(j);
    if (s.names()[j] == name && (ji == ancestor || is_below(s, ji, ancestor))) {
      found = ji;
      if (!last) break;
    }
  }
  return found;
}

}  // namespace

RetargetChainRole chain_role(std::string_view name) {
  for (int i = 0; i < 6; ++i)
    if (name == kRoleNames[i]) return static_cast<RetargetChainRole>(i);
  return RetargetChainRole::kOther;
}

Result<RetargetProfile> parse_profile(std::string_view text, std::string_view file) {
  const std::string f(file);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return Error{f + ": not valid JSON"};
  if (!j.is_object()) return Error{f + ": /: a retarget profile is a JSON object"};
  RetargetProfile p;
  if (!j.contains("root") || !j["root"].is_string()) return Error{f + ": /root: the pelvis joint's name (a string) is required"};
  p.root = j["root"].get<std::string>();
  if (!j.contains("chains") || !j["chains"].is_object()) return Error{f + ": /chains: an object of chains is required"};
  for (const auto& [name, c] : j["chains"].items()) {
    const std::string ptr = f + ": /chains/" + name;
    if (!c.is_object()) return Error{ptr + ": a chain is an object {\"start\", \"end\", \"ik\", \"ik_weight\"}"};
    ProfileChain ch;
    ch.name = name;
    for (const auto& [key, value] : c.items()) {
      if (key == "start" || key == "end") {
        if (!value.is_string()) return Error{ptr + "/" + key + ": a joint name (string)"};
        (key == "start" ? ch.start : ch.end) = value.get<std::string>();
      } else if (key == "ik") {
        if (!value.is_boolean()) return Error{ptr + "/ik: true or false"};
        ch.ik = value.get<bool>();
      } else if (key == "ik_weight") {
        if (!value.is_number() || !(value.get<double>() >= 0.0 && value.get<double>() <= 1.0))
          return Error{ptr + "/ik_weight: a number in [0, 1]"};
        ch.ik_weight = value.get<float>();
      } else {
        return Error{ptr + "/" + key + ": unknown field (start, end, ik, ik_weight)"};
      }
    }
    if (ch.start.empty() || ch.end.empty()) return Error{ptr + ": \"start\" and \"end\" are required"};
    if (!c.contains("ik")) {
      const RetargetChainRole r = chain_role(name);
      ch.ik = r == RetargetChainRole::kLegLeft || r == RetargetChainRole::kLegRight || r == RetargetChainRole::kArmLeft ||
              r == RetargetChainRole::kArmRight;
    }
    p.chains.push_back(std::move(ch));
  }
  for (const auto& [key, value] : j.items())
    if (key != "root" && key != "chains" && key != "version") return Error{f + ": /" + key + ": unknown field (root, chains, version)"};
  return p;
}

nlohmann::ordered_json profile_to_json(const RetargetProfile& p) {
  nlohmann::ordered_json chains = nlohmann::ordered_json::object();
  for (const ProfileChain& c : p.chains) {
    nlohmann::ordered_json o = {{"start", c.start}, {"end", c.end}, {"ik", c.ik}};
    if (c.ik && c.ik_weight != 1.0f) o["ik_weight"] = c.ik_weight;
    chains[c.name] = o;
  }
  return {{"version", 1}, {"root", p.root}, {"chains", chains}};
}

Result<ResolvedProfile> resolve_profile(const RetargetProfile& p, const Skeleton& s, std::span<const Transform> reference_local,
                                        std::string_view file) {
  const std::string f(file);
  ResolvedProfile out;
  out.root = s.find(p.root);
  if (out.root == kNoJoint) return Error{f + ": retarget root (pelvis) '" + p.root + "': no such joint"};
  const ResolvedChain* legs[2] = {nullptr, nullptr};
  for (const ProfileChain& c : p.chains) {
    // Names may repeat (glTF mesh nodes under bones): the start is the first joint of its name at
    // or below the root (else the first of its name), the end the last of its name at or below the start.
    JointIndex start = find_at_or_below(s, c.start, out.root, false);
    if (start == kNoJoint) start = s.find(c.start);
    const JointIndex end = start == kNoJoint ? kNoJoint : c.end == c.start ? start : find_at_or_below(s, c.end, start, true);
    if (start == kNoJoint) return Error{f + ": chain '" + c.name + "': start joint '" + c.start + "': no such joint"};
    if (end == kNoJoint) {
      const JointIndex anywhere = s.find(c.end);
      if (anywhere == kNoJoint) return Error{f + ": chain '" + c.name + "': end joint '" + c.end + "': no such joint"};
      return Error{f + ": chain '" + c.name + "': end joint '" + c.end + "' is not below its start '" + c.start + "' in the hierarchy"};
    }
    if (end != start && !is_below(s, end, start))
      return Error{f + ": chain '" + c.name + "': end joint '" + c.end + "' is not below its start '" + c.start + "' in the hierarchy"};
    ResolvedChain rc{c.name, chain_role(c.name), {}, c.ik, c.ik_weight};
    for (JointIndex j = end;; j = s.parents()[static_cast<std::size_t>(j)]) {
      rc.joints.push_back(j);
      if (j == start) break;
    }
    std::reverse(rc.joints.begin(), rc.joints.end());
    if (std::find(rc.joints.begin(), rc.joints.end(), out.root) != rc.joints.end() && rc.joints.size() > 1)
      return Error{f + ": chain '" + c.name + "' passes through the pelvis '" + p.root + "'"};
    if (rc.ik && rc.joints.size() < 3)
      return Error{f + ": chain '" + c.name + "' from '" + c.start + "' to '" + c.end + "' has " + std::to_string(rc.joints.size()) +
                   " joint(s); an IK chain needs at least three (upper, middle, end)"};
    out.chains.push_back(std::move(rc));
  }
  for (const ResolvedChain& c : out.chains) {
    if (c.role == RetargetChainRole::kLegLeft) legs[0] = &c;
    if (c.role == RetargetChainRole::kLegRight) legs[1] = &c;
  }
  if (legs[0] == nullptr || legs[1] == nullptr)
    return Error{f + ": no " + std::string(legs[0] == nullptr ? "leg_left" : "leg_right") +
                 " chain: a retarget needs both legs (they define up, the ground and the hip height)"};

  std::vector<glm::mat4> model(s.joint_count());
  local_to_model(s.parents(), reference_local, model);
  auto at = [&](JointIndex j) { return glm::vec3(model[static_cast<std::size_t>(j)][3]); };
  auto frame = retarget_frame(model, s, out.root, legs[0]->joints.front(), legs[0]->joints.back(), legs[1]->joints.front(),
                              legs[1]->joints.back());
  if (!frame) return Error{f + ": " + frame.error().message};
  for (const ResolvedChain& c : out.chains) {
    float length = 0.0f;
    for (std::size_t i = 1; i < c.joints.size(); ++i) length += glm::length(at(c.joints[i]) - at(c.joints[i - 1]));
    const std::string& start = s.names()[static_cast<std::size_t>(c.joints.front())];
    const std::string& end = s.names()[static_cast<std::size_t>(c.joints.back())];
    if (c.joints.size() > 1 && !(length > 1e-6f * frame->hip_height))
      return Error{f + ": chain '" + c.name + "': the bones from '" + start + "' to '" + end + "' have zero length"};
    if (c.ik && c.joints.size() >= 3) {
      // Two-bone IK bends the chain at its middle joint (the inner joint whose normalised length
      // is nearest 0.5, the earlier on a tie, as the runtime picks it): both parts need a length.
      std::size_t mid = 1;
      float along = 0.0f, best = 2.0f;
      for (std::size_t i = 1; i + 1 < c.joints.size(); ++i) {
        along += glm::length(at(c.joints[i]) - at(c.joints[i - 1]));
        const float d = std::abs(along / length - 0.5f);
        if (d < best) best = d, mid = i;
      }
      const std::string& m = s.names()[static_cast<std::size_t>(c.joints[mid])];
      const float upper = glm::length(at(c.joints[mid]) - at(c.joints.front())), lower = glm::length(at(c.joints.back()) - at(c.joints[mid]));
      if (!(upper > 1e-6f * frame->hip_height) || !(lower > 1e-6f * frame->hip_height))
        return Error{f + ": chain '" + c.name + "': the bone " + (!(upper > 1e-6f * frame->hip_height) ? "from '" + start + "' to '" + m : "from '" + m + "' to '" + end) +
                     "' has zero length (two-bone IK bends the chain at '" + m + "')"};
    }
    const float rise = glm::dot(at(c.joints.back()) - at(c.joints.front()), frame->up);
    const bool leg = c.role == RetargetChainRole::kLegLeft || c.role == RetargetChainRole::kLegRight;
    if (leg && !(-rise >= 0.1f * length))
      return Error{f + ": chain '" + c.name + "': end joint '" + end + "' is not below its start '" + start +
                   "' at the reference pose (it must be lower by at least a tenth of the chain's length)"};
    if ((c.role == RetargetChainRole::kSpine || c.role == RetargetChainRole::kNeck) && c.joints.size() > 1 && !(rise > 0.0f))
      return Error{f + ": chain '" + c.name + "': end joint '" + end + "' is not above its start '" + start + "' at the reference pose"};
  }
  return out;
}

PairedDesc pair_profiles(const Skeleton& source, const ResolvedProfile& sp, std::vector<Transform> source_reference,
                         const Skeleton& target, const ResolvedProfile& tp, std::vector<Transform> target_reference,
                         const RetargetSettings& settings) {
  PairedDesc out;
  RetargetDesc& d = out.desc;
  d.source = &source;
  d.target = &target;
  d.source_reference_local = std::move(source_reference);
  d.target_reference_local = std::move(target_reference);
  d.source_root = sp.root;
  d.target_root = tp.root;
  d.settings = settings;
  for (const ResolvedChain& tc : tp.chains) {
    const auto sc = std::find_if(sp.chains.begin(), sp.chains.end(), [&](const ResolvedChain& c) { return c.name == tc.name; });
    if (sc == sp.chains.end()) {
      out.unpaired.push_back(tc.name + " (target only)");
      continue;
    }
    RetargetChainPair pair;
    pair.name = tc.name;
    pair.role = tc.role;
    pair.source_joints = sc->joints;
    pair.target_joints = tc.joints;
    pair.fk = sc->joints.size() == tc.joints.size() ? RetargetFk::kOneToOne : RetargetFk::kInterpolated;
    const bool leg = tc.role == RetargetChainRole::kLegLeft || tc.role == RetargetChainRole::kLegRight;
    if (tc.ik && sc->ik) {
      pair.goal = leg ? RetargetGoal::kGround : RetargetGoal::kChainStart;
      pair.contacts = leg;
      pair.ik_weight = tc.ik_weight;
    }
    d.chains.push_back(std::move(pair));
  }
  for (const ResolvedChain& sc : sp.chains)
    if (std::none_of(tp.chains.begin(), tp.chains.end(), [&](const ResolvedChain& c) { return c.name == sc.name; }))
      out.unpaired.push_back(sc.name + " (source only)");
  return out;
}

}  // namespace sinew::offline
