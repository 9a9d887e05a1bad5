// Errors of masks, layers and additives: each names the file, the JSON pointer and what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "layer_rig.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::graph::test {
namespace {

// A valid graph; each case replaces one piece of it.
std::string graph(const std::string& masks, const std::string& layers, const std::string& additives,
                  const std::string& root = R"({"additive": "nod"})", int version = 2) {
  return R"({"format": "sinew-graph", "version": )" + std::to_string(version) + R"(,
    "parameters": [{"name": "wave", "type": "float"}, {"name": "on", "type": "bool"}],
    "masks": )" + masks + R"(, "layers": )" + layers + R"(, "additives": )" + additives + R"(,
    "root": )" + root + "}";
}
const std::string kMasks = R"([{"name": "upper", "branch": "chest", "blend_depth": 1}])";
const std::string kLayers =
    R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"motion": {"clip": "Wave"}, "weight": "wave", "mask": "upper"}]}])";
const std::string kAdditives = R"([{"name": "nod", "base": {"layer": "ww"}, "clip": "Nod", "weight": 1.5}])";

// The error of loading and binding `text` ("" when it loads and binds).
std::string error_of(const std::string& text) {
  Result<Definition> def = load_definition_from_string(text, "g.json");
  if (!def.ok()) return def.error().message;
  static const Rig rig = make_body_rig();
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  Result<Binding> binding = Binding::bind(shared, rig.skeleton, rig.clips);
  return binding.ok() ? "" : binding.error().message;
}

TEST(LayerErrors, TheValidGraphLoads) { EXPECT_EQ(error_of(graph(kMasks, kLayers, kAdditives)), ""); }

