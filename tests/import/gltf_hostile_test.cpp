// glTF files written by a hostile hand (issue 10): sizes that wrap, counts no bytes back, nesting
// that would overflow a recursive walker, hierarchies made to be slow. Each must fail fast with a
// message naming the file and the item, and allocate nothing in proportion to what it declares.
#include <gtest/gtest.h>

#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include "mini_gltf.hpp"
#include "temp_dir_test.hpp"
#include "sinew/import/asset.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;
using test::MiniGltf;

// CPU time an import of these files may take: milliseconds when sizes are checked first (the
// 150,000-node chain, the slowest, about 0.4 s in RelWithDebInfo); the quadratic hierarchy check
// took over 10 s. AddressSanitizer builds run several times slower.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kCpuLimitSeconds = 8.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double kCpuLimitSeconds = 8.0;
#else
constexpr double kCpuLimitSeconds = 1.0;
#endif
#else
constexpr double kCpuLimitSeconds = 1.0;
#endif

class GltfHostile : public test::TempDirTest {
 protected:
  GltfHostile() : TempDirTest("gltf-hostile") {}

  // The import's error for `g` written as .gltf (or .glb); fails the test if it imports, or takes
  // more than a second of CPU time (nothing here needs more than milliseconds when sizes are checked first).
  std::string error_of(MiniGltf& g, bool glb = false, ImportOptions options = {}) {
    const fs::path p = glb ? g.write_glb(dir_ / "m.glb") : g.write_gltf(dir_ / "m.gltf");
    return error_of_file(p, options);
  }
  std::string error_of_file(const fs::path& p, ImportOptions options = {}) {
    const std::clock_t start = std::clock();  // CPU time: the machine may be busy with other work
    auto a = import_asset(p, options);
    const double seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    EXPECT_LT(seconds, kCpuLimitSeconds) << p;
    EXPECT_FALSE(a) << p << " imported";
    if (a) return "";
    EXPECT_EQ(a.error().message.rfind(p.string() + ": ", 0), 0u) << "the error must start with the file: " << a.error().message;
    return a.error().message;
  }
  fs::path write_text(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }

};

// A skinned triangle whose POSITION accessor the test then corrupts.
MiniGltf triangle() { return test::two_joint_skin(); }

TEST_F(GltfHostile, AccessorCountNotBackedByItsBufferViewFailsBeforeAllocating) {
  MiniGltf g = triangle();
  g.json()["accessors"][0]["count"] = 1000000000;  // 12 GB of floats behind a 36-byte view
  EXPECT_NE(error_of(g).find(": accessors[0]: 1000000000 elements of 12 bytes, 12 apart from offset 0, do not fit in "
                             "bufferViews[0] (36 bytes)"),
            std::string::npos);
}

TEST_F(GltfHostile, StrideTimesCountThatWrapsIsCaught) {
  MiniGltf g = triangle();
  // 2^62 + 1 elements 4 bytes apart: stride * (count - 1) = 2^64, which wraps to 0 in 64 bits.
  g.json()["bufferViews"][0]["byteStride"] = 4;
  g.json()["accessors"][0]["componentType"] = 5121;  // 3-byte elements fit a stride of 4
  g.json()["accessors"][0]["count"] = 4611686018427387905ull;
  EXPECT_NE(error_of(g).find("elements of 3 bytes, 4 apart from offset 0, do not fit in bufferViews[0] (36 bytes)"),
            std::string::npos);
}

TEST_F(GltfHostile, BufferViewOffsetPlusLengthThatWrapsIsCaught) {
  MiniGltf g = triangle();
  g.json()["bufferViews"][0]["byteOffset"] = 18446744073709551600ull;  // + 36 wraps past 2^64
  const std::string e = error_of(g);
  EXPECT_NE(e.find("bufferViews[0] (offset 18446744073709551600, length 36) runs past the end of buffers[0]"),
            std::string::npos) << e;
}

