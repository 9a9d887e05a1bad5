// The IK node kinds through graph runs: vec3 parameters, two-bone IK, aim and foot placement on
// the biped of ik_rig.hpp, against hand-computed positions and the rules of docs/graph-format.md.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ik_rig.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/script.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::graph::test {
using namespace sinew::graph::test::ikrig;
namespace {

constexpr float kReach = 1e-4f;    // asset units: effector vs target
constexpr float kLength = 1e-5f;   // bone lengths kept

std::shared_ptr<const Binding> bind_ok(const std::string& text, const IkRig& rig) {
  auto b = load_ik_binding(text, rig);
  if (!b.ok()) throw std::runtime_error(b.error().message);
  return b.value();
}

std::string bind_error(const std::string& text, const IkRig& rig) {
  auto b = load_ik_binding(text, rig);
  EXPECT_FALSE(b.ok()) << text;
  return b.ok() ? "" : b.error().message;
}

// The arm: shoulder (0.2, 1.6, 0), upper 0.3, lower 0.3.
std::string arm_graph(const std::string& extra = "", const std::string& hand = "[0.5, 1.4, 0.2]") {
  return ik_graph(R"({"name": "hand", "type": "vec3", "default": )" + hand + R"(},
                     {"name": "w", "type": "float", "default": 1})",
                  R"("two_bone_iks": [{"name": "reach", "input": {"clip": "Stand"}, "root": "shoulder", "mid": "elbow",
                     "end": "wrist", "target": "hand", "weight": "w")" + extra + "}]",
                  R"({"two_bone_ik": "reach"})");
}

float quat_angle(const glm::quat& q) { return 2.0f * std::acos(std::min(1.0f, std::abs(q.w))); }

TEST(GraphIk, TwoBoneReachesAReachableTargetAndKeepsBoneLengths) {
  const IkRig rig = make_ik_rig();
  Instance instance(bind_ok(arm_graph(R"(, "pole": [0.35, 1.6, -1])"), rig));
  instance.update(0.1);
  const glm::vec3 target(0.5f, 1.4f, 0.2f);
  for (const glm::vec3 t : {target, glm::vec3(0.3f, 1.8f, 0.35f), glm::vec3(0.1f, 1.3f, -0.2f)}) {
    instance.set_vec3(*instance.definition().find_parameter("hand"), glm::dvec3(t));
    const auto model = model_pose(instance);
    EXPECT_LT(glm::length(position(model, kWrist) - t), kReach) << t.x << " " << t.y << " " << t.z;
    EXPECT_NEAR(glm::length(position(model, kElbow) - position(model, kShoulder)), 0.3f, kLength);
    EXPECT_NEAR(glm::length(position(model, kWrist) - position(model, kElbow)), 0.3f, kLength);
  }
}

TEST(GraphIk, TwoBoneElbowLiesInThePolePlaneOnThePoleSide) {
  const IkRig rig = make_ik_rig();
  const glm::vec3 a(0.2f, 1.6f, 0.0f), t(0.5f, 1.4f, 0.2f);
  for (const float side : {-1.0f, 1.0f}) {
    const glm::vec3 pole(0.35f, 1.6f, side);
    Instance instance(bind_ok(arm_graph(R"(, "pole": [0.35, 1.6, )" + std::to_string(side) + "]"), rig));
    const auto model = model_pose(instance);
    const glm::vec3 e = position(model, kElbow) - a;
    const glm::vec3 dir = glm::normalize(t - a);
    EXPECT_NEAR(glm::dot(e, glm::normalize(glm::cross(t - a, pole - a))), 0.0f, 1e-4f);
    const glm::vec3 e_perp = e - dir * glm::dot(e, dir);
    const glm::vec3 p_perp = (pole - a) - dir * glm::dot(pole - a, dir);
    EXPECT_GT(glm::dot(e_perp, p_perp), 0.0f) << "side " << side;
    EXPECT_LT(glm::length(position(model, kWrist) - t), kReach);
  }
}

