// `sinew render` on the shared assets, headless (no DISPLAY): the Fox GPU-vs-CPU contract, golden
// images, every skinned asset without GL errors, broken textures in files, animation outputs.
//
// Goldens live in tests/render/golden/. Regenerate them (after a deliberate change, and look at
// them) with:  SINEW_UPDATE_GOLDEN=1 ctest --test-dir build/dev -R RenderGolden
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "mini_gltf.hpp"
#include "pixel_count.hpp"
#include "run_program.hpp"
#include "sinew/render/image_file.hpp"

namespace sinew::render::test {
namespace {

using namespace sinew::test;  // run_program, run_sinew, ProgramResult (tests/support/run_program.hpp)

namespace fs = std::filesystem;

// GPU vs CPU skinning (issue contract): <= 0.5% of pixels differ by more than 1 per channel.
constexpr double kSkinningPathsMaxDifferingFraction = 0.005;
constexpr int kSkinningPathsChannelTolerance = 1;
// Goldens: llvmpipe is deterministic, so this only absorbs rounding differences between LLVM
// versions and CPU vector widths: <= 0.1% of pixels may differ by more than 3 per channel.
constexpr double kGoldenMaxDifferingFraction = 0.001;
constexpr int kGoldenChannelTolerance = 3;

fs::path out_dir() {
  const fs::path dir = fs::path(::testing::TempDir()) / "sinew_render_command_test";
  fs::create_directories(dir);
  return dir;
}

std::string asset(const std::string& relative) { return std::string(SINEW_ASSETS_DIR) + "/" + relative; }

// Fox fur as the lit shader draws it: strong orange.
double fox_orange_fraction(const Image& image) {
  std::size_t count = 0;
  for (std::size_t i = 0; i + 3 < image.rgba8.size(); i += 4) {
    const int r = image.rgba8[i];
    const int g = image.rgba8[i + 1];
    const int b = image.rgba8[i + 2];
    if (r > 150 && g > 60 && g < 160 && b < 70 && r > g + 50) ++count;
  }
  return static_cast<double>(count) / (static_cast<double>(image.width) * image.height);
}

// Pixels unlike the clear colour (render with --no-grid for this to mean "the model").
double coverage(const Image& image) {
  return static_cast<double>(count_pixels_unlike(image, corner_color(image))) /
         (static_cast<double>(image.width) * image.height);
}

Image render_to_image(const std::vector<std::string>& args, const std::string& out_name) {
  const fs::path out = out_dir() / out_name;
  std::vector<std::string> full = {"render"};
  full.insert(full.end(), args.begin(), args.end());
  full.insert(full.end(), {"--out", out.string(), "--gl-debug"});
  const ProgramResult result = run_sinew(full);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err.find("GL error"), std::string::npos) << result.err;
  auto image = read_image_file(out);
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
  return image.ok() ? *image : Image{};
}

TEST(RenderCommand, FoxRunGpuAndCpuSkinningAgree) {
  const Image gpu = render_to_image({asset("Fox/Fox.glb"), "--clip", "Run", "--time", "0.4"}, "fox_gpu.png");
  const Image cpu = render_to_image({asset("Fox/Fox.glb"), "--clip", "Run", "--time", "0.4", "--skinning", "cpu"},
                                    "fox_cpu.png");
  // A plausible part of the frame: the framed fox, not an empty or flooded picture.
  EXPECT_GT(fox_orange_fraction(gpu), 0.03);
  EXPECT_LT(fox_orange_fraction(gpu), 0.6);
  const ImageDifference difference = compare_images(gpu, cpu, kSkinningPathsChannelTolerance);
  EXPECT_TRUE(difference.same_size);
  EXPECT_LE(difference.differing_fraction(), kSkinningPathsMaxDifferingFraction)
      << difference.differing_pixels << " pixels differ, max delta " << difference.max_channel_delta;
}

// Dual-quaternion skinning (docs/render.md): the vertex shader's and the runtime's give the same
// picture, on the twisted cylinder and on the Fox, and differ from linear blend skinning where the
// cylinder's twist pinches it.
std::string twist_cylinder() { return std::string(SINEW_ASSETS_DIR) + "/../examples/models/twist-cylinder.gltf"; }

TEST(RenderCommand, DualQuaternionSkinningOnTheGpuAndTheCpuAgree) {
  for (const auto& [file, clip, time] : {std::tuple<std::string, std::string, std::string>{twist_cylinder(), "twist", "1"},
                                         {asset("Fox/Fox.glb"), "Run", "0.4"}}) {
    const std::string stem = fs::path(file).stem().string();
    const Image gpu = render_to_image({file, "--clip", clip, "--time", time, "--skinning", "dqs", "--no-grid"}, stem + "_dqs_gpu.png");
    const Image cpu =
        render_to_image({file, "--clip", clip, "--time", time, "--skinning", "cpu,dqs", "--no-grid"}, stem + "_dqs_cpu.png");
    EXPECT_GT(coverage(gpu), 0.03) << stem;
    const ImageDifference difference = compare_images(gpu, cpu, kSkinningPathsChannelTolerance);
    EXPECT_TRUE(difference.same_size);
    EXPECT_LE(difference.differing_fraction(), kSkinningPathsMaxDifferingFraction)
        << stem << ": " << difference.differing_pixels << " pixels differ, max delta " << difference.max_channel_delta;
  }
  // Half a turn: linear blend skinning pinches the middle to a line, dual quaternions keep it round.
  const std::vector<std::string> twist = {twist_cylinder(), "--clip", "twist", "--time", "1", "--no-grid", "--camera", "25,20"};
  std::vector<std::string> lbs = twist, dqs = twist;
  lbs.insert(lbs.end(), {"--skinning", "lbs"});
  dqs.insert(dqs.end(), {"--skinning", "dqs"});
  const double lbs_coverage = coverage(render_to_image(lbs, "twist_lbs.png"));
  const double dqs_coverage = coverage(render_to_image(dqs, "twist_dqs.png"));
  EXPECT_GT(dqs_coverage, 1.2 * lbs_coverage) << lbs_coverage << " vs " << dqs_coverage;
}

// Morph targets drawn (the cube's "Square" clip animates its two targets; MorphStressTest has
// eight; RobotExpressive's face morphs on a rigid head): the vertex shader's path and the CPU's
// draw the same picture, and the animated weights change it.
class RenderMorphAsset : public ::testing::TestWithParam<std::vector<std::string>> {};

TEST_P(RenderMorphAsset, GpuAndCpuMorphingAgreeAndTheWeightsShow) {
  std::vector<std::string> args = GetParam();  // file, options..., the time to look at
  const std::string stem = fs::path(args[0]).stem().string();
  const std::string time = args.back();
  args.pop_back();
  args[0] = asset(args[0]);
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--size", "320x240", "--no-grid"});
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Image gpu = render_to_image(with({"--time", time}), stem + "_morph_gpu.png");
  const Image cpu = render_to_image(with({"--time", time, "--skinning", "cpu"}), stem + "_morph_cpu.png");
  const ImageDifference same = compare_images(gpu, cpu, kSkinningPathsChannelTolerance);
  EXPECT_LE(same.differing_fraction(), kSkinningPathsMaxDifferingFraction)
      << same.differing_pixels << " pixels differ, max delta " << same.max_channel_delta;
  const Image start = render_to_image(with({"--time", "0"}), stem + "_morph_start.png");
  EXPECT_GT(compare_images(gpu, start, kSkinningPathsChannelTolerance).differing_fraction(), 0.002)
      << "the morph weights at t = " << time << " must change the picture";
}

INSTANTIATE_TEST_SUITE_P(
    Morph, RenderMorphAsset,
    ::testing::Values(std::vector<std::string>{"AnimatedMorphCube/AnimatedMorphCube.glb", "--clip", "Square", "1.0"},
                      std::vector<std::string>{"MorphStressTest/MorphStressTest.glb", "--clip", "TheWave", "0.5"},
                      // FBX blend shapes through Assimp (docs/clip-formats.md): Smile and Blink at 0.5
                      std::vector<std::string>{"MorphFace/morph_face.fbx", "--camera", "20,20", "1.5"}),
    [](const ::testing::TestParamInfo<std::vector<std::string>>& param_info) {
      return fs::path(param_info.param[0]).stem().string();
    });

struct GoldenCase {
  const char* name;  // golden file stem
  std::vector<std::string> args;
};

class RenderGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(RenderGolden, MatchesTheStoredPicture) {
  const GoldenCase& c = GetParam();
  std::vector<std::string> args = c.args;
  args[0] = asset(args[0]);
  args.insert(args.end(), {"--size", "480x270"});
  const Image image = render_to_image(args, std::string(c.name) + ".png");
  const fs::path golden = fs::path(SINEW_SOURCE_DIR) / "tests/render/golden" / (std::string(c.name) + ".png");
  if (std::getenv("SINEW_UPDATE_GOLDEN") != nullptr) {
    ASSERT_FALSE(write_png(golden, image).has_value());
    GTEST_SKIP() << "wrote " << golden;
  }
  auto expected = read_image_file(golden);
  ASSERT_TRUE(expected.ok()) << expected.error().message << " (regenerate with SINEW_UPDATE_GOLDEN=1)";
  const ImageDifference difference = compare_images(image, *expected, kGoldenChannelTolerance);
  EXPECT_TRUE(difference.same_size);
  EXPECT_LE(difference.differing_fraction(), kGoldenMaxDifferingFraction)
      << difference.differing_pixels << " pixels differ from " << golden << ", max delta "
      << difference.max_channel_delta;
}

INSTANTIATE_TEST_SUITE_P(
    Assets, RenderGolden,
    ::testing::Values(GoldenCase{"fox_run_0.4", {"Fox/Fox.glb", "--clip", "Run", "--time", "0.4"}},
                      GoldenCase{"cesiumman_0.5", {"CesiumMan/CesiumMan.glb", "--time", "0.5", "--camera", "20,10"}},
                      GoldenCase{"riggedfigure_0.6_skeleton",
                                 {"RiggedFigure/RiggedFigure.glb", "--time", "0.6", "--skeleton", "--camera", "35,15"}}),
    [](const ::testing::TestParamInfo<GoldenCase>& param_info) {
      std::string name = param_info.param.name;
      for (char& ch : name) {
        if (ch == '.') ch = '_';
      }
      return name;
    });

class RenderEveryAsset : public ::testing::TestWithParam<const char*> {};

TEST_P(RenderEveryAsset, DrawsWithoutGlErrors) {
  std::string stem = fs::path(GetParam()).stem().string();
  const Image image =
      render_to_image({asset(GetParam()), "--size", "320x240", "--time", "0.3", "--no-grid"}, stem + ".png");
  EXPECT_GT(coverage(image), 0.005) << GetParam() << " is (almost) not in the picture";
}

INSTANTIATE_TEST_SUITE_P(Skinned, RenderEveryAsset,
                         ::testing::Values("Fox/Fox.glb", "CesiumMan/CesiumMan.glb", "RiggedSimple/RiggedSimple.glb",
                                           "RiggedFigure/RiggedFigure.glb", "SimpleSkin/SimpleSkin.gltf",
                                           "RobotExpressive/RobotExpressive.glb", "Greenman/greenman.glb",
                                           "AssimpAnimationWithSkeleton/animation_with_skeleton.fbx",
                                           "PabLocomotion/skeleton.fbx", "Stormtrooper/stormtrooper.dae",
                                           // library_animation_clips.dae is left out: Assimp 5.2
                                           // cannot parse it (an import limitation, not drawing).
                                           // not skinned: rigid node animation
                                           "BoxAnimated/BoxAnimated.glb",
                                           // no mesh: drawn as the skeleton
                                           "PabLocomotion/locomotions.fbx", "Pirouette/pirouette.bvh",
                                           "CMU_01_01/01_01.bvh"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           std::string name = fs::path(param_info.param).stem().string();
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

// A textured quad whose image is `image_uri` next to the file.
fs::path write_textured_quad(const std::string& file_name, const std::string& image_uri) {
  sinew::test::MiniGltf g;
  auto& j = g.json();
  const int positions = g.add_floats({-1, 0, 0, 1, 0, 0, 1, 2, 0, -1, 2, 0}, "VEC3");
  const int uvs = g.add_floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int indices = g.add_ints<std::uint16_t>({0, 1, 2, 0, 2, 3}, 5123, "SCALAR");
  j["meshes"] = {{{"name", "quad"},
                  {"primitives", {{{"attributes", {{"POSITION", positions}, {"TEXCOORD_0", uvs}}},
                                   {"indices", indices},
                                   {"material", 0}}}}}};
  j["materials"] = {{{"name", "painted"},
                     {"doubleSided", true},
                     {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  j["textures"] = {{{"source", 0}}};
  j["images"] = {{{"uri", image_uri}}};
  j["scenes"][0]["nodes"] = {g.add_node({{"name", "quad"}, {"mesh", 0}})};
  return g.write_gltf(out_dir() / file_name);
}

std::size_t magenta_pixels(const Image& image) { return sinew::test::count_pixels(image, sinew::test::is_checker_magenta); }

TEST(RenderCommand, MissingAndCorruptTextureFilesRenderTheCheckerWithAWarning) {
  std::ofstream(out_dir() / "corrupt.png", std::ios::binary) << "\x89PNG\r\n\x1a\nthis is not a png";
  for (const char* uri : {"missing.png", "corrupt.png"}) {
    const fs::path file = write_textured_quad(std::string("quad_") + uri + ".gltf", uri);
    const fs::path out = out_dir() / (std::string("quad_") + uri);
    const ProgramResult result =
        run_sinew({"render", file.string(), "--out", out.string(), "--size", "200x200", "--gl-debug", "--camera", "0,0"});
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_NE(result.err.find(uri), std::string::npos) << "no warning naming " << uri << ":\n" << result.err;
    auto image = read_image_file(out);
    ASSERT_TRUE(image.ok());
    EXPECT_GT(magenta_pixels(*image), 2000u) << uri;
  }
}

TEST(RenderCommand, AnimationToGifMp4AndNumberedPngs) {
  const fs::path gif = out_dir() / "fox_walk.gif";
  fs::remove(gif);
  ProgramResult result = run_sinew({"render", asset("Fox/Fox.glb"), "--clip", "Walk", "--frames", "6", "--fps", "10",
                                    "--size", "160x120", "--out", gif.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  ASSERT_TRUE(fs::exists(gif));
  std::ifstream gif_file(gif, std::ios::binary);
  std::string magic(6, '\0');
  gif_file.read(magic.data(), 6);
  EXPECT_EQ(magic, "GIF89a");

  const fs::path mp4 = out_dir() / "fox_walk.mp4";
  fs::remove(mp4);
  result = run_sinew({"render", asset("Fox/Fox.glb"), "--clip", "Walk", "--frames", "6", "--fps", "10", "--size",
                      "160x120", "--out", mp4.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  std::ifstream mp4_file(mp4, std::ios::binary);
  std::string box(8, '\0');
  mp4_file.read(box.data(), 8);
  EXPECT_EQ(box.substr(4), "ftyp");  // an ISO media file starts with its ftyp box
  result = run_sinew({"render", asset("Fox/Fox.glb"), "--frames", "2", "--size", "161x120", "--out",
                      (out_dir() / "odd.mp4").string()});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("even"), std::string::npos) << result.err;

  const fs::path folder = out_dir() / "fox_walk_frames";
  fs::remove_all(folder);
  result = run_sinew({"render", asset("Fox/Fox.glb"), "--clip", "Walk", "--frames", "3", "--fps", "10", "--size",
                      "160x120", "--out", folder.string() + "/"});  // a folder is asked for with the '/'
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto first = read_image_file(folder / "frame_0000.png");
  auto last = read_image_file(folder / "frame_0002.png");
  ASSERT_TRUE(first.ok() && last.ok());
  EXPECT_FALSE(fs::exists(folder / "frame_0003.png"));
  EXPECT_GT(compare_images(*first, *last, 8).differing_pixels, 50u) << "the fox did not move";
}

TEST(RenderCommand, BadArgumentsFailWithAMessage) {
  const std::string fox = asset("Fox/Fox.glb");
  const std::string out = (out_dir() / "never.png").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", fox, "--clip", "Gallop", "--out", out},
        {"render", fox, "--size", "100", "--out", out},
        {"render", fox, "--skinning", "magic", "--out", out},
        {"render", fox, "--skinning", "dqs,lbs", "--out", out},
        {"render", fox, "--skinning", "gpu,cpu", "--out", out},
        {"render", fox, "--skinning", "gpu,", "--out", out},
        {"render", fox, "--camera", "1", "--out", out},
        {"render", fox, "--frames", "4", "--out", out}}) {
    const ProgramResult result = run_sinew(args);
    EXPECT_NE(result.exit_code, 0) << args[2];
    EXPECT_NE(result.err.find("sinew render: "), std::string::npos) << result.err;
  }
}

}  // namespace
}  // namespace sinew::render::test
