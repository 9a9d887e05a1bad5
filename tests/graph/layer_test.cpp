// Layer nodes and bone masks (docs/graph-format.md, "Layers", "Bone masks"): masked joints take
// the layer's pose, the others keep the base's; blend-depth falloff; model-space rotation blend;
// weights from parameters, clamped; root motion and clip weights through layers.
#include <gtest/gtest.h>

#include <vector>

#include "layer_rig.hpp"
#include "sinew/graph/load.hpp"

namespace sinew::graph::test {
namespace {

constexpr float kExact = 0.0f;
constexpr float kRounding = 1e-6f;  // one nlerp / normalize at weight 1

void expect_joint(const Transform& got, const Transform& want, float tolerance, const char* what, std::size_t j) {
  SCOPED_TRACE(std::string(what) + " joint " + std::to_string(j));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got.translation[c], want.translation[c], tolerance);
    EXPECT_NEAR(got.scale[c], want.scale[c], tolerance);
  }
  EXPECT_TRUE(same_rotation(got.rotation, want.rotation, tolerance))
      << got.rotation.w << " " << got.rotation.x << " " << got.rotation.y << " " << got.rotation.z << " vs "
      << want.rotation.w << " " << want.rotation.x << " " << want.rotation.y << " " << want.rotation.z;
}

// Walk with Wave over it, weight from parameter "wave", through mask `mask`.
GraphBuilder walk_wave(MaskRefDesc mask, LayerSpace space = LayerSpace::kLocal, double wave = 1.0) {
  GraphBuilder g;
  g.parameter("wave", ParamType::kFloat, wave);
  add_layer(g.layer("walk_wave", clip_motion("Walk")), clip_motion("Wave"), weight_parameter("wave"), space).mask =
      std::move(mask);
  g.root(layer_motion("walk_wave"));
  return g;
}

TEST(LayerNode, MaskedJointsTakeTheLayerAndTheOthersKeepTheBase) {
  const Rig rig = make_body_rig();
  GraphBuilder g = walk_wave(named_mask("upper"));
  g.mask("upper", "chest");
  const auto binding = bind_or_die(g.desc(), rig);
  const auto mask = binding->mask_weights(0);
  EXPECT_EQ(std::vector<float>(mask.begin(), mask.end()), (std::vector<float>{0, 0, 1, 1, 1, 0}));
  const auto pose = pose_after(binding, 0.4);
  const auto walk = clip_pose(rig, "Walk", 0.4f);
  const auto wave = clip_pose(rig, "Wave", 0.4f);
  for (const JointIndex j : {kHips, kSpine, kLeg}) expect_joint(pose[j], walk[j], kExact, "base", j);
  for (const JointIndex j : {kChest, kHead, kArm}) expect_joint(pose[j], wave[j], kRounding, "layer", j);
  // The walk's leg moved (20 deg at 0.4 s) and the wave's leg (50 deg) did not get in.
  EXPECT_TRUE(same_rotation(pose[kLeg].rotation, about_x(16.0f), 1e-6f));
}

