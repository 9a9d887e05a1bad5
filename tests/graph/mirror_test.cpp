// The mirror node (docs/graph-format.md, "Mirror"; docs/pose-operations.md, "Mirror") against an
// independent reflection computed here in double precision: the mirrored pose's model-space
// position of joint j is the input's position of j's counterpart reflected, its rotation
// S R_c S snap((S Rrest_c S)^-1 Rrest_j), and its root motion the input's reflected (translation
// along the axis negated, yaw negated). On the robot (RobotExpressive, ".L"/".R" names), the PAB biped
// ("Left..."/"Right...", "Lefthand", "Bip01 L ..." names, frames that are not mirror images) and
// a hand-built rig whose left and right frames differ; errors for bad mirror fields. The name
// patterns, pairs and the rest correction on their own: tests/runtime/mirror_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "axis_snap_reference.hpp"

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/mirror.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/mirror.hpp"

namespace {

using namespace sinew;
using namespace sinew::graph;

const std::string kAssets = SINEW_ASSETS_DIR;

struct DModel {
  std::vector<glm::dvec3> position;
  std::vector<glm::dquat> rotation;
};

// p_j = p_parent + R_parent (sigma_parent * t_j), R_j = R_parent r_j, sigma_j = sigma_parent * s_j.
DModel model_of(const Skeleton& skeleton, std::span<const Transform> local) {
  const std::size_t n = skeleton.joint_count();
  DModel m{std::vector<glm::dvec3>(n), std::vector<glm::dquat>(n)};
  std::vector<glm::dvec3> scale(n);
  for (std::size_t j = 0; j < n; ++j) {
    const glm::dvec3 t(local[j].translation);
    const glm::dquat r = glm::normalize(glm::dquat(local[j].rotation));
    const glm::dvec3 s(local[j].scale);
    const JointIndex p = skeleton.parents()[j];
    if (p == kNoJoint) {
      m.position[j] = t;
      m.rotation[j] = r;
      scale[j] = s;
    } else {
      const auto u = static_cast<std::size_t>(p);
      m.position[j] = m.position[u] + m.rotation[u] * (scale[u] * t);
      m.rotation[j] = m.rotation[u] * r;
      scale[j] = scale[u] * s;
    }
  }
  return m;
}

glm::dvec3 reflect(glm::dvec3 v, int axis) {
  v[axis] = -v[axis];
  return v;
}
// S R S for the reflection S: the quaternion (w, v) becomes (w, -S v).
glm::dquat reflect(const glm::dquat& q, int axis) {
  const glm::dvec3 v = -reflect(glm::dvec3(q.x, q.y, q.z), axis);
  return glm::dquat(q.w, v.x, v.y, v.z);
}

// The documented snap (tests/support/axis_snap_reference.hpp).
glm::dquat snap(const glm::dquat& q) { return sinew::test::snap_to_axis_rotation(q); }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The counterparts of the rigs used here, by this test's own reading of the names: "_l" <-> "_r"
// and ".L" <-> ".R" at the end, "Left" <-> "Right" (matched ignoring case, for the PAB's "Lefthand"), "Bip01 L " <->
// "Bip01 R "; the n-th joint of a repeated name with the n-th of its mirror.
std::vector<std::size_t> counterparts_by_name(const Skeleton& skeleton) {
  const auto names = skeleton.names();
  const std::size_t n = names.size();
  const auto swap = [](std::string s) {
    const auto replace_all = [&](const std::string& a, const std::string& b) {
      std::string out;
      for (std::size_t i = 0; i < s.size();) {
        if (s.compare(i, a.size(), a) == 0) {
          out += b;
          i += a.size();
        } else {
          out += s[i++];
        }
      }
      s = out;
    };
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "_l") == 0) return s.substr(0, s.size() - 2) + "_r";
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "_r") == 0) return s.substr(0, s.size() - 2) + "_l";
    if (s.size() > 2 && s.compare(s.size() - 2, 2, ".L") == 0) return s.substr(0, s.size() - 2) + ".R";
    if (s.size() > 2 && s.compare(s.size() - 2, 2, ".R") == 0) return s.substr(0, s.size() - 2) + ".L";
    if (s.rfind("Bip01 L ", 0) == 0) return "Bip01 R " + s.substr(8);
    if (s.rfind("Bip01 R ", 0) == 0) return "Bip01 L " + s.substr(8);
    if (s.rfind("Left", 0) == 0) return "Right" + s.substr(4);
    if (s.rfind("Right", 0) == 0) return "Left" + s.substr(5);
    replace_all("Left", "@");
    replace_all("Right", "Left");
    replace_all("@", "Right");
    return s;
  };
  std::vector<std::size_t> out(n);
  for (std::size_t j = 0; j < n; ++j) {
    out[j] = j;
    const std::string other = swap(names[j]);
    if (other == names[j]) continue;
    std::size_t occurrence = 0;
    for (std::size_t k = 0; k < j; ++k) occurrence += names[k] == names[j] ? 1 : 0;
    std::vector<std::size_t> found;
    for (std::size_t k = 0; k < n; ++k) {
      if (names[k] == other) found.push_back(k);
    }
    if (found.empty()) {
      for (std::size_t k = 0; k < n; ++k) {
        if (lower(names[k]) == lower(other)) found.push_back(k);
      }
    }
    if (occurrence < found.size()) out[j] = found[occurrence];
  }
  return out;
}

