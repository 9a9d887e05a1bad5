// Dual-quaternion skinning in the vertex shader against the runtime's skin_vertices_dqs
// (docs/render.md, "Dual-quaternion skinning"): positions read back by transform feedback agree
// to 1e-4 of the mesh's size, through the uniform block and the texture buffer, with and without
// scaled joints; and the pictures differ from linear blend skinning where they should.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "../support/two_bone_cylinder.hpp"
#include "headless_gl.hpp"
#include "sinew/render/offscreen_target.hpp"
#include "sinew/runtime/skeleton.hpp"
#include "sinew/runtime/skin_dqs.hpp"

namespace sinew::render {
namespace {

class DualQuatRenderTest : public test::HeadlessGlTest {
 protected:
  void SetUp() override {
    HeadlessGlTest::SetUp();
    auto target = OffscreenTarget::create(8, 8, 1);  // transform feedback wants a complete framebuffer
    ASSERT_TRUE(target.ok());
    target_ = std::make_unique<OffscreenTarget>(std::move(*target));
    target_->bind();
  }
  void TearDown() override {
    target_.reset();
    HeadlessGlTest::TearDown();
  }
  std::unique_ptr<OffscreenTarget> target_;
};

struct CylinderModel {
  Skeleton skeleton;
  std::vector<Skin> skins;
  std::vector<Mesh> meshes;
};

CylinderModel cylinder_model() {
  CylinderModel m;
  Transform at_joint;
  at_joint.translation = glm::vec3(1, 0, 0);
  m.skeleton = std::move(Skeleton::create({kNoJoint, 0}, {"root", "joint"}, {Transform{}, at_joint})).value();
  Skin skin;
  skin.joints = {0, 1};
  skin.inverse_bind = {glm::mat4(1.0f), glm::mat4(1.0f)};
  m.skins.push_back(skin);
  m.meshes.push_back(sinew::test::two_bone_cylinder());
  return m;
}

// The largest distance between GPU and CPU positions, over the mesh's size (its bind bounds'
// diagonal), for `palette` taken as model_from_joint (inverse binds are the identity).
double gpu_cpu_difference(Renderer& renderer, const CylinderModel& m, const std::vector<glm::mat4>& palette,
                          SkinningMethod method) {
  ModelDesc desc{&m.skeleton, m.skins, m.meshes, {}, {}};
  RenderModel model = renderer.upload(desc);
  auto gpu = renderer.capture_skinned_positions(model, 0, palette, {SkinningMode::kGpu, false, method});
  EXPECT_TRUE(gpu.ok()) << (gpu.ok() ? "" : gpu.error().message);
  if (!gpu.ok()) return 1e30;
  const Mesh& mesh = m.meshes[0];
  std::vector<glm::vec3> cpu(mesh.positions.size());
  if (method == SkinningMethod::kDualQuaternion) {
    std::vector<DualQuatJoint> dq(palette.size());
    compute_dual_quat_palette(palette, dq);
    skin_vertices_dqs(mesh.positions, {}, mesh.influences, dq, cpu, {});
  } else {
    skin_vertices(mesh.positions, {}, mesh.influences, palette, cpu, {});
  }
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  double worst = 0.0;
  for (std::size_t v = 0; v < cpu.size(); ++v) worst = std::max(worst, static_cast<double>(glm::length((*gpu)[v] - cpu[v])));
  return worst / static_cast<double>(glm::length(hi - lo));
}

const float kPi = std::numbers::pi_v<float>;

TEST_F(DualQuatRenderTest, GpuAndCpuDualQuaternionPositionsAgreeOnTheTwistedAndBentCylinder) {
  Renderer renderer = make_renderer();
  const CylinderModel m = cylinder_model();
  for (float degrees : {30.0f, 90.0f, 180.0f, 270.0f}) {
    const float a = glm::radians(degrees);
    EXPECT_LE(gpu_cpu_difference(renderer, m, sinew::test::cylinder_palette(a, {1, 0, 0}), SkinningMethod::kDualQuaternion), 1e-4)
        << "twist " << degrees;
    EXPECT_LE(gpu_cpu_difference(renderer, m, sinew::test::cylinder_palette(a, {0, 0, 1}), SkinningMethod::kDualQuaternion), 1e-4)
        << "bend " << degrees;
  }
  // Moved and turned as a whole, joint 1 also turned about a slanted axis.
  const glm::mat4 whole = glm::translate(glm::mat4(1.0f), {3, -1, 2}) * glm::rotate(glm::mat4(1.0f), 0.8f, {0, 1, 0});
  const std::vector<glm::mat4> palette = {whole, whole * glm::rotate(glm::mat4(1.0f), 2.0f, glm::normalize(glm::vec3(1, 1, 1)))};
  EXPECT_LE(gpu_cpu_difference(renderer, m, palette, SkinningMethod::kDualQuaternion), 1e-4);
  EXPECT_LE(gpu_cpu_difference(renderer, m, palette, SkinningMethod::kLinear), 1e-4);
}

TEST_F(DualQuatRenderTest, TheTextureBufferPaletteGivesTheSamePositions) {
  RendererOptions options;
  options.max_uniform_palette_joints = 0;  // every palette through the texture buffer
  Renderer renderer = make_renderer(options);
  const CylinderModel m = cylinder_model();
  EXPECT_LE(gpu_cpu_difference(renderer, m, sinew::test::cylinder_palette(kPi, {1, 0, 0}), SkinningMethod::kDualQuaternion), 1e-4);
}

TEST_F(DualQuatRenderTest, ScaledJointsAreStretchedAsOnTheCpu) {
  Renderer renderer = make_renderer();
  const CylinderModel m = cylinder_model();
  const std::vector<glm::mat4> palette = {
      glm::scale(glm::mat4(1.0f), {1.0f, 1.5f, 0.5f}),
      glm::rotate(glm::mat4(1.0f), 1.2f, glm::vec3(1, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f))};
  EXPECT_LE(gpu_cpu_difference(renderer, m, palette, SkinningMethod::kDualQuaternion), 1e-4);
}

TEST_F(DualQuatRenderTest, TheGpuTwistKeepsTheMidRingRoundWhereLinearSkinningPinchesIt) {
  Renderer renderer = make_renderer();
  const CylinderModel m = cylinder_model();
  ModelDesc desc{&m.skeleton, m.skins, m.meshes, {}, {}};
  RenderModel model = renderer.upload(desc);
  const auto palette = sinew::test::cylinder_palette(kPi, {1, 0, 0});
  const auto radius = [&](SkinningMethod method) {
    auto p = renderer.capture_skinned_positions(model, 0, palette, {SkinningMode::kGpu, false, method});
    EXPECT_TRUE(p.ok());
    float smallest = 1e30f;
    for (int s = 0; s < sinew::test::kCylinderSegments; ++s) {
      const glm::vec3 v = (*p)[sinew::test::cylinder_vertex(sinew::test::kCylinderMidRing, s)];
      smallest = std::min(smallest, std::hypot(v.y, v.z));
    }
    return smallest;
  };
  EXPECT_GE(radius(SkinningMethod::kDualQuaternion), 0.95f * sinew::test::kCylinderRadius);
  EXPECT_LT(radius(SkinningMethod::kLinear), 0.10f * sinew::test::kCylinderRadius);
}

}  // namespace
}  // namespace sinew::render
