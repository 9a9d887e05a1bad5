// Dual-quaternion skinning (docs/render.md, "Dual-quaternion skinning"): hand-computed cases of
// the blend, the sign rule and the scale rule, then issue 22's two-bone cylinder.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "../support/two_bone_cylinder.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/skin_dqs.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::kFloatTol;
constexpr float kPi = std::numbers::pi_v<float>;

glm::mat4 rotation_z(float degrees) { return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 0, 1)); }
glm::mat4 translation(glm::vec3 t) { return glm::translate(glm::mat4(1.0f), t); }

InfluenceSet one_vertex(glm::u16vec4 joints, glm::vec4 weights) {
  InfluenceSet s;
  s.joints = {joints};
  s.weights = {weights};
  return s;
}

// One vertex through skin_vertices_dqs with the dual quaternions of `palette`.
glm::vec3 dqs_one(const std::vector<glm::mat4>& palette, const InfluenceSet& set, glm::vec3 p,
                  glm::vec3* normal = nullptr) {
  std::vector<DualQuatJoint> dq(palette.size());
  compute_dual_quat_palette(palette, dq);
  std::vector<glm::vec3> out(1), out_n(1);
  const std::vector<glm::vec3> pos = {p};
  const std::vector<glm::vec3> nrm = {normal != nullptr ? *normal : glm::vec3(0, 0, 1)};
  skin_vertices_dqs(pos, nrm, std::span(&set, 1), dq, out, out_n);
  if (normal != nullptr) *normal = out_n[0];
  return out[0];
}

