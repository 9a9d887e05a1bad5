// The robot's face graph (examples/robot-face.json's structure: locomotion, a waving layer, a
// face layer on a curve mask, a blinking additive) with 50 more morph curves: a mesh of 50
// targets added to RobotExpressive, each target keyed on the walk, run and idle clips. After the
// instance is created, no frame allocates (update + evaluate, through fades and an inertialized
// punch), and the curves are the documented blend of the keys.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "count_allocations.hpp"
#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/import/asset.hpp"

namespace {

using namespace sinew;
using namespace sinew::graph;
using sinew::test::g_allocations;

constexpr int kExtraCurves = 50;

// Keys of curve m<i> on a clip: LINEAR from i/100 at 0 to 1 - i/100 at 0.9 s.
std::string keys(int i) {
  return "\"m" + std::to_string(i) + "\": {\"times\": [0, 0.9], \"values\": [" + std::to_string(i / 100.0) + ", " +
         std::to_string(1.0 - i / 100.0) + "]}";
}

std::string graph_text() {
  std::string curves;
  for (int i = 0; i < kExtraCurves; ++i) curves += (i == 0 ? "" : ", ") + keys(i);
  std::string face;
  for (int i = 0; i < kExtraCurves; ++i) face += ", \"m" + std::to_string(i) + "\": 1";
  return R"({"format": "sinew-graph", "version": 2,
    "parameters": [{"name": "speed", "type": "float"}, {"name": "angry", "type": "float"}, {"name": "punch", "type": "trigger"}],
    "clips": [{"clip": "Walking", "curves": {)" + curves + R"(}}, {"clip": "Running", "curves": {)" + curves + R"(}},
              {"clip": "Idle", "curves": {)" + curves + R"(}},
              {"clip": "Dance", "curves": {"Surprised": {"times": [0, 2.6, 2.7, 2.9, 3.3], "values": [0, 0, 1, 0, 0]}}}],
    "masks": [{"name": "upper", "branch": "Abdomen"}, {"name": "face", "curves": {"Angry": 1, "Sad": 1)" + face + R"(}},
              {"name": "blink", "curves": {"Surprised": 1}}],
    "machines": [{"name": "loco", "states": [{"name": "idle", "clip": "Idle"}, {"name": "walk", "clip": "Walking"}, {"name": "run", "clip": "Running"}],
       "transitions": [{"from": "idle", "to": "walk", "when": "speed > 0.1", "duration": 0.2},
                       {"from": "walk", "to": "run", "when": "speed > 2", "duration": 0.2},
                       {"from": "*", "to": "idle", "when": "speed <= 0.1", "duration": 0.3, "blend": "inertialize"}]},
                 {"name": "mood", "states": [{"name": "calm", "modify_curves": "calm"}, {"name": "mad", "modify_curves": "mad"}],
       "transitions": [{"from": "calm", "to": "mad", "when": "punch", "duration": 0.15}, {"from": "mad", "to": "calm", "when": "curve(\"Angry\") > 0.99", "duration": 0.4}]}],
    "modify_curves": [{"name": "calm", "input": {"clip": "Walking"}, "curves": [{"curve": "Angry", "value": "angry"}]},
                      {"name": "mad", "input": {"clip": "Running"}, "curves": [{"curve": "Angry", "value": 1}, {"curve": "m3", "op": "scale", "value": 2}]}],
    "layers": [{"name": "body", "base": {"machine": "loco"}, "layers": [{"motion": {"clip": "Wave"}, "weight": 0.7, "mask": "upper", "rotation_space": "model"}]},
               {"name": "face", "base": {"layer": "body"}, "layers": [{"motion": {"machine": "mood"}, "mask": "face"}]}],
    "additives": [{"name": "blinking", "base": {"layer": "face"}, "clip": "Dance", "mask": "blink"}],
    "root": {"additive": "blinking"}})";
}

TEST(CurvesAllocation, TheRobotsFrameWithFiftyMorphCurvesAllocatesNothing) {
  Result<Asset> loaded = import_asset(std::string(SINEW_ASSETS_DIR) + "/RobotExpressive/RobotExpressive.glb");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  Asset asset = std::move(loaded).value();
  Mesh face;  // 50 targets named m0..m49 (no geometry needed: the binding reads names and defaults)
  face.name = "Face50";
  for (int i = 0; i < kExtraCurves; ++i) face.morph_targets.push_back({"m" + std::to_string(i), {}, {}});
  face.morph_weights.assign(kExtraCurves, 0.0f);
  asset.meshes.push_back(face);
  Result<Definition> def = load_definition_from_string(graph_text(), "robot-face-50.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  Result<Binding> bound = Binding::bind(std::make_shared<const Definition>(std::move(def).value()), asset.skeleton, asset.clips, asset.meshes);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  auto binding = std::make_shared<const Binding>(std::move(bound).value());
  // Angry, Sad, m0..m49, Surprised named by the file (Surprised by the Dance keys first), plus none
  // left over: the robot's three targets are all named.
  ASSERT_EQ(binding->curve_names().size(), 3u + kExtraCurves);
  EXPECT_EQ(binding->morph_curves(asset.meshes.size() - 1).size(), static_cast<std::size_t>(kExtraCurves));

  const long before_create = g_allocations.load();
  Instance instance(binding);
  EXPECT_EQ(g_allocations.load() - before_create, 1);  // the one block
  std::vector<Transform> local(asset.skeleton.joint_count());
  const ParamIndex speed = *binding->definition().find_parameter("speed");
  const ParamIndex angry = *binding->definition().find_parameter("angry");
  const ParamIndex punch = *binding->definition().find_parameter("punch");
  const long before_frames = g_allocations.load();
  for (int frame = 0; frame < 1200; ++frame) {
    instance.set_number(speed, (frame / 120) % 4 == 3 ? 0.0 : 1.0 + ((frame / 120) % 4) * 0.8);
    instance.set_number(angry, (frame % 100) / 100.0);
    if (frame % 170 == 0) instance.fire(punch);
    instance.update(1.0 / 60.0);
    instance.evaluate(local);
  }
  EXPECT_EQ(g_allocations.load() - before_frames, 0);

  // After a reset, walking and calm: the face layer (mask weight 1 on m0..m49) gives the mood's
  // calm state, whose Walking clip node entered at the reset and is at clip time 0.5: m7 is its
  // LINEAR keys there, 0.07 + (0.5 / 0.9) (0.93 - 0.07); Angry is set to the parameter.
  instance.reset();
  instance.set_number(speed, 1.0);
  instance.set_number(angry, 0.25);
  instance.update(0.5);
  instance.evaluate(local);
  const std::uint32_t m7 = binding->find_curve("m7");
  EXPECT_NEAR(instance.curves()[m7], 0.07f + (0.5f / 0.9f) * (0.93f - 0.07f), 1e-5f);
  EXPECT_NEAR(instance.curves()[binding->find_curve("Angry")], 0.25f, 1e-6f);
}

}  // namespace
