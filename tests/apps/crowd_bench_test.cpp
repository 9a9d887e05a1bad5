// `sinew bench`'s crowd (apps/sinew/blend_character.hpp) on a sinew::parallel::Pool: every palette
// matrix bit for bit the same at one thread and at every core, forward and at random times, and
// equal to each character computed alone with its own buffers (so sharing a thread's scratch
// leaks nothing from one character into the next).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "blend_character.hpp"
#include "run_program.hpp"
#include "sinew/parallel/pool.hpp"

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

struct Crowd {
  Crowd(const Asset& asset, const char* a, const char* b, std::size_t count, std::size_t threads) : pool(threads) {
    for (std::size_t k = 0; k < count; ++k) {
      characters.emplace_back(asset, clip(asset, a), clip(asset, b), 0.3f, 0.037 * static_cast<double>(k),
                              static_cast<std::uint32_t>(k + 1));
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
  std::vector<BlendCharacter> characters;
  std::vector<BlendScratch> scratch;
};

bool same_bits(std::span<const glm::mat4> a, std::span<const glm::mat4> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

void expect_identical_at_one_and_every_thread(const Asset& asset, const char* a, const char* b) {
  constexpr std::size_t kCount = 200;
  Crowd one(asset, a, b, kCount, 1), all(asset, a, b, kCount, 0);
  ASSERT_EQ(all.pool.threads(), parallel::hardware_threads());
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
  expect_identical_at_one_and_every_thread(load("Fox/Fox.glb"), "Walk", "Run");
}

TEST(CrowdBench, RobotPalettesBitIdenticalAtOneAndEveryThread) {  // two skins
  expect_identical_at_one_and_every_thread(load("RobotExpressive/RobotExpressive.glb"), "Walking", "Running");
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
  // The same number BlendCharacter::state_bytes gives in-process.
  const Asset& a = load("Fox/Fox.glb");
  const BlendCharacter c(a, clip(a, "Walk"), clip(a, "Run"), 0.5f, 0.0);
  EXPECT_EQ(j["state_bytes_per_character"], c.state_bytes());
  EXPECT_EQ(j["scratch_bytes_per_thread"], BlendScratch(a.skeleton).bytes());
  EXPECT_GT(j["cpu_ns_per_character_frame"].get<double>(), 0.0);

  const ProgramResult all = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "2", "--json"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(nlohmann::json::parse(all.out)["threads"], parallel::hardware_threads());  // default: every core
}

TEST(CrowdBenchCommand, NegativeThreadsIsAnError) {
  const std::string fox = std::string(SINEW_ASSETS_DIR) + "/Fox/Fox.glb";
  const ProgramResult r = run_sinew({"bench", fox, "--clips", "Walk,Run", "--frames", "1", "--threads", "-1"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--threads must be >= 0"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sinew::cli