struct GraphRun {
  std::shared_ptr<const Binding> binding;
  std::unique_ptr<Instance> instance;
};

GraphRun make_run(const std::string& json, const Asset& asset) {
  Result<Definition> def = load_definition_from_string(json, "mirror.json");
  EXPECT_TRUE(def.ok()) << def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(*def)), asset.skeleton, asset.clips);
  EXPECT_TRUE(bound.ok()) << bound.error().message;
  GraphRun run;
  run.binding = std::make_shared<const Binding>(std::move(*bound));
  run.instance = std::make_unique<Instance>(run.binding);
  return run;
}

// A graph playing `clip` (root motion extracted), directly or through a mirror across `axis`.
std::string graph_json(const std::string& clip, const std::string& axis, bool mirrored, const std::string& extra = "") {
  const std::string play = "{\"clip\": \"" + clip + "\"}";
  return R"({"format": "sinew-graph", "version": 2, "clips": [{"clip": ")" + clip +
         R"(", "root_motion": "extract"}], "mirrors": [{"name": "m", "input": )" + play + R"(, "axis": ")" + axis + "\"" +
         extra + "}], \"root\": " + (mirrored ? std::string(R"({"mirror": "m"})") : play) + "}";
}

// Runs the plain and the mirrored graph side by side and checks, at every sample time, the
// mirrored pose against the reflection of the plain one, and every update's root motion.
void check_mirror(const Asset& asset, const std::string& plain_json, const std::string& mirrored_json, int axis,
                  const std::vector<double>& times) {
  GraphRun plain = make_run(plain_json, asset);
  GraphRun mirrored = make_run(mirrored_json, asset);
  ASSERT_TRUE(plain.instance && mirrored.instance);
  const Skeleton& skeleton = asset.skeleton;
  const std::size_t n = skeleton.joint_count();
  const std::vector<std::size_t> c = counterparts_by_name(skeleton);
  std::size_t paired = 0;
  for (std::size_t j = 0; j < n; ++j) paired += c[j] != j ? 1 : 0;
  EXPECT_GE(paired, 6u) << "the rig's left and right joints are found by name";
  const DModel rest = model_of(skeleton, skeleton.rest_local());
  std::vector<Transform> pose_in(n), pose_out(n);
  const double dt = 1.0 / 30.0;
  double t = 0.0;
  bool moved = false;
  for (const double sample : times) {
    while (t + 1e-9 < sample) {
      plain.instance->update(dt);
      mirrored.instance->update(dt);
      t += dt;
      const RootMotion& a = plain.instance->root_motion();
      const RootMotion& b = mirrored.instance->root_motion();
      const glm::dvec3 expect = reflect(glm::dvec3(a.translation), axis);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.translation[k], expect[k], 1e-6 * std::max(1.0, std::abs(expect[k]))) << t;
      EXPECT_NEAR(b.yaw_rad, axis == 1 ? a.yaw_rad : -a.yaw_rad, 1e-7) << t;
      moved = moved || glm::length(a.translation) > 1e-6f;
    }
    plain.instance->evaluate(pose_in);
    mirrored.instance->evaluate(pose_out);
    const DModel in = model_of(skeleton, pose_in);
    const DModel out = model_of(skeleton, pose_out);
    double scale = 1.0;
    for (std::size_t j = 0; j < n; ++j) scale = std::max(scale, glm::length(in.position[j]));
    for (std::size_t j = 0; j < n; ++j) {
      const glm::dvec3 expect = reflect(in.position[c[j]], axis);
      EXPECT_LT(glm::length(out.position[j] - expect), 2e-6 * scale)
          << skeleton.names()[j] << " at " << sample << " s: got " << out.position[j].x << ", " << out.position[j].y << ", "
          << out.position[j].z << " want " << expect.x << ", " << expect.y << ", " << expect.z;
      const glm::dquat want =
          reflect(in.rotation[c[j]], axis) * snap(glm::inverse(reflect(rest.rotation[c[j]], axis)) * rest.rotation[j]);
      EXPECT_GT(std::abs(glm::dot(glm::normalize(want), glm::normalize(out.rotation[j]))), 1.0 - 2e-6)
          << skeleton.names()[j] << " at " << sample << " s";
    }
  }
  EXPECT_TRUE(moved) << "the clip has root motion to mirror";
}