TEST(LayerErrors, EachNamesThePointerAndTheProblem) {
  const struct {
    std::string text;
    std::string message;
  } cases[] = {
      {graph(R"([{"name": "upper", "branch": "chst"}])", kLayers, kAdditives),
       "g.json: /masks/0/branch: the skeleton has no joint 'chst'"},
      {graph(R"([{"name": "upper", "joints": [{"joint": "head"}, {"joint": "tail", "weight": 0.5}]}])", kLayers, kAdditives),
       "g.json: /masks/0/joints/1/joint: the skeleton has no joint 'tail'"},
      {graph(kMasks,
             R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"motion": {"clip": "Wave"}, "mask": {"branch": "neck"}}]}])",
             kAdditives),
       "g.json: /layers/0/layers/0/mask/branch: the skeleton has no joint 'neck'"},
      {graph(kMasks, R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"motion": {"clip": "Wave"}, "mask": "lower"}]}])",
             kAdditives),
       "g.json: /layers/0/layers/0/mask: unknown mask 'lower'"},
      {graph(kMasks, R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"motion": {"clip": "Wave"}, "weight": "on"}]}])",
             kAdditives),
       "g.json: /layers/0/layers/0/weight: type mismatch: layer weight parameter 'on' must be float or int"},
      {graph(kMasks, R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"motion": {"clip": "Wave"}, "weight": "speed"}]}])",
             kAdditives),
       "g.json: /layers/0/layers/0/weight: unknown parameter 'speed'"},
      {graph(kMasks, R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"motion": {"clip": "Wave"}, "weight": true}]}])",
             kAdditives),
       "g.json: /layers/0/layers/0/weight: expected a number or a parameter name, got a boolean"},
      {graph(kMasks, R"([{"name": "ww", "base": {"additive": "nod"}, "layers": [{"motion": {"clip": "Wave"}}]}])", kAdditives),
       "g.json: /additives/0/base/layer: sub-graph cycle: layer 'ww' contains itself ('ww' -> 'nod' -> 'ww')"},
      {graph(kMasks, R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": []}])", kAdditives),
       "g.json: /layers/0/layers: a layer node needs at least one layer"},
      {graph(R"([{"name": "upper", "branch": "chest", "blend_depth": -1}])", kLayers, kAdditives),
       "g.json: /masks/0/blend_depth: blend depth must be a whole number >= 0"},
      {graph(R"([{"name": "upper", "joints": [{"joint": "head", "weight": 1.5}]}])", kLayers, kAdditives),
       "g.json: /masks/0/joints/0/weight: mask weight must be a number in [0, 1]"},
      {graph(R"([{"name": "upper", "joints": [{"joint": "head"}, {"joint": "head"}]}])", kLayers, kAdditives),
       "g.json: /masks/0/joints/1/joint: joint 'head' listed twice"},
      {graph(R"([{"name": "upper"}])", kLayers, kAdditives), "g.json: /masks/0: a mask needs a 'branch', 'joints', 'curves' or more of them"},
      {graph(R"([{"name": "upper", "branch": "chest"}, {"name": "upper", "branch": "head"}])", kLayers, kAdditives),
       "g.json: /masks/1/name: duplicate mask 'upper'"},
      {graph(kMasks, kLayers, R"([{"name": "nod", "base": {"layer": "ww"}, "clip": "Nop"}])"),
       "g.json: /additives/0/clip: unknown clip 'Nop'"},
      {graph(kMasks, kLayers, R"([{"name": "nod", "base": {"layer": "ww"}, "clip": "Nod", "reference": {"clip": "Reff"}}])"),
       "g.json: /additives/0/reference/clip: unknown clip 'Reff'"},
      {graph(kMasks, kLayers, R"([{"name": "nod", "base": {"layer": "ww"}, "clip": "Nod", "reference": {"clip": "Ref", "time": 2}}])"),
       "g.json: /additives/0/reference/time: 2.000000 s is after the end of clip 'Ref' (1.000000 s)"},
      {graph(kMasks, kLayers, R"([{"name": "nod", "base": {"layer": "ww"}, "clip": "Nod", "reference": "last_frame"}])"),
       "g.json: /additives/0/reference: unknown value 'last_frame' (expected 'first_frame', 'rest')"},
      {graph(kMasks, kLayers, R"([{"name": "nod", "base": {"layer": "wv"}, "clip": "Nod"}])"),
       "g.json: /additives/0/base/layer: unknown layer 'wv'"},
      {graph(kMasks, kLayers, R"([{"name": "nod", "base": {"layer": "ww"}}])"),
       "g.json: /additives/0: missing key 'clip' (an additive plays a clip)"},
      {graph(kMasks, kLayers, R"([{"name": "nod", "base": {"layer": "ww"}, "clip": "Nod", "rotation_space": "world"}])"),
       "g.json: /additives/0/rotation_space: unknown value 'world' (expected 'local', 'model')"},
      {graph(kMasks, R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"motion": {"clip": "Wave"}, "rotation_space": "mesh"}]}])",
             kAdditives),
       "g.json: /layers/0/layers/0/rotation_space: unknown value 'mesh' (expected 'local', 'model')"},
      {graph(kMasks, R"([{"name": "ww", "base": {"clip": "Walk"}, "layers": [{"clip": "Wave"}]}])", kAdditives),
       "g.json: /layers/0/layers/0/clip: unknown key 'clip'"},
      {graph(kMasks, kLayers, kAdditives, R"({"additive": "nod"})", 1), "g.json: /masks: 'masks' needs \"version\": 2"},
      {R"({"format": "sinew-graph", "version": 1, "root": {"layer": "ww"}})", "g.json: /root/layer: layers need \"version\": 2"},
  };
  for (const auto& c : cases) {
    const std::string error = error_of(c.text);
    EXPECT_NE(error.find(c.message), std::string::npos) << "expected: " << c.message << "\n     got: " << error;
  }
}

TEST(LayerErrors, CyclesThroughLayersAreErrorsEvenWhenUnused) {
  GraphBuilder g;
  add_layer(g.layer("a", layer_motion("b")), clip_motion("Wave"));
  add_layer(g.layer("b", clip_motion("Walk")), layer_motion("a"));
  g.root(clip_motion("Walk"));
  Result<Definition> def = compile(g.desc(), "code");
  ASSERT_FALSE(def.ok());
  EXPECT_NE(def.error().message.find("sub-graph cycle: layer 'a' contains itself ('a' -> 'b' -> 'a')"), std::string::npos)
      << def.error().message;
}

}  // namespace
}  // namespace sinew::graph::test