TEST(GraphIk, TwoBoneUnreachableTargetFollowsTheSoftLimit) {
  const IkRig rig = make_ik_rig();
  const glm::vec3 a(0.2f, 1.6f, 0.0f);
  const glm::vec3 dir = glm::normalize(glm::vec3(1.0f, -1.0f, 0.5f));
  const glm::vec3 t = a + dir;  // 1.0 from the shoulder, reach L = 0.6
  const std::string hand = "[" + std::to_string(t.x) + ", " + std::to_string(t.y) + ", " + std::to_string(t.z) + "]";
  // d1 = d_s + (L - d_s)(1 - exp(-(d0 - d_s)/(L - d_s))), d_s = 0.9 L.
  const double L = 0.6, ds = 0.54, d0 = glm::length(t - a);
  const double soft = ds + (L - ds) * (1.0 - std::exp(-(d0 - ds) / (L - ds)));
  for (const auto& [extra, expected] : {std::pair{std::string(R"(, "pole": [0.3, 1.6, -1], "soft_start": 0.9)"), soft},
                                        std::pair{std::string(R"(, "pole": [0.3, 1.6, -1])"), L}}) {
    Instance instance(bind_ok(arm_graph(extra, hand), rig));
    const auto model = model_pose(instance);
    const glm::vec3 wrist = position(model, kWrist);
    EXPECT_LT(glm::length(wrist - (a + dir * static_cast<float>(expected))), kReach) << extra;
    EXPECT_NEAR(glm::length(position(model, kElbow) - a), 0.3f, kLength);
  }
}

TEST(GraphIk, TwoBoneWeightZeroIsTheInputAndHalfHalvesEachTurn) {
  const IkRig rig = make_ik_rig();
  Instance instance(bind_ok(arm_graph(R"(, "pole": [0.35, 1.6, -1])"), rig));
  const ParamIndex w = *instance.definition().find_parameter("w");
  std::vector<Transform> local;
  instance.set_number(w, 0.0);
  model_pose(instance, &local);
  const auto rest = rig.skeleton.rest_local();
  for (std::size_t j = 0; j < local.size(); ++j) {
    EXPECT_EQ(local[j].rotation, rest[j].rotation) << j;
    EXPECT_EQ(local[j].translation, rest[j].translation) << j;
  }
  // Weight w turns the shoulder and the elbow by w times their full turns, about the same axes
  // (the local change of each is R^-1 D^w R).
  std::vector<Transform> full, half;
  instance.set_number(w, 1.0);
  model_pose(instance, &full);
  instance.set_number(w, 0.5);
  model_pose(instance, &half);
  for (const JointIndex j : {JointIndex{kShoulder}, JointIndex{kElbow}}) {
    const glm::quat full_turn = glm::inverse(rest[j].rotation) * full[j].rotation;
    const glm::quat half_turn = glm::inverse(rest[j].rotation) * half[j].rotation;
    EXPECT_GT(quat_angle(full_turn), 0.1f);
    EXPECT_NEAR(quat_angle(half_turn), 0.5f * quat_angle(full_turn), 1e-4f) << j;
    EXPECT_GT(glm::dot(glm::axis(half_turn), glm::axis(full_turn)), 0.9999f) << j;
  }
}

TEST(GraphIk, TwoBoneHingeTurnsTheElbowAboutItsAxisOnly) {
  // The elbow is bent 30 degrees about its +y; a target in the arm's plane (y = 1.6) at 0.45.
  const IkRig rig = make_ik_rig();
  const glm::vec3 a(0.2f, 1.6f, 0.0f);
  const glm::vec3 t = a + 0.45f * glm::normalize(glm::vec3(1.0f, 0.0f, 0.3f));
  const std::string hand = "[" + std::to_string(t.x) + ", " + std::to_string(t.y) + ", " + std::to_string(t.z) + "]";
  Instance instance(bind_ok(arm_graph(R"(, "bend": "hinge", "hinge_axis": [0, 2, 0])", hand), rig));
  std::vector<Transform> local;
  const auto model = model_pose(instance, &local);
  EXPECT_LT(glm::length(position(model, kWrist) - glm::vec3(std::stof(std::to_string(t.x)), t.y,
                                                             std::stof(std::to_string(t.z)))),
            1e-4f);
  const glm::quat turn = glm::inverse(rig.skeleton.rest_local()[kElbow].rotation) * local[kElbow].rotation;
  EXPECT_GT(quat_angle(turn), 0.05f);
  EXPECT_GT(std::abs(glm::dot(glm::axis(turn), glm::vec3(0, 1, 0))), 0.99999f);
}

