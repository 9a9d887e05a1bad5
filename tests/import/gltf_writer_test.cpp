// write_glb: the assets of assets/ written as .glb and read back through import_gltf give the same
// skeleton (node j = joint j), skins, meshes, materials and, sampled every 1/120 s, the same
// model-space poses (to 1e-6 of the character's size: quaternion keys are renormalised on the way
// in; rotation columns compared relative to their length); and the file is valid glTF by the structure rules an independent loader relies on (every
// reference in range, accessors inside their views and views inside the buffer, POSITION and
// animation-input min/max equal to the data, increasing key times, a node forest).
#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "sinew/import/asset.hpp"
#include "sinew/import/gltf_writer.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;
const fs::path kAssets = SINEW_ASSETS_DIR;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sinew_gltf_writer_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

float extent(const Asset& a) {
  std::vector<glm::mat4> m(a.skeleton.joint_count());
  local_to_model(a.skeleton.parents(), a.skeleton.rest_local(), m);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& x : m) {
    lo = glm::min(lo, glm::vec3(x[3]));
    hi = glm::max(hi, glm::vec3(x[3]));
  }
  for (const Mesh& mesh : a.meshes)
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return std::max(glm::length(hi - lo), 1e-3f);
}

std::size_t component_bytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// The structure an independent loader relies on, checked on the file as tinygltf reads it.
void expect_valid_gltf(const fs::path& file) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, file.string())) << err;
  EXPECT_EQ(m.asset.version, "2.0");
  ASSERT_EQ(m.buffers.size(), 1u);
  const std::size_t buffer_bytes = m.buffers[0].data.size();
  for (const auto& v : m.bufferViews) {
    EXPECT_EQ(v.buffer, 0);
    EXPECT_LE(v.byteOffset + v.byteLength, buffer_bytes);
  }
  for (std::size_t i = 0; i < m.accessors.size(); ++i) {
    const auto& a = m.accessors[i];
    ASSERT_GE(a.bufferView, 0);
    ASSERT_LT(static_cast<std::size_t>(a.bufferView), m.bufferViews.size());
    const auto& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const std::size_t elem = component_bytes(a.componentType) * static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)));
    ASSERT_GT(elem, 0u) << "accessor " << i;
    EXPECT_EQ(a.byteOffset % component_bytes(a.componentType), 0u) << "accessor " << i;
    EXPECT_LE(a.byteOffset + a.count * elem, v.byteLength) << "accessor " << i;
    EXPECT_GT(a.count, 0u) << "accessor " << i;
  }
  auto floats = [&](int index) {
    const auto& a = m.accessors[static_cast<std::size_t>(index)];
    const auto& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const float* p = reinterpret_cast<const float*>(m.buffers[0].data.data() + v.byteOffset + a.byteOffset);
    return std::vector<float>(p, p + a.count * static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type))));
  };
  auto expect_bounds = [&](int index, const char* what) {
    const auto& a = m.accessors[static_cast<std::size_t>(index)];
    const auto n = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)));
    ASSERT_EQ(a.minValues.size(), n) << what;
    ASSERT_EQ(a.maxValues.size(), n) << what;
    const std::vector<float> x = floats(index);
    for (std::size_t c = 0; c < n; ++c) {
      double lo = 1e300, hi = -1e300;
      for (std::size_t k = c; k < x.size(); k += n) lo = std::min(lo, double(x[k])), hi = std::max(hi, double(x[k]));
      EXPECT_EQ(a.minValues[c], lo) << what;
      EXPECT_EQ(a.maxValues[c], hi) << what;
    }
  };
  // Nodes: a forest; the scene lists exactly its roots.
  std::vector<int> parent(m.nodes.size(), -1);
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children) {
      ASSERT_GE(c, 0);
      ASSERT_LT(static_cast<std::size_t>(c), m.nodes.size());
      EXPECT_EQ(parent[static_cast<std::size_t>(c)], -1) << "node " << c << " has two parents";
      parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
    }
  ASSERT_EQ(m.scenes.size(), 1u);
  std::set<int> roots(m.scenes[0].nodes.begin(), m.scenes[0].nodes.end());
  for (std::size_t i = 0; i < m.nodes.size(); ++i) EXPECT_EQ(roots.count(static_cast<int>(i)) == 1, parent[i] == -1) << "node " << i;
  for (const auto& s : m.skins) {
    ASSERT_FALSE(s.joints.empty());
    for (int j : s.joints) EXPECT_TRUE(j >= 0 && static_cast<std::size_t>(j) < m.nodes.size());
    ASSERT_GE(s.inverseBindMatrices, 0);
    EXPECT_EQ(m.accessors[static_cast<std::size_t>(s.inverseBindMatrices)].count, s.joints.size());
    EXPECT_EQ(m.accessors[static_cast<std::size_t>(s.inverseBindMatrices)].type, TINYGLTF_TYPE_MAT4);
  }
  for (const auto& n : m.nodes) {
    if (n.mesh >= 0) { EXPECT_LT(static_cast<std::size_t>(n.mesh), m.meshes.size()); }
    if (n.skin >= 0) {
      EXPECT_LT(static_cast<std::size_t>(n.skin), m.skins.size());
      EXPECT_GE(n.mesh, 0);
    }
    if (n.rotation.size() == 4) {
      EXPECT_NEAR(std::hypot(std::hypot(n.rotation[0], n.rotation[1]), std::hypot(n.rotation[2], n.rotation[3])), 1.0, 1e-6);
    }
  }
  for (const auto& mesh : m.meshes)
    for (const auto& p : mesh.primitives) {
      ASSERT_TRUE(p.attributes.count("POSITION"));
      const int pos = p.attributes.at("POSITION");
      expect_bounds(pos, "POSITION");
      const std::size_t nv = m.accessors[static_cast<std::size_t>(pos)].count;
      for (const auto& [name, a] : p.attributes) EXPECT_EQ(m.accessors[static_cast<std::size_t>(a)].count, nv) << name;
      for (const auto& t : p.targets)
        if (t.count("POSITION")) expect_bounds(t.at("POSITION"), "morph POSITION");
      if (p.indices >= 0) {
        const auto& a = m.accessors[static_cast<std::size_t>(p.indices)];
        EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
        EXPECT_LT(a.maxValues.at(0), double(nv));
        EXPECT_EQ(m.bufferViews[static_cast<std::size_t>(a.bufferView)].target, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      }
      if (p.material >= 0) { EXPECT_LT(static_cast<std::size_t>(p.material), m.materials.size()); }
    }
  for (const auto& t : m.textures) EXPECT_TRUE(t.source >= 0 && static_cast<std::size_t>(t.source) < m.images.size());
  for (const auto& img : m.images) EXPECT_EQ(img.mimeType, "image/png");
  for (const auto& anim : m.animations) {
    ASSERT_FALSE(anim.channels.empty());
    for (const auto& ch : anim.channels) {
      ASSERT_TRUE(ch.sampler >= 0 && static_cast<std::size_t>(ch.sampler) < anim.samplers.size());
      EXPECT_TRUE(ch.target_node >= 0 && static_cast<std::size_t>(ch.target_node) < m.nodes.size());
    }
    for (const auto& s : anim.samplers) {
      expect_bounds(s.input, "animation input");
      const std::vector<float> t = floats(s.input);
      for (std::size_t k = 1; k < t.size(); ++k) EXPECT_LT(t[k - 1], t[k]);
    }
  }
}

