// Morph targets from glTF (§3.7.2.2): dense and sparse displacements, default weights from the
// node over the mesh, target names, animated weights, and `sinew pose --vertices --morph-targets`
// against positions worked out by hand.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "mini_gltf.hpp"
#include "temp_dir_test.hpp"
#include "run_program.hpp"
#include "sinew/import/asset.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/mesh.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;
using test::MiniGltf;

// The two-joint skinned triangle (0,0,0) root, (1,1,0) and (0,2,0) tip, with two morph targets:
// 0 dense [(0,0,0.5), (0,0,1), (0,0,0)], 1 sparse moving vertex 2 by (1,0,0); mesh weights
// [0.25, 0.5] overridden by the node's [1, 0]; and a LINEAR weights channel on the mesh node,
// (0.5, 0.25) at t = 0 to (1, 0) at t = 1, in the "Bend" clip (the tip turns 90 degrees about Z).
MiniGltf morph_triangle() {
  MiniGltf g = test::two_joint_skin();
  auto& j = g.json();
  const int dense = g.add_floats({0, 0, 0.5f, 0, 0, 1, 0, 0, 0}, "VEC3");
  const std::uint32_t sparse_index[] = {2};
  const float sparse_value[] = {1, 0, 0};
  g.add_accessor_bytes(sparse_index, sizeof sparse_index, 5125, "SCALAR", 1);
  const auto index_view = j["bufferViews"].size() - 1;
  g.add_accessor_bytes(sparse_value, sizeof sparse_value, 5126, "VEC3", 1);
  const auto value_view = j["bufferViews"].size() - 1;
  j["accessors"].push_back({{"componentType", 5126}, {"type", "VEC3"}, {"count", 3},
                            {"sparse", {{"count", 1}, {"indices", {{"bufferView", index_view}, {"componentType", 5125}}},
                                        {"values", {{"bufferView", value_view}}}}}});
  const int sparse = static_cast<int>(j["accessors"].size() - 1);
  j["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", dense}}, {{"POSITION", sparse}}};
  j["meshes"][0]["weights"] = {0.25, 0.5};
  j["meshes"][0]["extras"] = {{"targetNames", {"puff", "reach"}}};
  const int mesh_node = 2;  // two_joint_skin: root 0, tip 1, mesh 2
  j["nodes"][mesh_node]["weights"] = {1.0, 0.0};
  const int times = g.add_floats({0, 1}, "SCALAR");
  const int values = g.add_floats({0.5f, 0.25f, 1.0f, 0.0f}, "SCALAR");
  j["animations"][0]["samplers"].push_back({{"input", times}, {"output", values}, {"interpolation", "LINEAR"}});
  j["animations"][0]["channels"].push_back({{"sampler", 1}, {"target", {{"node", mesh_node}, {"path", "weights"}}}});
  return g;
}

class GltfMorph : public test::TempDirTest {
 protected:
  GltfMorph() : TempDirTest("gltf-morph") {}
};

void expect_vec3(const glm::vec3& actual, const glm::vec3& expected, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], 1e-6) << what << "[" << c << "]";
}

TEST_F(GltfMorph, TargetsWeightsNamesAndTrackAreImported) {
  MiniGltf g = morph_triangle();
  auto asset = import_asset(g.write_gltf(dir_ / "m.gltf"));
  ASSERT_TRUE(asset) << asset.error().message;
  const Mesh& mesh = asset->meshes.at(0);
  ASSERT_EQ(mesh.morph_targets.size(), 2u);
  EXPECT_EQ(mesh.morph_targets[0].name, "puff");
  EXPECT_EQ(mesh.morph_targets[1].name, "reach");
  ASSERT_EQ(mesh.morph_targets[0].position_deltas.size(), 3u);
  expect_vec3(mesh.morph_targets[0].position_deltas[1], {0, 0, 1}, "dense[1]");
  ASSERT_EQ(mesh.morph_targets[1].position_deltas.size(), 3u);
  expect_vec3(mesh.morph_targets[1].position_deltas[0], {0, 0, 0}, "sparse[0]");
  expect_vec3(mesh.morph_targets[1].position_deltas[2], {1, 0, 0}, "sparse[2]");
  EXPECT_TRUE(mesh.morph_targets[0].normal_deltas.empty());
  EXPECT_EQ(mesh.morph_weights, (std::vector<float>{1.0f, 0.0f}));  // the node's, not the mesh's
  EXPECT_EQ(mesh.morph_track, 2u);
  // The clip's weights at t = 0.25: (0.5, 0.25) + 0.25 * ((1, 0) - (0.5, 0.25)).
  std::vector<float> w(2);
  morph_weights_at(mesh, asset->clips.at(0), 0.25f, w);
  EXPECT_NEAR(w[0], 0.625f, 1e-7);
  EXPECT_NEAR(w[1], 0.1875f, 1e-7);
  // A clip without a weights track leaves the defaults.
  ClipBuilder plain("plain");
  plain.extend_duration(1.0f);
  auto built = std::move(plain).build(asset->skeleton.joint_count());
  ASSERT_TRUE(built);
  morph_weights_at(mesh, *built, 0.25f, w);
  EXPECT_EQ(w, (std::vector<float>{1.0f, 0.0f}));
}

