// The Assimp path (FBX, COLLADA, BVH): invalid input first, then each shared asset against the
// facts of assets/README.md and against numbers read from the files themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "../../src/import/assimp_importer.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew {
namespace {

const std::filesystem::path kAssets = SINEW_ASSETS_DIR;
constexpr float kDurationTolerance_s = 1e-3f;
constexpr float kRelativeTolerance = 1e-3f;  // of the model's size

Asset load(const std::filesystem::path& file, const ImportOptions& options = {}) {
  auto asset = import_with_assimp(file, options);
  EXPECT_TRUE(asset.ok()) << (asset.ok() ? "" : asset.error().message);
  return asset.ok() ? std::move(asset.value()) : Asset{};
}

std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("sinew_assimp_test_" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<glm::mat4> model_at(const Asset& a, const Clip* clip, float t_s) {
  std::vector<Transform> local(a.skeleton.rest_local().begin(), a.skeleton.rest_local().end());
  if (clip != nullptr) {
    SamplingCache cache(*clip);
    sample_clip(*clip, a.skeleton.rest_local(), t_s, cache, local);
  }
  std::vector<glm::mat4> model(a.skeleton.joint_count());
  local_to_model(a.skeleton.parents(), local, model);
  return model;
}

float bbox_diagonal(const std::vector<glm::vec3>& points) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

const Clip* clip_named(const Asset& a, const std::string& name) {
  auto i = a.find_clip(name);
  return i ? &a.clips[*i] : nullptr;
}

void expect_names_present(const Asset& a, const std::vector<std::string>& names, const std::string& file) {
  for (const std::string& n : names) EXPECT_NE(a.skeleton.find(n), kNoJoint) << file << ": joint '" << n << "' missing";
}

// The rest pose against the bind pose. Skinned vertices land at M * v at bind time, M being the
// model matrix of `bind_node`: the mesh node for FBX (Assimp's offsets are relative to it); for
// COLLADA the skin's own frame (bind shape matrix), which here is the Armature node's. A joint
// whose rest model matrix equals its bind matrix has palette entry M; every vertex weighted only
// to such joints must land at M * v within 1e-3 of the model size. Files saved in a pose differ
// from their bind pose for some joints (FBX Lcl transforms are the pose at save time); those are
// counted, and their counts pinned, so a change shows.
struct RestVsBind {
  std::size_t joints_at_bind = 0;
  std::size_t joints_posed = 0;
  std::size_t vertices_checked = 0;
  std::size_t vertices = 0;
};

RestVsBind check_rest_against_bind(const Asset& a, const std::string& bind_node) {
  RestVsBind r;
  const JointIndex node = a.skeleton.find(bind_node);
  EXPECT_NE(node, kNoJoint) << bind_node;
  if (node == kNoJoint) return r;
  const std::vector<glm::mat4> model = model_at(a, nullptr, 0.0f);
  const glm::mat4& m = model[static_cast<std::size_t>(node)];
  for (const Mesh& mesh : a.meshes) {
    if (mesh.skin < 0) continue;
    const Skin& skin = a.skins[static_cast<std::size_t>(mesh.skin)];
    std::vector<glm::mat4> palette(skin.joints.size());
    compute_skinning_palette(skin, model, palette);
    std::vector<glm::vec3> out(mesh.positions.size()), expected(mesh.positions.size());
    skin_vertices(mesh.positions, {}, mesh.influences, palette, out, {});
    for (std::size_t v = 0; v < out.size(); ++v) expected[v] = glm::vec3(m * glm::vec4(mesh.positions[v], 1.0f));
    const float size = bbox_diagonal(expected);
    const float tolerance = kRelativeTolerance * size;
    std::vector<bool> at_bind(skin.joints.size());
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
      float worst = 0.0f;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, glm::length(glm::vec3(palette[k][c] - m[c])) / glm::length(glm::vec3(m[c])));
      const float worst_t = glm::length(glm::vec3(palette[k][3] - m[3])) / size;
      at_bind[k] = worst < 1e-3f && worst_t < kRelativeTolerance;
      ++(at_bind[k] ? r.joints_at_bind : r.joints_posed);
    }
    const InfluenceSet& set = mesh.influences[0];
    for (std::size_t v = 0; v < out.size(); ++v) {
      ++r.vertices;
      bool rigid = true;
      for (int c = 0; c < 4; ++c) rigid = rigid && (set.weights[v][c] == 0.0f || at_bind[set.joints[v][c]]);
      if (!rigid) continue;
      ++r.vertices_checked;
      EXPECT_LT(glm::length(out[v] - expected[v]), tolerance) << mesh.name << " vertex " << v;
    }
  }
  EXPECT_GT(r.vertices_checked, r.vertices / 2) << "too few vertices weighted to joints at their bind pose";
  return r;
}

