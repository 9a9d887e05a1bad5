// Pose mirroring (docs/pose-operations.md, "Mirror"): the joint-name patterns, the counterparts
// and explicit pairs with their errors, and mirror_pose against the rule computed here in double
// precision on a hand-built rig whose left and right bone frames are not mirror images.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "axis_snap_reference.hpp"

#include "sinew/runtime/mirror.hpp"

namespace {

using namespace sinew;

TEST(MirrorNames, PatternsSwapLeftAndRight) {
  const struct {
    const char* in;
    const char* out;
  } cases[] = {
      {"LeftArm", "RightArm"},         {"mixamorig:LeftHand", "mixamorig:RightHand"},
      {"RightUpLeg", "LeftUpLeg"},     {"hand_left", "hand_right"},
      {"LEFT_EYE", "RIGHT_EYE"},       {"Lefthand", "Righthand"},
      {"hand_l", "hand_r"},            {"hand_R", "hand_L"},
      {"Foot.L", "Foot.R"},            {"arm.r", "arm.l"},
      {"Bip01 L Thigh", "Bip01 R Thigh"}, {"Bip01 R Finger0Nub", "Bip01 L Finger0Nub"},
      {"L_hand", "R_hand"},            {"UpperLegL", "UpperLegR"},
      {"Palm2R", "Palm2L"},            {"Bright", "Bright"},
      {"Copyright", "Copyright"},      {"Spine", "Spine"},
      {"HeadTopL", "HeadTopR"},        {"Bip01 HeadNub", "Bip01 HeadNub"},
      {"LR", "LR"},                    {"", ""},
      {"upperarm_twist_l", "upperarm_twist_r"}, {"ShoulderLeft", "ShoulderRight"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(mirrored_joint_name(c.in), c.out) << c.in;
    EXPECT_EQ(mirrored_joint_name(mirrored_joint_name(c.in)), c.in) << c.in;
  }
}

enum : JointIndex { kRoot, kSpine, kArmL, kForeL, kHandL, kArmR, kForeR, kHandR, kTail, kCount };

// A root, a spine, two arms whose rest frames are not mirror images (the left arm's turned 90
// degrees about x, the right's -90 about z), each with a forearm and a hand placed so that the
// rest is symmetric in model space, and a tail on the plane.
Skeleton asymmetric_rig() {
  const auto t = [](glm::vec3 p, glm::quat r = glm::quat(1, 0, 0, 0)) {
    Transform tr;
    tr.translation = p;
    tr.rotation = r;
    return tr;
  };
  const glm::quat left = glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
  const glm::quat right = glm::angleAxis(glm::radians(-90.0f), glm::vec3(0, 0, 1));
  const glm::vec3 fore(0.3f, -0.05f, 0.02f), hand(0.25f, 0.0f, 0.04f), flip(-1, 1, 1);
  std::vector<Transform> rest = {
      t({0, 1, 0}),
      t({0, 0.4f, 0}),
      t({0.2f, 0.1f, 0}, left),
      t(glm::inverse(left) * fore),
      t(glm::inverse(left) * hand),
      t({-0.2f, 0.1f, 0}, right),
      t(glm::inverse(right) * (fore * flip)),
      t(glm::inverse(right) * (hand * flip)),
      t({0, -0.3f, -0.2f}),
  };
  return std::move(Skeleton::create({kNoJoint, kRoot, kSpine, kArmL, kForeL, kSpine, kArmR, kForeR, kRoot},
                                    {"root", "spine", "arm_l", "fore_l", "hand_l", "arm_r", "fore_r", "hand_r", "tail"},
                                    rest))
      .value();
}

struct DModel {
  std::vector<glm::dvec3> p;
  std::vector<glm::dquat> r;
};
DModel model_of(const Skeleton& s, std::span<const Transform> local) {
  DModel m{std::vector<glm::dvec3>(s.joint_count()), std::vector<glm::dquat>(s.joint_count())};
  for (std::size_t j = 0; j < s.joint_count(); ++j) {
    const JointIndex parent = s.parents()[j];
    const glm::dquat r(local[j].rotation);
    const glm::dvec3 t(local[j].translation);
    if (parent == kNoJoint) {
      m.p[j] = t;
      m.r[j] = r;
    } else {
      m.p[j] = m.p[parent] + m.r[parent] * t;  // unit scales here
      m.r[j] = m.r[parent] * r;
    }
  }
  return m;
}
glm::dvec3 reflect(glm::dvec3 v) { return {-v.x, v.y, v.z}; }
// m(q) = (w, -S (x, y, z)) for the reflection S across the YZ plane.
glm::dquat reflect(const glm::dquat& q) { return {q.w, q.x, -q.y, -q.z}; }

// The documented snap (tests/support/axis_snap_reference.hpp).
glm::dquat snap(const glm::dquat& q) { return sinew::test::snap_to_axis_rotation(q); }

TEST(MirrorCounterparts, FromNamesAndPairs) {
  const Skeleton s = asymmetric_rig();
  Result<std::vector<JointIndex>> c = mirror_counterparts(s);
  ASSERT_TRUE(c.ok());
  const std::vector<JointIndex> want = {kRoot, kSpine, kArmR, kForeR, kHandR, kArmL, kForeL, kHandL, kTail};
  EXPECT_EQ(*c, want);
  // hand_l with fore_r: fore_l and hand_r lose their partners; then spine with tail.
  c = mirror_counterparts(s, std::vector<std::pair<std::string, std::string>>{{"hand_l", "fore_r"}, {"spine", "tail"}});
  ASSERT_TRUE(c.ok()) << c.error().message;
  const std::vector<JointIndex> paired = {kRoot, kTail, kArmR, kForeL, kForeR, kArmL, kHandL, kHandR, kSpine};
  EXPECT_EQ(*c, paired);
}

TEST(MirrorCounterparts, BadPairsAreNamed) {
  const Skeleton s = asymmetric_rig();
  using Pairs = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(mirror_counterparts(s, Pairs{{"arm_l", "arm_r"}, {"elbow", "arm_r"}}).error().message,
            "pairs/1/0: unknown joint 'elbow'");
  EXPECT_EQ(mirror_counterparts(s, Pairs{{"arm_l", "arm_l"}}).error().message, "pairs/0/1: the pair names joint 'arm_l' twice");
  EXPECT_EQ(mirror_counterparts(s, Pairs{{"arm_l", "arm_r"}, {"hand_r", "arm_l"}}).error().message,
            "pairs/1/1: joint 'arm_l' is already in pair 0");
}

TEST(MirrorPose, MatchesTheRuleAndMirrorsTheRestOntoItself) {
  const Skeleton s = asymmetric_rig();
  const std::vector<JointIndex> c = mirror_counterparts(s).value();
  const MirrorRig rig = make_mirror_rig(s, c, MirrorAxis::kX);
  const std::size_t n = s.joint_count();
  std::vector<Transform> a(n), b(n);

  std::vector<Transform> pose(s.rest_local().begin(), s.rest_local().end());
  mirror_pose(rig, s.parents(), pose, a, b, pose);  // in place
  for (std::size_t j = 0; j < n; ++j) {
    EXPECT_LT(glm::length(pose[j].translation - s.rest_local()[j].translation), 1e-6f) << j;
    EXPECT_GT(std::abs(glm::dot(pose[j].rotation, s.rest_local()[j].rotation)), 1.0f - 1e-6f) << j;
  }

  // A posed input: the root moved and turned, the left arm swung, the right forearm bent.
  std::vector<Transform> in(s.rest_local().begin(), s.rest_local().end());
  in[kRoot].translation = {0.3f, 1.1f, 0.5f};
  in[kRoot].rotation = glm::angleAxis(0.4f, glm::normalize(glm::vec3(0.1f, 1, 0.2f)));
  in[kArmL].rotation = in[kArmL].rotation * glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.2f, 1, 0.3f)));
  in[kForeR].rotation = glm::angleAxis(0.9f, glm::vec3(1, 0, 0));
  in[kTail].rotation = glm::angleAxis(0.5f, glm::vec3(0, 1, 0));
  std::vector<Transform> out(n);
  mirror_pose(rig, s.parents(), in, a, b, out);
  const DModel mi = model_of(s, in), mo = model_of(s, out), rest = model_of(s, s.rest_local());
  for (std::size_t j = 0; j < n; ++j) {
    EXPECT_LT(glm::length(mo.p[j] - reflect(mi.p[c[j]])), 2e-6) << j;
    const glm::dquat want = glm::normalize(reflect(mi.r[c[j]]) * snap(glm::inverse(reflect(rest.r[c[j]])) * rest.r[j]));
    EXPECT_GT(std::abs(glm::dot(want, glm::normalize(mo.r[j]))), 1.0 - 2e-6) << j;
  }
  // Twice is the identity.
  std::vector<Transform> back(n);
  mirror_pose(rig, s.parents(), out, a, b, back);
  for (std::size_t j = 0; j < n; ++j) {
    EXPECT_LT(glm::length(back[j].translation - in[j].translation), 2e-6f) << j;
    EXPECT_GT(std::abs(glm::dot(back[j].rotation, in[j].rotation)), 1.0f - 2e-6f) << j;
  }
}