void check_mirror(const Asset& asset, const std::string& clip, int axis, const std::vector<double>& times) {
  const char* axis_name[] = {"x", "y", "z"};
  check_mirror(asset, graph_json(clip, axis_name[axis], false), graph_json(clip, axis_name[axis], true), axis, times);
}

// A hand-built rig: a root, a spine, two arms whose rest frames are not mirror images (the left
// arm's rotated 90 degrees about x, the right's -90 about z), each with a forearm and a hand.
Asset asymmetric_rig() {
  enum : JointIndex { kRoot, kSpine, kArmL, kForeL, kHandL, kArmR, kForeR, kHandR, kTail, kCount };
  const auto t = [](float x, float y, float z, glm::quat r = glm::quat(1, 0, 0, 0)) {
    Transform tr;
    tr.translation = {x, y, z};
    tr.rotation = r;
    return tr;
  };
  const glm::quat left_frame = glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0));
  const glm::quat right_frame = glm::angleAxis(glm::radians(-90.0f), glm::vec3(0, 0, 1));
  // The arms' children are placed so that the rest is symmetric in model space.
  const glm::vec3 fore_model(0.3f, -0.05f, 0.02f), hand_model(0.25f, 0.0f, 0.04f);
  const auto in_frame = [](const glm::quat& frame, glm::vec3 model) { return glm::inverse(frame) * model; };
  const glm::vec3 fore_l = in_frame(left_frame, fore_model), hand_l = in_frame(left_frame, hand_model);
  const glm::vec3 fore_r = in_frame(right_frame, fore_model * glm::vec3(-1, 1, 1));
  const glm::vec3 hand_r = in_frame(right_frame, hand_model * glm::vec3(-1, 1, 1));
  std::vector<Transform> rest = {
      t(0, 1, 0),
      t(0, 0.4f, 0),
      t(0.2f, 0.1f, 0, left_frame),
      t(fore_l.x, fore_l.y, fore_l.z),
      t(hand_l.x, hand_l.y, hand_l.z),
      t(-0.2f, 0.1f, 0, right_frame),
      t(fore_r.x, fore_r.y, fore_r.z),
      t(hand_r.x, hand_r.y, hand_r.z),
      t(0, -0.3f, -0.2f),
  };
  Asset asset;
  asset.skeleton = std::move(Skeleton::create({kNoJoint, kRoot, kSpine, kArmL, kForeL, kSpine, kArmR, kForeR, kRoot},
                                              {"root", "spine", "arm_l", "fore_l", "hand_l", "arm_r", "fore_r", "hand_r", "tail"},
                                              rest))
                       .value();
  // "Move": the root walks along x and z and turns; the left arm swings, the right forearm bends.
  const float times[] = {0.0f, 1.0f, 2.0f};
  ClipBuilder move("Move");
  const glm::vec3 root_at[] = {{0, 1, 0}, {0.3f, 1, 0.5f}, {0.5f, 1, 1.2f}};
  move.add_translation(kRoot, Interpolation::kLinear, times, root_at);
  const glm::quat root_turn[] = {glm::quat(1, 0, 0, 0), glm::angleAxis(0.3f, glm::vec3(0, 1, 0)),
                                 glm::angleAxis(0.5f, glm::vec3(0, 1, 0))};
  move.add_rotation(kRoot, Interpolation::kLinear, times, root_turn);
  const glm::quat swing[] = {left_frame, left_frame * glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.2f, 1, 0.3f))),
                             left_frame * glm::angleAxis(-0.4f, glm::vec3(0, 0, 1))};
  move.add_rotation(kArmL, Interpolation::kLinear, times, swing);
  const glm::quat bend[] = {glm::quat(1, 0, 0, 0), glm::angleAxis(0.9f, glm::vec3(1, 0, 0)), glm::angleAxis(0.2f, glm::vec3(0, 1, 0))};
  move.add_rotation(kForeR, Interpolation::kLinear, times, bend);
  const glm::quat tail[] = {glm::quat(1, 0, 0, 0), glm::angleAxis(0.5f, glm::vec3(0, 1, 0)), glm::angleAxis(-0.5f, glm::vec3(1, 0, 0))};
  move.add_rotation(kTail, Interpolation::kLinear, times, tail);
  asset.clips.push_back(std::move(std::move(move).build(kCount)).value());
  return asset;
}

