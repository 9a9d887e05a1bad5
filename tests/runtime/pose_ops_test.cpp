#include <gtest/gtest.h>

#include <random>

#include "sinew/runtime/pose_ops.hpp"
#include "test_math.hpp"

namespace sinew {
namespace {

using test::axis_angle;
using test::kFloatTol;

TEST(PoseOps, MatrixFromTransformIsTRS) {
  Transform t;
  t.translation = {1, 2, 3};
  t.rotation = axis_angle(static_cast<float>(test::kPi / 2), 0, 0, 1);  // x -> y
  t.scale = {2, 3, 4};
  const glm::mat4 m = matrix_from_transform(t);
  // S first: (1,0,0) -> (2,0,0); R: -> (0,2,0); T: -> (1,4,3).
  const glm::vec4 p = m * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1.0f, kFloatTol);
  EXPECT_NEAR(p.y, 4.0f, kFloatTol);
  EXPECT_NEAR(p.z, 3.0f, kFloatTol);
}

TEST(PoseOps, TransformFromMatrixKeepsNegativeScale) {
  Transform t;
  t.translation = {0, 1, 0};
  t.rotation = axis_angle(0.3f, 0, 1, 0);
  t.scale = {-2, 1, 0.5f};
  const glm::mat4 m = matrix_from_transform(t);
  const glm::mat4 back = matrix_from_transform(transform_from_matrix(m));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(back[c][r], m[c][r], 1e-6f);
}

TEST(PoseOps, LocalToModelComposesParentsFirst) {
  // Chain of three joints each 1 m along its parent's x, each turned 90 deg about z.
  std::vector<Transform> local(3);
  for (Transform& t : local) {
    t.translation = {1, 0, 0};
    t.rotation = axis_angle(static_cast<float>(test::kPi / 2), 0, 0, 1);
  }
  const std::vector<JointIndex> parents = {kNoJoint, 0, 1};
  std::vector<glm::mat4> model(3);
  local_to_model(parents, local, model);
  // Joint 0 at (1,0,0) facing +y; joint 1 at (1,1,0) facing -x; joint 2 at (0,1,0).
  EXPECT_NEAR(model[1][3].x, 1.0f, kFloatTol);
  EXPECT_NEAR(model[1][3].y, 1.0f, kFloatTol);
  EXPECT_NEAR(model[2][3].x, 0.0f, kFloatTol);
  EXPECT_NEAR(model[2][3].y, 1.0f, kFloatTol);
  EXPECT_EQ(model[2][0][3], 0.0f);
  EXPECT_EQ(model[2][3][3], 1.0f);
}

TEST(PoseOps, NonUniformParentScaleShearsTheChildAsMatricesDo) {
  std::vector<Transform> local(2);
  local[0].scale = {2, 1, 1};
  local[1].rotation = axis_angle(static_cast<float>(test::kPi / 4), 0, 0, 1);
  std::vector<glm::mat4> model(2);
  local_to_model(std::vector<JointIndex>{kNoJoint, 0}, local, model);
  const glm::mat4 expected = matrix_from_transform(local[0]) * matrix_from_transform(local[1]);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(model[1][c][r], expected[c][r], kFloatTol);
}

TEST(PoseOps, BlendTwoLerpsAndTakesTheShortRotation) {
  std::vector<Transform> a(1), b(1), out(1);
  a[0].translation = {0, 0, 0};
  b[0].translation = {4, 0, 0};
  b[0].scale = {3, 3, 3};
  a[0].rotation = axis_angle(0.0f, 0, 0, 1);
  b[0].rotation = -axis_angle(static_cast<float>(test::kPi / 2), 0, 0, 1);  // other hemisphere
  blend_two(a, b, 0.25f, out);
  EXPECT_NEAR(out[0].translation.x, 1.0f, kFloatTol);
  EXPECT_NEAR(out[0].scale.y, 1.5f, kFloatTol);
  // nlerp of 0 and 90 deg at 0.25: atan2(0.25 sin45, 0.75 + 0.25 cos45) * 2
  const double half = std::atan2(0.25 * std::sin(test::kPi / 4), 0.75 + 0.25 * std::cos(test::kPi / 4));
  EXPECT_NEAR(test::rotation_between(out[0].rotation, glm::quat(1, 0, 0, 0)), 2 * half, 1e-6);
  EXPECT_NEAR(glm::length(out[0].rotation), 1.0f, kFloatTol);
}

// Random local poses: unit rotations (half of them in the negative hemisphere), non-uniform and
// negative scales.
std::vector<Transform> random_pose(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Transform> pose(n);
  for (Transform& t : pose) {
    t.translation = {3 * u(rng), 3 * u(rng), 3 * u(rng)};
    t.rotation = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
    t.scale = {0.5f + u(rng), 1.2f + 0.5f * u(rng), u(rng) < -0.5f ? -1.0f : 1.0f};
  }
  return pose;
}

TEST(PoseOps, BlendTwoMatchesTheFormulaOnEveryJointForEvenAndOddCountsAndInPlace) {
  std::mt19937 rng(5);
  for (std::size_t n = 1; n <= 7; ++n) {
    const std::vector<Transform> a = random_pose(rng, n), b = random_pose(rng, n);
    for (const float w : {0.0f, 0.3f, 1.0f}) {
      std::vector<Transform> out(n), in_place = a;
      blend_two(a, b, w, out);
      blend_two(in_place, b, w, in_place);  // out aliasing a
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 t = a[i].translation * (1 - w) + b[i].translation * w;
        const glm::vec3 s = a[i].scale * (1 - w) + b[i].scale * w;
        const glm::quat qb = glm::dot(a[i].rotation, b[i].rotation) < 0 ? -b[i].rotation : b[i].rotation;
        const glm::quat q = glm::normalize(a[i].rotation * (1 - w) + qb * w);
        for (const std::vector<Transform>* got : {&out, &in_place}) {
          const Transform& g = (*got)[i];
          EXPECT_LT(glm::length(g.translation - t), 1e-6f) << n << " " << i;
          EXPECT_LT(glm::length(g.scale - s), 1e-6f) << n << " " << i;
          EXPECT_LT(std::abs(g.rotation.x - q.x) + std::abs(g.rotation.y - q.y) + std::abs(g.rotation.z - q.z) +
                        std::abs(g.rotation.w - q.w), 1e-6f)
              << n << " " << i;
        }
      }
    }
  }
  // Zero quaternions (no rotation data at all) blend to the identity, not to NaN, in both the
  // paired and the single-joint path.
  std::vector<Transform> zero(3), result(3);
  for (Transform& t : zero) t.rotation = glm::quat(0, 0, 0, 0);
  blend_two(zero, zero, 0.5f, result);
  for (const Transform& t : result) EXPECT_EQ(t.rotation, glm::quat(1, 0, 0, 0));
}

