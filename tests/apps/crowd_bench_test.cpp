// `sinew bench`'s crowd (apps/sinew/blend_character.hpp) on a sinew::parallel::Pool: every palette
// matrix bit for bit the same at one thread and at every core, forward and at random times, and
// equal to each character computed alone with its own buffers (so sharing a thread's scratch
// leaks nothing from one character into the next).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <nlohmann/json.hpp>

#include "blend_character.hpp"
#include "run_program.hpp"
#include "sinew/import/native_compressed.hpp"
#include "sinew/parallel/pool.hpp"
#include "sinew/offline/key_reduction.hpp"

namespace sinew::cli {
namespace {

const Asset& load(const std::string& relative) {
  static std::vector<std::unique_ptr<Asset>> cache;
  auto asset = import_asset(std::string(SINEW_ASSETS_DIR) + "/" + relative);
  if (!asset) throw std::runtime_error(asset.error().message);
  cache.push_back(std::make_unique<Asset>(std::move(asset).value()));
  return *cache.back();
}

const Clip& clip(const Asset& asset, const char* name) { return asset.clips[*asset.find_clip(name)]; }

template <class ClipT>
struct BasicCrowd {
  BasicCrowd(const Asset& asset, const ClipT& a, const ClipT& b, std::size_t count, std::size_t threads) : pool(threads) {
    for (std::size_t k = 0; k < count; ++k) {
      characters.emplace_back(asset, a, b, 0.3f, 0.037 * static_cast<double>(k), static_cast<std::uint32_t>(k + 1));
    }
    for (std::size_t t = 0; t < pool.threads(); ++t) scratch.emplace_back(asset.skeleton);
  }
  void frame(bool random) {
    auto body = [&](std::size_t begin, std::size_t end) {
      BlendScratch& s = scratch[parallel::Pool::thread_index()];
      for (std::size_t k = begin; k < end; ++k) {
        if (random) {
          characters[k].update_random(s);
        } else {
          characters[k].update(1.0 / 60.0, s);
        }
      }
    };
    pool.for_ranges(characters.size(), 1, body);
  }
  parallel::Pool pool;
  std::vector<BasicBlendCharacter<ClipT>> characters;
  std::vector<BlendScratch> scratch;
};

struct Crowd : BasicCrowd<Clip> {
  Crowd(const Asset& asset, const char* a, const char* b, std::size_t count, std::size_t threads)
      : BasicCrowd<Clip>(asset, clip(asset, a), clip(asset, b), count, threads) {}
};

bool same_bits(std::span<const glm::mat4> a, std::span<const glm::mat4> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

// `threads` 0: every hardware thread.
template <class ClipT>
void expect_identical_at_one_and_more_threads(const Asset& asset, const ClipT& a, const ClipT& b, std::size_t threads = 0) {
  constexpr std::size_t kCount = 200;
  BasicCrowd<ClipT> one(asset, a, b, kCount, 1), all(asset, a, b, kCount, threads);
  ASSERT_EQ(all.pool.threads(), threads == 0 ? parallel::hardware_threads() : threads);
  for (int frame = 0; frame < 120; ++frame) {
    const bool random = frame >= 60;  // forward, then jumping
    one.frame(random);
    all.frame(random);
    for (std::size_t k = 0; k < kCount; ++k) {
      ASSERT_TRUE(same_bits(one.characters[k].palettes(), all.characters[k].palettes()))
          << "character " << k << " frame " << frame;
    }
  }
  EXPECT_FALSE(same_bits(one.characters[0].palettes(), one.characters[7].palettes()));
}

TEST(CrowdBench, FoxPalettesBitIdenticalAtOneAndEveryThread) {
  const Asset& fox = load("Fox/Fox.glb");
  expect_identical_at_one_and_more_threads(fox, clip(fox, "Walk"), clip(fox, "Run"));
}

TEST(CrowdBench, RobotPalettesBitIdenticalAtOneAndEveryThread) {  // two skins
  const Asset& robot = load("RobotExpressive/RobotExpressive.glb");
  expect_identical_at_one_and_more_threads(robot, clip(robot, "Walking"), clip(robot, "Running"));
}

// Each character alone, through the runtime with its own buffers and its own sampling caches.
TEST(CrowdBench, SharedScratchGivesWhatEachCharacterComputesAlone) {
  const Asset& fox = load("Fox/Fox.glb");
  const Clip& walk = clip(fox, "Walk");
  const Clip& run = clip(fox, "Run");
  Crowd crowd(fox, "Walk", "Run", 16, 0);
  const std::size_t n = fox.skeleton.joint_count();
  for (std::size_t k = 0; k < crowd.characters.size(); ++k) {
    SamplingCache cache_a(walk), cache_b(run);
    std::vector<Transform> la(n), lb(n), blended(n);
    std::vector<glm::mat4> model(n), palette(fox.skins[0].joints.size());
    double t = 0.037 * static_cast<double>(k);
    if (k == 0) {
      for (int f = 0; f < 90; ++f) crowd.frame(false);
    }
    for (int f = 0; f < 90; ++f) {
      t += 1.0 / 60.0;
      const double ta = t - walk.duration_s() * static_cast<double>(static_cast<long long>(t / walk.duration_s()));
      const double tb = t - run.duration_s() * static_cast<double>(static_cast<long long>(t / run.duration_s()));
      sample_clip(walk, fox.skeleton.rest_local(), static_cast<float>(ta), cache_a, la);
      sample_clip(run, fox.skeleton.rest_local(), static_cast<float>(tb), cache_b, lb);
    }
    blend_two(la, lb, 0.3f, blended);
    local_to_model(fox.skeleton.parents(), blended, model);
    compute_skinning_palette(fox.skins[0], model, palette);
    EXPECT_TRUE(same_bits(crowd.characters[k].palettes(), palette)) << "character " << k;
  }
}

TEST(CrowdBench, StateBytesAreTheCursorsAndPalettes) {
  const Asset& fox = load("Fox/Fox.glb");
  const Clip& walk = clip(fox, "Walk");
  const Clip& run = clip(fox, "Run");
  const BlendCharacter c(fox, walk, run, 0.5f, 0.0);
  const std::size_t groups = SamplingCursors::group_count(walk) + SamplingCursors::group_count(run);
  EXPECT_EQ(c.state_bytes(), sizeof(BlendCharacter) + groups * sizeof(CursorGroup) + 24 * sizeof(glm::mat4));
  EXPECT_LE(c.state_bytes(), 6u * 1024u);  // issue 11's goal for the Fox's two-clip character
}

}  // namespace
}  // namespace sinew::cli

// The command line: the JSON fields, the thread count it got, and a clear error for a bad one.
namespace sinew::cli {
namespace {

using sinew::test::ProgramResult;
using sinew::test::run_sinew;

TEST(CrowdBenchCommand, JsonReportsThreadsModeAndStateBytes) {
  const std::string fox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";
  const ProgramResult r = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "5", "--characters", "40",
                                     "--threads", "1", "--random", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["threads"], 1);
  EXPECT_EQ(j["mode"], "random");
  EXPECT_EQ(j["characters"], 40);
  // The same number BlendCharacter::state_bytes gives in-process, for the clips key-reduced as
  // `sinew convert` reduces them by default (bench's default for a model file).
  const Asset& a = load("Fox/Fox.glb");
  auto walk = reduce_keys(a.skeleton, a.skeleton.rest_local(), clip(a, "Walk"));
  auto run = reduce_keys(a.skeleton, a.skeleton.rest_local(), clip(a, "Run"));
  ASSERT_TRUE(walk && run);
  const BlendCharacter c(a, walk->clip, run->clip, 0.5f, 0.0);
  EXPECT_EQ(j["state_bytes_per_character"], c.state_bytes());
  EXPECT_EQ(j["keys"]["mode"], "reduced");
  EXPECT_EQ(j["keys"]["key_counts"], nlohmann::json::array({walk->keys_after, run->keys_after}));
  EXPECT_EQ(j["scratch_bytes_per_thread"], BlendScratch(a.skeleton).bytes());
  EXPECT_GT(j["cpu_ns_per_character_frame"].get<double>(), 0.0);

