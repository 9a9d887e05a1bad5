// The Assimp path, FBX and the static formats: each shared asset against the facts of
// assets/README.md and against numbers read from the files themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "assimp_import_support.hpp"

namespace sinew {
namespace {

using namespace assimp_test;

// ---- FBX ---------------------------------------------------------------------------------------

// The 66 LimbNode models of PabLocomotion/skeleton.fbx, read from the binary FBX's Objects section.
const std::vector<std::string> kPabSkeletonLimbNodes = {
    "Pelvis", "Spine", "Spine1", "Spine2", "Spine3", "Neck", "Head", "Bip01 HeadNub", "LeftShoulder", "LeftArm",
    "LeftForeArm", "Lefthand", "LeftHandThumb1", "LeftHandThumb2", "LeftHandThumb3", "Bip01 L Finger0Nub",
    "LeftHandIndex1", "LeftHandIndex2", "LeftHandIndex3", "Bip01 L Finger1Nub", "LeftHandMiddle1",
    "LeftHandMiddle2", "LeftHandMiddle3", "Bip01 L Finger2Nub", "LeftHandRing1", "LeftHandRing2",
    "LeftHandRing3", "Bip01 L Finger3Nub", "LeftHandRingPinky1", "LeftHandRingPinky2", "LeftHandRingPinky3",
    "Bip01 L Finger4Nub", "RightShoulder", "RightArm", "RightForeArm", "RightHand", "RightHandThumb1",
    "RightHandThumb2", "RightHandThumb3", "Bip01 R Finger0Nub", "RightHandIndex1", "RightHandIndex2",
    "RightHandIndex3", "Bip01 R Finger1Nub", "RightHandMiddle1", "RightHandMiddle2", "RightHandMiddle3",
    "Bip01 R Finger2Nub", "RightHandRing1", "RightHandRing2", "RightHandRing3", "Bip01 R Finger3Nub",
    "RightHandPinky1", "RightHandPinky2", "RightHandPinky3", "Bip01 R Finger4Nub", "LeftUpLeg", "LeftLeg",
    "LeftFoot", "LeftFootThumb1", "Bip01 L Toe0Nub", "RightUpLeg", "RightLeg", "RightFoot", "RightFootThumb1",
    "Bip01 R Toe0Nub"};

// locomotions.fbx spells the end nodes without blanks ("Bip01HeadNub").
std::vector<std::string> locomotion_names() {
  std::vector<std::string> names = kPabSkeletonLimbNodes;
  for (std::string& n : names) {
    if (n.rfind("Bip01 ", 0) == 0) n.erase(std::remove(n.begin(), n.end(), ' '), n.end());
  }
  return names;
}

TEST(AssimpImportFbx, PabSkeleton) {
  const auto file = kAssets / "PabLocomotion" / "skeleton.fbx";
  Asset a = load(file);
  // 66 LimbNodes + the Hips null above them + Assimp's RootNode + the mesh node.
  EXPECT_EQ(a.skeleton.joint_count(), 69u);
  expect_names_present(a, kPabSkeletonLimbNodes, file.string());
  EXPECT_NE(a.skeleton.find("Hips"), kNoJoint);
  EXPECT_EQ(a.skeleton.find("Hips_$AssimpFbx$_Translation"), kNoJoint);
  EXPECT_EQ(std::count(a.is_skin_joint.begin(), a.is_skin_joint.end(), true), 53);  // 53 clusters
  EXPECT_TRUE(std::all_of(a.joint_node.begin(), a.joint_node.end(), [](int n) { return n == -1; }));
  ASSERT_EQ(a.clips.size(), 1u);
  EXPECT_EQ(a.clips[0].name(), "Take 001");
  EXPECT_NEAR(a.clips[0].duration_s(), 5.0f, kDurationTolerance_s);  // LocalStop, keys only at 0
  ASSERT_EQ(a.skins.size(), 1u);
  ASSERT_EQ(a.meshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].skin, 0);
  EXPECT_EQ(a.skins[0].joints.size(), 53u);
  EXPECT_FALSE(a.meshes[0].normals.empty());
  EXPECT_EQ(a.meshes[0].submeshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].submeshes[0].material, 0);
  ASSERT_EQ(a.materials.size(), 1u);
  EXPECT_NEAR(a.materials[0].base_color_factor.x, 0.588235f, 1e-5f);
  const RestVsBind rb = check_rest_against_bind(a, "GENERIC MAN new");
  // Fingers 2 and 3 and the first finger joints' rotations are curled in the saved pose.
  EXPECT_EQ(rb.joints_at_bind, 23u);
  EXPECT_EQ(rb.joints_posed, 30u);
  expect_weights_normalised(a);
  EXPECT_TRUE(has_warning(a, "more than 4 influences"));
}

