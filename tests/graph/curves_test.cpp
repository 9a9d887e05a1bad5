// Curves through the graph (docs/graph-format.md, "Curves"): AnimatedMorphCube's morph weights
// against the documented LINEAR rule computed here from its keys, authored STEP / LINEAR /
// CUBICSPLINE keys, the weighted sum of a blend (a curve one input lacks takes its default),
// additive (base + w (clip - reference)), layers with a mask's curve weights, a mirror's swap,
// modify_curves, inertialized switches, curve("x") in conditions, and the errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/graph/nodes/modify_curves.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/skeleton.hpp"


namespace {

using namespace sinew;
using namespace sinew::graph;

constexpr float kTol = 1e-6f;

Skeleton one_joint() { return std::move(Skeleton::create({kNoJoint}, {"toe"}, {Transform{}})).value(); }

Clip still_clip(const std::string& name, float duration_s) {
  ClipBuilder builder(name);
  const std::vector<float> times{0.0f, duration_s};
  const std::vector<glm::vec3> values{{0, 0, 0}, {0, 0, 0}};
  builder.add_translation(0, Interpolation::kLinear, times, values);
  return std::move(std::move(builder).build(1)).value();
}

struct Rig {
  Skeleton skeleton = one_joint();
  std::vector<Clip> clips;
  std::vector<Mesh> meshes;
  Rig() {
    clips.push_back(still_clip("A", 1.0f));
    clips.push_back(still_clip("B", 1.0f));
  }
};

Result<Binding> bind_text(const std::string& text, const Rig& rig) {
  Result<Definition> def = load_definition_from_string(text, "curves.json");
  if (!def.ok()) return def.error();
  return Binding::bind(std::make_shared<const Definition>(std::move(def).value()), rig.skeleton, rig.clips, rig.meshes);
}

std::shared_ptr<const Binding> bind_ok(const std::string& text, const Rig& rig) {
  Result<Binding> b = bind_text(text, rig);
  EXPECT_TRUE(b.ok()) << b.error().message;
  if (!b.ok()) return nullptr;
  return std::make_shared<const Binding>(std::move(b).value());
}

float curve(const Instance& instance, const std::string& name) {
  const std::uint32_t k = instance.binding().find_curve(name);
  EXPECT_NE(k, kNoCurve) << name;
  return k == kNoCurve ? NAN : instance.curves()[k];
}

// A: "smile" LINEAR 0 -> 1 over [0, 1], "blink" STEP 0 then 1 from 0.5. B: "smile" CUBICSPLINE
// from 1 (out-tangent 0) to 0 (in-tangent -2) over [0, 1]; no "blink".
const char* kClips = R"("clips": [
      {"clip": "A", "curves": {"smile": {"times": [0, 1], "values": [0, 1]},
                               "blink": {"interpolation": "STEP", "times": [0, 0.5], "values": [0, 1]}}},
      {"clip": "B", "curves": {"smile": {"interpolation": "CUBICSPLINE", "times": [0, 1], "values": [0, 1, 0, -2, 0, 0]}}}])";

std::string graph(const std::string& rest) {
  return std::string(R"({"format": "sinew-graph", "version": 2, )") + kClips + ", " + rest + "}";
}

// Hermite of B's smile at s in [0, 1] (dt = 1): p0 = 1, m0 = 0, p1 = 0, m1 = -2.
float b_smile(float s) {
  const float s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * 1.0f + (s3 - s2) * -2.0f;
}

TEST(Curves, AuthoredKeysFollowTheirInterpolation) {
  Rig rig;
  auto b = bind_ok(graph(R"("root": {"clip": "B"})"), rig);
  ASSERT_TRUE(b);
  // A clip's curves are read by name (JSON objects sorted): A's blink, A's smile.
  ASSERT_EQ(b->curve_names().size(), 2u);
  EXPECT_EQ(b->curve_names()[0], "blink");
  EXPECT_EQ(b->curve_names()[1], "smile");
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.25);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), b_smile(0.25f), kTol);
  EXPECT_NEAR(curve(instance, "smile"), 0.9375f, kTol);  // (2/64 - 3/16 + 1) + (1/64 - 1/16)(-2)
  EXPECT_EQ(curve(instance, "blink"), 0.0f);  // B lacks it: its default
}

// A blend's curves are the weighted sum: (1 - w) A + w B, and B's missing "blink" counts as 0.
TEST(Curves, ABlendIsTheWeightedSumAndAMissingCurveCountsAsItsDefault) {
  Rig rig;
  auto b = bind_ok(graph(R"("parameters": [{"name": "w", "type": "float", "default": 0.3}],
      "blends": [{"name": "ab", "parameter": "w", "range": [0, 1], "from": {"clip": "A"}, "to": {"clip": "B"}}],
      "root": {"blend": "ab"})"), rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.6);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), 0.7f * 0.6f + 0.3f * b_smile(0.6f), kTol);
  EXPECT_NEAR(curve(instance, "blink"), 0.7f * 1.0f, kTol);
  instance.update(0.1);  // t = 0.7 (both loop from 0)
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), 0.7f * 0.7f + 0.3f * b_smile(0.7f), kTol);
}

