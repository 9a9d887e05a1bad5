// The humanoid auto map on the rigs of assets/ (3ds Max biped with Mixamo names, CMU BVH,
// Quaternius, numbered CesiumMan), the Fox refused, joint name words, profile files and their
// errors (docs/retargeting.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "sinew/import/asset.hpp"
#include "sinew/offline/retarget_profile.hpp"

namespace sinew::offline {
namespace {

const std::filesystem::path kAssets = SINEW_ASSETS_DIR;

using Words = std::vector<std::string>;

TEST(JointNameWords, SplitsAtCaseDigitsAndSeparators) {
  EXPECT_EQ(joint_name_words("Bip01 L Thigh"), (Words{"bip", "01", "l", "thigh"}));
  EXPECT_EQ(joint_name_words("mixamorig:LeftUpLeg"), (Words{"left", "up", "leg"}));
  EXPECT_EQ(joint_name_words("LHipJoint"), (Words{"l", "hip", "joint"}));
  EXPECT_EQ(joint_name_words("UpperLegL"), (Words{"upper", "leg", "l"}));
  EXPECT_EQ(joint_name_words("DEF-upper_arm.L.001"), (Words{"def", "upper", "arm", "l", "001"}));
  EXPECT_EQ(joint_name_words("thigh_l"), (Words{"thigh", "l"}));
  EXPECT_EQ(joint_name_words("Lefthand"), (Words{"left", "hand"}));
  EXPECT_EQ(joint_name_words("Skeleton_arm_joint_L__4_"), (Words{"skeleton", "arm", "joint", "l", "4"}));
}

Asset load(const std::string& rel) {
  auto a = import_asset(kAssets / rel);
  if (!a) throw std::runtime_error(a.error().message);
  return std::move(a.value());
}

std::map<std::string, std::pair<std::string, std::string>> chains_of(const HumanoidMap& m) {
  std::map<std::string, std::pair<std::string, std::string>> out;
  for (const ProfileChain& c : m.profile.chains) out[c.name] = {c.start, c.end};
  return out;
}

using Chains = std::map<std::string, std::pair<std::string, std::string>>;

struct RigCase {
  const char* file;
  const char* root;
  Chains chains;
};

class HumanoidRigs : public ::testing::TestWithParam<RigCase> {};

TEST_P(HumanoidRigs, MapsEveryChain) {
  const RigCase& rc = GetParam();
  const Asset a = load(rc.file);
  auto map = map_humanoid(a.skeleton, rc.file);
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->profile.root, rc.root);
  EXPECT_EQ(chains_of(*map), rc.chains);
  // The profile survives JSON.
  auto back = parse_profile(profile_to_json(map->profile).dump(), "p.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(profile_to_json(*back), profile_to_json(map->profile));
}

INSTANTIATE_TEST_SUITE_P(
    Assets, HumanoidRigs,
    ::testing::Values(
        RigCase{"CMU_01_01/01_01.bvh", "Hips",
                {{"spine", {"LowerBack", "Spine1"}}, {"neck", {"Neck", "Head"}}, {"leg_left", {"LeftUpLeg", "LeftFoot"}},
                 {"leg_right", {"RightUpLeg", "RightFoot"}}, {"shoulder_left", {"LeftShoulder", "LeftShoulder"}},
                 {"arm_left", {"LeftArm", "LeftHand"}}, {"shoulder_right", {"RightShoulder", "RightShoulder"}},
                 {"arm_right", {"RightArm", "RightHand"}}}},
        RigCase{"PabLocomotion/locomotions.fbx", "Pelvis",
                {{"spine", {"Spine", "Spine3"}}, {"neck", {"Neck", "Head"}}, {"leg_left", {"LeftUpLeg", "LeftFoot"}},
                 {"leg_right", {"RightUpLeg", "RightFoot"}}, {"shoulder_left", {"LeftShoulder", "LeftShoulder"}},
                 {"arm_left", {"LeftArm", "Lefthand"}}, {"shoulder_right", {"RightShoulder", "RightShoulder"}},
                 {"arm_right", {"RightArm", "RightHand"}}}},
        // Quaternius: the legs hang off "Body", beside "Hips"; no foot below the knee (the feet are
        // IK controls under the armature), so the leg ends at the node at the ankle; no hand, so the
        // arm ends at the forearm's first child.
        RigCase{"RobotExpressive/RobotExpressive.glb", "Body",
                {{"spine", {"Hips", "Torso"}}, {"neck", {"Neck", "Head"}}, {"leg_left", {"UpperLeg.L", "LowerLeg.L"}},
                 {"leg_right", {"UpperLeg.R", "LowerLeg.R"}}, {"shoulder_left", {"Shoulder.L", "Shoulder.L"}},
                 {"arm_left", {"UpperArm.L", "Palm2.L"}}, {"shoulder_right", {"Shoulder.R", "Shoulder.R"}},
                 {"arm_right", {"UpperArm.R", "Palm2.R"}}}},
        // Numbered joints: runs of "leg" and "arm" joints by depth, the root where the legs meet.
        RigCase{"CesiumMan/CesiumMan.glb", "Skeleton_torso_joint_1",
                {{"spine", {"Skeleton_torso_joint_2", "torso_joint_3"}}, {"neck", {"Skeleton_neck_joint_1", "Skeleton_neck_joint_2"}},
                 {"leg_left", {"leg_joint_L_1", "leg_joint_L_3"}}, {"leg_right", {"leg_joint_R_1", "leg_joint_R_3"}},
                 {"arm_left", {"Skeleton_arm_joint_L__4_", "Skeleton_arm_joint_L__2_"}},
                 {"arm_right", {"Skeleton_arm_joint_R", "Skeleton_arm_joint_R__3_"}}}},
        // Mixamo names with their namespace.
        RigCase{"Stormtrooper/stormtrooper.dae", "mixamorig:Hips",
                {{"spine", {"mixamorig:Spine", "mixamorig:Spine2"}}, {"neck", {"mixamorig:Neck", "mixamorig:Head"}},
                 {"leg_left", {"mixamorig:LeftUpLeg", "mixamorig:LeftFoot"}}, {"leg_right", {"mixamorig:RightUpLeg", "mixamorig:RightFoot"}},
                 {"shoulder_left", {"mixamorig:LeftShoulder", "mixamorig:LeftShoulder"}}, {"arm_left", {"mixamorig:LeftArm", "mixamorig:LeftHand"}},
                 {"shoulder_right", {"mixamorig:RightShoulder", "mixamorig:RightShoulder"}},
                 {"arm_right", {"mixamorig:RightArm", "mixamorig:RightHand"}}}}),
    [](const auto& test_info) {
      std::string n = test_info.param.file;
      return n.substr(0, n.find('/'));
    });

TEST(HumanoidMap, TheFoxIsNotAHumanoid) {
  const Asset a = load("Fox/Fox.glb");
  auto map = map_humanoid(a.skeleton, "Fox.glb");
  ASSERT_FALSE(map.ok());
  EXPECT_NE(map.error().message.find("Fox.glb: not a humanoid"), std::string::npos) << map.error().message;
  EXPECT_NE(map.error().message.find("b_Head_05"), std::string::npos) << map.error().message;
}

// A small hand-made humanoid: pelvis, spine, head, two legs of three joints (y up, metres).
Skeleton little_man(float left_foot_y = 0.0f, float knee_offset = -0.45f) {
  std::vector<JointIndex> parents = {kNoJoint, 0, 1, 0, 3, 4, 0, 6, 7};
  std::vector<std::string> names = {"Hips", "Spine", "Head", "LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot"};
  std::vector<Transform> rest(9);
  rest[0].translation = {0, 0.9f, 0};
  rest[1].translation = {0, 0.3f, 0};
  rest[2].translation = {0, 0.4f, 0};
  rest[3].translation = {0.1f, 0, 0};
  rest[4].translation = {0, knee_offset, 0};
  rest[5].translation = {0, left_foot_y - 0.9f - knee_offset, 0};
  rest[6].translation = {-0.1f, 0, 0};
  rest[7].translation = {0, -0.45f, 0};
  rest[8].translation = {0, -0.45f, 0};
  return Skeleton::create(parents, names, rest).value();
}

TEST(RetargetProfile, ErrorsNameTheFileTheChainAndTheJoint) {
  const Skeleton s = little_man();
  auto ok = map_humanoid(s, "man.glb");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  auto expect_error = [&](const RetargetProfile& p, const Skeleton& sk, const std::string& text) {
    auto r = resolve_profile(p, sk, sk.rest_local(), "man.json");
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.error().message.find(text), std::string::npos) << r.error().message;
  };
  RetargetProfile p = ok->profile;
  p.chains[1].end = "LeftToe";  // leg_left
  expect_error(p, s, "man.json: chain 'leg_left': end joint 'LeftToe': no such joint");
  p = ok->profile;
  p.chains[1].start = "RightUpLeg";  // LeftFoot is not below RightUpLeg
  expect_error(p, s, "man.json: chain 'leg_left': end joint 'LeftFoot' is not below its start 'RightUpLeg'");
  p = ok->profile;
  p.chains.erase(p.chains.begin() + 2);  // leg_right
  expect_error(p, s, "man.json: no leg_right chain");
  p = ok->profile;
  p.root = "Pelvis";
  expect_error(p, s, "man.json: retarget root (pelvis) 'Pelvis': no such joint");
  // A left foot above the hip.
  const Skeleton up = little_man(1.6f, 0.3f);
  expect_error(ok->profile, up, "man.json: chain 'leg_left': end joint 'LeftFoot' is not below its start 'LeftUpLeg'");
  // Zero-length leg.
  const Skeleton flat = little_man(0.9f, 0.0f);
  expect_error(ok->profile, flat, "man.json: chain 'leg_left': the bones from 'LeftUpLeg' to 'LeftFoot' have zero length");
}

TEST(RetargetProfile, ATargetWithoutLegsIsNotAHumanoid) {
  std::vector<JointIndex> parents = {kNoJoint, 0, 1};
  std::vector<std::string> names = {"Hips", "Spine", "Head"};
  std::vector<Transform> rest(3);
  rest[1].translation = {0, 0.3f, 0};
  rest[2].translation = {0, 0.4f, 0};
  const Skeleton s = Skeleton::create(parents, names, rest).value();
  auto map = map_humanoid(s, "torso.glb");
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.error().message,
            "torso.glb: not a humanoid: no left upper leg (no joint named like LeftUpLeg, thigh_l, UpperLegL, Bip01 L Thigh)");
}