  const ProgramResult all = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "2", "--json"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(nlohmann::json::parse(all.out)["threads"], parallel::hardware_threads());  // default: every core
}

// --keys: reduced by default (fewer keys than the file's, none of them new), raw keeps every key;
// a .sinew file is sampled as written, and says so.
TEST(CrowdBenchCommand, KeysAreReducedByDefaultAndRawOnRequest) {
  const std::string fox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";
  const Asset& a = load("Fox/Fox.glb");
  const std::size_t walk_keys = clip(a, "Walk").key_count(), run_keys = clip(a, "Run").key_count();
  const ProgramResult raw = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "1", "--keys", "raw", "--json"});
  ASSERT_EQ(raw.exit_code, 0) << raw.err;
  const nlohmann::json r = nlohmann::json::parse(raw.out)["keys"];
  EXPECT_EQ(r["mode"], "raw");
  EXPECT_EQ(r["key_counts"], nlohmann::json::array({walk_keys, run_keys}));
  const ProgramResult reduced = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "1", "--json"});
  ASSERT_EQ(reduced.exit_code, 0) << reduced.err;
  const nlohmann::json k = nlohmann::json::parse(reduced.out)["keys"];
  EXPECT_LT(k["key_counts"][0].get<std::size_t>(), walk_keys);
  EXPECT_LT(k["key_counts"][1].get<std::size_t>(), run_keys);
  EXPECT_FLOAT_EQ(k["tolerance_m"].get<float>(), 0.001f);
  EXPECT_FLOAT_EQ(k["virtual_vertex_distance_m"].get<float>(), 0.1f);

  const ProgramResult bad = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "1", "--keys", "some"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--keys must be reduced or raw, not 'some'"), std::string::npos) << bad.err;
  // Checked before the file is read: a missing file with a bad --keys names the option.
  const ProgramResult first = run_sinew({"bench", "no/such/file.glb", "--clips", "A,B", "--frames", "1", "--keys", "some"});
  EXPECT_NE(first.exit_code, 0);
  EXPECT_NE(first.err.find("--keys must be reduced or raw"), std::string::npos) << first.err;
  const ProgramResult both = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "1", "--keys", "raw", "--compressed"});
  EXPECT_NE(both.exit_code, 0);
  EXPECT_NE(both.err.find("--keys and --compressed"), std::string::npos) << both.err;

  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("bench_keys_" + std::to_string(getpid()) + ".sinew");
  ASSERT_EQ(run_sinew({"convert", fox, file.string(), "--keys", "raw"}).exit_code, 0);
  const ProgramResult written = run_sinew({"bench", file.string(), "--clips", "Walk,Run", "--frames", "1", "--json"});
  ASSERT_EQ(written.exit_code, 0) << written.err;
  const nlohmann::json w = nlohmann::json::parse(written.out)["keys"];
  EXPECT_EQ(w["mode"], "as written");
  EXPECT_EQ(w["key_counts"], nlohmann::json::array({walk_keys, run_keys}));
  const ProgramResult refused = run_sinew({"bench", file.string(), "--clips", "Walk,Run", "--frames", "1", "--keys", "raw"});
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("a .sinew file's clips are sampled as written"), std::string::npos) << refused.err;
  std::filesystem::remove(file);
}