TEST(LayerNode, BlendDepthRampsTheWeightBelowTheBranchRoot) {
  const Rig rig = make_body_rig();
  GraphBuilder g = walk_wave(named_mask("soft"));
  g.mask("soft", "spine", 2);
  const auto binding = bind_or_die(g.desc(), rig);
  const auto mask = binding->mask_weights(0);
  // w = min(1, (k + 1) / (D + 1)) with k levels below spine, D = 2.
  EXPECT_FLOAT_EQ(mask[kHips], 0.0f);
  EXPECT_FLOAT_EQ(mask[kSpine], 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(mask[kChest], 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(mask[kHead], 1.0f);
  EXPECT_FLOAT_EQ(mask[kArm], 1.0f);
  EXPECT_FLOAT_EQ(mask[kLeg], 0.0f);
  // The spine: nlerp(30 deg x, -20 deg z, 1/3), by hand.
  const auto pose = pose_after(binding, 0.25);
  const glm::quat a = about_x(30), b = about_z(-20);
  const glm::quat want = glm::normalize(a * (2.0f / 3.0f) + b * (1.0f / 3.0f));
  EXPECT_TRUE(same_rotation(pose[kSpine].rotation, want, 1e-6f));
  const glm::quat chest = glm::normalize(glm::quat(1, 0, 0, 0) * (1.0f / 3.0f) + about_z(10) * (2.0f / 3.0f));
  EXPECT_TRUE(same_rotation(pose[kChest].rotation, chest, 1e-6f));
}

TEST(LayerNode, ListedJointsOverrideTheBranch) {
  const Rig rig = make_body_rig();
  MaskDesc mask;
  mask.branch = "chest";
  mask.joints = {{"head", 0.0}, {"leg", 0.5}};
  const auto binding = bind_or_die(walk_wave(inline_mask(mask)).desc(), rig);
  const auto w = binding->mask_weights(0);
  EXPECT_EQ(std::vector<float>(w.begin(), w.end()), (std::vector<float>{0, 0, 1, 0, 1, 0.5f}));
  // A list alone: unlisted joints 0.
  MaskDesc list;
  list.joints = {{"arm", 0.25}};
  const auto only = bind_or_die(walk_wave(inline_mask(list)).desc(), rig);
  const auto wl = only->mask_weights(0);
  EXPECT_EQ(std::vector<float>(wl.begin(), wl.end()), (std::vector<float>{0, 0, 0, 0, 0.25f, 0}));
  const auto pose = pose_after(only, 0.5);
  // arm: nlerp(identity, 45 deg z, 0.25).
  const glm::quat want = glm::normalize(glm::quat(1, 0, 0, 0) * 0.75f + about_z(45) * 0.25f);
  EXPECT_TRUE(same_rotation(pose[kArm].rotation, want, 1e-6f));
  expect_joint(pose[kHead], clip_pose(rig, "Walk", 0.5f)[kHead], kExact, "base", kHead);
}

TEST(LayerNode, ModelSpaceKeepsTheLayersOrientationWhileTheSpineBelowMoves) {
  const Rig rig = make_body_rig();
  GraphBuilder g = walk_wave(named_mask("upper"), LayerSpace::kModel);
  g.mask("upper", "chest");
  const auto model_pose = pose_after(bind_or_die(g.desc(), rig), 0.4);
  GraphBuilder local = walk_wave(named_mask("upper"), LayerSpace::kLocal);
  local.mask("upper", "chest");
  const auto local_pose = pose_after(bind_or_die(local.desc(), rig), 0.4);
  const auto walk = clip_pose(rig, "Walk", 0.4f);
  const auto wave = clip_pose(rig, "Wave", 0.4f);
  const auto wave_model = model_rotations(rig, wave);
  const auto got_model = model_rotations(rig, model_pose);
  const auto got_local = model_rotations(rig, local_pose);
  // The spine is the walk's (30 deg x), unlike the wave's (-20 deg z).
  expect_joint(model_pose[kSpine], walk[kSpine], kExact, "base", kSpine);
  for (const JointIndex j : {kChest, kHead, kArm}) {
    EXPECT_TRUE(same_rotation(got_model[j], wave_model[j], 1e-6f)) << "model-space joint " << j;
  }
  // By hand: chest local = (30 deg x)^-1 * (-20 deg z * 10 deg z).
  EXPECT_TRUE(same_rotation(model_pose[kChest].rotation, glm::inverse(about_x(30)) * about_z(-10), 1e-6f));
  // Local space: the chest keeps its local rotation, so its model rotation follows the walk's spine.
  EXPECT_TRUE(same_rotation(got_local[kChest], about_x(30) * about_z(10), 1e-6f));
  EXPECT_FALSE(same_rotation(got_local[kChest], wave_model[kChest], 1e-3f));
}

TEST(LayerNode, WeightsAreClampedAndZeroLeavesTheBase) {
  const Rig rig = make_body_rig();
  GraphBuilder g = walk_wave(named_mask("upper"), LayerSpace::kLocal, 0.5);
  g.mask("upper", "chest");
  const auto binding = bind_or_die(g.desc(), rig);
  Instance instance(binding);
  std::vector<Transform> pose(kBodyJoints);
  instance.update(0.5);
  instance.evaluate(pose);
  EXPECT_FLOAT_EQ(instance.layer_weight(0), 0.5f);
  EXPECT_TRUE(same_rotation(pose[kArm].rotation, glm::normalize(glm::quat(1, 0, 0, 0) * 0.5f + about_z(45) * 0.5f), 1e-6f));
  const auto walk = clip_pose(rig, "Walk", 0.5f);
  const auto wave = clip_pose(rig, "Wave", 0.5f);
  instance.set_number(0, 3.0);  // clamped to 1
  EXPECT_FLOAT_EQ(instance.layer_weight(0), 1.0f);
  instance.evaluate(pose);
  expect_joint(pose[kArm], wave[kArm], kRounding, "weight 3", kArm);
  instance.set_number(0, -2.0);  // clamped to 0
  instance.evaluate(pose);
  for (std::size_t j = 0; j < kBodyJoints; ++j) expect_joint(pose[j], walk[j], kExact, "weight -2", j);
}

TEST(LayerNode, LayersApplyInOrderOverTheResultSoFar) {
  const Rig rig = make_body_rig();
  GraphBuilder g;
  LayerDesc& l = g.layer("two", clip_motion("Walk"));
  add_layer(l, clip_motion("Wave"), weight_value(1.0)).mask = named_mask("arm");
  add_layer(l, clip_motion("Nod"), weight_value(0.5)).mask = named_mask("arm");
  g.mask("arm", "arm");
  g.root(layer_motion("two"));
  const auto pose = pose_after(bind_or_die(g.desc(), rig), 0.5);
  // arm: Wave's 45 deg z, then halfway to Nod's arm (rest rotation, scale (1.5, 1, 1)).
  const glm::quat want = glm::normalize(about_z(45) * 0.5f + glm::quat(1, 0, 0, 0) * 0.5f);
  EXPECT_TRUE(same_rotation(pose[kArm].rotation, want, 1e-6f));
  EXPECT_NEAR(pose[kArm].scale.x, 1.0f + 0.5f * 0.5f, 1e-6f);
}

TEST(LayerNode, RootMotionComesFromTheBaseUnlessALayerTakesIt) {
  Rig rig = make_body_rig();
  {
    ClipBuilder b("Run");  // hips 3 m per second along +Z
    move(b, kHips, {0, 0, 0}, {0, 0, 3});
    rig.clips.push_back(built(std::move(b)));
  }
  const auto total = [&](bool layer_root_motion, MaskRefDesc mask, double weight, const char* sync_group = "") {
    GraphBuilder g;
    g.clip_settings("Walk").root_motion = RootMotionMode::kExtract;
    g.clip_settings("Run").root_motion = RootMotionMode::kExtract;
    g.mask("upper", "chest");
    MotionDesc run = clip_motion("Run");
    run.sync_group = sync_group;  // a group member adds its root motion after the tree's update
    LayerEntryDesc& e = add_layer(g.layer("l", clip_motion("Walk")), run, weight_value(weight));
    e.root_motion = layer_root_motion;
    e.mask = std::move(mask);
    g.root(layer_motion("l"));
    Instance instance(bind_or_die(g.desc(), rig));
    instance.update(0.2);
    return instance.root_motion().translation.z;
  };
  EXPECT_NEAR(total(false, {}, 0.25), 0.2f, 1e-6f);  // the base's only
  EXPECT_NEAR(total(true, {}, 0.25), 0.75f * 0.2f + 0.25f * 0.6f, 1e-6f);
  EXPECT_NEAR(total(true, {}, 1.0), 0.6f, 1e-6f);
  // The mask's weight at the layer root joint (hips) scales it: a branch from the chest takes none.
  EXPECT_NEAR(total(true, named_mask("upper"), 1.0), 0.2f, 1e-6f);
  MaskDesc half;
  half.joints = {{"hips", 0.5}};
  EXPECT_NEAR(total(true, inline_mask(half), 0.5), 0.75f * 0.2f + 0.25f * 0.6f, 1e-6f);
  EXPECT_NEAR(total(true, {}, 0.25, "run"), 0.75f * 0.2f + 0.25f * 0.6f, 1e-6f);
  EXPECT_NEAR(total(false, {}, 0.25, "run"), 0.2f, 1e-6f);
}

TEST(LayerNode, ClipWeightsCountTheBaseWholeAndEachLayerByItsWeight) {
  const Rig rig = make_body_rig();
  GraphBuilder g = walk_wave(named_mask("upper"), LayerSpace::kLocal, 0.3);
  g.mask("upper", "chest");
  Instance instance(bind_or_die(g.desc(), rig));
  std::vector<float> weights(instance.definition().clips().size());
  EXPECT_EQ(instance.clip_weights(weights), 0.0f);
  EXPECT_FLOAT_EQ(weights[0], 1.0f);  // Walk
  EXPECT_FLOAT_EQ(weights[1], 0.3f);  // Wave
}

TEST(LayerNode, TheBaseGivesTheFactsAndThePhase) {
  const Rig rig = make_body_rig();
  GraphBuilder g;
  g.parameter("go", ParamType::kTrigger);
  g.mask("upper", "chest");
  add_layer(g.layer("l", clip_motion("Walk", PlayMode::kOnce)), clip_motion("Wave", PlayMode::kOnce, 3.0))
      .mask = named_mask("upper");
  MachineDesc& m = g.machine("m");
  add_state(m, "layered", layer_motion("l"));
  add_state(m, "wave", clip_motion("Wave"));
  add_transition(m, "layered", "wave", "finished");
  g.root(machine_motion("m"));
  Instance instance(bind_or_die(g.desc(), rig));
  instance.update(0.6);
  EXPECT_EQ(state_name(instance), "layered");  // the Wave layer finished (3 x 0.6 s), the base did not
  instance.update(0.5);
  EXPECT_EQ(state_name(instance), "wave");
}

TEST(LayerNode, JsonGraphMatchesTheBuiltOne) {
  const Rig rig = make_body_rig();
  const char* text = R"({
    "format": "sinew-graph", "version": 2,
    "parameters": [{"name": "wave", "type": "float", "default": 0.7}],
    "masks": [{"name": "upper", "branch": "spine", "blend_depth": 1, "joints": [{"joint": "head", "weight": 0.25}]}],
    "layers": [{"name": "walk_wave", "base": {"clip": "Walk"},
                "layers": [{"motion": {"clip": "Wave"}, "weight": "wave", "mask": "upper", "rotation_space": "model"}]}],
    "root": {"layer": "walk_wave"}
  })";
  Result<Definition> def = load_definition_from_string(text, "layers.json");
  ASSERT_TRUE(def.ok()) << def.error().message;
  GraphBuilder g = walk_wave(named_mask("upper"), LayerSpace::kModel, 0.7);
  g.mask("upper", "spine", 1).joints = {{"head", 0.25}};
  const auto built = pose_after(bind_or_die(g.desc(), rig), 0.3);
  auto shared = std::make_shared<const Definition>(std::move(def).value());
  Result<Binding> bound = Binding::bind(shared, rig.skeleton, rig.clips);
  ASSERT_TRUE(bound.ok()) << bound.error().message;
  const auto binding = std::make_shared<const Binding>(std::move(bound).value());
  const auto w = binding->mask_weights(0);
  EXPECT_EQ(std::vector<float>(w.begin(), w.end()), (std::vector<float>{0, 0.5f, 1, 0.25f, 1, 0}));
  const auto loaded = pose_after(binding, 0.3);
  for (std::size_t j = 0; j < kBodyJoints; ++j) expect_joint(loaded[j], built[j], kExact, "json", j);
}

}  // namespace
}  // namespace sinew::graph::test