// base + w (clip(t) - clip(0)): A's smile over B's at weight 2.
TEST(Curves, AnAdditiveAddsItsWeightTimesTheClipMinusTheReference) {
  Rig rig;
  auto b = bind_ok(graph(R"("additives": [{"name": "add", "base": {"clip": "B"}, "clip": "A", "weight": 2}],
      "root": {"additive": "add"})"), rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.4);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), b_smile(0.4f) + 2.0f * (0.4f - 0.0f), kTol);
  instance.update(0.2);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "blink"), 0.0f + 2.0f * (1.0f - 0.0f), kTol);
}

// A layer blends each curve by its weight times the mask's curve weight; a mask that does not
// name a curve leaves the base's value.
TEST(Curves, ALayersMaskNamesCurvesWithWeights) {
  Rig rig;
  auto b = bind_ok(graph(R"("parameters": [{"name": "w", "type": "float", "default": 0.8}],
      "masks": [{"name": "face", "curves": {"smile": 0.5}}],
      "layers": [{"name": "l", "base": {"clip": "B"}, "layers": [{"motion": {"clip": "A"}, "weight": "w", "mask": "face"}]},
                 {"name": "all", "base": {"clip": "B"}, "layers": [{"motion": {"clip": "A"}, "weight": "w"}]}],
      "root": {"layer": "l"})"), rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.6);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), (1.0f - 0.4f) * b_smile(0.6f) + 0.4f * 0.6f, kTol);
  EXPECT_EQ(curve(instance, "blink"), 0.0f);  // not in the mask: B's (its default)
}

TEST(Curves, ALayerWithoutAMaskBlendsEveryCurve) {
  Rig rig;
  auto b = bind_ok(graph(R"("parameters": [{"name": "w", "type": "float", "default": 0.8}],
      "layers": [{"name": "all", "base": {"clip": "B"}, "layers": [{"motion": {"clip": "A"}, "weight": "w"}]}],
      "root": {"layer": "all"})"), rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.6);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), 0.2f * b_smile(0.6f) + 0.8f * 0.6f, kTol);
  EXPECT_NEAR(curve(instance, "blink"), 0.8f, kTol);
}

// set / add / scale / remap, each v + w (r - v).
TEST(Curves, ModifyCurvesSetsAddsScalesAndRemaps) {
  Rig rig;
  auto b = bind_ok(graph(R"("parameters": [{"name": "angry", "type": "float", "default": 0.9}, {"name": "k", "type": "float", "default": 0.5}],
      "modify_curves": [{"name": "m", "input": {"clip": "A"}, "curves": [
        {"curve": "angry", "op": "set", "value": "angry", "weight": "k"},
        {"curve": "smile", "op": "scale", "value": 3},
        {"curve": "blink", "op": "remap", "from": [0, 2], "to": [1, 0]},
        {"curve": "smile", "op": "add", "value": -0.1, "weight": 0.5}]}],
      "root": {"modify_curves": "m"})"), rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.6);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "angry"), 0.0f + 0.5f * (0.9f - 0.0f), kTol);
  EXPECT_NEAR(curve(instance, "smile"), 3.0f * 0.6f - 0.05f, kTol);
  EXPECT_NEAR(curve(instance, "blink"), 0.5f, kTol);  // v = 1: (1 - 0) / 2 = 0.5 of the way from 1 to 0
}

// A mirror moves each curve to the curve whose name mirrors it (joint name rules).
TEST(Curves, AMirrorSwapsCurvesWhoseNamesMirror) {
  Rig rig;
  auto b = bind_ok(R"({"format": "sinew-graph", "version": 2,
      "clips": [{"clip": "A", "curves": {"brow_L": {"times": [0], "values": [0.25]}, "brow_R": {"times": [0], "values": [0.75]},
                                         "jaw": {"times": [0], "values": [0.5]}}}],
      "mirrors": [{"name": "m", "input": {"clip": "A"}}], "root": {"mirror": "m"}})", rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.1);
  instance.evaluate(pose);
  EXPECT_EQ(curve(instance, "brow_L"), 0.75f);
  EXPECT_EQ(curve(instance, "brow_R"), 0.25f);
  EXPECT_EQ(curve(instance, "jaw"), 0.5f);
}

// curve("x") reads the last output: the machine leaves A once its blink has reached 1.
TEST(Curves, ConditionsReadTheLastOutputsCurves) {
  Rig rig;
  auto b = bind_ok(graph(R"("machines": [{"name": "m", "states": [{"name": "a", "clip": "A"}, {"name": "b", "clip": "B"}],
      "transitions": [{"from": "a", "to": "b", "when": "curve(\"blink\") > 0.5 && curve(\"smile\") >= 0.5"}]}],
      "root": {"machine": "m"})"), rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.55);
  EXPECT_EQ(instance.machine(0).current, 0u);  // no evaluate yet: the curves are their defaults
  instance.evaluate(pose);
  instance.update(0.01);
  EXPECT_EQ(instance.machine(0).current, 1u);
}

// Inertialized: the output's curve is continuous at the switch (the source's value) and is the
// target's from the duration on.
TEST(Curves, AnInertializedSwitchDecaysEachCurvesOffset) {
  Rig rig;
  auto b = bind_ok(graph(R"("parameters": [{"name": "go", "type": "bool"}],
      "machines": [{"name": "m", "states": [{"name": "a", "clip": "A"}, {"name": "b", "clip": "B"}],
      "transitions": [{"from": "a", "to": "b", "when": "go", "duration": 0.2, "blend": "inertialize"}]}],
      "root": {"machine": "m"})"), rig);
  ASSERT_TRUE(b);
  Instance instance(b);
  std::vector<Transform> pose(1);
  instance.update(0.5);
  instance.evaluate(pose);
  const float before = curve(instance, "smile");  // A at 0.5
  EXPECT_NEAR(before, 0.5f, kTol);
  instance.set_bool(*b->definition().find_parameter("go"), true);
  instance.update(0.0);  // switches: B entered at 0 (smile 1), offset 0.5 - 1
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), before, 1e-5f);
  instance.update(0.2);
  instance.evaluate(pose);
  EXPECT_NEAR(curve(instance, "smile"), b_smile(0.2f), kTol);
}