TEST(MirrorNode, AsymmetricRigAgainstTheReflection) {
  check_mirror(asymmetric_rig(), "Move", 0, {0.1, 0.55, 1.0, 1.7});
  check_mirror(asymmetric_rig(), "Move", 2, {0.3, 1.4});
  check_mirror(asymmetric_rig(), "Move", 1, {0.8});
}

TEST(MirrorNode, RobotWalkAgainstTheReflection) {
  const Result<Asset> asset = import_asset(kAssets + "/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  check_mirror(*asset, "Walking", 0, {0.2, 0.5, 0.9, 1.35});
}

TEST(MirrorNode, PabWalkAgainstTheReflection) {
  Result<Asset> asset = import_asset(kAssets + "/PabLocomotion/skeleton.fbx");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const Result<Asset> clips = import_asset(kAssets + "/PabLocomotion/locomotions.fbx");
  ASSERT_TRUE(clips.ok()) << clips.error().message;
  ASSERT_FALSE(add_clips_from(*asset, *clips).has_value());
  check_mirror(*asset, "walk", 0, {0.1, 0.45, 0.8, 1.2});
}

// Root motion that a blend space adds, and that a sync group adds when it advances (walk and jog
// in one group under a blend), is reflected too: on the PAB, each against its unmirrored graph.
TEST(MirrorNode, PabBlendSpaceAndSyncGroupAgainstTheReflection) {
  Result<Asset> asset = import_asset(kAssets + "/PabLocomotion/skeleton.fbx");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const Result<Asset> clips = import_asset(kAssets + "/PabLocomotion/locomotions.fbx");
  ASSERT_TRUE(clips.ok()) << clips.error().message;
  ASSERT_FALSE(add_clips_from(*asset, *clips).has_value());
  const auto g = [](bool mirrored) {
    return std::string(R"({"format": "sinew-graph", "version": 2, "meters_per_unit": 0.01, "root_motion_joint": "Hips",
      "clips": [{"clip": "walk", "root_motion": "extract"}, {"clip": "jog", "root_motion": "extract"}],
      "parameters": [{"name": "speed", "type": "float", "default": 1.1}],
      "blend_spaces": [{"name": "move", "parameters": ["speed"],
                        "samples": [{"clip": "walk", "position": 0.8}, {"clip": "jog", "position": 1.6}]}],
      "mirrors": [{"name": "m", "input": {"blend_space": "move"}}],
      "root": )") + (mirrored ? R"({"mirror": "m"}})" : R"({"blend_space": "move"}})");
  };
  check_mirror(*asset, g(false), g(true), 0, {0.2, 0.7, 1.3});
  const auto synced = [](bool mirrored) {
    return std::string(R"({"format": "sinew-graph", "version": 2, "root_motion_joint": "Hips",
      "clips": [{"clip": "walk", "root_motion": "extract"}, {"clip": "jog", "root_motion": "extract"}],
      "parameters": [{"name": "w", "type": "float", "default": 0.4}],
      "blends": [{"name": "b", "parameter": "w", "range": [0, 1],
                  "from": {"clip": "walk", "sync_group": "feet"}, "to": {"clip": "jog", "sync_group": "feet"}}],
      "mirrors": [{"name": "m", "input": {"blend": "b"}}],
      "root": )") + (mirrored ? R"({"mirror": "m"}})" : R"({"blend": "b"}})");
  };
  check_mirror(*asset, synced(false), synced(true), 0, {0.3, 0.9});
}

