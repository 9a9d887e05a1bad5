// Proves that the pose operations of a frame allocate nothing, by counting global operator new in
// this binary.
#include <gtest/gtest.h>

#include <vector>

#include "sinew/runtime/additive.hpp"
#include "sinew/runtime/aim.hpp"
#include "sinew/runtime/bone_mask.hpp"
#include "sinew/runtime/foot_placement.hpp"
#include "sinew/runtime/inertialization.hpp"
#include "sinew/runtime/layered_blend.hpp"
#include "sinew/runtime/mirror.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/two_bone_ik.hpp"

#include "count_allocations.hpp"

namespace sinew {
namespace {

TEST(PoseOpsAllocation, NoAllocationInAnyFrameOperation) {
  // pelvis(0) -> hip(1) -> knee(2) -> ankle(3); pelvis -> hip(4) -> knee(5) -> ankle(6);
  // pelvis -> spine(7) -> head(8)
  const std::vector<JointIndex> parents = {kNoJoint, 0, 1, 2, 0, 4, 5, 0, 7};
  const std::size_t n = parents.size();
  std::vector<Transform> base(n), layer(n), out(n), additive(n), prev(n);
  for (std::size_t i = 1; i < n; ++i) base[i].translation = layer[i].translation = {0.05f, -0.4f, 0.02f};
  base[7].translation = base[8].translation = {0, 0.4f, 0};
  layer[2].rotation = glm::normalize(glm::quat(1, 0.2f, 0, 0));
  prev = base;
  prev[1].rotation = glm::normalize(glm::quat(1, 0.1f, 0, 0));
  std::vector<float> mask(n);
  std::vector<glm::quat> scratch(2 * n);
  std::vector<glm::mat4> model(n);
  std::vector<InertialJoint> state(n);
  const PoseLayer layers[] = {{layer, 0.5f, mask, LayerRotationSpace::kModel}, {layer, 0.5f, {}, LayerRotationSpace::kLocal}};
  const JointIndex aim_joints[] = {7, 8};
  const float shares[] = {0.3f, 0.7f};
  FootLeg legs[2];
  legs[0].chain = {1, 2, 3};
  legs[1].chain = {4, 5, 6};
  const FootGround ground[] = {{0.1f, {0, 1, 0}}, {-0.1f, glm::normalize(glm::vec3(0, 1, 0.2f))}};
  // The legs mirror each other (set-up allocates; mirror_pose does not).
  MirrorRig mirror;
  mirror.counterpart = {0, 4, 5, 6, 1, 2, 3, 7, 8};
  mirror.rest_correction.assign(n, glm::quat(1, 0, 0, 0));
  std::vector<Transform> model_in(n), model_out(n);

  const long before = test::g_allocations.load();
  fill_branch_mask(parents, 7, 1, mask);
  combine_masks(mask, mask, MaskCombine::kUnion, mask);
  layered_blend(parents, base, layers, out, scratch);
  make_additive(parents, layer, base, AdditiveSpace::kModel, additive, scratch);
  apply_additive(parents, out, additive, 1.5f, AdditiveSpace::kModel, out, mask, scratch);
  make_additive(parents, layer, base, AdditiveSpace::kLocal, additive);
  apply_additive(parents, out, additive, 0.5f, AdditiveSpace::kLocal, out);
  local_to_model(parents, out, model);
  solve_two_bone_ik({1, 2, 3}, {0.1f, -0.5f, 0.2f}, {}, model, out);
  solve_aim({aim_joints, shares}, {1, 1, 1}, {}, model, out);
  local_to_model(parents, out, model);
  place_feet(parents, 0, legs, ground, {}, out, model);
  start_inertialization(prev, base, out, out, 1.0f / 60.0f, 0.2f, state);
  apply_inertialization(state, 0.05f, out, out);
  mirror_pose(mirror, parents, out, model_in, model_out, out);
  EXPECT_EQ(test::g_allocations.load(), before);
}

}  // namespace
}  // namespace sinew
