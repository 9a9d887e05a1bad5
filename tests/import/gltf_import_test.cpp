// glTF import edge cases built in code (filament gltfio's approach): each checked against an
// independent double-precision evaluation of the node JSON or values computed by hand.
#include <gtest/gtest.h>

#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "mini_gltf.hpp"
#include "temp_dir_test.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;
using test::MiniGltf;

constexpr double kMatrixTol = 2e-6;  // float model matrices against double references

class GltfImport : public test::TempDirTest {
 protected:
  GltfImport() : TempDirTest("gltf-import") {}

  Asset load(MiniGltf& g, bool glb = false, ImportOptions options = {}) {
    const fs::path p = glb ? g.write_glb(dir_ / "m.glb") : g.write_gltf(dir_ / "m.gltf");
    auto a = import_asset(p, options);
    EXPECT_TRUE(a) << a.error().message;
    return a ? std::move(a.value()) : Asset{};
  }

  // Global matrix of node n from the JSON alone, in double.
  static glm::dmat4 reference_global(const nlohmann::json& nodes, int n) {
    std::vector<int> parent(nodes.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int c : nodes[i].value("children", std::vector<int>{})) parent[static_cast<std::size_t>(c)] = static_cast<int>(i);
    glm::dmat4 m(1.0);
    for (int k = n; k != -1; k = parent[static_cast<std::size_t>(k)]) m = reference_local(nodes[static_cast<std::size_t>(k)]) * m;
    return m;
  }
  static glm::dmat4 reference_local(const nlohmann::json& node) {
    if (node.contains("matrix")) {
      const auto v = node["matrix"].get<std::vector<double>>();
      return glm::make_mat4(v.data());
    }
    glm::dmat4 m(1.0);
    if (node.contains("translation")) {
      const auto t = node["translation"].get<std::vector<double>>();
      m = glm::translate(m, glm::dvec3(t[0], t[1], t[2]));
    }
    if (node.contains("rotation")) {
      const auto r = node["rotation"].get<std::vector<double>>();
      m = m * glm::mat4_cast(glm::normalize(glm::dquat(r[3], r[0], r[1], r[2])));
    }
    if (node.contains("scale")) {
      const auto s = node["scale"].get<std::vector<double>>();
      m = glm::scale(m, glm::dvec3(s[0], s[1], s[2]));
    }
    return m;
  }
  static std::vector<glm::mat4> rest_model(const Asset& a) {
    std::vector<glm::mat4> model(a.skeleton.joint_count());
    local_to_model(a.skeleton.parents(), a.skeleton.rest_local(), model);
    return model;
  }
  static void expect_matrix_near(const glm::mat4& actual, const glm::dmat4& expected, const std::string& what) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(actual[c][r], expected[c][r], kMatrixTol) << what << " [" << c << "][" << r << "]";
  }
  static JointIndex joint_of_node(const Asset& a, int node) {
    for (std::size_t j = 0; j < a.joint_node.size(); ++j)
      if (a.joint_node[j] == node) return static_cast<JointIndex>(j);
    return kNoJoint;
  }

};

TEST_F(GltfImport, NonJointAncestorsWithNegativeAndNonUniformScaleAndMatrices) {
  MiniGltf g = test::two_joint_skin();
  auto& j = g.json();
  // world (negative, non-uniform scale + rotation) -> armature (matrix) -> root joint.
  const double c = std::cos(0.4), s = std::sin(0.4);
  const int armature = g.add_node({{"name", "armature"}, {"children", {0}},
                                   {"matrix", {c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 3, -2, 1, 1}}});
  const int world = g.add_node({{"name", "world"}, {"children", {armature}}, {"scale", {-1.0, 2.0, 0.5}},
                                {"rotation", {0.0, 0.3826834, 0.0, 0.9238795}}, {"translation", {0, 0, 5}}});
  j["scenes"][0]["nodes"] = {world, 2};
  Asset a = load(g);
  ASSERT_EQ(a.skeleton.joint_count(), 4u);  // world, armature, root, tip
  EXPECT_FALSE(a.is_skin_joint[static_cast<std::size_t>(joint_of_node(a, world))]);
  const auto model = rest_model(a);
  for (int node : {0, 1, armature, world}) {
    const JointIndex ji = joint_of_node(a, node);
    ASSERT_NE(ji, kNoJoint);
    expect_matrix_near(model[static_cast<std::size_t>(ji)], reference_global(j["nodes"], node), "node " + std::to_string(node));
  }
}