// A rest that is not symmetric (the tail, on the plane, turned 0.3 rad about y) is reflected, not
// kept: the snap leaves no part of the rest's asymmetry in the correction.
TEST(MirrorPose, AnAsymmetricRestIsReflected) {
  Skeleton s = asymmetric_rig();
  std::vector<Transform> rest(s.rest_local().begin(), s.rest_local().end());
  rest[kTail].rotation = glm::angleAxis(0.3f, glm::vec3(0, 1, 0));
  s = std::move(Skeleton::create(std::vector<JointIndex>(s.parents().begin(), s.parents().end()),
                                 std::vector<std::string>(s.names().begin(), s.names().end()), rest))
          .value();
  const MirrorRig rig = make_mirror_rig(s, mirror_counterparts(s).value(), MirrorAxis::kX);
  std::vector<Transform> out(s.joint_count()), a(out), b(out);
  mirror_pose(rig, s.parents(), rest, a, b, out);
  const glm::quat want = glm::angleAxis(-0.3f, glm::vec3(0, 1, 0));
  EXPECT_GT(std::abs(glm::dot(out[kTail].rotation, want)), 1.0f - 1e-6f);
}

TEST(MirrorPose, NearestAxisRotation) {
  // 10 degrees off the identity, off a quarter turn about y, off a third of a turn about (1, 1, 1).
  const glm::quat small = glm::angleAxis(glm::radians(10.0f), glm::normalize(glm::vec3(1, 2, 3)));
  EXPECT_GT(std::abs(glm::dot(nearest_axis_rotation(small), glm::quat(1, 0, 0, 0))), 1.0f - 1e-7f);
  const glm::quat quarter = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
  EXPECT_GT(std::abs(glm::dot(nearest_axis_rotation(quarter * small), quarter)), 1.0f - 1e-7f);
  const glm::quat third = glm::angleAxis(glm::radians(120.0f), glm::normalize(glm::vec3(1, 1, 1)));
  EXPECT_GT(std::abs(glm::dot(nearest_axis_rotation(small * third), third)), 1.0f - 1e-6f);
  // 44 degrees about z is nearer the identity, 46 nearer the quarter turn.
  EXPECT_GT(std::abs(nearest_axis_rotation(glm::angleAxis(glm::radians(44.0f), glm::vec3(0, 0, 1))).w), 1.0f - 1e-7f);
  EXPECT_NEAR(std::abs(nearest_axis_rotation(glm::angleAxis(glm::radians(46.0f), glm::vec3(0, 0, 1))).w), 0.70710678f, 1e-6f);
}

