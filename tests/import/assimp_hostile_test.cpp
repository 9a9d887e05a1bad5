// Hostile input on the Assimp path (issue 10): files built here that overflow Assimp's stack,
// trip its asserts or make it allocate from declared counts, each refused with a message naming
// the file, the line or byte and what is wrong; the child-process sandbox on its own (signal,
// time limit, memory limit); and that a normal import still works with the sandbox on.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "../../src/import/assimp/assimp_importer.hpp"
#include "../../src/import/assimp/assimp_precheck.hpp"
#include "../../src/import/assimp/assimp_sandbox.hpp"
#include "assimp_hostile_support.hpp"
#include "sinew/import/asset.hpp"

namespace sinew {
namespace {

using assimp_detail::run_in_child;
using assimp_detail::SandboxLimits;
using namespace sinew::test;  // NOLINT: the shared helpers

// ---- BVH ---------------------------------------------------------------------------------------

TEST(AssimpHostileBvh, HundredThousandNestedJointsAreRefusedBeforeAssimp) {
  const auto file = write_file("deep.bvh", nested_bvh(100'000, "Frames: 1", 300'003));
  // ROOT's `{` is on line 3 (depth 1); JOINT k's `{` on line 7 + 4k, so depth 1025 is k = 1023.
  EXPECT_EQ(import_error(file), file.string() + ": line 4099: the joint hierarchy nests deeper than 1024 levels (limit max_hierarchy_depth)");
}

TEST(AssimpHostileBvh, DeepNestingThatPassesTheLimitsCrashesAssimpInTheChildOnly) {
  // With the limits lifted the file reaches Assimp, whose recursive reader overflows the stack.
  const auto file = write_file("deep_unlimited.bvh", nested_bvh(100'000, "Frames: 1", 300'003));
  ImportOptions options;
  options.limits.max_hierarchy_depth = SIZE_MAX;
  options.limits.max_joints = SIZE_MAX;
  EXPECT_EQ(import_error(file, options), file.string() + ": " + crash_text("SIGSEGV", "", "stack-overflow"));
}

TEST(AssimpHostileBvh, HugeFrameCountIsRefused) {
  const auto file = write_file("frames.bvh", nested_bvh(0, "Frames: 2147483648", 6));
  EXPECT_EQ(import_error(file), file.string() + ": line 12: Frames: 2147483648 is more than 10000000 keys per track (limit max_keys)");
  ImportOptions options;
  options.limits.max_keys = std::uint64_t{1} << 32;
  EXPECT_EQ(import_error(file, options),
            file.string() + ": line 12: Frames: 2147483648 x 3 channels needs 6442450944 values, but the MOTION section holds 6");
}

TEST(AssimpHostileBvh, FramesFrameTimeAndChannelsAreNumbersInRange) {
  auto f = write_file("frames_neg.bvh", nested_bvh(0, "Frames: -1", 3));
  EXPECT_EQ(import_error(f), f.string() + ": line 12: Frames: -1 is not a whole number of frames from 0 to 2^32 - 1");
  f = write_file("frames_big.bvh", nested_bvh(0, "Frames: 1e10", 3));
  EXPECT_EQ(import_error(f), f.string() + ": line 12: Frames: 1e10 is not a whole number of frames from 0 to 2^32 - 1");
  std::string s = nested_bvh(0, "Frames: 1", 3);
  s.replace(s.find("Frame Time: 0.1"), 15, "Frame Time: nan");
  f = write_file("frametime.bvh", s);
  EXPECT_EQ(import_error(f), f.string() + ": line 13: Frame Time: nan is not a finite number of seconds above 0");
  s.replace(s.find("Frame Time: nan"), 15, "Frame Time: 0");
  f = write_file("frametime0.bvh", s);
  EXPECT_EQ(import_error(f), f.string() + ": line 13: Frame Time: 0 is not a finite number of seconds above 0");
  s = nested_bvh(0, "Frames: 1", 3);
  s.replace(s.find("CHANNELS 3"), 10, "CHANNELS 4000000000");
  f = write_file("channels.bvh", s);
  EXPECT_EQ(import_error(f), f.string() + ": line 5: CHANNELS 4000000000 is not a channel count from 0 to 6");
}

TEST(AssimpHostileBvh, JointAndNodeLimitsAreOptions) {
  const auto file = write_file("joints.bvh", nested_bvh(40, "Frames: 1", 123));
  ASSERT_EQ(import_error(file), "(imported)");
  ImportOptions options;
  options.limits.max_joints = 30;
  // ROOT on line 2, JOINT k on line 6 + 4k: the 31st joint is JOINT 29.
  EXPECT_EQ(import_error(file, options), file.string() + ": line 122: more than 30 joints and end sites (limit max_joints)");
  options = {};
  options.limits.max_nodes = 20;  // checked on Assimp's node tree by the conversion
  EXPECT_EQ(import_error(file, options), file.string() + ": more than 20 nodes (limit max_nodes)");
}

// ---- COLLADA -----------------------------------------------------------------------------------

std::string dae(const std::string& libraries, const std::string& nodes) {
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<asset><unit meter=\"1\"/><up_axis>Y_UP</up_axis></asset>\n" +
         libraries + "<library_visual_scenes><visual_scene id=\"scene\">\n" + nodes +
         "</visual_scene></library_visual_scenes>\n<scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
}

// One animation of node j's translate.X with 3 keys; the time accessor's stride as given.
std::string animated_dae(const std::string& time_stride) {
  const std::string anim =
      "<library_animations><animation id=\"a\">\n"
      "<source id=\"t\"><float_array id=\"t-array\" count=\"3\">0 1 2</float_array>\n"
      "<technique_common><accessor source=\"#t-array\" count=\"3\" stride=\"" + time_stride +
      "\"><param name=\"TIME\" type=\"float\"/></accessor></technique_common></source>\n"
      "<source id=\"v\"><float_array id=\"v-array\" count=\"3\">0 10 20</float_array>\n"
      "<technique_common><accessor source=\"#v-array\" count=\"3\"><param name=\"X\" type=\"float\"/></accessor></technique_common></source>\n"
      "<source id=\"i\"><Name_array id=\"i-array\" count=\"3\">LINEAR LINEAR LINEAR</Name_array>\n"
      "<technique_common><accessor source=\"#i-array\" count=\"3\"><param name=\"INTERPOLATION\" type=\"name\"/></accessor></technique_common></source>\n"
      "<sampler id=\"s\"><input semantic=\"INPUT\" source=\"#t\"/><input semantic=\"OUTPUT\" source=\"#v\"/>"
      "<input semantic=\"INTERPOLATION\" source=\"#i\"/></sampler>\n"
      "<channel source=\"#s\" target=\"j/location.X\"/>\n"
      "</animation></library_animations>\n";
  return dae(anim, "<node id=\"j\" name=\"j\" sid=\"j\" type=\"JOINT\"><translate sid=\"location\">0 0 0</translate>"
                   "<node id=\"k\" name=\"k\" sid=\"k\" type=\"JOINT\"><translate sid=\"location\">0 1 0</translate></node></node>\n");
}

// One <triangles> mesh on a node: 3 positions, the given <input> offset and triangle count.
std::string mesh_dae(const std::string& offset, const std::string& count, const std::string& array_count = "9") {
  const std::string geo =
      "<library_geometries><geometry id=\"g\"><mesh>\n"
      "<source id=\"p\"><float_array id=\"p-array\" count=\"" + array_count + "\">0 0 0 1 0 0 0 1 0</float_array>\n"
      "<technique_common><accessor source=\"#p-array\" count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/>"
      "<param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
      "<vertices id=\"vx\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
      "<triangles count=\"" + count + "\"><input semantic=\"VERTEX\" source=\"#vx\" offset=\"" + offset + "\"/><p>0 1 2</p></triangles>\n"
      "</mesh></geometry></library_geometries>\n";
  return dae(geo, "<node id=\"m\" name=\"m\"><instance_geometry url=\"#g\"/></node>\n");
}

TEST(AssimpHostileCollada, FiftyThousandNestedNodesAreRefusedBeforeAssimp) {
  std::string nodes;
  for (int i = 0; i < 50'000; ++i) nodes += "<node id=\"n" + std::to_string(i) + "\" type=\"JOINT\">\n";
  for (int i = 0; i < 50'000; ++i) nodes += "</node>";
  const auto file = write_file("deep.dae", dae("", nodes));
  // The first <node> is on line 5; node 1025 on line 1029.
  EXPECT_EQ(import_error(file), file.string() + ": line 1029: <node> elements nest deeper than 1024 (limit max_hierarchy_depth)");
}

TEST(AssimpHostileCollada, ValidAnimationStillImports) {
  const auto file = write_file("anim.dae", animated_dae("1"));
  auto asset = import_with_assimp(file, {});
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  ASSERT_EQ(asset->clips.size(), 1u);
  EXPECT_NEAR(asset->clips[0].duration_s(), 2.0f, 1e-6f);
  ImportOptions options;
  options.limits.max_keys = 2;  // the conversion's own key limit on what Assimp hands over
  EXPECT_EQ(import_error(file, options), file.string() + ": animation 'animation' channel 'j' has 3 keys, more than 2 (limit max_keys)");
}

TEST(AssimpHostileCollada, HugeStrideIsRefusedAndReallyAbortsAssimp) {
  const auto file = write_file("stride.dae", animated_dae("100000000"));
  EXPECT_EQ(import_error(file), file.string() + ": line 6: <accessor source=\"#t-array\" count=\"3\" stride=\"100000000\" offset=\"0\">"
                                                " reaches value 300000000 of an array holding 3");
  // The same file straight into Assimp (no pre-check), in the sandbox: its ai_assert aborts.
  auto failed = run_in_child(file.string(), {}, [&]() -> std::optional<std::string> {
    Assimp::Importer importer;
    if (importer.ReadFile(file.string(), 0) == nullptr) return std::string(importer.GetErrorString());
    return std::nullopt;
  });
  ASSERT_TRUE(failed.has_value());
  EXPECT_EQ(failed->message,
            file.string() + ": " + crash_text("SIGABRT", "ai_assert failure in ./code/AssetLib/Collada/ColladaLoader.cpp(1743): pos < pData.mValues.size()"));
}

TEST(AssimpHostileCollada, DeclaredCountsMustBeBackedByValues) {
  auto f = write_file("mesh.dae", mesh_dae("0", "1"));
  ASSERT_EQ(import_error(f), "(imported)");
  f = write_file("offset.dae", mesh_dae("4294967295", "1"));
  EXPECT_EQ(import_error(f), f.string() + ": line 8: <triangles count=\"1\">: <input> offset 4294967295 is beyond the 3 indices of its <p>");
  f = write_file("offset64.dae", mesh_dae("4294967296", "1"));
  EXPECT_EQ(import_error(f), f.string() + ": line 8: <input> offset=\"4294967296\" does not fit 32 bits");
  f = write_file("tricount.dae", mesh_dae("0", "1000000000"));
  EXPECT_EQ(import_error(f), f.string() + ": line 8: <triangles count=\"1000000000\"> needs 3000000000 indices (3000000000 x 1 inputs), but its <p> holds 3");
  // Without a readable count Assimp keeps no values and then reads vertex 0 from an empty array.
  std::string no_count = mesh_dae("0", "1");
  const std::string attr = "<float_array id=\"p-array\" count";
  no_count.replace(no_count.find(attr), attr.size(), "<float_array id=\"p-array\" cou?t");
  f = write_file("nocount.dae", no_count);
  EXPECT_EQ(import_error(f), f.string() + ": line 6: <accessor source=\"#p-array\" count=\"3\" stride=\"3\" offset=\"0\"> reaches value 9"
                                          " of an array holding 0");
  f = write_file("arraycount.dae", mesh_dae("0", "1", "4000000000"));
  EXPECT_EQ(import_error(f), f.string() + ": line 5: <float_array id=\"p-array\"> declares count=\"4000000000\" but holds 9 values");
}

// ---- FBX ---------------------------------------------------------------------------------------

void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// A binary FBX 7400 record without children: `props` already encoded, `at` where it starts.
std::string record(std::size_t at, const std::string& name, std::uint32_t num_props, const std::string& props) {
  std::string r;
  const std::size_t end = at + 13 + name.size() + props.size();
  put_u32(r, static_cast<std::uint32_t>(end));
  put_u32(r, num_props);
  put_u32(r, static_cast<std::uint32_t>(props.size()));
  r.push_back(static_cast<char>(name.size()));
  return r + name + props;
}

std::string fbx_header() {
  std::string h = "Kaydara FBX Binary  ";
  h.push_back('\0');
  h.push_back('\x1a');
  h.push_back('\0');
  put_u32(h, 7400);
  return h;
}

std::string array_prop(char type, std::uint32_t count, std::uint32_t encoding, const std::string& data) {
  std::string p(1, type);
  put_u32(p, count);
  put_u32(p, encoding);
  put_u32(p, static_cast<std::uint32_t>(data.size()));
  return p + data;
}

TEST(AssimpHostileFbx, HugeArrayCountIsRefused) {
  std::string file = fbx_header();
  file += record(file.size(), "Vertices", 1, array_prop('d', 0x40000000u, 1, std::string(10, '\x78')));
  file += std::string(13, '\0');
  auto f = write_file("array.fbx", file);
  EXPECT_EQ(import_error(f), f.string() + ": byte 48: node record 'Vertices': array property 'd' of 1073741824 elements (8589934592 bytes)"
                                          " cannot inflate from 10 zlib bytes (at most 1032:1, and under 4 GiB)");
  file = fbx_header();
  file += record(file.size(), "Vertices", 1, array_prop('d', 3, 0, std::string(16, '\0')));
  file += std::string(13, '\0');
  f = write_file("raw.fbx", file);
  EXPECT_EQ(import_error(f), f.string() + ": byte 48: node record 'Vertices': array property 'd' of 3 elements (24 bytes) is stored raw in 16 bytes");
}

TEST(AssimpHostileFbx, DeepRecordNestingIsRefused) {
  // 2000 records each holding the next; record k starts at 27 + 14k (13-byte header + 1-byte name).
  const std::size_t n = 2000;
  std::string body;
  std::vector<std::size_t> ends(n);
  const std::size_t start = 27;
  for (std::size_t k = 0; k < n; ++k) ends[k] = start + 14 * n + 13 * (n - 1 - k);  // all headers, then the null records
  std::string file = fbx_header();
  for (std::size_t k = 0; k < n; ++k) {
    put_u32(file, static_cast<std::uint32_t>(k + 1 == n ? start + 14 * n : ends[k]));
    put_u32(file, 0);
    put_u32(file, 0);
    file.push_back(1);
    file.push_back('N');
  }
  file += std::string(13 * (n - 1), '\0');  // the null records closing records 0 .. n-2
  file += std::string(13, '\0');            // the top-level end
  const auto f = write_file("deep.fbx", file);
  // Record k has k open ancestors: record 1024 is the first to open level 1025.
  EXPECT_EQ(import_error(f), f.string() + ": byte " + std::to_string(27 + 14 * 1024) +
                                 ": node record 'N' nests deeper than 1024 levels (limit max_hierarchy_depth)");
}

TEST(AssimpHostileFbx, AsciiBraceDepthAndArrayCountsAreChecked) {
  std::string s = "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n}\n";
  for (int i = 0; i < 2000; ++i) s += "A: {\n";
  auto f = write_file("deep_ascii.fbx", s);
  EXPECT_EQ(import_error(f), f.string() + ": line 1028: `{` blocks nest deeper than 1024 (limit max_hierarchy_depth)");
  f = write_file("array_ascii.fbx", "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n}\nVertices: *4000000000 {\n a: 1,2,3\n}\n");
  EXPECT_EQ(import_error(f), f.string() + ": line 4: array *4000000000 declares more values than the 15 bytes left in the file");
}

// An ASCII FBX whose texture's embedded Content is not valid base64. Assimp 5.2.5's
// Video::Video (FBXMaterial.cpp) then deletes the decoded buffer, throws, catches its own error
// and deletes it again in the destructor: a double free.
std::string fbx_with_embedded_content(const std::string& base64) {
  return "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n FBXHeaderVersion: 1003\n FBXVersion: 7400\n}\n"
         "Objects:  {\n"
         " Geometry: 10, \"Geometry::g\", \"Mesh\" {\n  Vertices: *9 {\n   a: 0,0,0,1,0,0,0,1,0\n  }\n"
         "  PolygonVertexIndex: *3 {\n   a: 0,1,-3\n  }\n"
         "  LayerElementMaterial: 0 {\n   MappingInformationType: \"AllSame\"\n   ReferenceInformationType: \"IndexToDirect\"\n"
         "   Materials: *1 {\n    a: 0\n   }\n  }\n"
         "  Layer: 0 {\n   LayerElement:  {\n    Type: \"LayerElementMaterial\"\n    TypedIndex: 0\n   }\n  }\n }\n"
         " Model: 20, \"Model::m\", \"Mesh\" {\n }\n"
         " Material: 30, \"Material::mat\", \"\" {\n  ShadingModel: \"phong\"\n }\n"
         " Video: 40, \"Video::v\", \"Clip\" {\n  Type: \"Clip\"\n  Content: \"" + base64 + "\"\n }\n"
         " Texture: 50, \"Texture::t\", \"\" {\n  Type: \"TextureVideoClip\"\n  FileName: \"t.png\"\n  Media: \"Video::v\"\n }\n"
         "}\n"
         "Connections:  {\n C: \"OO\",20,0\n C: \"OO\",10,20\n C: \"OO\",30,20\n C: \"OP\",50,30, \"DiffuseColor\"\n C: \"OO\",40,50\n}\n";
}

TEST(AssimpHostileFbx, CorruptEmbeddedTextureIsRefusedAndReallyCrashesAssimp) {
  const auto good = write_file("content_ok.fbx", fbx_with_embedded_content("QUJDREVG"));
  auto asset = import_with_assimp(good, {});
  ASSERT_TRUE(asset.ok()) << asset.error().message;
  EXPECT_EQ(asset->meshes.size(), 1u);
  const auto bad = write_file("content_bad.fbx", fbx_with_embedded_content("QUJD!EVG"));
  EXPECT_EQ(import_error(bad), bad.string() + ": line 35: embedded Content holds '!' at character 4, which is not base64"
                                              " (Assimp 5.2.5 frees such content twice)");
  // The same file straight into Assimp with the importer's flags, in the sandbox: it crashes.
  auto failed = run_in_child(bad.string(), {}, [&]() -> std::optional<std::string> {
    Assimp::Importer importer;
    if (importer.ReadFile(bad.string(), 0) == nullptr) return std::string(importer.GetErrorString());
    return std::nullopt;
  });
  ASSERT_TRUE(failed.has_value());
  // The double free ends in SIGSEGV or glibc's SIGABRT depending on the heap's state.
  EXPECT_TRUE(failed->message == bad.string() + ": " + crash_text("SIGSEGV", "", "attempting double-free") ||
              failed->message == bad.string() + ": " + crash_text("SIGSEGV") ||
              failed->message == bad.string() + ": " + crash_text("SIGABRT", "free(): double free detected in tcache 2"))
      << failed->message;
}

// An ASCII FBX of `models` Null models (ids 1..N) and the given "OO" connections (child, parent).
std::string fbx_models(std::size_t models, const std::vector<std::pair<int, int>>& links) {
  std::string s = "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n FBXHeaderVersion: 1003\n FBXVersion: 7400\n}\nObjects:  {\n";
  for (std::size_t i = 1; i <= models; ++i) s += " Model: " + std::to_string(i) + ", \"Model::m" + std::to_string(i) + "\", \"Null\" {\n }\n";
  s += "}\nConnections:  {\n";
  for (auto [child, parent] : links) s += " C: \"OO\"," + std::to_string(child) + "," + std::to_string(parent) + "\n";
  return s + "}\n";
}

TEST(AssimpHostileFbx, DeepModelChainIsRefusedAndReallyOverflowsAssimp) {
  const std::size_t n = 100'000;
  std::vector<std::pair<int, int>> links{{1, 0}};
  for (int k = 2; k <= static_cast<int>(n); ++k) links.emplace_back(k, k - 1);
  const auto file = write_file("chain.fbx", fbx_models(n, links));
  // Objects from line 7, two lines per model; connection k -> k - 1 on line 8 + 2n + k; model 1025
  // is the first deeper than 1024.
  EXPECT_EQ(import_error(file), file.string() + ": line " + std::to_string(8 + 2 * n + 1025) +
                                    ": the Model hierarchy of its connections nests deeper than 1024 levels (limit max_hierarchy_depth)");
  auto failed = run_in_child(file.string(), {}, [&]() -> std::optional<std::string> {
    Assimp::Importer importer;
    if (importer.ReadFile(file.string(), 0) == nullptr) return std::string(importer.GetErrorString());
    return std::nullopt;
  });
  ASSERT_TRUE(failed.has_value());
  EXPECT_EQ(failed->message, file.string() + ": " + crash_text("SIGSEGV", "", "stack-overflow"));
}

TEST(AssimpHostileFbx, ModelCyclesAndExponentialExpansionAreRefused) {
  auto f = write_file("cycle.fbx", fbx_models(3, {{1, 0}, {2, 1}, {3, 2}, {2, 3}}));
  EXPECT_EQ(import_error(f), f.string() + ": line 16: the Model connections form a cycle (Assimp 5.2.5 would recurse without end)");
  // 40 levels of two models, each linked under both models of the level above: 2^40 paths.
  std::vector<std::pair<int, int>> links{{1, 0}, {2, 0}};
  for (int level = 1; level < 40; ++level) {
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) links.emplace_back(2 * level + 1 + a, 2 * level - 1 + b);
    }
  }
  f = write_file("lattice.fbx", fbx_models(80, links));
  const std::string got = import_error(f);
  const std::string tail = ": the Model connections expand to more than 1000000 scene nodes (limit max_nodes)";
  EXPECT_TRUE(got.starts_with(f.string() + ": line ") && got.ends_with(tail)) << got;
  ImportOptions few;
  few.limits.max_nodes = 2;
  f = write_file("models.fbx", fbx_models(3, {{1, 0}}));
  EXPECT_EQ(import_error(f, few), f.string() + ": 3 Model objects, more than 2 (limit max_nodes)");
  ImportOptions all_nodes;  // no mesh or animation: keep the plain nodes as joints
  all_nodes.all_nodes = true;
  auto ok = import_with_assimp(write_file("tree.fbx", fbx_models(3, {{1, 0}, {2, 1}, {3, 1}})), all_nodes);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->skeleton.joint_count(), 4u);  // Assimp's RootNode and the three models
}

TEST(AssimpHostileFbx, NormalFbxImportsWithAndWithoutTheChild) {
  const auto file = kAssets / "PabLocomotion" / "locomotions.fbx";
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto in_child = import_with_assimp(file, {});
  const auto t1 = Clock::now();
  ASSERT_TRUE(in_child.ok()) << in_child.error().message;
  ImportOptions direct;
  direct.assimp_in_child_process = false;
  auto here = import_with_assimp(file, direct);
  const auto t2 = Clock::now();
  ASSERT_TRUE(here.ok()) << here.error().message;
  // The sandbox's cost, for the record (docs/import-limits.md); not asserted, machines differ.
  std::printf("locomotions.fbx: %.3f s with the child, %.3f s without\n", std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count());
  EXPECT_EQ(in_child->skeleton.joint_count(), here->skeleton.joint_count());
  EXPECT_EQ(in_child->clips.size(), here->clips.size());
  EXPECT_GT(in_child->clips.size(), 0u);
}

// ---- OBJ and the file size --------------------------------------------------------------------

TEST(AssimpHostileObj, FaceIndicesMustNameDefinedVertices) {
  auto f = write_file("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n");
  EXPECT_EQ(import_error(f), f.string() + ": line 5: vertex index 7 refers past the 3 the file defines");
  f = write_file("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_EQ(import_error(f), f.string() + ": line 4: face index 0 (OBJ indices start at 1)");
  f = write_file("relative.obj", "v 0 0 0\nvt 0 0\nf -1/-2 -1/-1 -1/-1\n");
  EXPECT_EQ(import_error(f), f.string() + ": line 3: relative texture coordinate index -2 reaches before the first of the 1 defined so far");
}

TEST(AssimpHostileLimits, FileSizeLimit) {
  const auto file = write_file("size.bvh", nested_bvh(2, "Frames: 1", 9));
  ImportOptions options;
  options.limits.max_file_bytes = 100;
  EXPECT_EQ(import_error(file, options), file.string() + ": the file has " + std::to_string(std::filesystem::file_size(file)) +
                                             " bytes, more than 100 (limit max_file_bytes)");
}

}  // namespace
}  // namespace sinew
