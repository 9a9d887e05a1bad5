// The Assimp path (FBX, COLLADA, BVH), invalid input: missing, corrupt, truncated and empty files,
// non-finite keys, and the COLLADA file Assimp 5.2.5 cannot parse, each a clear error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "assimp_import_support.hpp"

namespace sinew {
namespace {

using namespace assimp_test;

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

}  // namespace
}  // namespace sinew