TEST(MirrorPose, OtherAxesReflectTheirComponent) {
  const Skeleton s = asymmetric_rig();
  const std::vector<JointIndex> c = mirror_counterparts(s).value();
  for (const MirrorAxis axis : {MirrorAxis::kY, MirrorAxis::kZ}) {
    const int k = axis == MirrorAxis::kY ? 1 : 2;
    const MirrorRig rig = make_mirror_rig(s, c, axis);
    std::vector<Transform> in(s.rest_local().begin(), s.rest_local().end()), out(s.joint_count()), a(out), b(out);
    in[kRoot].translation = {0.3f, 1.1f, 0.5f};
    in[kArmL].rotation = in[kArmL].rotation * glm::angleAxis(0.6f, glm::vec3(0, 0, 1));
    mirror_pose(rig, s.parents(), in, a, b, out);
    const DModel mi = model_of(s, in), mo = model_of(s, out);
    for (std::size_t j = 0; j < s.joint_count(); ++j) {
      glm::dvec3 want = mi.p[c[j]];
      want[k] = -want[k];
      EXPECT_LT(glm::length(mo.p[j] - want), 2e-6) << j << " axis " << k;
    }
    const glm::quat q(0.8f, 0.2f, 0.4f, 0.4f);
    const glm::quat m = mirror_rotation(q, axis);
    EXPECT_FLOAT_EQ(m.w, q.w);
    for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(m[i], i == k ? q[i] : -q[i]) << i;
  }
}

}  // namespace
