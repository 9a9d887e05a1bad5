// Both compiled copies of the matrix kernels (sinew/runtime/kernel_isa.hpp) against a double-precision
// reference and against each other. In a build without the x86-64-v3 copy, or on a CPU without
// AVX2 and FMA, only the build's own copy runs and the comparisons are skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "sinew/runtime/kernel_isa.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew {
namespace {

struct Results {
  std::vector<Transform> blended;     // 9 joints: four pairs and the odd one, two groups of four and one
  std::vector<glm::mat4> model;       // local_to_model of `blended`
  std::vector<glm::mat4> palette;     // every other joint, reversed
};

struct Inputs {
  std::vector<Transform> a, b;
  std::vector<JointIndex> parents;
  glm::mat4 root;
  Skin skin;
};

Inputs make_inputs(std::size_t n = 9) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  auto pose = [&] {
    std::vector<Transform> p(n);
    for (Transform& t : p) {
      t.translation = {2 * u(rng), 2 * u(rng), 2 * u(rng)};
      t.rotation = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
      t.scale = {1.0f + 0.4f * u(rng), 1.0f + 0.4f * u(rng), 1.0f + 0.4f * u(rng)};
    }
    return p;
  };
  Inputs in{pose(), pose(), std::vector<JointIndex>(n, kNoJoint), glm::mat4(1.0f), {}};
  for (std::size_t i = 1; i < n; ++i) in.parents[i] = static_cast<JointIndex>(i % 3 == 0 ? i / 3 : i - 1);
  in.root = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, -1.0f, 2.0f)) * glm::mat4_cast(in.a[0].rotation);
  for (std::size_t i = n; i-- > 0;) {
    if (i % 2 != 0) continue;
    in.skin.joints.push_back(static_cast<JointIndex>(i));
    in.skin.inverse_bind.push_back(glm::inverse(glm::translate(glm::mat4(1.0f), in.b[i].translation) *
                                                glm::mat4_cast(in.b[i].rotation)));
  }
  return in;
}

Results run(const Inputs& in) {
  Results r{std::vector<Transform>(in.a.size()), std::vector<glm::mat4>(in.a.size()),
            std::vector<glm::mat4>(in.skin.joints.size())};
  blend_two(in.a, in.b, 0.3f, r.blended);
  local_to_model(in.parents, r.blended, r.model, in.root);
  compute_skinning_palette(in.skin, r.model, r.palette);
  return r;
}

glm::dmat4 trs(const Transform& t) {
  return glm::translate(glm::dmat4(1.0), glm::dvec3(t.translation)) * glm::mat4_cast(glm::dquat(t.rotation)) *
         glm::scale(glm::dmat4(1.0), glm::dvec3(t.scale));
}

void expect_near(const glm::mat4& got, const glm::dmat4& want, double tol, const char* what, std::size_t i) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      EXPECT_NEAR(got[c][r], want[c][r], tol * (1.0 + std::abs(want[c][r]))) << what << " " << i << " [" << c << "][" << r << "]";
    }
  }
}

// The results of whichever copy is active, against double precision.
void expect_matches_reference(const Inputs& in, const Results& r) {
  const std::size_t n = in.a.size();
  std::vector<glm::dmat4> model(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Transform& a = in.a[i];
    const Transform& b = in.b[i];
    const glm::dquat qa(a.rotation), qb0(b.rotation);
    const glm::dquat qb = glm::dot(qa, qb0) < 0 ? -qb0 : qb0;
    const glm::dquat q = glm::normalize(qa * 0.7 + qb * 0.3);
    const glm::dvec3 t = glm::dvec3(a.translation) * 0.7 + glm::dvec3(b.translation) * 0.3;
    const glm::dvec3 s = glm::dvec3(a.scale) * 0.7 + glm::dvec3(b.scale) * 0.3;
    const Transform& g = r.blended[i];
    EXPECT_LT(glm::length(glm::dvec3(g.translation) - t), 1e-6) << i;
    EXPECT_LT(glm::length(glm::dvec3(g.scale) - s), 1e-6) << i;
    EXPECT_LT(std::abs(g.rotation.x - q.x) + std::abs(g.rotation.y - q.y) + std::abs(g.rotation.z - q.z) +
                  std::abs(g.rotation.w - q.w), 1e-6) << i;
    const JointIndex p = in.parents[i];
    model[i] = (p == kNoJoint ? glm::dmat4(in.root) : model[static_cast<std::size_t>(p)]) * trs(g);
    expect_near(r.model[i], model[i], 1e-5, "model", i);
  }
  for (std::size_t k = 0; k < in.skin.joints.size(); ++k) {
    const glm::dmat4 want = model[static_cast<std::size_t>(in.skin.joints[k])] * glm::dmat4(in.skin.inverse_bind[k]);
    expect_near(r.palette[k], want, 1e-5, "palette", k);
  }
}

class KernelIsaTest : public testing::Test {
 protected:
  void TearDown() override { set_kernel_isa(initial_); }
  KernelIsa initial_ = kernel_isa();
};

// ctest runs runtime_test a second time with SINEW_KERNEL_ISA=build (runtime_test_build_kernels).
TEST_F(KernelIsaTest, TheEnvironmentForcesTheBuildsCopy) {
  const char* forced = std::getenv("SINEW_KERNEL_ISA");
  if (forced == nullptr || std::string_view(forced) != "build") GTEST_SKIP() << "SINEW_KERNEL_ISA is not \"build\"";
  EXPECT_EQ(initial_, KernelIsa::kBuild);
}

