// The foot lock node (docs/graph-format.md, "Foot locks") on the PAB biped at 60 fps: while a
// leg is locked its contact joint's world position (the actor's placement integrated here from the
// root motion, by ActorMotion's rule) is the planted point; no leg reaches past max_extension of
// its length, measured here from the output pose; reset zeroes the node's per-character state and
// copy_state_from carries it; errors for bad foot lock settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/foot_locks.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/graph/trace.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace {

using namespace sinew;
using namespace sinew::graph;

const std::string kAssets = SINEW_ASSETS_DIR;
const std::string kExamples = std::string(SINEW_SOURCE_DIR) + "/examples";

class FootLocks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Result<Asset> asset = import_asset(kAssets + "/PabLocomotion/skeleton.fbx");
    ASSERT_TRUE(asset.ok()) << asset.error().message;
    const Result<Asset> clips = import_asset(kAssets + "/PabLocomotion/locomotions.fbx");
    ASSERT_TRUE(clips.ok()) << clips.error().message;
    ASSERT_FALSE(add_clips_from(*asset, *clips).has_value());
    asset_ = std::make_unique<Asset>(std::move(asset).value());
  }
  static void TearDownTestSuite() { asset_.reset(); }

  static Result<std::shared_ptr<const Binding>> bind(const std::string& text) {
    Result<Definition> def = load_definition_from_string(text, "locks.json");
    if (!def.ok()) return def.error();
    Result<Binding> b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset_->skeleton, asset_->clips);
    if (!b.ok()) return b.error();
    return std::make_shared<const Binding>(std::move(b).value());
  }
  static std::string example() {
    Result<Definition> def = load_definition(kExamples + "/pab-foot-locks.json");
    EXPECT_TRUE(def.ok()) << def.error().message;
    std::FILE* f = std::fopen((kExamples + "/pab-foot-locks.json").c_str(), "rb");
    std::string text;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), f)) > 0;) text.append(buffer, n);
    std::fclose(f);
    return text;
  }
  static std::unique_ptr<Asset> asset_;
};
std::unique_ptr<Asset> FootLocks::asset_;

