// load_compressed_clips (sinew/import/native_compressed.hpp): the kind-7 sections that `sinew
// convert --keys compressed` writes, read back and matched to their clips; files without them;
// a clip the file holds raw only; sections out of clip order; damaged and foreign sections.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "run_program.hpp"
#include "sinew/import/native.hpp"
#include "sinew/import/native_compressed.hpp"
#include "sinew/offline/clip_compressor.hpp"
#include "temp_dir_test.hpp"

namespace sinew::test {
namespace {

namespace fs = std::filesystem;

std::string asset_path(const char* relative) { return std::string(SINEW_ASSETS_DIR) + "/" + relative; }

Asset import_or_throw(const fs::path& file) {
  Result<Asset> a = import_asset(file);
  if (!a) throw std::runtime_error(a.error().message);
  return std::move(a).value();
}

std::vector<std::byte> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> out(chars.size());
  std::memcpy(out.data(), chars.data(), chars.size());
  return out;
}

class CompressedClipsFile : public TempDirTest {
 protected:
  CompressedClipsFile() : TempDirTest("compressed-clips") {}
  fs::path convert_fox(const char* keys) {
    const fs::path out = dir_ / (std::string("fox-") + keys + ".sinew");
    const ProgramResult r = run_sinew({"convert", asset_path("Fox/Fox.glb"), out.string(), "--keys", keys});
    if (r.exit_code != 0) ADD_FAILURE() << r.err;
    return out;
  }
};

// Every Fox clip compresses at the default 0.01 cm at 3 cm: three sections, each the blob
// compress_clip makes from the glTF's clip, matched to the clip of its name.
TEST_F(CompressedClipsFile, FoxRoundTripThroughConvertGivesTheCompressorsBlobs) {
  const fs::path file = convert_fox("compressed");
  const Asset source = import_or_throw(asset_path("Fox/Fox.glb"));
  const Asset asset = import_or_throw(file);
  const Result<NativeCompressedClips> loaded = load_compressed_clips(file, asset);
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_EQ(loaded->clips.size(), 3u);
  ASSERT_EQ(asset.clips.size(), 3u);
  for (std::size_t c = 0; c < asset.clips.size(); ++c) {
    const CompressedClip* twin = loaded->twin_of(c);
    ASSERT_NE(twin, nullptr) << c;
    EXPECT_EQ(twin, &loaded->clips[c]);  // in clip order
    EXPECT_EQ(twin->name(), asset.clips[c].name());
    EXPECT_EQ(twin->joint_count(), asset.skeleton.joint_count());
    const Result<CompressedClip> direct = compress_clip(source.skeleton, source.clips[c]);
    ASSERT_TRUE(direct) << direct.error().message;
    ASSERT_EQ(twin->bytes().size(), direct->bytes().size()) << twin->name();
    EXPECT_EQ(std::memcmp(twin->bytes().data(), direct->bytes().data(), direct->bytes().size()), 0) << twin->name();
  }
  EXPECT_EQ(loaded->twin_of(3), nullptr);  // past the clips
}

TEST_F(CompressedClipsFile, RawFileHasNone) {
  const fs::path file = convert_fox("raw");
  const Asset asset = import_or_throw(file);
  const Result<NativeCompressedClips> loaded = load_compressed_clips(file, asset);
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_TRUE(loaded->clips.empty());
  ASSERT_EQ(loaded->twin.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(loaded->twin_of(c), nullptr);
}

// A file whose middle clip has no kind-7 section (the compressor kept it raw): the sections
// after it still find their clips; sections out of clip order are an error naming the section.
TEST_F(CompressedClipsFile, ClipKeptRawAndSectionsOutOfOrder) {
  const Asset fox = import_or_throw(asset_path("Fox/Fox.glb"));
  ASSERT_EQ(fox.clips.size(), 3u);
  std::vector<CompressedClip> blobs;
  for (const Clip& clip : fox.clips) {
    Result<CompressedClip> c = compress_clip(fox.skeleton, clip);
    ASSERT_TRUE(c) << c.error().message;
    blobs.push_back(std::move(c).value());
  }
  auto section = [&](std::size_t c) {
    return NativeExtraSection{static_cast<std::uint32_t>(NativeSectionKind::kCompressedClip),
                              {blobs[c].bytes().begin(), blobs[c].bytes().end()}};
  };
  NativeWriteOptions options;
  options.meshes = false;
  options.extra_sections = {section(0), section(2)};
  Result<std::vector<std::byte>> bytes = encode_native(fox, options);
  ASSERT_TRUE(bytes) << bytes.error().message;
  Result<NativeCompressedClips> loaded = decode_compressed_clips(*bytes, "gap.sinew", fox);
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_EQ(loaded->clips.size(), 2u);
  EXPECT_EQ(loaded->twin_of(0), &loaded->clips[0]);
  EXPECT_EQ(loaded->twin_of(1), nullptr);
  EXPECT_EQ(loaded->twin_of(2), &loaded->clips[1]);
  EXPECT_EQ(loaded->clips[1].name(), fox.clips[2].name());

  options.extra_sections = {section(2), section(0)};
  bytes = encode_native(fox, options);
  ASSERT_TRUE(bytes) << bytes.error().message;
  loaded = decode_compressed_clips(*bytes, "swapped.sinew", fox);
  ASSERT_FALSE(loaded);
  const std::string& m = loaded.error().message;
  EXPECT_EQ(m.rfind("swapped.sinew: section ", 0), 0u) << m;
  EXPECT_NE(m.find("(compressed clip, payload at byte "), std::string::npos) << m;
  EXPECT_NE(m.find("compressed clip '" + fox.clips[0].name() + "' matches no clip of the file after clip " + fox.clips[2].name()),
            std::string::npos)
      << m;
}

// A damaged payload: the error names the file, the section and its offset, then from_bytes's field.
TEST_F(CompressedClipsFile, CorruptSectionNamesFileSectionAndField) {
  const fs::path file = convert_fox("compressed");
  const Asset asset = import_or_throw(file);
  std::vector<std::byte> bytes = read_bytes(file);
  const Result<NativeContainer> container = parse_native_container(bytes, file.string());
  ASSERT_TRUE(container) << container.error().message;
  std::size_t index = 0;
  while (index < container->sections.size() &&
         container->sections[index].kind != static_cast<std::uint32_t>(NativeSectionKind::kCompressedClip)) {
    ++index;
  }
  ASSERT_LT(index, container->sections.size());
  const std::uint64_t offset = container->sections[index].offset;
  // The blob's joint count (bytes 12-15 of its header) no longer the skeleton's.
  bytes[static_cast<std::size_t>(offset) + 12] = std::byte{0xEE};
  const Result<NativeCompressedClips> loaded = decode_compressed_clips(bytes, file, asset);
  ASSERT_FALSE(loaded);
  const std::string expected = file.string() + ": section " + std::to_string(index) + " (compressed clip, payload at byte " +
                               std::to_string(offset) + "): compressed clip:";
  EXPECT_EQ(loaded.error().message.rfind(expected, 0), 0u) << loaded.error().message;

  // Sound bytes, but a skeleton of another joint count (RobotExpressive): from_bytes refuses them.
  const Asset robot = import_or_throw(asset_path("RobotExpressive/RobotExpressive.glb"));
  const Result<NativeCompressedClips> foreign = decode_compressed_clips(read_bytes(file), file, robot);
  ASSERT_FALSE(foreign);
  EXPECT_NE(foreign.error().message.find("(compressed clip, payload at byte "), std::string::npos) << foreign.error().message;

  // Not a .sinew file at all, and a missing one.
  const Result<NativeCompressedClips> glb = load_compressed_clips(asset_path("Fox/Fox.glb"), asset);
  ASSERT_FALSE(glb);
  EXPECT_NE(glb.error().message.find("not a .sinew file"), std::string::npos) << glb.error().message;
  const Result<NativeCompressedClips> missing = load_compressed_clips(dir_ / "missing.sinew", asset);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("missing.sinew: cannot read it"), std::string::npos) << missing.error().message;
}

}  // namespace
}  // namespace sinew::test
