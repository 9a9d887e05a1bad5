// Morph targets through Assimp (docs/clip-formats.md, "Morph targets from FBX and COLLADA"):
// assets/MorphFace/morph_face.fbx, a unit square with two blend shapes ("Smile" moves vertex 2 by
// (0,1,0), "Blink" moves vertex 3 by (0,0,1)) whose DeformPercent curves are keyed at 0, 0.5, 1
// and 2 s: Smile 0 50 100 0, Blink 0 25 0 100 (read from the file). Imported into the same Mesh
// and Clip structures as glTF's, sampled and skinned like them; hostile variants are errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "assimp_import_support.hpp"
#include "sinew/runtime/clip.hpp"
#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/mesh_pose.hpp"

namespace sinew {
namespace {

using namespace sinew::assimp_test;

const std::filesystem::path kMorphFace = kAssets / "MorphFace" / "morph_face.fbx";

const Mesh& face_mesh(const Asset& a) {
  EXPECT_EQ(a.meshes.size(), 1u);
  return a.meshes.front();
}

// The square's vertex at `corner` ((0,0), (1,0), (1,1) or (0,1)); Assimp may reorder vertices.
std::size_t vertex_at(const Mesh& mesh, float x, float y) {
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    if (std::abs(mesh.positions[v].x - x) < 1e-6f && std::abs(mesh.positions[v].y - y) < 1e-6f) return v;
  }
  ADD_FAILURE() << "no vertex at " << x << ", " << y;
  return 0;
}

TEST(AssimpMorph, BlendShapesBecomeMorphTargetsOfDisplacements) {
  const Asset a = load(kMorphFace);
  const Mesh& mesh = face_mesh(a);
  ASSERT_EQ(mesh.positions.size(), 4u);
  ASSERT_EQ(mesh.morph_targets.size(), 2u);
  EXPECT_EQ(mesh.morph_targets[0].name, "Smile");
  EXPECT_EQ(mesh.morph_targets[1].name, "Blink");
  ASSERT_EQ(mesh.morph_weights, (std::vector<float>{0.0f, 0.0f}));  // defaults 0, not Assimp's mWeight of 1
  EXPECT_NE(mesh.morph_track, kNoMorphTrack);
  const std::size_t top_right = vertex_at(mesh, 1, 1), top_left = vertex_at(mesh, 0, 1);
  for (std::size_t v = 0; v < 4; ++v) {
    const glm::vec3 smile = mesh.morph_targets[0].position_deltas[v];
    const glm::vec3 blink = mesh.morph_targets[1].position_deltas[v];
    EXPECT_EQ(smile, v == top_right ? glm::vec3(0, 1, 0) : glm::vec3(0)) << v;
    EXPECT_EQ(blink, v == top_left ? glm::vec3(0, 0, 1) : glm::vec3(0)) << v;
  }
}

TEST(AssimpMorph, TheDeformPercentCurvesAreTheClipsWeightsOverOneHundred) {
  const Asset a = load(kMorphFace);
  ASSERT_EQ(a.clips.size(), 1u);
  const Clip& clip = a.clips[0];
  EXPECT_NEAR(clip.duration_s(), 2.0f, kDurationTolerance_s);
  ASSERT_EQ(clip.weights_tracks().size(), 1u);
  const Mesh& mesh = face_mesh(a);
  // Keys (read from the file) and LINEAR between them: (time, smile, blink).
  const float expected[][3] = {{0.0f, 0.0f, 0.0f},   {0.25f, 0.25f, 0.125f}, {0.5f, 0.5f, 0.25f}, {0.75f, 0.75f, 0.125f},
                               {1.0f, 1.0f, 0.0f},   {1.5f, 0.5f, 0.5f},     {2.0f, 0.0f, 1.0f},  {3.0f, 0.0f, 1.0f}};
  std::vector<float> weights(2);
  for (const auto& e : expected) {
    morph_weights_at(mesh, clip, e[0], weights);
    EXPECT_NEAR(weights[0], e[1], 1e-6f) << "Smile at " << e[0];
    EXPECT_NEAR(weights[1], e[2], 1e-6f) << "Blink at " << e[0];
  }
}

TEST(AssimpMorph, VerticesAreMorphedAsGltfsAre) {
  const Asset a = load(kMorphFace);
  const Mesh& mesh = face_mesh(a);
  const std::vector<glm::mat4> model = model_at(a, &a.clips[0], 1.5f);
  MeshPoseScratch scratch;
  std::vector<glm::vec3> out(mesh.positions.size());
  mesh_vertices_at(mesh, nullptr, model, &a.clips[0], 1.5f, scratch, out);
  // At 1.5 s: Smile 0.5, Blink 0.5.
  EXPECT_NEAR(out[vertex_at(mesh, 1, 1)].y, 1.5f, 1e-6f);
  EXPECT_NEAR(out[vertex_at(mesh, 0, 1)].z, 0.5f, 1e-6f);
  EXPECT_EQ(out[vertex_at(mesh, 0, 0)], glm::vec3(0.0f));
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AssimpMorph, AShapeIndexPastTheVerticesIsAnErrorOrAWarningNeverACrash) {
  const std::filesystem::path dir = temp_dir("assimp_morph_test");
  const std::string text = read_text(kMorphFace);
  // A shape whose index is past the mesh's vertices: Assimp drops or clamps it; the import must
  // not crash and either fails with the file named or keeps the square with a warning.
  std::string bad = text;
  const std::string indexes = "Indexes: *1 {\n\t\t\ta: 2\n";
  ASSERT_NE(bad.find(indexes), std::string::npos);
  bad.replace(bad.find(indexes), indexes.size(), "Indexes: *1 {\n\t\t\ta: 99\n");
  const std::filesystem::path file = dir / "bad_index.fbx";
  std::ofstream(file) << bad;
  auto asset = import_asset(file.string());
  if (!asset) {
    EXPECT_NE(asset.error().message.find("bad_index.fbx"), std::string::npos) << asset.error().message;
  } else {
    ASSERT_EQ(asset->meshes.size(), 1u);
    for (const MorphTarget& t : asset->meshes[0].morph_targets) {
      EXPECT_TRUE(t.position_deltas.empty() || t.position_deltas.size() == asset->meshes[0].positions.size());
    }
  }
}

}  // namespace
}  // namespace sinew