TEST(GraphIk, ScriptEventsSetVec3TargetsAndTheTracePrintsThem) {
  const IkRig rig = make_ik_rig();
  Instance instance(bind_ok(arm_graph(R"(, "pole": [0.35, 1.6, -1])"), rig));
  auto script = parse_script(R"({"events": [{"t": 0.5, "set": {"hand": [0.4, 1.3, -0.1], "w": 1}}]})", "s.json",
                             instance.definition());
  ASSERT_TRUE(script.ok()) << script.error().message;
  EXPECT_EQ(apply_script(*script, 0, 0.4, instance), 0u);
  EXPECT_EQ(trace_json(0.4, instance)["params"]["hand"], nlohmann::ordered_json::array({0.5, 1.4, 0.2}));
  EXPECT_EQ(apply_script(*script, 0, 0.5, instance), 2u);
  EXPECT_EQ(trace_json(0.5, instance)["params"]["hand"], nlohmann::ordered_json::array({0.4, 1.3, -0.1}));
  const auto model = model_pose(instance);
  EXPECT_LT(glm::length(position(model, kWrist) - glm::vec3(0.4f, 1.3f, -0.1f)), kReach);

  auto bad = parse_script(R"({"events": [{"t": 0, "set": {"hand": [1, 2]}}]})", "s.json", instance.definition());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "s.json: /events/0/set/hand: type mismatch: 'hand' takes [x, y, z], three numbers");
  bad = parse_script(R"({"events": [{"t": 0, "set": {"w": [1, 2, 3]}}]})", "s.json", instance.definition());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "s.json: /events/0/set/w: type mismatch: 'w' takes a number");
}

// Head at (0, 1.8, 0) facing +z; chain neck -> head.
std::string aim_graph(const std::string& extra, const std::string& look) {
  return ik_graph(R"({"name": "look", "type": "vec3", "default": )" + look + "}",
                  R"("aims": [{"name": "look_at", "input": {"clip": "Stand"}, "chain": ["neck", "head"],
                     "axis": [0, 0, 1], "target": "look")" + extra + "}]",
                  R"({"aim": "look_at"})");
}

glm::vec3 head_axis(const std::vector<glm::mat4>& model) { return glm::normalize(glm::mat3(model[kHead]) * glm::vec3(0, 0, 1)); }

TEST(GraphIk, AimPointsTheAxisAtTheTargetInsideTheCone) {
  const IkRig rig = make_ik_rig();
  const glm::vec3 look(0.5f, 2.1f, 2.0f);
  Instance instance(bind_ok(aim_graph(R"(, "shares": [1, 3], "max_angle": 60)", "[0.5, 2.1, 2.0]"), rig));
  const auto model = model_pose(instance);
  const glm::vec3 to_target = glm::normalize(look - position(model, kHead));
  EXPECT_GT(glm::dot(head_axis(model), to_target), std::cos(1e-4f));
  // The neck took part of the turn.
  std::vector<Transform> local;
  model_pose(instance, &local);
  EXPECT_GT(quat_angle(local[kNeck].rotation), 0.01f);
}

TEST(GraphIk, AimStopsAtTheConeEdgeTowardTheTarget) {
  const IkRig rig = make_ik_rig();
  const glm::vec3 look(2.0f, 1.8f, 0.5f);  // 76 degrees off +z
  Instance instance(bind_ok(aim_graph(R"(, "max_angle": 30)", "[2.0, 1.8, 0.5]"), rig));
  const auto model = model_pose(instance);
  const glm::vec3 f0(0, 0, 1);
  const glm::vec3 axis = head_axis(model);
  EXPECT_NEAR(std::acos(std::clamp(glm::dot(axis, f0), -1.0f, 1.0f)), glm::radians(30.0f), 1e-4f);
  EXPECT_NEAR(glm::dot(axis, glm::normalize(glm::cross(f0, look - position(model, kHead)))), 0.0f, 1e-4f);
  EXPECT_GT(axis.x, 0.0f);
}

// Both feet on one plane through `point` with normal `normal` (rising toward +x for a positive
// slope), ankle height 0.1.
std::string feet_graph(const std::string& point, const std::string& normal, const std::string& extra = "") {
  return ik_graph(R"({"name": "ground", "type": "vec3", "default": )" + point + R"(},
                     {"name": "normal", "type": "vec3", "default": )" + normal + R"(},
                     {"name": "w", "type": "float", "default": 1})",
                  R"("foot_placements": [{"name": "feet", "input": {"clip": "Stand"}, "pelvis": "pelvis",
                     "legs": [{"hip": "hip.L", "knee": "knee.L", "ankle": "ankle.L", "ankle_height": 0.1,
                               "ground_point": "ground", "ground_normal": "normal"},
                              {"hip": "hip.R", "knee": "knee.R", "ankle": "ankle.R", "ankle_height": 0.1,
                               "ground_point": "ground", "ground_normal": "normal"}])" + extra + "}]",
                  R"({"foot_placement": "feet"})");
}

