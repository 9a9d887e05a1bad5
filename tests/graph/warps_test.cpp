// Stride and orientation warps (docs/graph-format.md, "Stride warps", "Orientation warps") on the
// PAB biped at 60 fps, against the rules: the actor moves at the requested speed; each toe is the
// input's toe with its distance along the travel direction scaled (two instances, one rooted at
// the input); planted toes skate far less than with play-rate scaling alone; no leg past 0.99 of
// its length; with an orientation warp the actor travels at the angle, the plants advance along
// it and the chest keeps the input's model rotation; errors name their pointer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "node_state_as.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/orientation_warps.hpp"
#include "sinew/graph/nodes/stride_warps.hpp"
#include "sinew/graph/root_motion.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"

namespace {

using namespace sinew;
using namespace sinew::graph;
using nlohmann::json;

const std::string kAssets = SINEW_ASSETS_DIR;
const std::string kExample = std::string(SINEW_SOURCE_DIR) + "/examples/pab-locomotion-warped.json";
constexpr double kDt = 1.0 / 60.0;
constexpr double kPi = 3.14159265358979323846;

class Warps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Result<Asset> asset = import_asset(kAssets + "/PabLocomotion/skeleton.fbx");
    ASSERT_TRUE(asset.ok()) << asset.error().message;
    const Result<Asset> clips = import_asset(kAssets + "/PabLocomotion/locomotions.fbx");
    ASSERT_TRUE(clips.ok()) << clips.error().message;
    ASSERT_FALSE(add_clips_from(*asset, *clips).has_value());
    asset_ = std::make_unique<Asset>(std::move(asset).value());
    std::FILE* f = std::fopen(kExample.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    std::string text;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), f)) > 0;) text.append(buffer, n);
    std::fclose(f);
    example_ = json::parse(text);
  }
  static void TearDownTestSuite() { asset_.reset(); }

  // The example with `edit` applied, bound to the PAB.
  template <typename Edit>
  static std::shared_ptr<const Binding> bind(Edit edit) {
    json j = example_;
    edit(j);
    Result<Definition> def = load_definition_from_string(j.dump(), "warps.json");
    EXPECT_TRUE(def.ok()) << def.error().message;
    if (!def.ok()) return nullptr;
    Result<Binding> b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset_->skeleton, asset_->clips);
    EXPECT_TRUE(b.ok()) << b.error().message;
    if (!b.ok()) return nullptr;
    return std::make_shared<const Binding>(std::move(b).value());
  }
  template <typename Edit>
  static std::string error_of(Edit edit) {
    json j = example_;
    edit(j);
    Result<Definition> def = load_definition_from_string(j.dump(), "warps.json");
    if (!def.ok()) return def.error().message;
    Result<Binding> b = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset_->skeleton, asset_->clips);
    return b.ok() ? std::string("no error") : b.error().message;
  }
  static JointIndex joint(const char* name) { return asset_->skeleton.find(name); }

  static std::unique_ptr<Asset> asset_;
  static json example_;
};
std::unique_ptr<Asset> Warps::asset_;
json Warps::example_;