// examples/robot-mirror.json: with "mirrored" (the default) the robot waves with its left arm. The
// Wave clip raises the right hand (Middle2.R) well above the left; the example's left hand is
// where the clip's right hand is, reflected, and its right hand where the clip's left is.
TEST(MirrorExamples, TheRobotWavesWithTheOtherArm) {
  const Result<Asset> asset = import_asset(kAssets + "/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  Result<Definition> def = load_definition(kAssets + "/../examples/robot-mirror.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(*def)), asset->skeleton, asset->clips);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  Instance example(std::make_shared<const Binding>(std::move(*bound)));
  GraphRun clip = make_run(R"({"format": "sinew-graph", "version": 2, "root": {"clip": "Wave"}})", *asset);
  const Skeleton& skeleton = asset->skeleton;
  const std::size_t left = static_cast<std::size_t>(skeleton.find("Middle2.L"));
  const std::size_t right = static_cast<std::size_t>(skeleton.find("Middle2.R"));
  std::vector<Transform> a(skeleton.joint_count()), b(skeleton.joint_count());
  for (int frame = 0; frame < 18; ++frame) {  // 0.6 s at 30 fps
    example.update(1.0 / 30.0);
    clip.instance->update(1.0 / 30.0);
  }
  example.evaluate(a);
  clip.instance->evaluate(b);
  const DModel mirrored = model_of(skeleton, a), plain = model_of(skeleton, b);
  EXPECT_GT(plain.position[right].y - plain.position[left].y, 0.5) << "the clip waves with the right hand";
  EXPECT_LT(glm::length(mirrored.position[left] - reflect(plain.position[right], 0)), 1e-4);
  EXPECT_LT(glm::length(mirrored.position[right] - reflect(plain.position[left], 0)), 1e-4);
}