TEST(AssimpImportFbx, PabLocomotionsClipsAndPosture) {
  const auto file = kAssets / "PabLocomotion" / "locomotions.fbx";
  Asset a = load(file);
  // 66 LimbNodes + Hips + "Bip01 Footsteps" (animated) + RootNode.
  EXPECT_EQ(a.skeleton.joint_count(), 69u);
  expect_names_present(a, locomotion_names(), file.string());
  EXPECT_TRUE(a.meshes.empty());
  EXPECT_TRUE(a.skins.empty());
  ASSERT_EQ(a.clips.size(), 3u);
  const std::pair<const char*, float> expected[] = {{"jog", 0.8f}, {"run", 0.6667f}, {"walk", 1.3333f}};
  for (const auto& [name, duration] : expected) {
    const Clip* clip = clip_named(a, name);
    ASSERT_NE(clip, nullptr) << name;
    EXPECT_NEAR(clip->duration_s(), duration, kDurationTolerance_s) << name;
    // Y up, centimetres: the head stays well above the hips and the hips above the feet. A lost
    // pre-rotation on Hips would lay the figure down; a doubled rest translation would float it.
    for (float t = 0.0f; t <= clip->duration_s(); t += 0.1f) {
      const auto model = model_at(a, clip, t);
      auto y = [&](const char* joint) { return model[static_cast<std::size_t>(a.skeleton.find(joint))][3].y; };
      const float support_foot = std::min(y("LeftFoot"), y("RightFoot"));
      EXPECT_GT(y("Head") - y("Pelvis"), 40.0f) << name << " t=" << t;
      EXPECT_GT(y("Pelvis") - support_foot, 60.0f) << name << " t=" << t;
      EXPECT_LT(y("Head"), 200.0f) << name << " t=" << t;
      EXPECT_GT(support_foot, -5.0f) << name << " t=" << t;
      EXPECT_LT(support_foot, 30.0f) << name << " t=" << t;
    }
  }
}

// With pivots preserved Assimp makes `_$AssimpFbx$_` helper nodes; folded back by the importer they
// must give the same model-space pose as Assimp's own baking, at rest and through every clip.
TEST(AssimpImportFbx, PivotHelpersFoldToAssimpsBaking) {
  for (const char* rel : {"PabLocomotion/skeleton.fbx", "PabLocomotion/locomotions.fbx",
                          "AssimpAnimationWithSkeleton/animation_with_skeleton.fbx"}) {
    const auto file = kAssets / rel;
    auto baked = assimp_detail::import_with_assimp(file, {}, {false});
    auto folded = assimp_detail::import_with_assimp(file, {}, {true});
    ASSERT_TRUE(baked.ok() && folded.ok()) << rel;
    ASSERT_EQ(baked->skeleton.joint_count(), folded->skeleton.joint_count()) << rel;
    ASSERT_EQ(baked->clips.size(), folded->clips.size()) << rel;
    for (std::size_t j = 0; j < baked->skeleton.joint_count(); ++j) {
      EXPECT_EQ(baked->skeleton.names()[j], folded->skeleton.names()[j]) << rel;
    }
    for (std::size_t c = 0; c <= baked->clips.size(); ++c) {
      const Clip* cb = c < baked->clips.size() ? &baked->clips[c] : nullptr;
      const Clip* cf = c < folded->clips.size() ? &folded->clips[c] : nullptr;
      const float duration = cb != nullptr ? cb->duration_s() : 0.0f;
      for (float t = 0.0f; t <= duration; t += duration > 0.0f ? duration / 7.0f : 1.0f) {
        const auto mb = model_at(*baked, cb, t);
        const auto mf = model_at(*folded, cf, t);
        for (std::size_t j = 0; j < mb.size(); ++j) {
          for (int col = 0; col < 4; ++col) {
            const float tol = col == 3 ? 1e-2f : 1e-4f;  // centimetres / unitless
            for (int row = 0; row < 3; ++row) {
              EXPECT_NEAR(mb[j][col][row], mf[j][col][row], tol)
                  << rel << " clip " << c << " t=" << t << " joint " << baked->skeleton.names()[j];
            }
          }
        }
        if (duration == 0.0f) break;
      }
    }
  }
}