TEST_F(GltfHostile, AccessorWithoutBufferViewIsBoundedByTheLimit) {
  MiniGltf g = triangle();
  g.json()["accessors"][0].erase("bufferView");
  g.json()["accessors"][0]["count"] = 1000000000;
  EXPECT_NE(error_of(g).find(": accessors[0]: count 1000000000 without a bufferView exceeds the limit of 16777216 "
                             "elements (ImportLimits::max_elements_without_data)"),
            std::string::npos);
  // Below the limit such an accessor is zeros, as the spec says; the limit is the caller's.
  ImportOptions options;
  options.limits.max_elements_without_data = 10;
  g.json()["accessors"][0]["count"] = 11;
  EXPECT_NE(error_of(g, false, options).find("count 11 without a bufferView exceeds the limit of 10"), std::string::npos);
}

TEST_F(GltfHostile, DeeplyNestedExtrasAreRefusedBeforeAnyRecursiveWalk) {
  MiniGltf g = triangle();
  const fs::path p = g.write_gltf(dir_ / "m.gltf");
  std::string text;
  std::ifstream(p) >> text;
  // 100,000 nested arrays in the asset's extras: tinygltf converts extras recursively.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  text.replace(text.find("\"asset\":{"), 9, "\"asset\":{\"extras\":" + deep + ",");
  const std::string e = error_of_file(write_text("deep.gltf", text));
  EXPECT_NE(e.find("deep.gltf: JSON nests deeper than 128 levels"), std::string::npos) << e;
}

TEST_F(GltfHostile, NumbersOutOfRangeAndBrokenJsonNameTheByte) {
  const std::string e = error_of_file(write_text("big.gltf", R"({"asset":{"version":"2.0"},"nodes":[{"scale":[1e999,1,1]}]})"));
  EXPECT_NE(e.find("big.gltf: invalid JSON at byte 51: "), std::string::npos) << e;  // the last byte of 1e999
  EXPECT_NE(e.find("number overflow parsing '1e999'"), std::string::npos) << e;
  const std::string cut = error_of_file(write_text("cut.gltf", R"({"asset":{"version":"2.0"},"nodes":[)"));
  EXPECT_NE(cut.find("cut.gltf: invalid JSON at byte 37: "), std::string::npos) << cut;
}

TEST_F(GltfHostile, GlbBufferOfLengthZeroIsAnError) {
  MiniGltf g = triangle();
  const fs::path p = g.write_glb(dir_ / "m.glb");
  // Rewrite the JSON chunk with byteLength 0 (same length: pad with spaces).
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "\"byteLength\":" + std::to_string(g.blob().size());
  const auto at = bytes.find(from);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, from.size(), "\"byteLength\":0" + std::string(from.size() - 14, ' '));
  std::ofstream(p, std::ios::binary) << bytes;
  EXPECT_NE(error_of_file(p).find("m.glb: buffers[0].byteLength must be a number >= 1"), std::string::npos);
}

TEST_F(GltfHostile, GlbBinChunkRunningPastTheFileIsAnError) {
  MiniGltf g = triangle();
  const fs::path p = g.write_glb(dir_ / "m.glb");
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::uint32_t json_length;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  // The BIN chunk's length as the bytes after the JSON chunk, forgetting its own 8-byte header.
  const auto bin_length = static_cast<std::uint32_t>(bytes.size() - 20 - json_length);
  std::memcpy(bytes.data() + 20 + json_length, &bin_length, 4);
  std::ofstream(p, std::ios::binary) << bytes;
  EXPECT_NE(error_of_file(p).find("m.glb: is truncated: the BIN chunk (" + std::to_string(bin_length) +
                                  " bytes) runs past the end of the file"),
            std::string::npos);
}

TEST_F(GltfHostile, BufferUriWithANulByteIsAnError) {
  MiniGltf g = triangle();
  g.write_gltf(dir_ / "m.gltf", "m.bin");
  std::ifstream in(dir_ / "m.gltf");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("\"m.bin\""), 7, "\"%00\"");
  EXPECT_NE(error_of_file(write_text("nul.gltf", text)).find("nul.gltf: buffers[0].uri contains a NUL byte (%00)"),
            std::string::npos);
}