std::string load_error(const std::string& text, const Rig& rig) {
  Result<Binding> b = bind_text(text, rig);
  return b.ok() ? std::string("(no error)") : b.error().message;
}

TEST(Curves, ErrorsNameTheFileAndThePointer) {
  Rig rig;
  EXPECT_EQ(load_error(R"({"format": "sinew-graph", "version": 2, "masks": [{"name": "f", "curves": {"Angyr": 1}}],
      "layers": [{"name": "l", "base": {"clip": "A"}, "layers": [{"motion": {"clip": "B"}, "mask": "f"}]}], "root": {"layer": "l"}})", rig),
            "curves.json: /masks/0/curves/Angyr: unknown curve 'Angyr' (no contact foot, authored curve, modify_curves node or "
            "morph target of the asset gives it)");
  EXPECT_EQ(load_error(R"({"format": "sinew-graph", "version": 2,
      "clips": [{"clip": "A", "curves": {"x": {"times": [0, 0], "values": [0, 1]}}}], "root": {"clip": "A"}})", rig),
            "curves.json: /clips/0/curves/x/times/1: key times must increase strictly");
  EXPECT_EQ(load_error(R"({"format": "sinew-graph", "version": 2,
      "clips": [{"clip": "A", "curves": {"x": {"interpolation": "CUBICSPLINE", "times": [0, 1], "values": [0, 1]}}}], "root": {"clip": "A"}})", rig),
            "curves.json: /clips/0/curves/x/values: 2 keys need 6 values (in-tangent, value, out-tangent per key), got 2");
  EXPECT_EQ(load_error(R"({"format": "sinew-graph", "version": 2,
      "clips": [{"clip": "A", "curves": {"x": {"times": [0, 2], "values": [0, 1]}}}], "root": {"clip": "A"}})", rig),
            "curves.json: /clips/0/curves/x/times: the last key is at 2.000000 s, past the end of clip 'A' (1.000000 s)");
  EXPECT_EQ(load_error(R"({"format": "sinew-graph", "version": 2, "machines": [{"name": "m", "states": [{"name": "a", "clip": "A"}],
      "transitions": [{"from": "a", "to": "a", "when": "curve(smile) > 1"}]}], "root": {"machine": "m"}})", rig),
            "curves.json: /machines/0/transitions/0/when: column 7: expected a quoted curve name: curve(\"name\")");
}