TEST(CrowdBenchCommand, NegativeThreadsIsAnError) {
  const std::string fox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";
  const ProgramResult r = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "1", "--threads", "-1"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--threads must be >= 0"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sinew::cli

// The compressed crowd (`sinew bench --compressed`): the Fox converted with `sinew convert --keys
// compressed` once for the suite, its characters sampling the kind-7 twins of Walk and Run.
namespace sinew::cli {
namespace {

namespace fs = std::filesystem;
using sinew::test::ProgramResult;
using sinew::test::run_sinew;

class CompressedCrowd : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir = fs::temp_directory_path() / ("sinew-compressed-crowd-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    file = dir / "fox.sinew";
    const ProgramResult r = run_sinew({"convert", std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb", file.string(), "--keys", "compressed"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto imported = import_asset(file);
    ASSERT_TRUE(imported) << imported.error().message;
    asset = std::make_unique<Asset>(std::move(imported).value());
    auto loaded = load_compressed_clips(file, *asset);
    ASSERT_TRUE(loaded) << loaded.error().message;
    compressed = std::make_unique<NativeCompressedClips>(std::move(loaded).value());
  }
  static void TearDownTestSuite() {
    compressed.reset();
    asset.reset();
    fs::remove_all(dir);
  }
  void SetUp() override { ASSERT_NE(compressed, nullptr); }
  static const CompressedClip& twin(const char* name) { return *compressed->twin_of(*asset->find_clip(name)); }

  static inline fs::path dir, file;
  static inline std::unique_ptr<Asset> asset;
  static inline std::unique_ptr<NativeCompressedClips> compressed;
};

TEST_F(CompressedCrowd, PalettesBitIdenticalAtOneAndTwoThreads) {
  expect_identical_at_one_and_more_threads(*asset, twin("Walk"), twin("Run"), 2);
}

// Each compressed character, forward then at random times, is the two compressed clips sampled
// directly with their own caches (the same LCG times), blended and skinned.
TEST_F(CompressedCrowd, EachCharacterIsTheCompressedClipsSampledDirectly) {
  const CompressedClip& walk = twin("Walk");
  const CompressedClip& run = twin("Run");
  BasicCrowd<CompressedClip> crowd(*asset, walk, run, 8, 2);
  const std::size_t n = asset->skeleton.joint_count();
  std::vector<CompressedSamplingCache> caches_a, caches_b;
  std::vector<double> t;
  std::vector<std::uint32_t> seed;
  for (std::size_t k = 0; k < crowd.characters.size(); ++k) {
    caches_a.emplace_back(walk);
    caches_b.emplace_back(run);
    t.push_back(0.037 * static_cast<double>(k));
    seed.push_back(static_cast<std::uint32_t>(k + 1));
  }
  auto ratio = [](std::uint32_t& s) {
    s = s * 1664525u + 1013904223u;
    return static_cast<float>(s >> 8) / static_cast<float>(1u << 24);
  };
  auto loop = [](double time_s, float duration_s) {
    const double d = static_cast<double>(duration_s);
    return time_s - d * static_cast<double>(static_cast<long long>(time_s / d));
  };
  std::vector<Transform> la(n), lb(n);
  std::vector<glm::mat4> model(n), palette(asset->skins[0].joints.size());
  for (int f = 0; f < 150; ++f) {
    const bool random = f >= 100;
    crowd.frame(random);
    for (std::size_t k = 0; k < crowd.characters.size(); ++k) {
      float ta, tb;
      if (random) {
        ta = ratio(seed[k]) * walk.duration_s();
        tb = ratio(seed[k]) * run.duration_s();
      } else {
        t[k] += 1.0 / 60.0;
        ta = static_cast<float>(loop(t[k], walk.duration_s()));
        tb = static_cast<float>(loop(t[k], run.duration_s()));
      }
      sample_clip(walk, asset->skeleton.rest_local(), ta, caches_a[k], la);
      sample_clip(run, asset->skeleton.rest_local(), tb, caches_b[k], lb);
      blend_two(la, lb, 0.3f, la);
      local_to_model(asset->skeleton.parents(), la, model);
      compute_skinning_palette(asset->skins[0], model, palette);
      ASSERT_TRUE(same_bits(crowd.characters[k].palettes(), palette)) << "character " << k << " frame " << f;
    }
  }
}

// Every skin joint's model-space position (the palette times the bind matrix) of each skin.
std::vector<glm::vec3> joint_positions(const Asset& asset, std::span<const glm::mat4> palettes) {
  std::vector<glm::vec3> out;
  for (const Skin& skin : asset.skins) {
    for (const glm::mat4& inverse_bind : skin.inverse_bind) {
      out.emplace_back((palettes[out.size()] * glm::inverse(inverse_bind))[3]);
    }
  }
  return out;
}

float largest_distance(std::span<const glm::vec3> a, std::span<const glm::vec3> b) {
  float d = 0.0f;
  for (std::size_t j = 0; j < a.size(); ++j) d = std::max(d, glm::distance(a[j], b[j]));
  return d;
}

// Against a raw character of the glTF's own clips where the compressor bounds the error: Walk
// alone (weight 0 on Run) at 24 frames a second from time 0, so every frame falls on one of its
// 24-per-second samples, looping twice. The skin joints stay within the tolerance (0.01 cm at 3 cm
// virtual vertices, which bounds the joint itself to about the tolerance), with room for the
// float rounding of the frame times. It is not the raw pose (the compressed clip was sampled).
TEST_F(CompressedCrowd, PoseAtTheSampleTimesWithinTheToleranceOfTheRawCharacters) {
  const Asset& fox = load("Fox/Fox.glb");
  const CompressedClip& walk = twin("Walk");
  ASSERT_FLOAT_EQ(walk.samples_per_second(), 24.0f);
  BlendCharacter raw(fox, clip(fox, "Walk"), clip(fox, "Run"), 0.0f, 0.0);
  CompressedBlendCharacter packed(*asset, walk, twin("Run"), 0.0f, 0.0);
  BlendScratch scratch(fox.skeleton);
  float largest = 0.0f;
  for (int f = 0; f < 2 * static_cast<int>(walk.sample_count()); ++f) {
    raw.update(1.0 / 24.0, scratch);
    packed.update(1.0 / 24.0, scratch);
    const float d = largest_distance(joint_positions(fox, raw.palettes()), joint_positions(*asset, packed.palettes()));
    ASSERT_LE(d, 2.0f * walk.tolerance()) << "frame " << f;
    largest = std::max(largest, d);
  }
  EXPECT_GT(largest, 0.0f);
}

// Walk and Run blended 0.3 at 60 frames a second, forward then at random times, against the raw
// crowd: both samplers slerp between samples, so every joint stays within twice the tolerance
// (each clip within it, the blend between them). With normalised lerp between samples, as before
// 2026-12-16, this failed by far: up to 0.4 Fox units on Run alone.
TEST_F(CompressedCrowd, BlendedPoseCloseToTheRawCharacters) {
  const Asset& fox = load("Fox/Fox.glb");
  Crowd raw(fox, "Walk", "Run", 32, 1);
  BasicCrowd<CompressedClip> packed(*asset, twin("Walk"), twin("Run"), 32, 2);
  float extent = 0.0f;
  raw.frame(false);
  packed.frame(false);
  for (const glm::vec3& p : joint_positions(fox, raw.characters[0].palettes())) extent = std::max(extent, glm::length(p));
  ASSERT_GT(extent, 10.0f);  // the Fox is about 100 units long
  const float bound = 2.0f * twin("Walk").tolerance();
  float largest = 0.0f;
  for (int f = 1; f < 180; ++f) {
    const bool random = f >= 120;
    raw.frame(random);
    packed.frame(random);
    for (std::size_t k = 0; k < raw.characters.size(); ++k) {
      const float d = largest_distance(joint_positions(fox, raw.characters[k].palettes()),
                                       joint_positions(*asset, packed.characters[k].palettes()));
      ASSERT_LE(d, bound) << "character " << k << " frame " << f;
      largest = std::max(largest, d);
    }
  }
  EXPECT_GT(largest, 0.0f);
  // A character whose Walk and Run were swapped is far outside the bound: the bound can fail.
  BasicCrowd<CompressedClip> swapped(*asset, twin("Run"), twin("Walk"), 1, 1);
  Crowd reference(fox, "Walk", "Run", 1, 1);
  for (int f = 0; f < 30; ++f) {
    swapped.frame(false);
    reference.frame(false);
  }
  EXPECT_GT(largest_distance(joint_positions(fox, reference.characters[0].palettes()),
                             joint_positions(*asset, swapped.characters[0].palettes())),
            0.01f * extent);
  std::printf("largest joint distance, compressed against raw: %g (bound %g)\n", static_cast<double>(largest),
              static_cast<double>(bound));
}

TEST_F(CompressedCrowd, StateBytesCountTheCompressedCursors) {
  const CompressedClip& walk = twin("Walk");
  const CompressedClip& run = twin("Run");
  const CompressedBlendCharacter c(*asset, walk, run, 0.5f, 0.0);
  const std::size_t decoded = CompressedCursors::storage_size(walk) + CompressedCursors::storage_size(run);
  // Per animated track: two decoded samples and one segment's component codes (two vec4s).
  EXPECT_EQ(decoded, 4 * (walk.animated_track_count() + run.animated_track_count()));
  EXPECT_EQ(c.state_bytes(), sizeof(CompressedBlendCharacter) + decoded * sizeof(glm::vec4) + 24 * sizeof(glm::mat4));
  EXPECT_LE(c.state_bytes(), 6u * 1024u);  // issue 11's goal for the Fox's two-clip character
}

TEST_F(CompressedCrowd, CommandRunsForwardAndRandomAtOneAndTwoThreads) {
  const CompressedBlendCharacter c(*asset, twin("Walk"), twin("Run"), 0.5f, 0.0);
  for (const char* threads : {"1", "2"}) {
    for (const bool random : {false, true}) {
      std::vector<std::string> args = {"bench", file.string(), "--clips", "Walk,Run", "--frames", "5", "--characters", "40",
                                       "--threads", threads, "--compressed", "--json"};
      if (random) args.push_back("--random");
      const ProgramResult r = run_sinew(args);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["clips"], "compressed");
      EXPECT_EQ(j["mode"], random ? "random" : "forward");
      EXPECT_EQ(j["threads"], std::stoi(threads));
      EXPECT_EQ(j["state_bytes_per_character"], c.state_bytes());
      EXPECT_GT(j["ns_per_character_frame"].get<double>(), 0.0);
    }
  }
  // The same file without the flag samples its kind-3 clips (the blobs decompressed).
  const ProgramResult r = run_sinew({"bench", file.string(), "--clips", "Walk,Run", "--frames", "2", "--threads", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["clips"], "raw");
}

TEST_F(CompressedCrowd, CommandRefusesFilesWithoutCompressedTwins) {
  const std::string glb = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";
  ProgramResult r = run_sinew({"bench", glb, "--clips", "Walk,Run", "--frames", "1", "--compressed"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--compressed reads the compressed clips of a .sinew file"), std::string::npos) << r.err;

  const fs::path raw = dir / "fox-raw.sinew";
  r = run_sinew({"convert", glb, raw.string(), "--keys", "raw"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_sinew({"bench", raw.string(), "--clips", "Walk,Run", "--frames", "1", "--compressed"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(raw.string() + ": clip 'Walk' has no compressed twin (no kind-7 section in the file)"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace sinew::cli
