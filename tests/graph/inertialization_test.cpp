// Inertialized transitions ("blend": "inertialize") in a state machine, against the curve of
// docs/pose-operations.md computed here in double from its formulas. Clips A, B are ramps
// (test_rig.hpp): A's joint at (t, 1, 0), B's at (t, 2, 0), t its clip time.
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/graph/load.hpp"
#include "test_rig.hpp"

namespace sinew::graph::test {
namespace {

constexpr double kDt_s = 0.1;
constexpr double kDuration_s = 0.5;

GraphBuilder ab_builder(TransitionBlend blend, double duration_s = kDuration_s) {
  GraphBuilder g;
  g.parameter("go", ParamType::kBool);
  MachineDesc& m = g.machine("m");
  add_state(m, "a", clip_motion("A"));
  add_state(m, "b", clip_motion("B"));
  add_transition(m, "a", "b", "go", duration_s).blend = blend;
  add_transition(m, "b", "a", "!go", 0.3);  // a crossfade back
  g.root(machine_motion("m"));
  return g;
}

// The quintic of docs/pose-operations.md for offset x0 at rate v0 over t1 (no overshoot here).
double quintic(double x0, double v0, double t1, double t) {
  if (t >= t1) return 0.0;
  const double a0 = std::max(0.0, (-8.0 * v0 * t1 - 20.0 * x0) / (t1 * t1));
  const double A = -(a0 * t1 * t1 + 6.0 * v0 * t1 + 12.0 * x0) / (2.0 * std::pow(t1, 5));
  const double B = (3.0 * a0 * t1 * t1 + 16.0 * v0 * t1 + 30.0 * x0) / (2.0 * std::pow(t1, 4));
  const double C = -(3.0 * a0 * t1 * t1 + 12.0 * v0 * t1 + 20.0 * x0) / (2.0 * std::pow(t1, 3));
  return ((((A * t + B) * t + C) * t + a0 / 2.0) * t + v0) * t + x0;
}

// Frames of kDt_s, evaluating after each (as a game does: the output's velocity comes from it).
glm::vec3 run(Instance& instance, int frames) {
  glm::vec3 t{0.0f};
  for (int i = 0; i < frames; ++i) {
    instance.update(kDt_s);
    t = root_translation(instance);
  }
  return t;
}

TEST(Inertialization, OffsetAndVelocityOfTheSourceDecayOnTheTarget) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(ab_builder(TransitionBlend::kInertialize).desc(), rig));
  run(instance, 3);  // a at 0.3 s: output (0.3, 1, 0), moving at (1, 0, 0)
  instance.set_bool(0, true);
  // a advances to 0.4 s, then the switch: the output is still the source's pose.
  glm::vec3 out = run(instance, 1);
  EXPECT_EQ(state_name(instance), "b");
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kTransitioning);
  EXPECT_TRUE(instance.machine(0).inertializing);
  EXPECT_NEAR(out.x, 0.4f, kPoseTolerance);
  EXPECT_NEAR(out.y, 1.0f, kPoseTolerance);

  // Offset source - target = (0.4, -1, 0) at the switch; a frame earlier (0.3, -1, 0) against the
  // target entered at 0 (no velocity of its own): x_-1 = (0.3, -1, 0) . dir.
  const glm::dvec3 offset{0.4, -1.0, 0.0};
  const double x0 = glm::length(offset);
  const glm::dvec3 dir = offset / x0;
  const double v0 = (x0 - glm::dot(glm::dvec3{0.3, -1.0, 0.0}, dir)) / kDt_s;
  for (int k = 1; k <= 6; ++k) {
    out = run(instance, 1);
    const double elapsed = k * kDt_s;
    const double x = quintic(x0, v0, kDuration_s, elapsed);
    SCOPED_TRACE(k);
    // B plays from 0 at full weight: (elapsed, 2, 0) plus the decaying offset.
    EXPECT_NEAR(out.x, elapsed + x * dir.x, 2e-6);
    EXPECT_NEAR(out.y, 2.0 + x * dir.y, 2e-6);
    if (elapsed + 1e-9 >= kDuration_s) {
      EXPECT_FLOAT_EQ(out.y, 2.0f);  // exactly the target from the end of the duration on
      EXPECT_FALSE(instance.machine(0).inertializing);
    } else {
      EXPECT_EQ(instance.machine(0).status, MachineStatus::kTransitioning);
    }
  }
  // The source was not played after the switch: A's clock stayed at 0.4 s.
  EXPECT_NEAR(instance.clip(0).player.time_s(), 0.4, 1e-9);
}

TEST(Inertialization, TheTargetHasTheWholeWeightAtOnce) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(ab_builder(TransitionBlend::kInertialize).desc(), rig));
  run(instance, 3);
  instance.set_bool(0, true);
  run(instance, 2);
  float weights[3];
  const float frozen = instance.clip_weights(weights);
  EXPECT_FLOAT_EQ(weights[0], 0.0f);
  EXPECT_FLOAT_EQ(weights[1], 1.0f);
  EXPECT_FLOAT_EQ(frozen, 0.0f);
  EXPECT_FLOAT_EQ(instance.machine(0).weight, 1.0f);
}