TEST_F(GltfHostile, ExternalBuffersAreReadOnlyFromTheFilesDirectory) {
  MiniGltf g = triangle();
  // The same name in the current directory must not be found when it is not beside the file.
  fs::create_directories(dir_ / "model");
  g.write_gltf(dir_ / "model" / "m.gltf", "m.bin");
  fs::rename(dir_ / "model" / "m.bin", dir_ / "m.bin");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  const std::string e = error_of_file(dir_ / "model" / "m.gltf");
  fs::current_path(cwd);
  EXPECT_NE(e.find("File not found : m.bin"), std::string::npos) << e;
  // And a directory is not a buffer.
  fs::create_directories(dir_ / "model" / "dir.bin");
  std::ifstream in(dir_ / "model" / "m.gltf");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("\"m.bin\""), 7, "\"dir.bin\"");
  EXPECT_NE(error_of_file(write_text("model/d.gltf", text)).find("File not found : dir.bin"), std::string::npos);
}

TEST_F(GltfHostile, LongNodeChainFailsInLinearTimeAtTheDepthLimit) {
  MiniGltf g = triangle();
  auto& nodes = g.json()["nodes"];
  const int first = static_cast<int>(nodes.size());
  constexpr int kChain = 150000;
  for (int i = 0; i < kChain; ++i) {
    nlohmann::json node = {{"name", "n"}};
    if (i + 1 < kChain) node["children"] = {first + i + 1};
    nodes.push_back(node);
  }
  g.json()["skins"][0]["joints"].push_back(first + kChain - 1);  // the chain's end is a joint
  EXPECT_NE(error_of(g).find(": nodes[" + std::to_string(first + 1024) +
                             "] is nested 1025 levels deep, over the limit of 1024 (ImportLimits::max_hierarchy_depth)"),
            std::string::npos);
  // Cut the chain after 500 nodes and close the rest into a cycle of 149,499 nodes: found in one
  // pass, and named by its lowest node.
  nodes[static_cast<std::size_t>(first + 500)].erase("children");
  nodes[static_cast<std::size_t>(first + kChain - 1)]["children"] = {first + 501};
  const std::string e = error_of(g);
  EXPECT_NE(e.find("the node hierarchy has a cycle through node " + std::to_string(first + 501)), std::string::npos) << e;
}

TEST_F(GltfHostile, NodeCountAndKeyCountLimitsAreTheCallers) {
  MiniGltf g = triangle();
  ImportOptions options;
  options.limits.max_nodes = 2;
  EXPECT_NE(error_of(g, false, options).find(": has 3 nodes, over the limit of 2 (ImportLimits::max_nodes)"),
            std::string::npos);
  options = {};
  options.limits.max_keys = 1;
  EXPECT_NE(error_of(g, false, options).find(".channels[0]: 2 keys, over the limit of 1 (ImportLimits::max_keys)"),
            std::string::npos);
}

TEST_F(GltfHostile, ImageDeclaringHugeDimensionsIsAWarningWithoutDecoding) {
  MiniGltf g = triangle();
  // A PNG signature and an IHDR chunk declaring 10000 x 10000 RGBA pixels, nothing else: 400 MB
  // decoded, under stb_image's own 1 GiB bound, over Sinew's default.
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                               0, 0, 0x27, 0x10, 0, 0, 0x27, 0x10, 8, 6, 0, 0, 0, 0, 0, 0, 0};
  std::ofstream(dir_ / "huge.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  g.json()["images"] = {{{"uri", "huge.png"}}};
  const fs::path p = g.write_gltf(dir_ / "m.gltf");
  auto a = import_asset(p);
  ASSERT_TRUE(a) << a.error().message;
  bool warned = false;
  for (const auto& w : a->warnings) {
    warned = warned || w.find("10000 x 10000 pixels, over the limit of 67108864 (ImportLimits::max_image_pixels)") !=
                           std::string::npos;
  }
  EXPECT_TRUE(warned);
  EXPECT_TRUE(a->images.at(0).rgba8.empty());
}

TEST_F(GltfHostile, FileOverTheSizeLimitIsNotRead) {
  MiniGltf g = triangle();
  ImportOptions options;
  options.limits.max_file_bytes = 100;
  const std::string e = error_of(g, false, options);
  EXPECT_NE(e.find(" bytes, over the limit of 100 (ImportLimits::max_file_bytes)"), std::string::npos) << e;
}

}  // namespace
}  // namespace sinew