TEST_F(GltfImport, OutOfOrderJointsAreStoredParentsFirst) {
  MiniGltf g;
  auto& j = g.json();
  // Node 0 is the leaf, node 2 the root: indices run against the hierarchy.
  g.add_node({{"name", "leaf"}, {"translation", {0, 1, 0}}, {"rotation", {0, 0, 0.2588190, 0.9659258}}});
  g.add_node({{"name", "mid"}, {"children", {0}}, {"translation", {0, 2, 0}}});
  g.add_node({{"name", "top"}, {"children", {1}}, {"scale", {1, 1, 3}}});
  j["scenes"][0]["nodes"] = {2};
  const int ibm = g.add_floats(std::vector<float>(48, 0.0f), "MAT4");
  j["skins"] = {{{"joints", {0, 2, 1}}, {"inverseBindMatrices", ibm}}};
  Asset a = load(g);
  ASSERT_EQ(a.skeleton.joint_count(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(a.skeleton.parents()[i], static_cast<JointIndex>(i));
  EXPECT_EQ(a.joint_node[0], 2);
  ASSERT_EQ(a.skins[0].joints.size(), 3u);
  EXPECT_EQ(a.joint_node[static_cast<std::size_t>(a.skins[0].joints[0])], 0);  // skin order kept
  const auto model = rest_model(a);
  for (int node = 0; node < 3; ++node)
    expect_matrix_near(model[static_cast<std::size_t>(joint_of_node(a, node))], reference_global(j["nodes"], node), "node");
}

TEST_F(GltfImport, SignFlippedQuaternionKeysTakeTheShortPath) {
  MiniGltf g = test::two_joint_skin();
  const int rot = g.json()["animations"][0]["samplers"][0]["output"];
  // Keys: +90 deg about z, then the same +100 deg stored negated.
  const double a = 45.0 * M_PI / 180, b = 50.0 * M_PI / 180;
  const std::vector<float> keys = {0, 0, static_cast<float>(std::sin(a)), static_cast<float>(std::cos(a)),
                                   0, 0, static_cast<float>(-std::sin(b)), static_cast<float>(-std::cos(b))};
  const std::size_t view = g.json()["accessors"][rot]["bufferView"];
  std::memcpy(g.blob().data() + static_cast<std::size_t>(g.json()["bufferViews"][view]["byteOffset"]), keys.data(), 32);
  Asset asset = load(g, /*glb=*/true);
  std::vector<Transform> local(asset.skeleton.joint_count());
  SamplingCache cache(asset.clips[0]);
  sample_clip(asset.clips[0], asset.skeleton.rest_local(), 0.5f, cache, local);
  const glm::quat q = local[static_cast<std::size_t>(joint_of_node(asset, 1))].rotation;
  const float angle = 2.0f * std::atan2(std::abs(q.z), std::abs(q.w));
  EXPECT_NEAR(angle, static_cast<float>(95.0 * M_PI / 180), 1e-6f);
}

TEST_F(GltfImport, EightInfluencesAndQuantisedAttributes) {
  MiniGltf g = test::two_joint_skin();
  auto& j = g.json();
  auto& attrs = j["meshes"][0]["primitives"][0]["attributes"];
  // Second influence set: vertex 2 gets half its weight from joint 0. Weights as normalised u8:
  // set 0 = 128/255 to joint 1, set 1 = 127/255 to joint 0.
  attrs["WEIGHTS_0"] = g.add_ints<std::uint8_t>({255, 0, 0, 0, 0, 0, 0, 0, 0, 128, 0, 0}, 5121, "VEC4", true);
  attrs["JOINTS_0"] = g.add_ints<std::uint16_t>({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, 5123, "VEC4");
  attrs["JOINTS_1"] = g.add_ints<std::uint8_t>({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, 5121, "VEC4");
  attrs["WEIGHTS_1"] = g.add_ints<std::uint8_t>({0, 0, 0, 0, 255, 0, 0, 0, 127, 0, 0, 0}, 5121, "VEC4", true);
  Asset a = load(g);
  ASSERT_EQ(a.meshes.size(), 1u);
  ASSERT_EQ(a.meshes[0].influences.size(), 2u);
  EXPECT_FLOAT_EQ(a.meshes[0].influences[0].weights[2].y, 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(a.meshes[0].influences[1].weights[2].x, 127.0f / 255.0f);
  // Pose: Bend at t=1 turns the tip 90 deg about z around (0,1,0). Vertex 2 = (0,2,0):
  // joint 1 takes it to (-1,1,0), joint 0 leaves it: 128/255 * (-1,1,0) + 127/255 * (0,2,0).
  std::vector<Transform> local(a.skeleton.joint_count());
  SamplingCache cache(a.clips[0]);
  sample_clip(a.clips[0], a.skeleton.rest_local(), 1.0f, cache, local);
  std::vector<glm::mat4> model(local.size()), palette(2);
  local_to_model(a.skeleton.parents(), local, model);
  compute_skinning_palette(a.skins[0], model, palette);
  std::vector<glm::vec3> out(3);
  skin_vertices(a.meshes[0].positions, {}, a.meshes[0].influences, palette, out, {});
  EXPECT_NEAR(out[2].x, -128.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(out[2].y, 128.0f / 255.0f + 2.0f * 127.0f / 255.0f, 1e-6f);
}

TEST_F(GltfImport, SparseAccessorsAndNormalisedRotationOutputs) {
  MiniGltf g = test::two_joint_skin();
  auto& j = g.json();
  // Translation clip on the tip: base accessor of three zero keys, sparse overrides key 1 -> (0,5,0).
  const int times = g.add_floats({0, 1, 2}, "SCALAR");
  const int base = g.add_floats(std::vector<float>(9, 0.0f), "VEC3");
  const int idx = g.add_ints<std::uint16_t>({1}, 5123, "SCALAR");
  const int vals = g.add_floats({0, 5, 0}, "VEC3");
  j["accessors"][base]["sparse"] = {{"count", 1},
                                    {"indices", {{"bufferView", j["accessors"][idx]["bufferView"]}, {"componentType", 5123}}},
                                    {"values", {{"bufferView", j["accessors"][vals]["bufferView"]}}}};
  // Rotation as normalised int16 (KHR_mesh_quantization): 90 deg about z = (0,0,.7071,.7071).
  const std::int16_t h = 23170;  // 0.70710 * 32767
  const int rot = g.add_ints<std::int16_t>({0, 0, 0, 32767, 0, 0, h, h, 0, 0, h, h}, 5122, "VEC4", true);
  j["animations"].push_back({{"name", "Quantised"},
                             {"samplers", {{{"input", times}, {"output", base}}, {{"input", times}, {"output", rot}}}},
                             {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}},
                                           {{"sampler", 1}, {"target", {{"node", 1}, {"path", "rotation"}}}}}}});
  Asset a = load(g);
  const auto clip = a.find_clip("Quantised");
  ASSERT_TRUE(clip);
  std::vector<Transform> local(a.skeleton.joint_count());
  SamplingCache cache(a.clips[*clip]);
  sample_clip(a.clips[*clip], a.skeleton.rest_local(), 0.5f, cache, local);
  const Transform& tip = local[static_cast<std::size_t>(joint_of_node(a, 1))];
  EXPECT_NEAR(tip.translation.y, 2.5f, 1e-6f);
  const float angle = 2.0f * std::atan2(tip.rotation.z, tip.rotation.w);
  EXPECT_NEAR(angle, static_cast<float>(M_PI / 4), 2e-5f);  // halfway to 90 deg; int16 quantisation
}

TEST_F(GltfImport, AllNodesMakesEveryNodeAJoint) {
  MiniGltf g = test::two_joint_skin();
  ImportOptions options;
  options.all_nodes = true;
  Asset a = load(g, false, options);
  EXPECT_EQ(a.skeleton.joint_count(), 3u);  // root, tip and the mesh node
}

TEST_F(GltfImport, DuplicateAndEmptyNamesAndUnnamedClips) {
  MiniGltf g = test::two_joint_skin();
  g.json()["nodes"][0]["name"] = "";
  g.json()["nodes"][1]["name"] = "";
  g.json()["animations"][0].erase("name");
  Asset a = load(g);
  EXPECT_EQ(a.skeleton.names()[0], "");
  EXPECT_EQ(a.clip_label(0), "#0");
  EXPECT_TRUE(a.find_clip("#0"));
  EXPECT_FALSE(a.find_clip("#1"));
  EXPECT_FALSE(a.find_clip("#x"));
}

TEST_F(GltfImport, TwoSkinsShareJoints) {
  MiniGltf g = test::two_joint_skin();
  auto& j = g.json();
  j["skins"].push_back(j["skins"][0]);
  j["nodes"].push_back({{"name", "mesh2"}, {"mesh", 0}, {"skin", 1}});
  j["scenes"][0]["nodes"].push_back(3);
  Asset a = load(g);
  EXPECT_EQ(a.skins.size(), 2u);
  EXPECT_EQ(a.meshes.size(), 2u);
  EXPECT_EQ(a.skins[1].joints, a.skins[0].joints);
  EXPECT_EQ(a.skeleton.joint_count(), 2u);
}

TEST_F(GltfImport, RigidMeshOnAJointFollowsIt) {
  MiniGltf g = test::two_joint_skin();
  auto& j = g.json();
  j["nodes"][1]["children"] = {3};
  j["nodes"].push_back({{"name", "hat"}, {"mesh", 0}, {"translation", {0, 0.5, 0}}});
  Asset a = load(g);
  ASSERT_EQ(a.meshes.size(), 2u);
  const Mesh& hat = a.meshes[1];
  EXPECT_EQ(hat.skin, -1);
  ASSERT_NE(hat.rigid_joint, kNoJoint);
  EXPECT_EQ(a.joint_node[static_cast<std::size_t>(hat.rigid_joint)], 3);
}

TEST_F(GltfImport, RealAssetsLoadWithTheirFacts) {
  struct Fact {
    const char* file;
    std::size_t skins, clips, vertices;
    float first_duration_s;
  };
  const Fact facts[] = {
      {"Fox/Fox.glb", 1, 3, 1728, 3.4166667f},
      {"CesiumMan/CesiumMan.glb", 1, 1, 3273, 2.0f},
      {"RobotExpressive/RobotExpressive.glb", 2, 14, 0, 3.3333333f},
      {"SimpleSkin/SimpleSkin.gltf", 1, 1, 10, 5.5f},
  };
  for (const Fact& f : facts) {
    auto a = import_asset(std::string(SINEW_ASSETS_DIR) + "/" + f.file);
    ASSERT_TRUE(a) << a.error().message;
    EXPECT_EQ(a->skins.size(), f.skins) << f.file;
    EXPECT_EQ(a->clips.size(), f.clips) << f.file;
    EXPECT_NEAR(a->clips[0].duration_s(), f.first_duration_s, 1e-6f) << f.file;
    std::size_t v = 0;
    for (const Mesh& m : a->meshes) v += m.positions.size();
    if (f.vertices) {
      EXPECT_EQ(v, f.vertices) << f.file;
    }
  }
  auto cesium = import_asset(std::string(SINEW_ASSETS_DIR) + "/CesiumMan/CesiumMan.glb");
  ASSERT_EQ(cesium->images.size(), 1u);
  EXPECT_GT(cesium->images[0].width, 0);
  EXPECT_EQ(cesium->images[0].rgba8.size(), static_cast<std::size_t>(cesium->images[0].width * cesium->images[0].height * 4));
  ASSERT_EQ(cesium->materials.size(), 1u);
  EXPECT_EQ(cesium->materials[0].base_color_texture, 0);
}

TEST_F(GltfImport, MissingOrCorruptImagesAreWarningsNotFailures) {
  MiniGltf g = test::two_joint_skin();
  auto& j = g.json();
  j["images"] = {{{"uri", "missing.png"}}, {{"uri", "data:image/png;base64,AAAA"}}};
  j["textures"] = {{{"source", 0}}, {{"source", 1}}};
  j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  Asset a = load(g);
  ASSERT_EQ(a.images.size(), 2u);
  EXPECT_EQ(a.images[0].width, 0);
  ASSERT_GE(a.warnings.size(), 2u);
  EXPECT_NE(a.warnings[0].find("missing.png"), std::string::npos) << a.warnings[0];
}

TEST_F(GltfImport, RequiredAppearanceExtensionsAreWarnings) {
  MiniGltf g = test::two_joint_skin();
  g.json()["extensionsRequired"] = {"KHR_materials_pbrSpecularGlossiness"};
  g.json()["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness"};
  Asset a = load(g);
  EXPECT_EQ(a.clips.size(), 1u);
  ASSERT_FALSE(a.warnings.empty());
  EXPECT_NE(a.warnings[0].find("KHR_materials_pbrSpecularGlossiness"), std::string::npos) << a.warnings[0];
}

TEST_F(GltfImport, UnsupportedRequiredExtensionIsAnError) {
  MiniGltf g = test::two_joint_skin();
  g.json()["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  g.json()["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  const fs::path p = g.write_gltf(dir_ / "draco.gltf");
  auto a = import_asset(p);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("KHR_draco_mesh_compression"), std::string::npos) << a.error().message;
}

}  // namespace
}  // namespace sinew