glm::dvec3 world(const ActorMotion& actor, const glm::vec3& p) {
  const double c = std::cos(actor.yaw_rad), s = std::sin(actor.yaw_rad);
  return actor.position + glm::dvec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

void set(Instance& instance, const char* name, double value) {
  instance.set_number(*instance.definition().find_parameter(name), value);
}

using sinew::graph::test::node_state_as;

// Mean world speed (cm/s) of the toes between pairs of frames where the output's contact is on, from
// t = 2 s to 10 s, and the largest leg extension seen.
struct Skate {
  double mean_cm_s = 0.0;
  double worst_extension = 0.0;
  double travelled_cm = 0.0;  // the actor, from 2 s to 10 s
};
Skate skate(const std::shared_ptr<const Binding>& binding, double blend_speed, double requested) {
  const Skeleton& skeleton = binding->skeleton();
  const JointIndex toes[2] = {skeleton.find("LeftFootThumb1"), skeleton.find("RightFootThumb1")};
  const JointIndex hips[2] = {skeleton.find("LeftUpLeg"), skeleton.find("RightUpLeg")};
  const JointIndex knees[2] = {skeleton.find("LeftLeg"), skeleton.find("RightLeg")};
  const JointIndex ankles[2] = {skeleton.find("LeftFoot"), skeleton.find("RightFoot")};
  Instance instance(binding);
  set(instance, "speed", blend_speed);
  set(instance, "requested_speed", requested);
  std::vector<Transform> local(skeleton.joint_count());
  std::vector<glm::mat4> model(skeleton.joint_count());
  ActorMotion actor;
  glm::dvec3 last[2]{};
  bool was_on[2]{};
  glm::dvec3 start{};
  double sum = 0.0;
  std::size_t count = 0;
  Skate out;
  for (int frame = 1; frame <= 600; ++frame) {
    instance.update(kDt);
    actor.apply(instance.root_motion());
    instance.evaluate(local);
    local_to_model(skeleton.parents(), local, model);
    if (frame == 120) start = actor.position;
    for (int l = 0; l < 2; ++l) {
      const glm::vec3 hip(model[hips[l]][3]), knee(model[knees[l]][3]), ankle(model[ankles[l]][3]);
      const double length = glm::length(knee - hip) + glm::length(ankle - knee);
      out.worst_extension = std::max(out.worst_extension, static_cast<double>(glm::length(ankle - hip)) / length);
      const glm::dvec3 toe = world(actor, glm::vec3(model[toes[l]][3]));
      const bool on = instance.curves()[l] >= 0.5f;
      if (frame > 120 && on && was_on[l]) {  // pairs of frames in contact, as graph run --contacts
        sum += glm::length(toe - last[l]) / kDt;
        ++count;
      }
      last[l] = toe;
      was_on[l] = on;
    }
  }
  out.mean_cm_s = count > 0 ? sum / static_cast<double>(count) : 0.0;
  out.travelled_cm = glm::length(actor.position - start);
  return out;
}

// The stride warp at the root, with a narrower play-rate range than the example's (so that the
// strides take more of the difference, which is what these tests look at).
void root_at_stride(json& j) {
  j["root"] = {{"stride_warps", "strides"}};
  j["stride_warps"][0]["play_rate"] = {0.85, 1.15};
  j["stride_warps"][0]["stride_scale"] = {0.6, 1.6};
}

TEST_F(Warps, TheActorMovesAtTheRequestedSpeed) {
  for (double requested : {0.8, 1.5}) {
    const Skate s = skate(bind(root_at_stride), 1.07, requested);
    EXPECT_NEAR(s.travelled_cm / 8.0, requested * 100.0, requested * 100.0 * 0.01) << requested;
    EXPECT_LE(s.worst_extension, 0.99 + 1e-4);
  }
}

// The goal of issue 21: skate during contacts reduced >= 80% against play-rate scaling alone
// (the same node with "stride_scale": [1, 1]: the actor at the requested speed, the strides
// unscaled), at 0.7x and 1.4x the walk's speed.
TEST_F(Warps, StridesSkateFarLessThanPlayRateScalingAlone) {
  const auto warped = bind(root_at_stride);
  const auto rate_only = bind([](json& j) {
    root_at_stride(j);
    j["stride_warps"][0]["stride_scale"] = {1.0, 1.0};
  });
  for (double factor : {0.7, 1.4}) {
    const Skate w = skate(warped, 1.07, 1.07 * factor);
    const Skate r = skate(rate_only, 1.07, 1.07 * factor);
    EXPECT_LT(w.mean_cm_s, 0.2 * r.mean_cm_s) << factor << ": " << w.mean_cm_s << " against " << r.mean_cm_s;
    std::printf("requested %.2fx the walk: %.2f cm/s with the stride warp, %.2f with play-rate scaling alone\n", factor,
                w.mean_cm_s, r.mean_cm_s);
    EXPECT_GT(r.mean_cm_s, 10.0) << factor;  // the baseline does skate, so the comparison means something
    EXPECT_LE(w.worst_extension, 0.99 + 1e-4);
  }
}

// Step 5 exactly: with the rate fixed at 1 and no pelvis drop, each toe of the output is the
// input's toe (an instance rooted at the machine, on the same clock) moved by
// (sigma - 1) (toe . d) d, where the leg is not pulled in to its reach.
TEST_F(Warps, EachToeIsTheInputsWithItsDistanceAlongTheTravelScaled) {
  auto fixed = [](json& j) {
    root_at_stride(j);
    j["stride_warps"][0]["play_rate"] = {1.0, 1.0};
    j["stride_warps"][0]["stride_scale"] = {0.8, 1.25};
    j["stride_warps"][0]["max_pelvis_drop"] = 0.0;
  };
  const auto warped = bind(fixed);
  const auto plain = bind([&](json& j) {
    fixed(j);
    j["root"] = {{"machine", "ground"}};
  });
  const Skeleton& skeleton = warped->skeleton();
  const NodeIndex node = stride_warps_nodes(warped->definition())[0].node;
  const JointIndex toes[2] = {joint("LeftFootThumb1"), joint("RightFootThumb1")};
  const JointIndex hips[2] = {joint("LeftUpLeg"), joint("RightUpLeg")};
  const JointIndex knees[2] = {joint("LeftLeg"), joint("RightLeg")};
  const JointIndex ankles[2] = {joint("LeftFoot"), joint("RightFoot")};
  Instance a(warped), b(plain);
  for (Instance* i : {&a, &b}) {
    set(*i, "speed", 1.07);
    set(*i, "requested_speed", 1.5);
  }
  std::vector<Transform> la(skeleton.joint_count()), lb(skeleton.joint_count());
  std::vector<glm::mat4> ma(skeleton.joint_count()), mb(skeleton.joint_count());
  std::size_t checked = 0;
  double worst = 0.0;
  for (int frame = 1; frame <= 240; ++frame) {
    a.update(kDt);
    b.update(kDt);
    a.evaluate(la);
    b.evaluate(lb);
    local_to_model(skeleton.parents(), la, ma);
    local_to_model(skeleton.parents(), lb, mb);
    const auto st = node_state_as<StrideWarpsState>(a, node);
    if (frame < 60) continue;
    EXPECT_FLOAT_EQ(st.stride_scale, 1.25f);  // 1.5 / 1.07 = 1.4, clamped
    EXPECT_GT(st.root_scale, 1.3f);
    for (int l = 0; l < 2; ++l) {
      const glm::vec3 in(mb[toes[l]][3]);
      const glm::vec3 expected = in + (st.applied_scale - 1.0f) * (in.x * st.direction.x + in.z * st.direction.z) * st.direction;
      // Legs within their reach only (the pull moves the toe off the rule by design).
      const glm::vec3 hip(mb[hips[l]][3]), knee(mb[knees[l]][3]), ankle(mb[ankles[l]][3]);
      const float length = glm::length(knee - hip) + glm::length(ankle - knee);
      if (glm::length(glm::vec3(ma[ankles[l]][3]) - glm::vec3(ma[hips[l]][3])) > 0.989f * length) continue;
      worst = std::max(worst, static_cast<double>(glm::length(glm::vec3(ma[toes[l]][3]) - expected)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 150u);
  EXPECT_LT(worst, 0.02);  // cm
}

// Orientation warps: the actor's travel turns by the angle from the input's, the plants of each
// foot advance within 5 degrees of the requested direction, the chest (every joint below the last
// spine joint) keeps the input's model rotation, and the legs turn by the angle.
TEST_F(Warps, OrientationTurnsTheTravelAndTheLegsAndKeepsTheChest) {
  auto turned = [](json& j) {
    j["orientation_warps"][0]["input"] = {{"machine", "ground"}};
    j["root"] = {{"orientation_warps", "strafe"}};
  };
  const auto warped = bind(turned);
  const auto plain = bind([&](json& j) {
    turned(j);
    j["root"] = {{"machine", "ground"}};
  });
  const Skeleton& skeleton = warped->skeleton();
  const JointIndex toes[2] = {joint("LeftFootThumb1"), joint("RightFootThumb1")};
  const JointIndex chest = joint("Spine3"), head = joint("Head"), thigh = joint("LeftUpLeg");
  for (double angle : {45.0, -45.0, 90.0, -90.0}) {
    Instance a(warped), b(plain);
    for (Instance* i : {&a, &b}) {
      set(*i, "speed", 1.07);
      set(*i, "travel_angle", angle);
    }
    std::vector<Transform> la(skeleton.joint_count()), lb(skeleton.joint_count());
    std::vector<glm::mat4> ma(skeleton.joint_count()), mb(skeleton.joint_count());
    ActorMotion actor_a, actor_b;
    glm::dvec3 start_a{}, start_b{};
    std::vector<glm::dvec3> plants[2];
    bool was_on[2]{};
    double worst_chest = 0.0, worst_thigh = 0.0;
    const glm::quat turn = glm::angleAxis(static_cast<float>(angle * kPi / 180.0), glm::vec3(0.0f, 1.0f, 0.0f));
    for (int frame = 1; frame <= 600; ++frame) {
      a.update(kDt);
      b.update(kDt);
      actor_a.apply(a.root_motion());
      actor_b.apply(b.root_motion());
      a.evaluate(la);
      b.evaluate(lb);
      local_to_model(skeleton.parents(), la, ma);
      local_to_model(skeleton.parents(), lb, mb);
      if (frame == 120) {
        start_a = actor_a.position;
        start_b = actor_b.position;
      }
      for (JointIndex j : {chest, head}) {
        const glm::quat qa = glm::quat_cast(glm::mat3(ma[j])), qb = glm::quat_cast(glm::mat3(mb[j]));
        worst_chest = std::max(worst_chest, 1.0 - std::fabs(static_cast<double>(glm::dot(qa, qb))));
      }
      const glm::quat qa = glm::quat_cast(glm::mat3(ma[thigh])), qb = turn * glm::quat_cast(glm::mat3(mb[thigh]));
      worst_thigh = std::max(worst_thigh, 1.0 - std::fabs(static_cast<double>(glm::dot(qa, qb))));
      for (int l = 0; l < 2; ++l) {
        const bool on = a.curves()[l] >= 0.5f;
        if (frame > 120 && on && !was_on[l]) plants[l].push_back(world(actor_a, glm::vec3(ma[toes[l]][3])));
        was_on[l] = on;
      }
    }
    const glm::dvec3 da = actor_a.position - start_a, db = actor_b.position - start_b;
    const double heading_a = std::atan2(da.x, da.z) * 180.0 / kPi, heading_b = std::atan2(db.x, db.z) * 180.0 / kPi;
    EXPECT_NEAR(heading_a - heading_b, angle, 0.5) << angle;
    EXPECT_NEAR(glm::length(da), glm::length(db), 0.01 * glm::length(db)) << angle;
    std::size_t steps = 0;
    for (const auto& p : plants) {
      for (std::size_t k = 1; k < p.size(); ++k) {
        const glm::dvec3 step = p[k] - p[k - 1];
        EXPECT_NEAR(std::atan2(step.x, step.z) * 180.0 / kPi, angle, 5.0) << angle << ", plant " << k;
        ++steps;
      }
    }
    EXPECT_GE(steps, 8u) << angle;
    EXPECT_LT(worst_chest, 1e-6) << angle;  // 1 - |cos(half angle)|: 1e-6 is 0.16 degrees
    EXPECT_LT(worst_thigh, 1e-6) << angle;
  }
}

TEST_F(Warps, BadSettingsNameTheirPointer) {
  auto stride = [](const char* key, json value) {
    return [=](json& j) { j["stride_warps"][0][key] = value; };
  };
  EXPECT_EQ(error_of(stride("play_rate", {1.2, 0.9})),
            "warps.json: /stride_warps/0/play_rate: play_rate must be [min, max] with 0.01 <= min <= max <= 100");
  EXPECT_EQ(error_of(stride("stride_scale", {0.5})), "warps.json: /stride_warps/0/stride_scale: expected [min, max], two numbers");
  EXPECT_EQ(error_of(stride("speed", -1.0)), "warps.json: /stride_warps/0/speed: speed must be a number >= 0 (m/s)");
  EXPECT_EQ(error_of(stride("speed_smoothing", -1.0)), "warps.json: /stride_warps/0/speed_smoothing: speed_smoothing must be in [0, 60] s");
  EXPECT_EQ(error_of([](json& j) { j["stride_warps"][0].erase("speed"); }), "warps.json: /stride_warps/0: missing key 'speed'");
  EXPECT_EQ(error_of([](json& j) { j["stride_warps"][0]["legs"][0]["foot"] = "Head"; }),
            "warps.json: /stride_warps/0/legs/0/foot: stride warp leg's foot: joint 'Head' is not below 'LeftFoot'");
  EXPECT_EQ(error_of([](json& j) { j["stride_warps"][0]["legs"][1] = j["stride_warps"][0]["legs"][0]; }),
            "warps.json: /stride_warps/0/legs/1: legs 0 and 1 share a joint");
  auto turn = [](const char* key, json value) {
    return [=](json& j) { j["orientation_warps"][0][key] = value; };
  };
  EXPECT_EQ(error_of(turn("spine", {{{"joint", "Spine"}, {"share", 0.5}}, {{"joint", "Spine1"}, {"share", 0.4}}})),
            "warps.json: /orientation_warps/0/spine: the spine shares sum to 0.9, not 1");
  EXPECT_EQ(error_of(turn("spine", json::array({"Spine", {{"joint", "Spine1"}, {"share", 1.0}}}))),
            "warps.json: /orientation_warps/0/spine/0: give every spine joint a share, or none (equal shares)");
  EXPECT_EQ(error_of(turn("spine", {"Spine2", "Spine1"})),
            "warps.json: /orientation_warps/0/spine/1: orientation warp spine (each below the one before): joint 'Spine1' is not below 'Spine2'");
  EXPECT_EQ(error_of(turn("max_angle", 200.0)), "warps.json: /orientation_warps/0/max_angle: max_angle must be in [0, 180] degrees");
  EXPECT_EQ(error_of(turn("smoothing", -0.1)), "warps.json: /orientation_warps/0/smoothing: smoothing must be in [0, 60] s");
  EXPECT_EQ(error_of([](json& j) { j["orientation_warps"][0].erase("angle"); }), "warps.json: /orientation_warps/0: missing key 'angle'");
}

}  // namespace