glm::dvec3 world(const ActorMotion& actor, const glm::vec3& p) {
  const double c = std::cos(actor.yaw_rad), s = std::sin(actor.yaw_rad);
  return actor.position + glm::dvec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

TEST_F(FootLocks, ALockedToeStaysOnItsPlantedPointAndNoLegOverExtends) {
  auto bound = bind(example());
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const Binding& binding = **bound;
  const Definition& def = binding.definition();
  const FootLocksNode& node = foot_locks_nodes(def)[0];
  const Skeleton& skeleton = binding.skeleton();
  const JointIndex toes[2] = {skeleton.find("LeftFootThumb1"), skeleton.find("RightFootThumb1")};
  const JointIndex hips[2] = {skeleton.find("LeftUpLeg"), skeleton.find("RightUpLeg")};
  const JointIndex knees[2] = {skeleton.find("LeftLeg"), skeleton.find("RightLeg")};
  const JointIndex ankles[2] = {skeleton.find("LeftFoot"), skeleton.find("RightFoot")};
  Instance instance(*bound);
  instance.set_number(*def.find_parameter("speed"), 2.0);
  std::vector<Transform> local(skeleton.joint_count());
  std::vector<glm::mat4> model(skeleton.joint_count());
  ActorMotion actor;
  std::size_t locked_frames = 0;
  double worst_lock_cm = 0.0, worst_extension = 0.0;
  for (int frame = 1; frame <= 360; ++frame) {
    instance.update(1.0 / 60.0);
    actor.apply(instance.root_motion());
    instance.evaluate(local);
    local_to_model(skeleton.parents(), local, model);
    const auto bytes = instance.node_state(node.node);
    ASSERT_EQ(bytes.size(), sizeof(FootLocksState));
    FootLocksState st;
    std::memcpy(&st, bytes.data(), sizeof st);
    for (int l = 0; l < 2; ++l) {
      const glm::vec3 hip(model[hips[l]][3]), knee(model[knees[l]][3]), ankle(model[ankles[l]][3]);
      const double length = glm::length(knee - hip) + glm::length(ankle - knee);
      worst_extension = std::max(worst_extension, static_cast<double>(glm::length(ankle - hip)) / length);
      if (st.legs[l].phase != FootLockPhase::kLocked) continue;
      ++locked_frames;
      const glm::dvec3 toe = world(actor, glm::vec3(model[toes[l]][3]));
      worst_lock_cm = std::max(worst_lock_cm, glm::length(toe - st.legs[l].planted_world));
    }
  }
  EXPECT_GT(locked_frames, 200u);
  EXPECT_LT(worst_lock_cm, 0.01);  // asset units are cm
  EXPECT_LE(worst_extension, 0.99 + 1e-4);
}

// Without the lock (the same graph rooted at its machine) the toe moves during its contacts: the
// measurement above can fail.
TEST_F(FootLocks, TheUnlockedToeSlidesDuringTheSameContacts) {
  std::string text = example();
  const std::string root = R"("root": {"foot_locks": "planted"})";
  text.replace(text.find(root), root.size(), R"("root": {"machine": "ground"})");
  auto bound = bind(text);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const Skeleton& skeleton = (*bound)->skeleton();
  const JointIndex toe = skeleton.find("LeftFootThumb1");
  Instance instance(*bound);
  instance.set_number(*(*bound)->definition().find_parameter("speed"), 2.0);
  std::vector<Transform> local(skeleton.joint_count());
  std::vector<glm::mat4> model(skeleton.joint_count());
  ActorMotion actor;
  double most_cm = 0.0;
  glm::dvec3 before(0.0);
  bool on_before = false;
  for (int frame = 1; frame <= 360; ++frame) {
    instance.update(1.0 / 60.0);
    actor.apply(instance.root_motion());
    instance.evaluate(local);
    local_to_model(skeleton.parents(), local, model);
    const glm::dvec3 p = world(actor, glm::vec3(model[toe][3]));
    const bool on = instance.curves()[0] >= 0.5f;
    if (on && on_before && frame > 60) most_cm = std::max(most_cm, glm::length(p - before));
    before = p;
    on_before = on;
  }
  EXPECT_GT(most_cm, 0.1);
}

TEST_F(FootLocks, ResetZeroesTheStateAndCopiesCarryIt) {
  auto bound = bind(example());
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const FootLocksNode& node = foot_locks_nodes((*bound)->definition())[0];
  const ParamIndex speed = *(*bound)->definition().find_parameter("speed");
  Instance a(*bound), b(*bound);
  std::vector<Transform> pa((*bound)->skeleton().joint_count()), pb(pa.size());
  a.set_number(speed, 1.5);
  for (int i = 0; i < 40; ++i) {
    a.update(1.0 / 60.0);
    a.evaluate(pa);
  }
  const auto bytes = a.node_state(node.node);
  EXPECT_TRUE(std::any_of(bytes.begin(), bytes.end(), [](std::byte x) { return x != std::byte{0}; }));
  b.copy_state_from(a);
  for (int i = 0; i < 30; ++i) {
    a.update(1.0 / 60.0);
    b.update(1.0 / 60.0);
    a.evaluate(pa);
    b.evaluate(pb);
  }
  for (std::size_t j = 0; j < pa.size(); ++j) {
    ASSERT_EQ(pa[j].rotation, pb[j].rotation) << j;
    ASSERT_EQ(pa[j].translation, pb[j].translation) << j;
  }
  a.reset();
  const auto after = a.node_state(node.node);
  EXPECT_TRUE(std::all_of(after.begin(), after.end(), [](std::byte x) { return x == std::byte{0}; }));
}

// A machine entering the state that holds the node resets the node's state (its enter): the lock
// inside "move", left for "idle" and entered again, starts from zero before its first step.
TEST_F(FootLocks, EnteringTheStateThatHoldsTheNodeResetsItsState) {
  std::string text = example();
  const auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  swap(R"({"name": "move", "blend_space": "locomotion"})", R"({"name": "move", "foot_locks": "planted"})");
  swap(R"("input": {"machine": "ground"})", R"("input": {"blend_space": "locomotion"})");
  swap(R"("root": {"foot_locks": "planted"})", R"("root": {"machine": "ground"})");
  auto bound = bind(text);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const Definition& def = (*bound)->definition();
  const FootLocksNode& node = foot_locks_nodes(def)[0];
  const ParamIndex speed = *def.find_parameter("speed");
  Instance instance(*bound);
  std::vector<Transform> pose((*bound)->skeleton().joint_count());
  const auto zero = [&] {
    const auto bytes = instance.node_state(node.node);
    return !bytes.empty() && std::all_of(bytes.begin(), bytes.end(), [](std::byte x) { return x == std::byte{0}; });
  };
  const auto frame = [&] {
    instance.update(1.0 / 60.0);
    instance.evaluate(pose);
  };
  instance.set_number(speed, 2.0);
  for (int i = 0; i < 60; ++i) frame();
  EXPECT_FALSE(zero());
  instance.set_number(speed, 0.0);
  for (int i = 0; i < 60; ++i) frame();  // to idle (0.4 s fade), the lock's state kept while it fades out
  ASSERT_EQ(state_path(instance), "idle");
  EXPECT_FALSE(zero());
  instance.set_number(speed, 2.0);
  instance.update(1.0 / 60.0);  // enters "move": the lock is entered
  ASSERT_EQ(state_path(instance), "move");
  EXPECT_TRUE(zero());
  instance.evaluate(pose);  // its first step
  EXPECT_FALSE(zero());
}

TEST_F(FootLocks, BadSettingsNameTheirPointer) {
  const std::string base = example();
  const auto expect_error = [&](const std::string& from, const std::string& to, const std::string& message) {
    std::string text = base;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    auto bound = bind(text);
    ASSERT_FALSE(bound.ok()) << from;
    EXPECT_EQ(bound.error().message, message);
  };
  expect_error(R"("contact": "left")", R"("contact": "middle")",
               "locks.json: /foot_locks/0/legs/0/contact: unknown contact foot 'middle' (declare it in /contacts/feet)");
  expect_error(R"("max_extension": 0.99)", R"("max_extension": 1.5)",
               "locks.json: /foot_locks/0/max_extension: max_extension must be in (0, 1] (of the leg's length)");
  expect_error(R"("release_time": 0.15)", R"("release_time": -1)", "locks.json: /foot_locks/0/release_time: release_time must be in [0, 60] s");
  expect_error(R"("release_radius": 25)", R"("release_radius": 0)", "locks.json: /foot_locks/0/release_radius: release_radius must be a number > 0");
  expect_error(R"("max_pelvis_drop": 6)", R"("max_pelvis_drop": -6)", "locks.json: /foot_locks/0/max_pelvis_drop: max_pelvis_drop must be a number >= 0");
  expect_error(R"("hip": "LeftUpLeg")", R"("hip": "LeftFoot")", "locks.json: /foot_locks/0/legs/0/knee: foot lock leg: joint 'LeftLeg' is not below 'LeftFoot'");
  expect_error(R"("pelvis": "Pelvis")", R"("pelvis": "Nowhere")", "locks.json: /foot_locks/0/pelvis: unknown joint 'Nowhere'");
  // The example is in the editor's canonical form (keys in its order, an entry per line).
  expect_error(R"({"hip": "LeftUpLeg", "knee": "LeftLeg", "ankle": "LeftFoot", "contact": "left"},)",
               R"({"hip": "LeftUpLeg", "knee": "LeftLeg", "ankle": "LeftFoot", "contact": "left"},
        {"contact": "left", "hip": "LeftUpLeg", "knee": "LeftLeg", "ankle": "LeftFoot"},)",
               "locks.json: /foot_locks/0/legs/1: legs 0 and 1 share a joint");
  expect_error(R"("input": {"machine": "ground"})", R"("input": {"machine": "air"})", "locks.json: /foot_locks/0/input/machine: unknown machine 'air'");
}

}  // namespace