void expect_weights_normalised(const Asset& a) {
  for (const Mesh& mesh : a.meshes) {
    if (mesh.skin < 0) continue;
    ASSERT_EQ(mesh.influences.size(), 1u);
    const InfluenceSet& set = mesh.influences[0];
    const std::size_t joints = a.skins[static_cast<std::size_t>(mesh.skin)].joints.size();
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec4 w = set.weights[v];
      EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-5f) << mesh.name << " vertex " << v;
      for (int c = 0; c < 4; ++c) {
        EXPECT_GE(w[c], 0.0f);
        EXPECT_LT(set.joints[v][c], joints);
      }
    }
  }
}

bool has_warning(const Asset& a, const std::string& part) {
  return std::any_of(a.warnings.begin(), a.warnings.end(), [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

// ---- Invalid input ---------------------------------------------------------------------------

TEST(AssimpImportErrors, MissingFileNamesIt) {
  auto r = import_with_assimp(kAssets / "nope" / "missing.fbx");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("missing.fbx"), std::string::npos) << r.error().message;
}

TEST(AssimpImportErrors, CorruptFbxNamesTheFileAndAssimp) {
  const auto file = temp_dir("corrupt") / "garbage.fbx";
  {
    std::ofstream out(file, std::ios::binary);
    for (int i = 0; i < 4096; ++i) out.put(static_cast<char>((i * 7919 + 13) % 251));
  }
  auto r = import_with_assimp(file);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(file.string()), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("Assimp could not import it"), std::string::npos) << r.error().message;
}

TEST(AssimpImportErrors, TruncatedFbxIsAnError) {
  const auto file = temp_dir("truncated") / "half.fbx";
  std::ifstream in(kAssets / "AssimpAnimationWithSkeleton" / "animation_with_skeleton.fbx", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() / 2);
  std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  auto r = import_with_assimp(file);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(file.string()), std::string::npos) << r.error().message;
}

TEST(AssimpImportErrors, EmptyFileIsAnError) {
  const auto file = temp_dir("empty") / "empty.dae";
  std::ofstream(file, std::ios::binary).flush();
  auto r = import_with_assimp(file);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(file.string()), std::string::npos) << r.error().message;
}

