// Additive nodes (docs/graph-format.md, "Additive"): results against the documented formulas
// computed here, for each reference pose, weights above 1 and below 0, masks, model space.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "layer_rig.hpp"
#include "quat_power.hpp"
#include "sinew/graph/load.hpp"
#include "sinew/runtime/additive.hpp"

namespace sinew::graph::test {
namespace {

constexpr float kTolerance = 2e-6f;

// base + w (pose - reference), per joint, local space (the formulas of docs/graph-format.md).
std::vector<Transform> compose(const std::vector<Transform>& base, const std::vector<Transform>& pose,
                               const std::vector<Transform>& reference, float w, const std::vector<float>& mask = {}) {
  std::vector<Transform> out = base;
  for (std::size_t j = 0; j < base.size(); ++j) {
    const float wj = mask.empty() ? w : w * mask[j];
    out[j].translation = base[j].translation + wj * (pose[j].translation - reference[j].translation);
    const glm::vec3 ratio = pose[j].scale / reference[j].scale;
    out[j].scale = base[j].scale * (glm::vec3(1.0f) + wj * (ratio - glm::vec3(1.0f)));
    out[j].rotation = glm::normalize(base[j].rotation * power(glm::inverse(reference[j].rotation) * pose[j].rotation, wj));
  }
  return out;
}

void expect_pose(const std::vector<Transform>& got, const std::vector<Transform>& want, const char* what) {
  for (std::size_t j = 0; j < got.size(); ++j) {
    SCOPED_TRACE(std::string(what) + " joint " + std::to_string(j));
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(got[j].translation[c], want[j].translation[c], kTolerance);
      EXPECT_NEAR(got[j].scale[c], want[j].scale[c], kTolerance);
    }
    EXPECT_TRUE(same_rotation(got[j].rotation, want[j].rotation, kTolerance));
  }
}

GraphBuilder walk_nod(AdditiveReferenceDesc reference, double weight, LayerSpace space = LayerSpace::kLocal) {
  GraphBuilder g;
  g.parameter("nod", ParamType::kFloat, weight);
  AdditiveDesc& add = g.additive("nod", clip_motion("Walk"), clip_motion("Nod"), weight_parameter("nod"));
  add.reference = std::move(reference);
  add.rotation_space = space;
  g.root(additive_motion("nod"));
  return g;
}

TEST(AdditiveNode, FirstFrameReferenceAtSeveralWeights) {
  const Rig rig = make_body_rig();
  const auto walk = clip_pose(rig, "Walk", 0.4f);
  const auto nod = clip_pose(rig, "Nod", 0.4f);
  const auto first = clip_pose(rig, "Nod", 0.0f);
  for (const double w : {1.0, 0.5, 2.0, -1.0, 0.0}) {
    SCOPED_TRACE("weight " + std::to_string(w));
    const auto pose = pose_after(bind_or_die(walk_nod({}, w).desc(), rig), 0.4);
    expect_pose(pose, compose(walk, nod, first, static_cast<float>(w)), "first frame");
  }
  // By hand at weight 2: the head turns 2 x 12 deg about x, the chest rises 2 x 0.08, the arm's x
  // scale is 1 + 2 x 0.4.
  const auto pose = pose_after(bind_or_die(walk_nod({}, 2.0).desc(), rig), 0.4);
  EXPECT_TRUE(same_rotation(pose[kHead].rotation, about_x(24.0f), 1e-6f));
  EXPECT_NEAR(pose[kChest].translation.y, 1.0f + 2.0f * 0.08f, 1e-6f);
  EXPECT_NEAR(pose[kArm].scale.x, 1.8f, 1e-6f);
}

TEST(AdditiveNode, RestAndClipFrameReferences) {
  const Rig rig = make_body_rig();
  const auto walk = clip_pose(rig, "Walk", 0.4f);
  const auto nod = clip_pose(rig, "Nod", 0.4f);
  AdditiveReferenceDesc rest;
  rest.kind = AdditiveReferenceDesc::Kind::kRest;
  const std::vector<Transform> rest_pose(rig.skeleton.rest_local().begin(), rig.skeleton.rest_local().end());
  expect_pose(pose_after(bind_or_die(walk_nod(rest, 1.5).desc(), rig), 0.4), compose(walk, nod, rest_pose, 1.5f), "rest");
  AdditiveReferenceDesc frame;
  frame.kind = AdditiveReferenceDesc::Kind::kClipFrame;
  frame.clip = "Ref";
  frame.time_s = 0.5;
  const auto pose = pose_after(bind_or_die(walk_nod(frame, 1.0).desc(), rig), 0.4);
  expect_pose(pose, compose(walk, nod, clip_pose(rig, "Ref", 0.5f), 1.0f), "Ref frame");
  // Head: 12 deg - 10 deg of Ref = 2 deg; chest: 1.08 - 1.1 = -0.02 over the walk's 1.
  EXPECT_TRUE(same_rotation(pose[kHead].rotation, about_x(2.0f), 1e-6f));
  EXPECT_NEAR(pose[kChest].translation.y, 0.98f, 1e-6f);
}

TEST(AdditiveNode, AMaskScalesTheWeightPerJoint) {
  const Rig rig = make_body_rig();
  GraphBuilder g = walk_nod({}, 1.0);
  g.mask("head", "head");
  GraphDesc desc = std::move(g).take();
  desc.additives[0].mask = named_mask("head");
  const auto pose = pose_after(bind_or_die(desc, rig), 0.4);
  const std::vector<float> mask = {0, 0, 0, 1, 0, 0};
  expect_pose(pose, compose(clip_pose(rig, "Walk", 0.4f), clip_pose(rig, "Nod", 0.4f), clip_pose(rig, "Nod", 0.0f), 1.0f, mask),
              "masked");
}

TEST(AdditiveNode, ModelSpaceMatchesTheRuntimeComposition) {
  const Rig rig = make_body_rig();
  // Walk has the spine at 30 deg x; Nod's head delta turns about model-space x in this space.
  const auto pose = pose_after(bind_or_die(walk_nod({}, 0.75, LayerSpace::kModel).desc(), rig), 0.4);
  const auto walk = clip_pose(rig, "Walk", 0.4f);
  const auto nod = clip_pose(rig, "Nod", 0.4f);
  const auto first = clip_pose(rig, "Nod", 0.0f);
  std::vector<Transform> delta(kBodyJoints), want(kBodyJoints);
  std::vector<glm::quat> scratch(additive_scratch_size(kBodyJoints));
  make_additive(rig.skeleton.parents(), nod, first, AdditiveSpace::kModel, delta, scratch);
  apply_additive(rig.skeleton.parents(), walk, delta, 0.75f, AdditiveSpace::kModel, want, {}, scratch);
  expect_pose(pose, want, "model");
  // By hand: the head's model rotation is (0.75 x 12 deg about x) * its walk model rotation.
  const auto got = model_rotations(rig, pose);
  const auto base = model_rotations(rig, walk);
  EXPECT_TRUE(same_rotation(got[kHead], about_x(9.0f) * base[kHead], 1e-6f));
}

TEST(AdditiveNode, TheClipPlaysLikeAClipNode) {
  const Rig rig = make_body_rig();
  GraphBuilder g = walk_nod({}, 1.0);
  GraphDesc desc = std::move(g).take();
  desc.additives[0].clip = clip_motion("Nod", PlayMode::kPingPong, 2.0, 0.1);
  Instance instance(bind_or_die(desc, rig));
  instance.update(0.6);  // 0.1 + 1.2 s of a 1 s ping-pong: 0.7 s on the way back
  std::vector<Transform> pose(kBodyJoints);
  instance.evaluate(pose);
  expect_pose(pose, compose(clip_pose(rig, "Walk", 0.6f), clip_pose(rig, "Nod", 0.7f), clip_pose(rig, "Nod", 0.0f), 1.0f),
              "ping-pong");
  std::vector<float> weights(instance.definition().clips().size());
  instance.clip_weights(weights);
  EXPECT_FLOAT_EQ(weights[0], 1.0f);
  EXPECT_FLOAT_EQ(weights[1], 1.0f);
  EXPECT_FLOAT_EQ(instance.additive_weight(0), 1.0f);
}

TEST(AdditiveNode, OverALayerAsInTheRobotExample) {
  const Rig rig = make_body_rig();
  GraphBuilder g;
  g.mask("upper", "chest");
  add_layer(g.layer("walk_wave", clip_motion("Walk")), clip_motion("Wave")).mask = named_mask("upper");
  g.additive("nod", layer_motion("walk_wave"), clip_motion("Nod"), weight_value(1.0));
  g.root(additive_motion("nod"));
  const auto pose = pose_after(bind_or_die(g.desc(), rig), 0.4);
  auto layered = clip_pose(rig, "Walk", 0.4f);
  const auto wave = clip_pose(rig, "Wave", 0.4f);
  for (const JointIndex j : {kChest, kHead, kArm}) layered[j] = wave[j];
  expect_pose(pose, compose(layered, clip_pose(rig, "Nod", 0.4f), clip_pose(rig, "Nod", 0.0f), 1.0f), "layer + additive");
}

}  // namespace
}  // namespace sinew::graph::test