TEST(GraphIk, FootPlacementOnASlopeLowersThePelvisAndAlignsBothSoles) {
  const IkRig rig = make_ik_rig();
  const double slope = 20.0 * 3.14159265358979323846 / 180.0;
  const glm::dvec3 n(-std::sin(slope), std::cos(slope), 0.0), p(0.0, -0.1, 0.0);
  const std::string normal = "[" + std::to_string(n.x) + ", " + std::to_string(n.y) + ", 0]";
  Instance instance(bind_ok(feet_graph("[0, -0.1, 0]", normal), rig));
  instance.set_vec3(*instance.definition().find_parameter("normal"), n);  // the exact value
  const auto model = model_pose(instance);
  // By hand: the ground under the ankle at x is y_g = -0.1 + x tan 20; the ankle goes to
  // y_g + 0.1 / cos 20 (no lift: the animated ankle is at 0.1 = floor + ankle height); the
  // pelvis drops by the lower foot's need.
  const double y_left = -0.1 + 0.1 * std::tan(slope) + 0.1 / std::cos(slope);
  const double y_right = -0.1 - 0.1 * std::tan(slope) + 0.1 / std::cos(slope);
  const double drop = std::min(y_left, y_right) - 0.1;
  EXPECT_NEAR(drop, -0.1300, 1e-4);
  EXPECT_NEAR(position(model, kPelvis).y, 1.1 + drop, 1e-5);
  EXPECT_NEAR(position(model, kPelvis).x, 0.0, 1e-6);
  const glm::vec3 left(0.1f, static_cast<float>(y_left), 0.0f), right(-0.1f, static_cast<float>(y_right), 0.0f);
  EXPECT_LT(glm::length(position(model, kAnkleL) - left), kReach);
  EXPECT_LT(glm::length(position(model, kAnkleR) - right), kReach);
  for (const JointIndex ankle : {JointIndex{kAnkleL}, JointIndex{kAnkleR}}) {
    const glm::vec3 sole_normal = glm::normalize(glm::mat3(model[ankle]) * glm::vec3(0, 1, 0));
    EXPECT_GT(glm::dot(sole_normal, glm::vec3(n)), std::cos(1e-3f)) << ankle;
    EXPECT_NEAR(glm::dot(position(model, ankle) - glm::vec3(p), glm::vec3(n)), 0.1f, kReach) << ankle;
  }
  for (const auto& [hip, knee] : {std::pair{kHipL, kKneeL}, std::pair{kHipR, kKneeR}}) {
    EXPECT_NEAR(glm::length(position(model, knee) - position(model, hip)), 0.5f, kLength);
  }
}

TEST(GraphIk, FootPlacementNeverRaisesThePelvisAndWeightZeroIsTheInput) {
  const IkRig rig = make_ik_rig();
  // A step 0.05 up under both feet: the knees bend, the pelvis stays, the ankles rise to 0.15.
  Instance instance(bind_ok(feet_graph("[0, 0.05, 0]", "[0, 1, 0]", R"(, "weight": "w")"), rig));
  auto model = model_pose(instance);
  EXPECT_EQ(position(model, kPelvis).y, 1.1f);
  EXPECT_LT(glm::length(position(model, kAnkleL) - glm::vec3(0.1f, 0.15f, 0.0f)), kReach);
  EXPECT_LT(glm::length(position(model, kAnkleR) - glm::vec3(-0.1f, 0.15f, 0.0f)), kReach);
  EXPECT_GT(position(model, kKneeL).z, 0.01f);  // a straight leg bends toward the default pole (+z)
  instance.set_number(*instance.definition().find_parameter("w"), 0.0);
  std::vector<Transform> local;
  model_pose(instance, &local);
  const auto rest = rig.skeleton.rest_local();
  for (std::size_t j = 0; j < local.size(); ++j) {
    EXPECT_EQ(local[j].rotation, rest[j].rotation) << j;
    EXPECT_EQ(local[j].translation, rest[j].translation) << j;
  }
}