constexpr const char* kTinyBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT Leg
  {
    OFFSET 0 -1 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    End Site
    {
      OFFSET 0 -1 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
0 1 0 0 0 0 0 0 0
0 1 0 0 0 0 LEGZ 0 0
)";

TEST(AssimpImportErrors, NonFiniteKeyNamesFileClipAndNode) {
  for (const char* bad : {"nan", "1e999"}) {
    const auto file = temp_dir("nan") / "nan.bvh";
    std::string text = kTinyBvh;
    text.replace(text.find("LEGZ"), 4, bad);
    std::ofstream(file) << text;
    auto r = import_with_assimp(file);
    ASSERT_FALSE(r.ok()) << bad;
    const std::string& m = r.error().message;
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
    EXPECT_NE(m.find("'Motion'"), std::string::npos) << m;
    EXPECT_NE(m.find("'Leg'"), std::string::npos) << m;
    EXPECT_NE(m.find("not finite"), std::string::npos) << m;
  }
}

TEST(AssimpImportErrors, TinyBvhLoadsWhenFinite) {
  const auto file = temp_dir("tiny") / "tiny.bvh";
  std::string text = kTinyBvh;
  text.replace(text.find("LEGZ"), 4, "90");
  std::ofstream(file) << text;
  Asset a = load(file);
  ASSERT_EQ(a.skeleton.joint_count(), 3u);  // Hips, Leg and the End Site node
  ASSERT_EQ(a.clips.size(), 1u);
  EXPECT_NEAR(a.clips[0].duration_s(), 1.0f, 1e-6f);  // 2 frames x 0.5 s
  // At t = 0.5 s the leg is turned 90 degrees about z: its end moves from (0,-1,0) to (1,0,0).
  const auto model = model_at(a, &a.clips[0], 0.5f);
  const glm::vec3 end(model[2][3]);
  EXPECT_NEAR(end.x, 1.0f, 1e-5f);
  EXPECT_NEAR(end.y, 0.0f, 1e-5f);
}

// Assimp 5.2.5's COLLADA parser rejects numbers with leading blanks ("<color>  0.0 ..."), which
// this file has: the error must say so rather than give a wrong asset.
TEST(AssimpImportErrors, LibraryAnimationClipsDaeFailsClearlyInAssimp525) {
  const auto file = kAssets / "AssimpLibraryAnimationClips" / "library_animation_clips.dae";
  auto r = import_with_assimp(file);
  if (r.ok()) {  // a newer Assimp: then the clips must be right
    ASSERT_EQ(r->clips.size(), 2u);
    EXPECT_TRUE(r->find_clip("bend").has_value());
    EXPECT_TRUE(r->find_clip("turn").has_value());
    return;
  }
  EXPECT_NE(r.error().message.find(file.string()), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("Assimp could not import it"), std::string::npos) << r.error().message;
}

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

// ---- Cross-check with the glTF path ----------------------------------------------------------

// Assimp also reads glTF: its joints, clips and skinned vertices must agree with tinygltf's import
// of the same file, which follows the spec to the letter (the golden-pose tests check it).
void cross_check_with_gltf(const std::filesystem::path& file) {
  Asset viaAssimp = load(file);
  auto viaGltf = import_gltf(file);
  ASSERT_TRUE(viaGltf.ok()) << viaGltf.error().message;
  ASSERT_EQ(viaAssimp.clips.size(), viaGltf->clips.size());
  ASSERT_FALSE(viaAssimp.meshes.empty());
  ASSERT_EQ(viaAssimp.images.size(), viaGltf->images.size());
  for (std::size_t i = 0; i < viaAssimp.images.size(); ++i) {  // embedded "*N" textures decoded
    EXPECT_EQ(viaAssimp.images[i].width, viaGltf->images[i].width);
    EXPECT_EQ(viaAssimp.images[i].rgba8, viaGltf->images[i].rgba8);
  }
  // UVs keep glTF's top-left origin (aiProcess_FlipUVs undoes Assimp's flip): every Assimp vertex
  // has a glTF vertex with the same bind position and UV.
  std::size_t unmatched_uv = 0;
  for (const Mesh& ma : viaAssimp.meshes) {
    for (std::size_t v = 0; v < ma.positions.size(); ++v) {
      bool found = false;
      for (const Mesh& mg : viaGltf->meshes) {
        for (std::size_t w = 0; w < mg.positions.size() && !found; ++w) {
          found = glm::length(ma.positions[v] - mg.positions[w]) < 1e-5f && !mg.uv0.empty() &&
                  glm::length(ma.uv0[v] - mg.uv0[w]) < 1e-5f;
        }
      }
      unmatched_uv += found ? 0 : 1;
    }
  }
  EXPECT_EQ(unmatched_uv, 0u) << file;
  for (std::size_t c = 0; c < viaAssimp.clips.size(); ++c) {
    EXPECT_NEAR(viaAssimp.clips[c].duration_s(), viaGltf->clips[c].duration_s(), 1e-4f);
    for (int step = 0; step <= 4; ++step) {
      const float t = viaGltf->clips[c].duration_s() * static_cast<float>(step) / 4.0f;
      const auto ma = model_at(viaAssimp, &viaAssimp.clips[c], t);
      const auto mg = model_at(*viaGltf, &viaGltf->clips[c], t);
      for (std::size_t j = 0; j < viaGltf->skeleton.joint_count(); ++j) {
        const JointIndex ja = viaAssimp.skeleton.find(viaGltf->skeleton.names()[j]);
        ASSERT_NE(ja, kNoJoint) << viaGltf->skeleton.names()[j];
        for (int col = 0; col < 4; ++col) {
          for (int row = 0; row < 3; ++row) {
            EXPECT_NEAR(ma[static_cast<std::size_t>(ja)][col][row], mg[j][col][row], 1e-3f)
                << file << " clip " << c << " t=" << t << " joint " << viaGltf->skeleton.names()[j];
          }
        }
      }
      // Skinned vertices: every Assimp vertex (joined, reordered) is one of the glTF path's.
      auto skinned = [&](const Asset& a, const std::vector<glm::mat4>& model) {
        std::vector<glm::vec3> all;
        for (const Mesh& mesh : a.meshes) {
          if (mesh.skin < 0) continue;
          const Skin& skin = a.skins[static_cast<std::size_t>(mesh.skin)];
          std::vector<glm::mat4> palette(skin.joints.size());
          compute_skinning_palette(skin, model, palette);
          std::vector<glm::vec3> out(mesh.positions.size());
          if (mesh.influences.size() == 1) {
            skin_vertices(mesh.positions, {}, mesh.influences, palette, out, {});
          } else {  // the glTF path keeps every set; limit like Assimp's path for comparison
            const InfluenceSet four = strongest_four_influences(mesh.influences, mesh.positions.size());
            skin_vertices(mesh.positions, {}, std::span(&four, 1), palette, out, {});
          }
          all.insert(all.end(), out.begin(), out.end());
        }
        return all;
      };
      const auto va = skinned(viaAssimp, ma);
      const auto vg = skinned(*viaGltf, mg);
      ASSERT_FALSE(va.empty());
      ASSERT_FALSE(vg.empty());
      const float tolerance = kRelativeTolerance * bbox_diagonal(vg);
      float worst = 0.0f;
      for (const glm::vec3& p : va) {
        float best = INFINITY;
        for (const glm::vec3& q : vg) best = std::min(best, glm::length(p - q));
        worst = std::max(worst, best);
      }
      EXPECT_LT(worst, tolerance) << file << " clip " << c << " t=" << t;
    }
  }
}

TEST(AssimpImportGltfCrossCheck, Fox) { cross_check_with_gltf(kAssets / "Fox" / "Fox.glb"); }

TEST(AssimpImportGltfCrossCheck, CesiumMan) { cross_check_with_gltf(kAssets / "CesiumMan" / "CesiumMan.glb"); }

// ---- COLLADA -------------------------------------------------------------------------------

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The name attributes of the file's <node type="JOINT"> elements.
std::vector<std::string> collada_joint_names(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  std::vector<std::string> names;
  const std::regex node_tag("<node[^>]*>");
  const std::regex name_attr("name=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), node_tag); it != std::sregex_iterator(); ++it) {
    const std::string tag = it->str();
    std::smatch m;
    if (tag.find("type=\"JOINT\"") != std::string::npos && std::regex_search(tag, m, name_attr)) names.push_back(m[1]);
  }
  return names;
}

TEST(AssimpImportCollada, Stormtrooper) {
  const auto file = kAssets / "Stormtrooper" / "stormtrooper.dae";
  Asset a = load(file);
  const auto joints = collada_joint_names(file);
  EXPECT_EQ(joints.size(), 65u);
  expect_names_present(a, joints, file.string());  // names as in the file ("mixamorig:Hips")
  EXPECT_EQ(a.skeleton.joint_count(), 68u);         // + Scene, Armature, the mesh node
  EXPECT_EQ(std::count(a.is_skin_joint.begin(), a.is_skin_joint.end(), true), 52);
  ASSERT_EQ(a.clips.size(), 1u);
  const Clip& clip = a.clips[0];
  EXPECT_NEAR(clip.duration_s(), 3.8667f, kDurationTolerance_s);
  ASSERT_FALSE(clip.times().empty());
  // Key times are kept relative to time 0: the timeline starts at 0.0333 s.
  EXPECT_NEAR(*std::min_element(clip.times().begin(), clip.times().end()), 0.0333f, kDurationTolerance_s);
  ASSERT_EQ(a.meshes.size(), 1u);
  EXPECT_EQ(a.meshes[0].indices.size(), 3u * 6518u);
  ASSERT_EQ(a.materials.size(), 1u);
  ASSERT_EQ(a.materials[0].base_color_texture, 0);
  ASSERT_EQ(a.images.size(), 1u);
  EXPECT_EQ(a.images[0].width, 1024);
  EXPECT_EQ(a.images[0].rgba8.size(), 1024u * 1024u * 4u);
  EXPECT_EQ(a.meshes[0].uv0.size(), a.meshes[0].positions.size());
  // The bind shape matrix equals the Armature node's transform: skinned vertices land in its frame,
  // not the (identity) mesh node's, as COLLADA defines and Assimp's offsets carry.
  const RestVsBind rb = check_rest_against_bind(a, "Armature");
  EXPECT_EQ(rb.joints_at_bind, 52u);
  EXPECT_EQ(rb.joints_posed, 0u);
  EXPECT_EQ(rb.vertices_checked, rb.vertices);
  expect_weights_normalised(a);
}

TEST(AssimpImportCollada, MissingTextureIsAWarningAndAnEmptyImage) {
  const auto dir = temp_dir("notexture");
  std::filesystem::copy_file(kAssets / "Stormtrooper" / "stormtrooper.dae", dir / "stormtrooper.dae",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(dir / "Stormtrooper_D.jpg");
  Asset a = load(dir / "stormtrooper.dae");
  ASSERT_EQ(a.images.size(), 1u);
  EXPECT_EQ(a.images[0].width, 0);
  EXPECT_EQ(a.materials[0].base_color_texture, 0);
  EXPECT_TRUE(has_warning(a, "Stormtrooper_D.jpg"));
}

// ---- BVH -----------------------------------------------------------------------------------

// A small BVH reader for checking: joint names in file order, End Site count, each joint's
// channels and the values of frame `frame`.
struct BvhJoint {
  std::string name;
  std::vector<std::string> channels;
  std::vector<float> values;  // of the requested frame
};

struct BvhFile {
  std::vector<BvhJoint> joints;
  int end_sites = 0;
  int frames = 0;
  double frame_time = 0.0;
};

BvhFile read_bvh(const std::filesystem::path& file, int frame) {
  std::istringstream in(read_text(file));
  BvhFile bvh;
  std::string word;
  while (in >> word && word != "MOTION") {
    if (word == "ROOT" || word == "JOINT") {
      BvhJoint j;
      in >> j.name;
      bvh.joints.push_back(j);
    } else if (word == "End") {
      ++bvh.end_sites;
    } else if (word == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int i = 0; i < n; ++i) {
        std::string c;
        in >> c;
        bvh.joints.back().channels.push_back(c);
      }
    }
  }
  in >> word >> bvh.frames >> word >> word >> bvh.frame_time;  // "Frames: N" "Frame Time: T"
  for (int f = 0; f <= frame; ++f) {
    for (BvhJoint& j : bvh.joints) {
      j.values.resize(j.channels.size());
      for (float& v : j.values) in >> v;
    }
  }
  return bvh;
}

// The joint's local transform from its BVH channels: rotations applied in the listed order
// (R = R1 * R2 * R3), translation from the position channels (else `offset`).
Transform bvh_local(const BvhJoint& j, const glm::vec3& offset) {
  Transform t;
  t.translation = offset;
  glm::quat r(1.0f, 0.0f, 0.0f, 0.0f);
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    const std::string& ch = j.channels[c];
    const float v = j.values[c];
    const int axis = ch[0] - 'X';
    if (ch.find("position") != std::string::npos) {
      t.translation[axis] = v;
    } else {
      glm::vec3 a(0.0f);
      a[axis] = 1.0f;
      r = r * glm::angleAxis(glm::radians(v), a);
    }
  }
  t.rotation = r;
  return t;
}