TEST(PoseOps, LocalToModelMatchesTheProductOfTRSMatricesOverARandomHierarchy) {
  std::mt19937 rng(9);
  const std::size_t n = 33;
  const std::vector<Transform> local = random_pose(rng, n);
  std::vector<JointIndex> parents(n, kNoJoint);
  for (std::size_t i = 1; i < n; ++i) {
    parents[i] = i % 11 == 0 ? kNoJoint : static_cast<JointIndex>(std::uniform_int_distribution<std::size_t>(0, i - 1)(rng));
  }
  glm::mat4 root = matrix_from_transform(random_pose(rng, 1)[0]);
  std::vector<glm::mat4> model(n);
  local_to_model(parents, local, model, root);
  std::vector<glm::dmat4> expected(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dmat4 parent = parents[i] == kNoJoint ? glm::dmat4(root) : expected[static_cast<std::size_t>(parents[i])];
    expected[i] = parent * glm::dmat4(matrix_from_transform(local[i]));
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        const double scale = 1.0 + std::abs(expected[i][c][r]);
        EXPECT_NEAR(model[i][c][r], expected[i][c][r], 2e-5 * scale) << "joint " << i << " [" << c << "][" << r << "]";
      }
    }
  }
}

TEST(PoseOps, BlendWeightedNormalisesWeightsAndHonoursMasks) {
  std::vector<Transform> a(2), b(2), c(2), out(2);
  a[0].translation = b[0].translation = c[0].translation = {0, 0, 0};
  b[0].translation = {3, 0, 0};
  c[0].translation = {0, 6, 0};
  b[1].translation = {10, 0, 0};
  const std::vector<float> mask = {1.0f, 0.0f};  // c affects joint 0 only
  const std::vector<WeightedPose> poses = {{a, 1.0f}, {b, 1.0f}, {c, 1.0f, mask}};
  blend_weighted(poses, out);
  EXPECT_NEAR(out[0].translation.x, 1.0f, kFloatTol);  // (0 + 3 + 0) / 3
  EXPECT_NEAR(out[0].translation.y, 2.0f, kFloatTol);  // (0 + 0 + 6) / 3
  EXPECT_NEAR(out[1].translation.x, 5.0f, kFloatTol);  // (0 + 10) / 2: c masked out
  const std::vector<WeightedPose> zero = {{a, 0.0f}, {b, 0.0f}};
  blend_weighted(zero, out);
  EXPECT_EQ(out[0].translation, a[0].translation);
}

}  // namespace
}  // namespace sinew