TEST(GraphIk, ErrorsNameTheFileThePointerAndTheJoint) {
  const IkRig rig = make_ik_rig();
  const auto with = [](const std::string& from, const std::string& to) {
    std::string text = arm_graph(R"(, "pole": [0, 0, -1])");
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  EXPECT_EQ(bind_error(with(R"("root": "shoulder")", R"("root": "shoulderX")"), rig),
            "ik.json: /two_bone_iks/0/root: unknown joint 'shoulderX'");
  EXPECT_EQ(bind_error(with(R"("end": "wrist")", R"("end": "tail")"), rig),
            "ik.json: /two_bone_iks/0/end: two-bone IK: joint 'tail' is not below 'elbow'");
  EXPECT_EQ(bind_error(with(R"("target": "hand")", R"("target": "w")"), rig),
            "ik.json: /two_bone_iks/0/target: type mismatch: parameter 'w' is float, this input takes a vec3");
  EXPECT_EQ(bind_error(with(R"("target": "hand")", R"("target": [1, 2])"), rig),
            "ik.json: /two_bone_iks/0/target: expected [x, y, z], three numbers, got an array of 2");
  EXPECT_EQ(bind_error(with(R"("default": [0.5, 1.4, 0.2])", R"("default": [0.5, 1.4])"), rig),
            "ik.json: /parameters/0/default: expected [x, y, z], three numbers, got an array of 2");
  EXPECT_EQ(bind_error(with(R"("weight": "w")", R"("weight": "hand")"), rig),
            "ik.json: /two_bone_iks/0/weight: type mismatch: weight parameter 'hand' must be float or int");
  EXPECT_EQ(bind_error(with(R"({"two_bone_ik": "reach"})", R"({"two_bone_ik": "grab"})"), rig),
            "ik.json: /root/two_bone_ik: unknown two_bone_ik 'grab'");
  EXPECT_EQ(bind_error(with(R"("pole": [0, 0, -1])", R"("soft_start": 0.9)"), rig),
            "ik.json: /two_bone_iks/0: missing key 'pole' (\"bend\": \"pole\", the default, bends the mid joint toward it)");
  EXPECT_EQ(bind_error(with(R"("version": 2)", R"("version": 1)"), rig),
            "ik.json: /two_bone_iks: 'two_bone_iks' needs \"version\": 2");
  std::string v1 = ik_graph(R"({"name": "hand", "type": "vec3"})", R"("blends": [])", R"({"clip": "Stand"})");
  v1.replace(v1.find(R"("version": 2)"), 12, R"("version": 1)");
  EXPECT_EQ(bind_error(v1, rig), "ik.json: /parameters/0/type: vec3 parameters need \"version\": 2");
  EXPECT_EQ(bind_error(with(R"("input": {"clip": "Stand"})", R"("input": {"two_bone_ik": "reach"})"), rig),
            "ik.json: /two_bone_iks/0/input/two_bone_ik: sub-graph cycle: two_bone_ik 'reach' contains itself "
            "('reach' -> 'reach')");
  // A vec3 in a condition.
  EXPECT_EQ(bind_error(ik_graph(R"({"name": "hand", "type": "vec3"})",
                                R"("machines": [{"name": "m", "states": [{"name": "a", "clip": "Stand"},
                                   {"name": "b", "clip": "Sway"}], "transitions": [{"from": "a", "to": "b", "when": "hand > 1"}]}])",
                                R"({"machine": "m"})"),
                       rig),
            "ik.json: /machines/0/transitions/0/when: column 1: parameter 'hand' is a vec3: conditions take numbers and "
            "true/false, not vectors");
  EXPECT_EQ(bind_error(aim_graph("", "[0, 0, 1]").replace(aim_graph("", "[0, 0, 1]").find(R"(["neck", "head"])"), 16,
                                                          R"(["head", "neck"])"),
                       rig),
            "ik.json: /aims/0/chain/1: aim chain: joint 'neck' is not below 'head'");
  std::string feet = feet_graph("[0, 0, 0]", "[0, 1, 0]");
  feet.replace(feet.find(R"("pelvis": "pelvis")"), 18, R"("pelvis": "spine")");
  EXPECT_EQ(bind_error(feet, rig), "ik.json: /foot_placements/0/legs/0/hip: foot placement leg: joint 'hip.L' is not below 'spine'");
}

}  // namespace
}  // namespace sinew::graph::test