void check_bvh(const std::filesystem::path& file, std::size_t joints, int end_sites, float duration_s) {
  Asset a = load(file);
  for (int frame : {0, 100}) {
    const BvhFile bvh = read_bvh(file, frame);
    ASSERT_EQ(bvh.joints.size(), joints);
    EXPECT_EQ(bvh.end_sites, end_sites);
    if (frame == 0) {
      EXPECT_NEAR(bvh.frames * bvh.frame_time, duration_s, kDurationTolerance_s);
      // Assimp makes a node of every End Site; they are kept as joints (the last bone's end).
      EXPECT_EQ(a.skeleton.joint_count(), joints + static_cast<std::size_t>(end_sites));
      for (const BvhJoint& j : bvh.joints) EXPECT_NE(a.skeleton.find(j.name), kNoJoint) << j.name;
      ASSERT_EQ(a.clips.size(), 1u);
      EXPECT_NEAR(a.clips[0].duration_s(), duration_s, kDurationTolerance_s);  // frames x frame time
    }
    // The sampled pose at the frame's time equals the file's numbers, joint by joint.
    std::vector<Transform> local(a.skeleton.joint_count());
    SamplingCache cache(a.clips[0]);
    sample_clip(a.clips[0], a.skeleton.rest_local(), static_cast<float>(frame * bvh.frame_time), cache, local);
    for (const BvhJoint& j : bvh.joints) {
      const auto index = static_cast<std::size_t>(a.skeleton.find(j.name));
      const Transform expected = bvh_local(j, a.skeleton.rest_local()[index].translation);
      const Transform& got = local[index];
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got.translation[c], expected.translation[c], 1e-3f) << j.name << " frame " << frame;
      EXPECT_GT(std::abs(glm::dot(got.rotation, expected.rotation)), 1.0f - 1e-5f) << j.name << " frame " << frame;
    }
  }
}

TEST(AssimpImportBvh, Pirouette) { check_bvh(kAssets / "Pirouette" / "pirouette.bvh", 43, 14, 4.933f); }

TEST(AssimpImportBvh, Cmu0101) { check_bvh(kAssets / "CMU_01_01" / "01_01.bvh", 31, 7, 22.933f); }

TEST(AssimpImportBvh, FrameZeroRootPositionFromTheMotionLine) {
  // Read the first MOTION line by hand: its first three numbers are the root's position.
  const auto file = kAssets / "Pirouette" / "pirouette.bvh";
  std::istringstream in(read_text(file));
  std::string line;
  while (std::getline(in, line) && line.rfind("Frame Time", 0) != 0) {}
  std::getline(in, line);
  std::istringstream first(line);
  glm::vec3 root;
  first >> root.x >> root.y >> root.z;
  EXPECT_NEAR(root.x, 15.3137f, 1e-4f);  // the file's numbers, as a sanity check of the reading
  Asset a = load(file);
  const auto model = model_at(a, &a.clips[0], 0.0f);
  const glm::vec3 hip(model[static_cast<std::size_t>(a.skeleton.find("hip"))][3]);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(hip[c], root[c], 1e-3f);
}

}  // namespace
}  // namespace sinew