TEST(Inertialization, WithoutAnEarlierOutputTheSourceHasNoVelocity) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(ab_builder(TransitionBlend::kInertialize).desc(), rig));
  for (int i = 0; i < 3; ++i) instance.update(kDt_s);  // never evaluated
  instance.set_bool(0, true);
  instance.update(kDt_s);  // switch at a = 0.4 s
  const glm::vec3 at_switch = root_translation(instance);
  EXPECT_NEAR(at_switch.x, 0.4f, kPoseTolerance);
  const glm::vec3 out = run(instance, 2);
  const glm::dvec3 offset{0.4, -1.0, 0.0};
  const double x = quintic(glm::length(offset), 0.0, kDuration_s, 0.2);
  EXPECT_NEAR(out.x, 0.2 + x * offset.x / glm::length(offset), 2e-6);
  EXPECT_NEAR(out.y, 2.0 + x * offset.y / glm::length(offset), 2e-6);
}

TEST(Inertialization, ACrossfadeInterruptingItStartsFromTheInertializedOutput) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(ab_builder(TransitionBlend::kInertialize).desc(), rig));
  run(instance, 3);
  instance.set_bool(0, true);
  run(instance, 1);                     // the switch to b
  const glm::vec3 shown = run(instance, 2);  // inertializing, 0.2 s in
  instance.set_bool(0, false);
  // b advances to 0.3 s; the crossfade back to a starts from a snapshot of what was shown then.
  instance.update(kDt_s);
  const glm::vec3 snapshot_pose = [&] {
    const glm::dvec3 offset{0.4, -1.0, 0.0};
    const double x0 = glm::length(offset);
    const glm::dvec3 dir = offset / x0;
    const double v0 = (x0 - glm::dot(glm::dvec3{0.3, -1.0, 0.0}, dir)) / kDt_s;
    const double x = quintic(x0, v0, kDuration_s, 0.3);
    return glm::vec3(glm::dvec3{0.3, 2.0, 0.0} + x * dir);
  }();
  EXPECT_EQ(state_name(instance), "a");
  EXPECT_FALSE(instance.machine(0).inertializing);
  const glm::vec3 at_switch = root_translation(instance);  // weight 0 on a: the snapshot
  EXPECT_NEAR(at_switch.x, snapshot_pose.x, 2e-6);
  EXPECT_NEAR(at_switch.y, snapshot_pose.y, 2e-6);
  EXPECT_GT(std::abs(at_switch.y - shown.y), 1e-3);  // it moved on from two frames ago
}

TEST(Inertialization, ZeroDurationIsACut) {
  const Rig rig = make_rig();
  Instance instance(bind_or_die(ab_builder(TransitionBlend::kInertialize, 0.0).desc(), rig));
  EXPECT_EQ(instance.definition().inertial_machine_count(), 0u);
  run(instance, 3);
  instance.set_bool(0, true);
  const glm::vec3 out = run(instance, 1);
  EXPECT_EQ(instance.machine(0).status, MachineStatus::kFinished);
  EXPECT_NEAR(out.x, 0.0f, kPoseTolerance);
  EXPECT_NEAR(out.y, 2.0f, kPoseTolerance);
}

std::string load_error(const std::string& transition, int version = 2) {
  const std::string text = R"({"format":"sinew-graph","version":)" + std::to_string(version) +
                           R"(,"parameters":[{"name":"go","type":"bool"}],
    "machines":[{"name":"m","states":[{"name":"a","clip":"A"},{"name":"b","clip":"B"}],
      "transitions":[)" + transition + R"(]}],"root":{"machine":"m"}})";
  Result<GraphDesc> desc = parse_graph_json(text, "g.json");
  if (!desc.ok()) return desc.error().message;
  Result<Definition> def = compile(*desc, "g.json");
  return def.ok() ? std::string("OK") : def.error().message;
}

TEST(Inertialization, FileFieldAndItsErrors) {
  EXPECT_EQ(load_error(R"({"from":"a","to":"b","when":"go","duration":0.2,"blend":"inertialize"})"), "OK");
  EXPECT_EQ(load_error(R"({"from":"a","to":"b","when":"go","duration":0.2,"blend":"crossfade","curve":"smoothstep"})"),
            "OK");
  EXPECT_NE(load_error(R"({"from":"a","to":"b","blend":"inertialize"})", 1).find("/machines/0/transitions/0/blend"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"from":"a","to":"b","duration":0.2,"blend":"inertialize","curve":"smoothstep"})")
                .find("/machines/0/transitions/0/curve: 'curve' shapes a crossfade"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"from":"a","to":"b","duration":0.2,"blend":"inertialize","fade_source":"play"})")
                .find("/machines/0/transitions/0/fade_source"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"from":"a","to":"b","duration":0.2,"blend":"inertial"})").find("/machines/0/transitions/0/blend"),
            std::string::npos);
}

}  // namespace
}  // namespace sinew::graph::test