// examples/pab-mirror.json binds, and after 2 s its root motion is the walk's reflected.
TEST(MirrorExamples, ThePabWalksTheMirrorImageOfItsPath) {
  Result<Asset> asset = import_asset(kAssets + "/PabLocomotion/skeleton.fbx");
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  const Result<Asset> clips = import_asset(kAssets + "/PabLocomotion/locomotions.fbx");
  ASSERT_TRUE(clips.ok()) << clips.error().message;
  ASSERT_FALSE(add_clips_from(*asset, *clips).has_value());
  Result<Definition> def = load_definition(kAssets + "/../examples/pab-mirror.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(*def)), asset->skeleton, asset->clips);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  Instance example(std::make_shared<const Binding>(std::move(*bound)));
  GraphRun walk = make_run(R"({"format": "sinew-graph", "version": 2, "root_motion_joint": "Hips",
                         "clips": [{"clip": "walk", "root_motion": "extract"}], "root": {"clip": "walk"}})",
                      *asset);
  glm::dvec3 mirrored(0.0), plain(0.0);
  for (int frame = 0; frame < 60; ++frame) {
    example.update(1.0 / 30.0);
    walk.instance->update(1.0 / 30.0);
    mirrored += glm::dvec3(example.root_motion().translation);
    plain += glm::dvec3(walk.instance->root_motion().translation);
  }
  EXPECT_GT(glm::length(plain), 50.0) << "the walk moves (cm)";
  EXPECT_LT(glm::length(mirrored - reflect(plain, 0)), 1e-3 * glm::length(plain));
}

std::string bind_error(const std::string& json, const Asset& asset) {
  Result<Definition> def = load_definition_from_string(json, "m.json");
  if (!def) return def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(*def)), asset.skeleton, asset.clips);
  return bound ? std::string() : bound.error().message;
}

TEST(MirrorErrors, BadFieldsAreNamed) {
  const Asset asset = asymmetric_rig();
  const auto g = [](const std::string& mirror_fields, int version = 2) {
    return R"({"format": "sinew-graph", "version": )" + std::to_string(version) +
           R"(, "mirrors": [{"name": "m", "input": {"clip": "Move"})" + mirror_fields + R"(}], "root": {"mirror": "m"}})";
  };
  EXPECT_EQ(bind_error(g(R"(, "axis": "w")"), asset), "m.json: /mirrors/0/axis: unknown value 'w' (expected 'x', 'y', 'z')");
  EXPECT_EQ(bind_error(g(R"(, "pairs": [["arm_l", "elbow"]])"), asset), "m.json: /mirrors/0/pairs/0/1: unknown joint 'elbow'");
  EXPECT_EQ(bind_error(g(R"(, "pairs": [["hand_l", "hand_l"]])"), asset),
            "m.json: /mirrors/0/pairs/0/1: the pair names joint 'hand_l' twice");
  EXPECT_EQ(bind_error(g(R"(, "pairs": [["arm_l", "arm_r"], ["hand_r", "arm_l"]])"), asset),
            "m.json: /mirrors/0/pairs/1/1: joint 'arm_l' is already in pair 0");
  EXPECT_EQ(bind_error(g(R"(, "pairs": [["arm_l"]])"), asset),
            "m.json: /mirrors/0/pairs/0: expected [\"left joint\", \"right joint\"], two joint names");
  EXPECT_EQ(bind_error(g(R"(, "pairs": [["", "arm_l"]])"), asset), "m.json: /mirrors/0/pairs/0/0: empty joint name");
  EXPECT_EQ(bind_error(g(R"(, "flip": true)"), asset), "m.json: /mirrors/0/flip: unknown key 'flip'");
  EXPECT_EQ(bind_error(g("", 1), asset), "m.json: /mirrors: 'mirrors' needs \"version\": 2");
  EXPECT_EQ(bind_error(R"({"format": "sinew-graph", "version": 2, "root": {"mirror": "nope"}})", asset),
            "m.json: /root/mirror: unknown mirror 'nope'");
  EXPECT_EQ(bind_error(R"({"format": "sinew-graph", "version": 2, "mirrors": [{"name": "m", "input": {"mirror": "m"}}],
                           "root": {"mirror": "m"}})",
                       asset),
            "m.json: /mirrors/0/input/mirror: sub-graph cycle: mirror 'm' contains itself ('m' -> 'm')");
}

}  // namespace