// An animated pivot helper (what Assimp makes of animated FBX pivots) folded into its real node:
// written as BVH, whose joint names may be anything, so the helper's channel is real data (Assimp
// reads BVH positions only from joints with rotation channels too).
TEST(AssimpImportFbx, AnimatedPivotHelperIsComposedIntoTheRealNode) {
  const auto file = temp_dir("helper") / "helper.bvh";
  std::ofstream(file) << R"(HIERARCHY
ROOT A_$AssimpFbx$_Translation
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT A
  {
    OFFSET 0 1 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    End Site
    {
      OFFSET 0 1 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
1 2 3 0 0 0 0 0 0
4 5 6 0 0 0 90 0 0
)";
  Asset a = load(file);
  ASSERT_EQ(a.skeleton.joint_count(), 2u);  // A and its End Site; the helper is folded away
  const JointIndex joint = a.skeleton.find("A");
  ASSERT_EQ(joint, 0);
  EXPECT_EQ(a.skeleton.parents()[0], kNoJoint);
  ASSERT_EQ(a.clips.size(), 1u);
  // End = translation(t) + offset(0,1,0) + Rz(angle(t)) * (0,1,0).
  const std::pair<float, glm::vec3> expected[] = {{0.0f, {1, 4, 3}}, {0.25f, {2.5f - std::sqrt(0.5f), 4.5f + std::sqrt(0.5f), 4.5f}}, {0.5f, {3, 6, 6}}};
  for (const auto& [t, end] : expected) {
    const auto model = model_at(a, &a.clips[0], t);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(model[1][3][c], end[c], 1e-4f) << "t=" << t;
  }
}

TEST(AssimpImportFbx, AnimationWithSkeleton) {
  const auto file = kAssets / "AssimpAnimationWithSkeleton" / "animation_with_skeleton.fbx";
  Asset a = load(file);
  const std::vector<std::string> limb_nodes = {"Bone",     "Bone.001", "Bone.002", "Bone.003",     "Bone.004",    "Bone.005",
                                               "Bone.006", "Bone.007", "Bone.008", "Bone.009",     "Bone.010",    "Bone.011",
                                               "Bone.012", "Bone.013", "Bone.006_end", "Bone.013_end"};
  expect_names_present(a, limb_nodes, file.string());
  // 16 LimbNodes + Armature + the mesh node Cube + RootNode; Light and Camera are not joints.
  EXPECT_EQ(a.skeleton.joint_count(), 19u);
  EXPECT_EQ(a.skeleton.find("Light"), kNoJoint);
  EXPECT_EQ(std::count(a.is_skin_joint.begin(), a.is_skin_joint.end(), true), 14);  // 14 clusters
  ASSERT_EQ(a.clips.size(), 1u);
  EXPECT_EQ(a.clips[0].name(), "Armature|ArmatureAction");
  EXPECT_NEAR(a.clips[0].duration_s(), 0.8333f, kDurationTolerance_s);
  ASSERT_EQ(a.meshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].skin, 0);
  const RestVsBind rb = check_rest_against_bind(a, "Cube");
  EXPECT_EQ(rb.joints_at_bind, 12u);
  EXPECT_EQ(rb.joints_posed, 2u);  // Bone.005 and Bone.006 are saved turned
  expect_weights_normalised(a);
  EXPECT_TRUE(has_warning(a, "more than 4 influences"));

  ImportOptions all;
  all.all_nodes = true;
  Asset every = load(file, all);
  EXPECT_EQ(every.skeleton.joint_count(), 21u);  // + Light, Camera
}

// ---- Static formats ----------------------------------------------------------------------------

TEST(AssimpImportObj, StaticMeshIsRigidOnItsNodeAndMissingTextureWarns) {
  const auto dir = temp_dir("obj");
  std::ofstream(dir / "tri.mtl") << "newmtl red\nKd 1 0 0\nmap_Kd textures/missing.png\n";
  std::ofstream(dir / "tri.obj") << "mtllib tri.mtl\no Tri\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                    "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nusemtl red\nf 1/1 2/2 4/4 3/3\n";
  Asset a = load(dir / "tri.obj");
  ASSERT_EQ(a.meshes.size(), 1u);
  const Mesh& mesh = a.meshes[0];
  EXPECT_EQ(mesh.skin, -1);
  ASSERT_NE(mesh.rigid_joint, kNoJoint);
  EXPECT_EQ(mesh.indices.size(), 6u);  // the quad, triangulated
  EXPECT_EQ(mesh.normals.size(), mesh.positions.size());  // generated
  ASSERT_EQ(mesh.uv0.size(), mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {  // v flipped to a top-left origin
    EXPECT_NEAR(mesh.uv0[v].x, mesh.positions[v].x, 1e-6f);
    EXPECT_NEAR(mesh.uv0[v].y, 1.0f - mesh.positions[v].y, 1e-6f);
  }
  ASSERT_EQ(mesh.submeshes.size(), 1u);
  const int m = mesh.submeshes[0].material;
  ASSERT_GE(m, 0);
  EXPECT_EQ(a.materials[static_cast<std::size_t>(m)].base_color_factor, glm::vec4(1, 0, 0, 1));
  const int image = a.materials[static_cast<std::size_t>(m)].base_color_texture;
  ASSERT_GE(image, 0);
  EXPECT_EQ(a.images[static_cast<std::size_t>(image)].width, 0);
  EXPECT_TRUE(has_warning(a, "missing.png"));
  EXPECT_TRUE(a.clips.empty());
}

}  // namespace
}  // namespace sinew