TEST(RetargetProfile, JsonErrorsNameThePointer) {
  auto expect_error = [](const std::string& text, const std::string& want) {
    auto r = parse_profile(text, "p.json");
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.error().message, want);
  };
  expect_error("[", "p.json: not valid JSON");
  expect_error("{\"chains\": {}}", "p.json: /root: the pelvis joint's name (a string) is required");
  expect_error("{\"root\": \"Hips\", \"chains\": {\"leg_left\": {\"start\": 3}}}", "p.json: /chains/leg_left/start: a joint name (string)");
  expect_error("{\"root\": \"Hips\", \"chains\": {\"leg_left\": {\"start\": \"a\", \"end\": \"b\", \"ik_weight\": 2}}}",
               "p.json: /chains/leg_left/ik_weight: a number in [0, 1]");
  expect_error("{\"root\": \"Hips\", \"chains\": {\"leg_left\": {\"start\": \"a\"}}}",
               "p.json: /chains/leg_left: \"start\" and \"end\" are required");
  expect_error("{\"root\": \"Hips\", \"chains\": {}, \"extra\": 1}", "p.json: /extra: unknown field (root, chains, version)");
  auto ok = parse_profile("{\"root\": \"Hips\", \"chains\": {\"leg_left\": {\"start\": \"a\", \"end\": \"b\"}, "
                          "\"tail\": {\"start\": \"t\", \"end\": \"u\"}}}",
                          "p.json");
  ASSERT_TRUE(ok.ok());
  EXPECT_TRUE(ok->chains[0].ik);   // legs and arms default to IK
  EXPECT_FALSE(ok->chains[1].ik);  // other chains FK only
}

}  // namespace
}  // namespace sinew::offline
