// The Assimp path against independent readings of the same files: glTF against tinygltf's import,
// COLLADA against its <node> elements, BVH against a small reader of its own.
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

#include "assimp_import_support.hpp"

namespace sinew {
namespace {

using namespace assimp_test;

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