TEST_F(GltfMorph, MorphVerticesAddsTheWeightedDisplacements) {
  const std::vector<glm::vec3> base = {{0, 0, 0}, {1, 1, 0}};
  const std::vector<glm::vec3> normals = {{0, 0, 1}, {0, 0, 1}};
  std::vector<MorphTarget> targets(3);
  targets[0].position_deltas = {{1, 0, 0}, {0, 1, 0}};
  targets[0].normal_deltas = {{1, 0, 0}, {0, 0, 0}};
  targets[1].position_deltas = {{0, 0, 2}, {0, 0, 2}};  // no normal displacement
  targets[2].position_deltas = {{100, 0, 0}, {100, 0, 0}};  // weight 0: no effect
  const std::vector<float> weights = {0.5f, -0.25f, 0.0f};
  std::vector<glm::vec3> p(2), n(2);
  morph_vertices(base, normals, targets, weights, p, n);
  expect_vec3(p[0], {0.5f, 0, -0.5f}, "p0");
  expect_vec3(p[1], {1, 1.5f, -0.5f}, "p1");
  expect_vec3(n[0], {0.5f, 0, 1}, "n0");  // not renormalised here
  expect_vec3(n[1], {0, 0, 1}, "n1");
}

TEST_F(GltfMorph, PoseWithMorphTargetsMatchesHandComputedVertices) {
  MiniGltf g = morph_triangle();
  const fs::path p = g.write_gltf(dir_ / "m.gltf");
  const auto r = test::run_sinew({"pose", p.string(), "--clip", "Bend", "--time", "0,1", "--json", "--vertices",
                                  "--morph-targets"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  // t = 0, weights (0.5, 0.25), rest pose: base + 0.5 d0 + 0.25 d1.
  // t = 1, weights (1, 0): base + d0, then the tip's vertices turned 90 degrees about Z around
  // (0, 1, 0): (1,1,1) -> (0,2,1), (0,2,0) -> (-1,1,0).
  const std::vector<std::vector<glm::vec3>> expected = {{{0, 0, 0.25f}, {1, 1, 0.5f}, {0.25f, 2, 0}},
                                                        {{0, 0, 0.5f}, {0, 2, 1}, {-1, 1, 0}}};
  for (std::size_t s = 0; s < 2; ++s) {
    const auto& vertices = doc["samples"][s]["vertices"];
    ASSERT_EQ(vertices.size(), 3u);
    for (std::size_t v = 0; v < 3; ++v) {
      const glm::vec3 got(vertices[v][0].get<float>(), vertices[v][1].get<float>(), vertices[v][2].get<float>());
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[s][v][c], 1e-6) << "sample " << s << " vertex " << v;
    }
  }
  // Without --morph-targets the contract's vertices: morph targets ignored.
  const auto plain = test::run_sinew({"pose", p.string(), "--clip", "Bend", "--time", "0", "--json", "--vertices"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(plain.out)["samples"][0]["vertices"][2], nlohmann::json({0.0, 2.0, 0.0}));
}

TEST_F(GltfMorph, InconsistentTargetsAndWeightsAreErrors) {
  MiniGltf g = morph_triangle();
  g.json()["nodes"][2]["weights"] = {1.0, 0.0, 0.5};
  auto a = import_asset(g.write_gltf(dir_ / "w.gltf"));
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("nodes[2] 'mesh'.weights has 3 values for 2 morph targets"), std::string::npos)
      << a.error().message;
  MiniGltf h = morph_triangle();
  h.json()["meshes"][0]["primitives"].push_back(h.json()["meshes"][0]["primitives"][0]);
  h.json()["meshes"][0]["primitives"][1]["targets"].erase(1);
  auto b = import_asset(h.write_gltf(dir_ / "t.gltf"));
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find(".primitives[1]: has 1 morph targets, the mesh's first primitive 2"), std::string::npos)
      << b.error().message;
}

}  // namespace
}  // namespace sinew
