// Retarget profiles: a skeleton's named chains (start joint, end joint, IK goal) and its retarget
// root (the pelvis), read from JSON or built from joint names by the humanoid auto map, checked
// against the skeleton, and paired with another skeleton's profile into a RetargetDesc. Offline
// work (allocates, reads JSON); the per-pose retarget is sinew/runtime/retarget.hpp. Every rule:
// docs/retargeting.md.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sinew/runtime/result.hpp"
#include "sinew/runtime/retarget.hpp"
#include "sinew/runtime/skeleton.hpp"

namespace sinew::offline {

struct ProfileChain {
  std::string name;   // spine, neck, arm_left, arm_right, leg_left, leg_right, or any other
  std::string start;  // joint names
  std::string end;
  bool ik = false;          // legs and arms by default
  float ik_weight = 1.0f;
};

struct RetargetProfile {
  std::string root;  // the pelvis
  std::vector<ProfileChain> chains;
};

// The role of a chain name ("leg_left" -> kLegLeft; unknown names -> kOther).
RetargetChainRole chain_role(std::string_view chain_name);

// A joint name cut into lower-case words: after the last ':', split at non-alphanumerics, at
// lower-to-upper case steps, at letter/digit steps and before the last capital of a capital run
// followed by a lower-case letter ("Bip01 L Thigh" -> bip 01 l thigh, "LHipJoint" -> l hip joint,
// "UpperLegL" -> upper leg l).
std::vector<std::string> joint_name_words(std::string_view name);

struct HumanoidMap {
  RetargetProfile profile;
  std::vector<std::string> mapped;    // one line per chain: "leg_left: LeftUpLeg -> LeftFoot (3 joints)"
  std::vector<std::string> left_out;  // joints in no chain (and not the root)
};

// The humanoid auto map from joint names (docs/retargeting.md, "Humanoid auto map") at the
// skeleton's rest pose. Fails, naming `file`, when the skeleton cannot be read as a humanoid (no
// pelvis, a leg missing, the head not above the pelvis).
Result<HumanoidMap> map_humanoid(const Skeleton& skeleton, std::string_view file);

// Profile JSON ({"root": ..., "chains": {"leg_left": {"start": ..., "end": ..., "ik": true}}}).
// Errors name `file` and the JSON pointer.
Result<RetargetProfile> parse_profile(std::string_view json_text, std::string_view file);
nlohmann::ordered_json profile_to_json(const RetargetProfile& profile);

// A profile's chains as joint paths on one skeleton, checked: every joint exists, each end lies
// below its start in the hierarchy, leg ends below leg starts in height at the reference pose,
// chains of more than one joint not of zero length. Errors name `file`, the chain and the joint.
struct ResolvedChain {
  std::string name;
  RetargetChainRole role = RetargetChainRole::kOther;
  std::vector<JointIndex> joints;  // start ... end, parents first
  bool ik = false;
  float ik_weight = 1.0f;
};
struct ResolvedProfile {
  JointIndex root = kNoJoint;
  std::vector<ResolvedChain> chains;
};
Result<ResolvedProfile> resolve_profile(const RetargetProfile& profile, const Skeleton& skeleton,
                                        std::span<const Transform> reference_local, std::string_view file);

// Source and target profiles paired by chain name into a runtime description: one_to_one where the
// chains have as many joints, interpolated otherwise; legs get ground goals and contacts, arms
// chain-start goals. Chains on one side only are listed in `unpaired`.
struct PairedDesc {
  RetargetDesc desc;
  std::vector<std::string> unpaired;
};
PairedDesc pair_profiles(const Skeleton& source, const ResolvedProfile& source_profile, std::vector<Transform> source_reference,
                         const Skeleton& target, const ResolvedProfile& target_profile, std::vector<Transform> target_reference,
                         const RetargetSettings& settings = {});

}  // namespace sinew::offline

namespace sinew::offline {

// Which pose a skeleton's rotation offsets are measured from (docs/retargeting.md, "Reference pose").
enum class ReferencePose : std::uint8_t {
  kRest,   // the skeleton's rest
  kTPose,  // the rest with every bone of the spine, neck, legs, arms and shoulders turned (shortest
           // arc, parents first) to its chain's canonical direction: spine and neck up, legs down,
           // left arm and shoulder to the character's left, right ones to its right
};

// The reference local pose from `base_local` (the rest, or a clip frame). Frames (up, left) come from
// base_local by the rule of retarget_frame.
Result<std::vector<Transform>> reference_pose(const Skeleton& skeleton, const ResolvedProfile& profile,
                                              std::span<const Transform> base_local, ReferencePose kind);

}  // namespace sinew::offline

namespace sinew::offline {

// One side of a retarget: a skeleton, the file it came from (for errors), and its profile (nullptr:
// the humanoid auto map).
struct RetargetSide {
  RetargetSide(const Skeleton* skeleton_, std::string file_, const RetargetProfile* profile_ = nullptr, std::string profile_file_ = {})
      : skeleton(skeleton_), file(std::move(file_)), profile(profile_), profile_file(std::move(profile_file_)) {}
  const Skeleton* skeleton = nullptr;
  std::string file;
  const RetargetProfile* profile = nullptr;
  // The profile's file, when there is one: errors in resolving it on the skeleton name it as
  // "PROFILE (profile of FILE)".
  std::string profile_file;
};

// Profiles (auto map or given) resolved on each side's rest, reference poses of `reference` kind,
// paired and made into a Retargeter. `notes` receives the chains left unpaired. The skeletons must
// outlive the Retargeter.
Result<Retargeter> make_retargeter(const RetargetSide& source, const RetargetSide& target, ReferencePose reference,
                                   const RetargetSettings& settings = {}, std::vector<std::string>* notes = nullptr);

}  // namespace sinew::offline