void expect_vec3_near(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(DualQuatSkinning, OneRigidInfluenceIsTheMatrixItself) {
  const glm::mat4 m = translation({1, -2, 3}) * glm::rotate(glm::mat4(1.0f), 1.1f, glm::normalize(glm::vec3(1, 2, -0.5f)));
  const glm::vec3 p(0.3f, -0.7f, 2.0f);
  expect_vec3_near(dqs_one({m}, one_vertex({0, 0, 0, 0}, {1, 0, 0, 0}), p), glm::vec3(m * glm::vec4(p, 1)), 1e-5f);
}

TEST(DualQuatSkinning, TheDualQuaternionOfARigidMatrix) {
  // 90 degrees about z then (2, 0, 0): real = (cos 45, 0, 0, sin 45), dual = 0.5 (0, t) real.
  std::vector<DualQuatJoint> dq(1);
  compute_dual_quat_palette(std::vector<glm::mat4>{translation({2, 0, 0}) * rotation_z(90)}, dq);
  const float h = std::sqrt(0.5f);
  EXPECT_TRUE(dq[0].rigid);
  EXPECT_NEAR(std::abs(dq[0].real.w), h, kFloatTol);
  const float sign = dq[0].real.w > 0 ? 1.0f : -1.0f;
  EXPECT_NEAR(sign * dq[0].real.z, h, kFloatTol);
  // (0, 2, 0, 0) * (h, 0, 0, h): w = 0, xyz = h * (2, 0, 0) + (2, 0, 0) x (0, 0, h) = (2h, -2h, 0).
  EXPECT_NEAR(sign * dq[0].dual.w, 0.0f, kFloatTol);
  EXPECT_NEAR(sign * dq[0].dual.x, h, kFloatTol);
  EXPECT_NEAR(sign * dq[0].dual.y, -h, kFloatTol);
  EXPECT_NEAR(sign * dq[0].dual.z, 0.0f, kFloatTol);
}

TEST(DualQuatSkinning, HalfwayBetweenRestAndAQuarterTurnIsAnEighthTurn) {
  // LBS gives (0.5, 0.5, 0); DQS turns the point by 45 degrees at full radius.
  const glm::vec3 p = dqs_one({glm::mat4(1.0f), rotation_z(90)}, one_vertex({0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}), {1, 0, 0});
  expect_vec3_near(p, {std::sqrt(0.5f), std::sqrt(0.5f), 0}, kFloatTol);
}

TEST(DualQuatSkinning, PureTranslationsBlendLinearly) {
  const glm::vec3 p = dqs_one({translation({2, 0, 0}), translation({0, 4, 0})},
                              one_vertex({0, 1, 0, 0}, {0.25f, 0.75f, 0, 0}), {1, 1, 1});
  expect_vec3_near(p, {1.5f, 4.0f, 1.0f}, kFloatTol);
}

TEST(DualQuatSkinning, WeightsAreNormalisedByTheBlendsLength) {
  // Weights 0.2 + 0.2 (sum 0.4) move the point as 0.5 + 0.5 do.
  const glm::vec3 p = dqs_one({translation({2, 0, 0}), translation({0, 4, 0})},
                              one_vertex({0, 1, 0, 0}, {0.2f, 0.2f, 0, 0}), {0, 0, 0});
  expect_vec3_near(p, {1.0f, 2.0f, 0.0f}, kFloatTol);
}

TEST(DualQuatSkinning, QuaternionsAreAlignedToTheFirstInfluence) {
  // Rest and 200 degrees about z: the 200-degree quaternion (cos 100, 0, 0, sin 100) has a negative
  // dot with rest's, so it is negated (-160 degrees) and the halfway blend turns by -80 degrees.
  const glm::vec3 p = dqs_one({glm::mat4(1.0f), rotation_z(200)}, one_vertex({0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}), {1, 0, 0});
  expect_vec3_near(p, {std::cos(glm::radians(-80.0f)), std::sin(glm::radians(-80.0f)), 0}, 1e-5f);
}

TEST(DualQuatSkinning, TheFirstInfluenceIsTheFirstOfNonZeroWeight) {
  // Joints 0, 1, 2 at 0, 120 and 240 degrees about z, a third each. Aligned to joint 0, joint 2
  // is negated (-120): the blend is the rest pose. Aligned to joint 1, nothing is negated and the
  // blend is (1, 0, 0, 1.732) / 3: 120 degrees.
  const std::vector<glm::mat4> palette = {glm::mat4(1.0f), rotation_z(120), rotation_z(240)};
  const float third = 1.0f / 3.0f;
  const glm::vec3 first_is_0 = dqs_one(palette, one_vertex({1, 0, 1, 2}, {0.0f, third, third, third}), {1, 0, 0});
  expect_vec3_near(first_is_0, {1, 0, 0}, 1e-5f);
  const glm::vec3 first_is_1 = dqs_one(palette, one_vertex({2, 1, 0, 2}, {0.0f, third, third, third}), {1, 0, 0});
  expect_vec3_near(first_is_1, {-0.5f, std::sqrt(3.0f) / 2, 0}, 1e-5f);
}

TEST(DualQuatSkinning, NormalsTurnWithTheBlendAndStayUnit) {
  glm::vec3 n(2, 0, 0);  // not unit: renormalised
  dqs_one({glm::mat4(1.0f), translation({5, 0, 0}) * rotation_z(90)}, one_vertex({0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}), {0, 0, 0}, &n);
  expect_vec3_near(n, {std::sqrt(0.5f), std::sqrt(0.5f), 0}, kFloatTol);
}

TEST(DualQuatSkinning, AVertexWithoutWeightKeepsItsBindPosition) {
  expect_vec3_near(dqs_one({translation({9, 9, 9})}, one_vertex({0, 0, 0, 0}, {0, 0, 0, 0}), {1, 2, 3}), {1, 2, 3}, 0.0f);
}

TEST(DualQuatSkinning, AScaledJointIsSplitIntoRotationAndStretch) {
  // M = T R diag(1, 3, 1): the stretch is diag(1, 3, 1), the rotation R's.
  const glm::mat4 m = translation({1, 2, 3}) * rotation_z(30) * glm::scale(glm::mat4(1.0f), {1, 3, 1});
  std::vector<DualQuatJoint> dq(1);
  compute_dual_quat_palette(std::vector<glm::mat4>{m}, dq);
  EXPECT_FALSE(dq[0].rigid);
  const glm::mat3 expected(glm::scale(glm::mat4(1.0f), {1, 3, 1}));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(dq[0].stretch[c][r], expected[c][r], 1e-5f) << c << r;
  EXPECT_NEAR(std::abs(dq[0].real.w), std::cos(glm::radians(15.0f)), kFloatTol);
  // Alone, the joint moves a point exactly as its matrix does (scale applied as in LBS).
  const glm::vec3 p(0.5f, -1, 2);
  expect_vec3_near(dqs_one({m}, one_vertex({0, 0, 0, 0}, {1, 0, 0, 0}), p), glm::vec3(m * glm::vec4(p, 1)), 1e-5f);
}

TEST(DualQuatSkinning, StretchesBlendLinearlyBeforeTheRigidBlend) {
  // Joint 0 scales by 2 and turns 90 degrees, joint 1 rests; halfway: stretch 1.5, turn 45.
  const std::vector<glm::mat4> palette = {rotation_z(90) * glm::scale(glm::mat4(1.0f), glm::vec3(2)), glm::mat4(1.0f)};
  const glm::vec3 p = dqs_one(palette, one_vertex({0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}), {1, 0, 0});
  expect_vec3_near(p, 1.5f * glm::vec3(std::sqrt(0.5f), std::sqrt(0.5f), 0), 1e-5f);
}

TEST(DualQuatSkinning, AMirroredJointKeepsItsReflectionInTheStretch) {
  const glm::mat4 m = translation({0, 1, 0}) * glm::scale(glm::mat4(1.0f), {-1, 1, 1});
  std::vector<DualQuatJoint> dq(1);
  compute_dual_quat_palette(std::vector<glm::mat4>{m}, dq);
  EXPECT_FALSE(dq[0].rigid);
  EXPECT_NEAR(glm::determinant(dq[0].stretch), -1.0f, kFloatTol);
  const glm::vec3 p(0.5f, 0.25f, -2);
  expect_vec3_near(dqs_one({m}, one_vertex({0, 0, 0, 0}, {1, 0, 0, 0}), p), glm::vec3(m * glm::vec4(p, 1)), 1e-5f);
}

TEST(DualQuatSkinning, InfluencesOverSeveralSetsBlendTogether) {
  std::vector<InfluenceSet> sets = {one_vertex({0, 0, 0, 0}, {0.5f, 0, 0, 0}), one_vertex({1, 0, 0, 0}, {0.5f, 0, 0, 0})};
  std::vector<DualQuatJoint> dq(2);
  compute_dual_quat_palette(std::vector<glm::mat4>{glm::mat4(1.0f), rotation_z(90)}, dq);
  const std::vector<glm::vec3> pos = {{1, 0, 0}};
  std::vector<glm::vec3> out(1);
  skin_vertices_dqs(pos, {}, sets, dq, out, {});
  expect_vec3_near(out[0], {std::sqrt(0.5f), std::sqrt(0.5f), 0}, kFloatTol);
}

// The cylinder of issue 22 (tests/support/two_bone_cylinder.hpp).
struct SkinnedCylinder {
  std::vector<glm::vec3> linear, dual_quat;
};

SkinnedCylinder skin_cylinder(const Mesh& mesh, const std::vector<glm::mat4>& palette) {
  SkinnedCylinder out;
  out.linear.resize(mesh.positions.size());
  out.dual_quat.resize(mesh.positions.size());
  skin_vertices(mesh.positions, {}, mesh.influences, palette, out.linear, {});
  std::vector<DualQuatJoint> dq(palette.size());
  compute_dual_quat_palette(palette, dq);
  skin_vertices_dqs(mesh.positions, {}, mesh.influences, dq, out.dual_quat, {});
  return out;
}

// The smallest distance of ring `ring`'s vertices from the x axis (the twist's axis).
float smallest_ring_radius(const std::vector<glm::vec3>& p, int ring) {
  float smallest = 1e30f;
  for (int s = 0; s < test::kCylinderSegments; ++s) {
    const glm::vec3 v = p[test::cylinder_vertex(ring, s)];
    smallest = std::min(smallest, std::sqrt(v.y * v.y + v.z * v.z));
  }
  return smallest;
}

TEST(DualQuatSkinning, TheCylinderTwistedHalfATurnKeepsItsMidRingWhereLinearSkinningCollapses) {
  const Mesh mesh = test::two_bone_cylinder();
  ASSERT_EQ(mesh.positions.size(), 64u * 32u + 2u);
  ASSERT_FLOAT_EQ(mesh.influences[0].weights[test::cylinder_vertex(test::kCylinderMidRing, 5)].y, 0.5f);
  const SkinnedCylinder skinned = skin_cylinder(mesh, test::cylinder_palette(kPi, {1, 0, 0}));
  const float rest = test::kCylinderRadius;
  const float dqs = smallest_ring_radius(skinned.dual_quat, test::kCylinderMidRing);
  const float lbs = smallest_ring_radius(skinned.linear, test::kCylinderMidRing);
  EXPECT_GE(dqs, 0.95f * rest);
  EXPECT_LT(lbs, 0.10f * rest);
  // Exactly: DQS turns the mid ring by 90 degrees at full radius; LBS averages v and -v there.
  EXPECT_NEAR(dqs, rest, 1e-5f);
  EXPECT_NEAR(lbs, 0.0f, 1e-5f);
  // Every ring keeps its radius under DQS (a rigid twist about the axis).
  for (int r = 0; r < test::kCylinderRings; ++r) EXPECT_NEAR(smallest_ring_radius(skinned.dual_quat, r), rest, 1e-5f) << r;
}

TEST(DualQuatSkinning, TheCylinderBentAQuarterTurnKeepsItsVolume) {
  const Mesh mesh = test::two_bone_cylinder();
  const double rest = test::enclosed_volume(mesh.positions, mesh.indices);
  // The 64-gon prism: 0.5 * 64 * r^2 * sin(2 pi / 64) * length 1.9375.
  EXPECT_NEAR(rest, 32.0 * 0.0625 * std::sin(2.0 * std::numbers::pi / 64.0) * 1.9375, 1e-6);
  const SkinnedCylinder skinned = skin_cylinder(mesh, test::cylinder_palette(kPi / 2, {0, 0, 1}));
  const double dqs = test::enclosed_volume(skinned.dual_quat, mesh.indices) / rest;
  const double lbs = test::enclosed_volume(skinned.linear, mesh.indices) / rest;
  std::printf("90-degree bend: volume %.4f of rest with DQS, %.4f with LBS\n", dqs, lbs);
  EXPECT_GE(dqs, 0.97);
  EXPECT_LE(dqs, 1.03);
  EXPECT_LT(lbs, dqs);
}

TEST(DualQuatSkinning, RigidPosesMatchLinearSkinningOnTheCylinder) {
  // Both joints moved by the same rigid motion: DQS and LBS agree (no blending of rotations).
  const Mesh mesh = test::two_bone_cylinder();
  const glm::mat4 m = translation({0.5f, 1, -2}) * glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 1, 0)));
  const SkinnedCylinder skinned = skin_cylinder(mesh, {m, m});
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) expect_vec3_near(skinned.dual_quat[v], skinned.linear[v], 1e-5f);
}

}  // namespace
}  // namespace sinew