TEST_F(KernelIsaTest, TheBuildsOwnCopyIsAlwaysThereAndMatchesTheReference) {
  ASSERT_TRUE(set_kernel_isa(KernelIsa::kBuild));
  EXPECT_EQ(kernel_isa(), KernelIsa::kBuild);
  const Inputs in = make_inputs();
  expect_matches_reference(in, run(in));
}

TEST_F(KernelIsaTest, TheV3CopyMatchesTheReferenceAndTheBuildsCopy) {
  if (!set_kernel_isa(KernelIsa::kX86_64_v3)) GTEST_SKIP() << "no x86-64-v3 copy in this build, or no AVX2 + FMA here";
  EXPECT_EQ(kernel_isa(), KernelIsa::kX86_64_v3);
  const Inputs in = make_inputs();
  const Results v3 = run(in);
  expect_matches_reference(in, v3);
  ASSERT_TRUE(set_kernel_isa(KernelIsa::kBuild));
  const Results base = run(in);
  // Fused multiply-adds round once where the baseline rounds twice: float rounding apart, no more.
  for (std::size_t i = 0; i < base.model.size(); ++i) {
    expect_near(v3.model[i], glm::dmat4(base.model[i]), 1e-6, "model v3 vs build", i);
    const float* x = &v3.blended[i].translation.x;
    const float* y = &base.blended[i].translation.x;
    for (int f = 0; f < 10; ++f) EXPECT_NEAR(x[f], y[f], 1e-6f) << "blend v3 vs build, joint " << i << " float " << f;
  }
  for (std::size_t k = 0; k < base.palette.size(); ++k) {
    expect_near(v3.palette[k], glm::dmat4(base.palette[k]), 1e-6, "palette v3 vs build", k);
  }
}

// local_to_model takes four joints at a time: every count of full groups and a tail of one to three,
// with parents in the same group (i - 1), in an earlier group (i / 3) and the root, in each copy.
TEST_F(KernelIsaTest, EveryJointCountMatchesTheReferenceInEachCopy) {
  for (const KernelIsa isa : {KernelIsa::kBuild, KernelIsa::kX86_64_v3}) {
    if (!set_kernel_isa(isa)) continue;
    for (std::size_t n = 1; n <= 13; ++n) {
      SCOPED_TRACE(testing::Message() << (isa == KernelIsa::kBuild ? "build" : "x86-64-v3") << ", " << n << " joints");
      const Inputs in = make_inputs(n);
      expect_matches_reference(in, run(in));
    }
  }
}

// local_to_model_joints on a subset closed under parents (every count of groups and tails, listed
// joints whose parent is in the same group, in an earlier one, or a root) writes exactly the bits
// the full pass gives those joints, in each copy, and leaves the others untouched; a list whose
// parents already hold their model matrices (a branch recomputed after a local change) too.
TEST_F(KernelIsaTest, ListedJointsGetTheFullPassBitsInEachCopy) {
  for (const KernelIsa isa : {KernelIsa::kBuild, KernelIsa::kX86_64_v3}) {
    if (!set_kernel_isa(isa)) continue;
    const std::size_t n = 27;
    Inputs in = make_inputs(n);
    std::vector<glm::mat4> full(n);
    local_to_model(in.parents, in.a, full, in.root);
    // Joints whose index is not 2 mod 5, with their ancestors: 1 to 4 per group of four.
    std::vector<bool> wanted(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      if (i % 5 == 2) continue;
      for (JointIndex j = static_cast<JointIndex>(i); j != kNoJoint; j = in.parents[static_cast<std::size_t>(j)]) {
        wanted[static_cast<std::size_t>(j)] = true;
      }
    }
    std::vector<JointIndex> listed;
    for (std::size_t i = 0; i < n; ++i) {
      if (wanted[i]) listed.push_back(static_cast<JointIndex>(i));
    }
    ASSERT_LT(listed.size(), n);
    for (std::size_t count = 1; count <= listed.size(); ++count) {
      SCOPED_TRACE(testing::Message() << (isa == KernelIsa::kBuild ? "build" : "x86-64-v3") << ", " << count << " listed");
      const glm::mat4 untouched(7.0f);
      std::vector<glm::mat4> part(n, untouched);
      local_to_model_joints(in.parents, std::span<const JointIndex>(listed.data(), count), in.a, part, in.root);
      for (std::size_t k = 0; k < n; ++k) {
        const bool listed_here = std::find(listed.begin(), listed.begin() + static_cast<std::ptrdiff_t>(count),
                                           static_cast<JointIndex>(k)) != listed.begin() + static_cast<std::ptrdiff_t>(count);
        const glm::mat4& want = listed_here ? full[k] : untouched;
        for (int c = 0; c < 4; ++c) {
          for (int r = 0; r < 4; ++r) EXPECT_EQ(part[k][c][r], want[c][r]) << "joint " << k << " [" << c << "][" << r << "]";
        }
      }
    }
    // A branch after its top joint's local transform changed, the joints above it already right.
    in.a[3].translation += glm::vec3(0.0f, -0.25f, 0.0f);
    std::vector<glm::mat4> changed(n);
    local_to_model(in.parents, in.a, changed, in.root);
    std::vector<JointIndex> branch;
    for (std::size_t i = 3; i < n; ++i) {
      for (JointIndex j = static_cast<JointIndex>(i); j != kNoJoint; j = in.parents[static_cast<std::size_t>(j)]) {
        if (j == 3) {
          branch.push_back(static_cast<JointIndex>(i));
          break;
        }
      }
    }
    local_to_model_joints(in.parents, branch, in.a, full, in.root);
    for (std::size_t k = 0; k < n; ++k) {
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) EXPECT_EQ(full[k][c][r], changed[k][c][r]) << "branch, joint " << k;
      }
    }
  }
}

}  // namespace
}  // namespace sinew