// Equal arrays, reported by size and first difference (not the whole arrays).
template <class T>
void expect_same(const std::vector<T>& got, const std::vector<T>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i)
    if (!(got[i] == want[i])) {
      ADD_FAILURE() << what << ": first difference at element " << i;
      return;
    }
}

struct RoundTrip {
  const char* file;
};
class GltfWriter : public ::testing::TestWithParam<RoundTrip> {};

TEST_P(GltfWriter, ReadsBackTheSameAssetAndPoses) {
  auto original = import_asset(kAssets / GetParam().file);
  ASSERT_TRUE(original.ok()) << original.error().message;
  const Asset& a = *original;
  const fs::path out = temp_file(fs::path(GetParam().file).stem().string() + ".glb");
  auto written = write_glb(out, a);
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_EQ(written->bytes, fs::file_size(out));
  expect_valid_gltf(out);
  auto back = import_gltf(out);
  ASSERT_TRUE(back.ok()) << back.error().message;
  const Asset& b = *back;

  // Joints: reimported joint k stands for node joint_node[k], which is original joint joint_node[k].
  const std::size_t nj = a.skeleton.joint_count();
  std::vector<JointIndex> original_of(b.skeleton.joint_count(), kNoJoint);
  std::size_t matched = 0;
  for (std::size_t k = 0; k < b.skeleton.joint_count(); ++k)
    if (b.joint_node[k] >= 0 && static_cast<std::size_t>(b.joint_node[k]) < nj) {
      original_of[k] = static_cast<JointIndex>(b.joint_node[k]);
      ++matched;
    }
  ASSERT_EQ(matched, nj);
  for (std::size_t k = 0; k < b.skeleton.joint_count(); ++k) {
    const JointIndex j = original_of[k];
    if (j == kNoJoint) continue;
    const auto js = static_cast<std::size_t>(j);
    EXPECT_EQ(b.skeleton.names()[k], a.skeleton.names()[js]);
    const JointIndex bp = b.skeleton.parents()[k];
    EXPECT_EQ(bp == kNoJoint ? kNoJoint : original_of[static_cast<std::size_t>(bp)], a.skeleton.parents()[js]);
    EXPECT_EQ(b.skeleton.rest_local()[k].translation, a.skeleton.rest_local()[js].translation);
    EXPECT_EQ(b.skeleton.rest_local()[k].scale, a.skeleton.rest_local()[js].scale);
  }
  // Skins (the extra skin of unskinned joints, when there is one, comes last).
  ASSERT_GE(b.skins.size(), a.skins.size());
  for (std::size_t s = 0; s < a.skins.size(); ++s) {
    ASSERT_EQ(b.skins[s].joints.size(), a.skins[s].joints.size());
    for (std::size_t i = 0; i < a.skins[s].joints.size(); ++i) {
      EXPECT_EQ(original_of[static_cast<std::size_t>(b.skins[s].joints[i])], a.skins[s].joints[i]);
      EXPECT_EQ(b.skins[s].inverse_bind[i], a.skins[s].inverse_bind[i]);
    }
  }
  // Meshes: same vertices, indices, influences, morph targets, materials.
  ASSERT_EQ(b.meshes.size(), a.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    const Mesh& x = a.meshes[i];
    const Mesh& y = b.meshes[i];
    expect_same(y.positions, x.positions, x.name + " positions");
    expect_same(y.normals, x.normals, x.name + " normals");
    expect_same(y.uv0, x.uv0, x.name + " uv0");
    expect_same(y.indices, x.indices, x.name + " indices");
    EXPECT_EQ(y.skin, x.skin) << x.name;
    ASSERT_EQ(y.influences.size(), x.skin >= 0 ? x.influences.size() : 0u) << x.name;
    for (std::size_t s = 0; s < y.influences.size(); ++s) {
      expect_same(y.influences[s].joints, x.influences[s].joints, x.name + " joints");
      expect_same(y.influences[s].weights, x.influences[s].weights, x.name + " weights");
    }
    ASSERT_EQ(y.morph_targets.size(), x.morph_targets.size()) << x.name;
    for (std::size_t t = 0; t < x.morph_targets.size(); ++t) {
      EXPECT_EQ(y.morph_targets[t].name, x.morph_targets[t].name);
      expect_same(y.morph_targets[t].position_deltas, x.morph_targets[t].position_deltas, x.name + " morph");
    }
    EXPECT_EQ(y.morph_weights, x.morph_weights) << x.name;
    if (x.skin < 0 && x.rigid_joint != kNoJoint) {
      EXPECT_EQ(original_of[static_cast<std::size_t>(y.rigid_joint)], x.rigid_joint) << x.name;
    }
  }
  ASSERT_EQ(b.materials.size(), a.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(b.materials[i].base_color_factor, a.materials[i].base_color_factor);
    EXPECT_EQ(b.materials[i].base_color_texture, a.materials[i].base_color_texture);
  }
  ASSERT_EQ(b.images.size(), a.images.size());
  for (std::size_t i = 0; i < a.images.size(); ++i) expect_same(b.images[i].rgba8, a.images[i].rgba8, "image");  // PNG is lossless

  // Poses: every clip every 1/120 s.
  const float size = extent(a);
  const float tolerance = 1e-6f * size;
  ASSERT_EQ(b.clips.size(), a.clips.size());
  std::vector<Transform> la(nj), lb(b.skeleton.joint_count());
  std::vector<glm::mat4> ma(nj), mb(lb.size());
  for (std::size_t c = 0; c < a.clips.size(); ++c) {
    EXPECT_EQ(b.clips[c].name(), a.clips[c].name());
    EXPECT_EQ(b.clips[c].weights_tracks().size(), a.clips[c].weights_tracks().size());
    SamplingCache ca, cb;
    float worst = 0.0f;
    const int steps = static_cast<int>(std::ceil(a.clips[c].duration_s() * 120.0f));
    for (int k = 0; k <= steps; ++k) {
      const float t = std::min(static_cast<float>(k) / 120.0f, a.clips[c].duration_s());
      sample_clip(a.clips[c], a.skeleton.rest_local(), t, ca, la);
      sample_clip(b.clips[c], b.skeleton.rest_local(), t, cb, lb);
      local_to_model(a.skeleton.parents(), la, ma);
      local_to_model(b.skeleton.parents(), lb, mb);
      for (std::size_t i = 0; i < lb.size(); ++i) {
        if (original_of[i] == kNoJoint) continue;
        const glm::mat4& x = ma[static_cast<std::size_t>(original_of[i])];
        // Rotation-scale columns relative to their length (the robot's armature scales by 100),
        // times the character's size; the translation as it is.
        for (int col = 0; col < 3; ++col) worst = std::max(worst, glm::length(x[col] - mb[i][col]) / std::max(glm::length(x[col]), 1e-30f) * size);
        worst = std::max(worst, glm::length(x[3] - mb[i][3]));
      }
    }
    EXPECT_LE(worst, tolerance) << a.clip_label(c);
  }
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Assets, GltfWriter,
                         ::testing::Values(RoundTrip{"CesiumMan/CesiumMan.glb"}, RoundTrip{"RobotExpressive/RobotExpressive.glb"},
                                           RoundTrip{"Fox/Fox.glb"}, RoundTrip{"AnimatedMorphCube/AnimatedMorphCube.glb"},
                                           RoundTrip{"InterpolationTest/InterpolationTest.glb"}, RoundTrip{"PabLocomotion/locomotions.fbx"},
                                           RoundTrip{"CMU_01_01/01_01.bvh"}),
                         [](const auto& test_info) {
                           std::string n = fs::path(test_info.param.file).stem().string();
                           n.erase(std::remove_if(n.begin(), n.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }), n.end());
                           return n;
                         });

TEST(GltfWriterErrors, NamesTheFile) {
  Asset a;
  auto r = write_glb("/nonexistent-dir/x.glb", a);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("/nonexistent-dir/x.glb: cannot open for writing"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace sinew