// AnimatedMorphCube: its two targets, unnamed in the file, are curves "Cube#0" and "Cube#1";
// played by a clip node their values are the LINEAR rule on the clip's keys, computed here.
TEST(Curves, AnimatedMorphCubesWeightsAreTheLinearRuleOnItsKeys) {
  Result<Asset> loaded = import_asset(std::string(SINEW_ASSETS_DIR) + "/AnimatedMorphCube/AnimatedMorphCube.glb");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Asset asset = std::move(loaded).value();
  Result<Definition> def = load_definition_from_string(R"({"format": "sinew-graph", "version": 2,
      "parameters": [{"name": "w", "type": "float", "default": 0.25}],
      "additives": [{"name": "add", "base": {"clip": "Square"}, "clip": "Square", "start_time": 1.0, "weight": "w"}],
      "root": {"additive": "add"}})", "cube.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset.skeleton, asset.clips, asset.meshes);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  auto b = std::make_shared<const Binding>(std::move(bound).value());
  ASSERT_EQ(b->curve_names().size(), 2u);
  EXPECT_EQ(b->curve_names()[0], "Cube#0");
  EXPECT_EQ(b->curve_names()[1], "Cube#1");
  const Clip& clip = asset.clips[0];
  const WeightsTrack& track = clip.weights_tracks()[0];
  const float* times = clip.times().data() + track.times_offset;
  const float* values = clip.weight_values().data() + track.values_offset;
  const auto linear = [&](float t, std::uint32_t c) {
    std::uint32_t k = 0;
    while (k + 1 < track.key_count && times[k + 1] <= t) ++k;
    if (k + 1 >= track.key_count) return values[k * 2 + c];
    const float s = (t - times[k]) / (times[k + 1] - times[k]);
    return values[k * 2 + c] + s * (values[(k + 1) * 2 + c] - values[k * 2 + c]);
  };
  Instance instance(b);
  std::vector<Transform> pose(1);
  std::vector<float> mesh_weights(2);
  const std::uint32_t k = b->find_curve("Cube#1");
  for (const double t : {0.4, 1.3, 2.05, 3.6}) {
    instance.reset();
    instance.update(t);
    instance.evaluate(pose);
    // The additive's clip started at 1 s and loops over the clip's duration.
    const auto tb = static_cast<float>(t), ta = static_cast<float>(std::fmod(t + 1.0, static_cast<double>(clip.duration_s())));
    for (std::uint32_t c = 0; c < 2; ++c) {
      // base(t) + w (clip(t + 1) - clip(0)), the clip's first key being its reference.
      const float expected = linear(tb, c) + 0.25f * (linear(ta, c) - linear(0.0f, c));
      EXPECT_NEAR(instance.curves()[c], expected, 1e-5f) << "t " << t << " target " << c;
    }
    // The mesh's weights come from the curves, target by target.
    b->morph_weights(0, instance.curves(), mesh_weights);
    EXPECT_EQ(mesh_weights[1], instance.curves()[k]);
    // And a clip node alone gives what the runtime gives the clip.
    std::vector<float> runtime(2);
    morph_weights_at(asset.meshes[0], clip, tb, runtime);
    EXPECT_NEAR(linear(tb, 1), runtime[1], 1e-6f);
  }
}

}  // namespace

namespace {

// examples/robot-face.json: driving the face (parameters, the punch trigger, blinking) changes
// the face curves and leaves every joint of the body bit-identical (its masks name curves only).
TEST(Curves, TheRobotsFaceLayerLeavesTheBodyUnchanged) {
  Result<Asset> loaded = import_asset(std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Asset asset = std::move(loaded).value();
  Result<Definition> def = load_definition(std::string(SINEW_ASSETS_DIR) + "/../examples/robot-face.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset.skeleton, asset.clips, asset.meshes);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  auto b = std::make_shared<const Binding>(std::move(bound).value());
  Instance driven(b), still(b);
  const Definition& d = b->definition();
  still.set_number(*d.find_parameter("blink"), 0.0);
  std::vector<Transform> a(asset.skeleton.joint_count()), c(asset.skeleton.joint_count());
  int face_frames = 0;
  for (int frame = 0; frame < 400; ++frame) {
    const double t = frame / 60.0;
    driven.set_number(*d.find_parameter("angry"), 0.5 + 0.5 * std::sin(t));
    driven.set_number(*d.find_parameter("sad"), t > 3.0 ? 1.0 : 0.0);
    if (frame % 90 == 0) driven.fire(*d.find_parameter("punch"));
    driven.update(1.0 / 60.0);
    still.update(1.0 / 60.0);
    driven.evaluate(a);
    still.evaluate(c);
    for (std::size_t j = 0; j < a.size(); ++j) {
      ASSERT_EQ(a[j].translation, c[j].translation) << "frame " << frame << " joint " << j;
      ASSERT_EQ(a[j].rotation, c[j].rotation) << "frame " << frame << " joint " << j;
      ASSERT_EQ(a[j].scale, c[j].scale) << "frame " << frame << " joint " << j;
    }
    if (driven.curves()[b->find_curve("Angry")] != still.curves()[b->find_curve("Angry")]) ++face_frames;
  }
  EXPECT_GT(face_frames, 300);
}

}  // namespace
