// The Assimp path's own safety nets: the conversion of Assimp's scene (linear, counts checked)
// and the child-process sandbox (signals, time and memory limits, threads, SIGCHLD).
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

// ---- The conversion of Assimp's scene ---------------------------------------------------------

// A chain of `n` nodes n0 > n1 > ... with a two-key channel on the last, built in memory (no file
// format could bring it through Assimp, whose readers recurse per level).
struct Chain {
  aiScene scene;
  std::vector<aiNode*> nodes;
  explicit Chain(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      nodes.push_back(new aiNode("n" + std::to_string(i)));
      if (i > 0) {
        nodes[i - 1]->mNumChildren = 1;
        nodes[i - 1]->mChildren = new aiNode*[1]{nodes[i]};
        nodes[i]->mParent = nodes[i - 1];
      }
    }
    scene.mRootNode = nodes[0];
    auto* channel = new aiNodeAnim;
    channel->mNodeName = nodes.back()->mName;
    channel->mNumPositionKeys = 2;
    channel->mPositionKeys = new aiVectorKey[2]{{0.0, aiVector3D(0, 0, 0)}, {25.0, aiVector3D(1, 0, 0)}};
    auto* anim = new aiAnimation;
    anim->mTicksPerSecond = 25.0;
    anim->mNumChannels = 1;
    anim->mChannels = new aiNodeAnim*[1]{channel};
    scene.mNumAnimations = 1;
    scene.mAnimations = new aiAnimation*[1]{anim};
  }
  ~Chain() {  // aiNode's destructor recurses per level: unlink and delete one by one
    for (aiNode* node : nodes) node->mNumChildren = 0;
    for (std::size_t i = 1; i < nodes.size(); ++i) delete nodes[i];
  }
};

TEST(AssimpHostileConversion, LongNodeChainsAreLinearAndLimited) {
  using Clock = std::chrono::steady_clock;
  {
    Chain chain(30'000);
    const auto start = Clock::now();
    auto asset = assimp_detail::convert_scene(chain.scene, "chain.fbx", {});
    const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    ASSERT_TRUE(asset.ok()) << asset.error().message;
    EXPECT_EQ(asset->skeleton.joint_count(), 30'000u);
    EXPECT_EQ(asset->skeleton.parents().back(), 29'998);
    std::printf("30,000-node chain converted in %.3f s\n", elapsed_s);
    EXPECT_LT(elapsed_s, 5.0);
  }
  {
    Chain chain(150'000);
    const auto start = Clock::now();
    EXPECT_EQ(assimp_detail::convert_scene(chain.scene, "chain.fbx", {}).error().message,
              "chain.fbx: node 'n32767' would be joint 32768, more than 32767 (limit max_joints)");
    std::printf("150,000-node chain refused in %.3f s\n", std::chrono::duration<double>(Clock::now() - start).count());
    // Linear: about 0.1 s here; walking ancestors per node would be 150,000^2 / 2 steps.
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 5.0);
    ImportOptions options;
    options.limits.max_nodes = 100'000;
    EXPECT_EQ(assimp_detail::convert_scene(chain.scene, "chain.fbx", options).error().message,
              "chain.fbx: more than 100000 nodes (limit max_nodes)");
    options = {};
    options.limits.max_keys = 1;
    EXPECT_EQ(assimp_detail::convert_scene(chain.scene, "chain.fbx", options).error().message,
              "chain.fbx: animation '' channel 'n149999' has 2 keys, more than 1 (limit max_keys)");
  }
}

TEST(AssimpHostileConversion, CountsWithoutDataAndBadIndicesAreErrors) {
  Chain chain(3);
  chain.scene.mAnimations[0]->mChannels[0]->mNumRotationKeys = 5;  // no rotation key array
  EXPECT_EQ(assimp_detail::convert_scene(chain.scene, "c.dae", {}).error().message,
            "c.dae: animation '' channel 'n2''s keys is missing (Assimp gave a count without data)");
  chain.scene.mAnimations[0]->mChannels[0]->mNumRotationKeys = 0;
  chain.nodes[1]->mNumMeshes = 1;
  chain.nodes[1]->mMeshes = new unsigned[1]{7};
  EXPECT_EQ(assimp_detail::convert_scene(chain.scene, "c.dae", {}).error().message,
            "c.dae: node 'n1' names mesh 7, which does not exist");
}

// ---- The sandbox itself -----------------------------------------------------------------------

bool no_children_left() { return ::waitpid(-1, nullptr, WNOHANG) == -1 && errno == ECHILD; }

TEST(AssimpSandbox, ReportsSuccessAndTheChildsMessage) {
  EXPECT_FALSE(run_in_child("f.fbx", {}, [] { return std::optional<std::string>(); }).has_value());
  auto e = run_in_child("f.fbx", {}, [] { return std::optional<std::string>("f.fbx: something precise"); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.fbx: something precise");
  EXPECT_TRUE(no_children_left());
}

TEST(AssimpSandbox, WorksWhenTheCallerIgnoresSigchld) {
  // With SIGCHLD ignored the kernel reaps the child and waitpid fails with ECHILD.
  auto previous = std::signal(SIGCHLD, SIG_IGN);
  auto ok = run_in_child("f.fbx", {}, [] { return std::optional<std::string>(); });
  auto e = run_in_child("f.fbx", {}, [] { return std::optional<std::string>("f.fbx: the child's message"); });
  std::signal(SIGCHLD, previous);
  EXPECT_FALSE(ok.has_value());
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.fbx: the child's message");
}

TEST(AssimpSandbox, ChildKilledBySignalIsAnError) {
  auto e = run_in_child("f.dae", {}, []() -> std::optional<std::string> {
    std::raise(SIGSEGV);
    return std::nullopt;
  });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.dae: " + crash_text("SIGSEGV"));
  e = run_in_child("f.dae", {}, []() -> std::optional<std::string> {
    std::fputs("ai_assert failure in x.cpp(1): y\n", stderr);  // as Assimp's assert handler writes it
    std::abort();
  });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.dae: " + crash_text("SIGABRT", "ai_assert failure in x.cpp(1): y"));
  e = run_in_child("f.dae", {}, []() -> std::optional<std::string> { std::abort(); });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.dae: Assimp crashed reading it (SIGABRT); the file is malformed or uses something Assimp 5.2.5 cannot read");
  EXPECT_TRUE(no_children_left());
}

TEST(AssimpSandbox, TimeLimitKillsTheChild) {
  SandboxLimits limits;
  limits.time_limit_s = 0.2;
  const auto start = std::chrono::steady_clock::now();
  auto e = run_in_child("f.bvh", limits, []() -> std::optional<std::string> {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  });
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.bvh: Assimp took longer than 0.2 s reading it (the time limit); the file is malformed or uses something Assimp 5.2.5 cannot read");
  EXPECT_GE(elapsed_s, 0.2);
  EXPECT_LT(elapsed_s, 2.0);
  EXPECT_TRUE(no_children_left());
}

TEST(AssimpSandbox, ForksWhileOtherThreadsAllocate) {
  // AddressSanitizer's allocator is not fork-safe while another thread allocates (a child can
  // inherit its lock held and hang until the time limit); glibc's malloc, which release builds
  // use, is.
  if (asan_build()) GTEST_SKIP() << "fork with concurrent allocation is not safe under AddressSanitizer's allocator";
  // Another thread allocating and locking all the time: the child (only the forking thread)
  // must still allocate freely; glibc resets malloc's locks in the child.
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::thread busy([&] {
    std::vector<std::unique_ptr<char[]>> blocks;
    while (!stop) {
      std::lock_guard<std::mutex> lock(mutex);
      blocks.emplace_back(new char[1000]);
      if (blocks.size() > 1000) blocks.clear();
    }
  });
  SandboxLimits limits;
  limits.time_limit_s = 10.0;
  int ok = 0;
  for (int i = 0; i < 50; ++i) {
    auto e = run_in_child("f.fbx", limits, []() -> std::optional<std::string> {
      std::vector<std::string> strings(10'000, std::string(100, 'x'));
      return strings.size() == 10'000 ? std::nullopt : std::optional<std::string>("f.fbx: lost strings");
    });
    ok += e.has_value() ? 0 : 1;
  }
  stop = true;
  busy.join();
  EXPECT_EQ(ok, 50);
  EXPECT_TRUE(no_children_left());
}

TEST(AssimpSandbox, NonFiniteTimeLimitMeansNone) {
  for (double t : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), -1.0}) {
    SandboxLimits limits;
    limits.time_limit_s = t;
    EXPECT_FALSE(run_in_child("f.fbx", limits, [] { return std::optional<std::string>(); }).has_value()) << t;
  }
}

TEST(AssimpSandbox, MemoryLimitStopsRunawayAllocation) {
  if (asan_build()) GTEST_SKIP() << "RLIMIT_AS is not applied under AddressSanitizer";
  SandboxLimits limits;
  limits.memory_limit_bytes = std::uint64_t{64} << 20;
  auto e = run_in_child("f.obj", limits, []() -> std::optional<std::string> {
    std::vector<std::vector<char>> blocks;
    for (int i = 0; i < 64; ++i) blocks.emplace_back(std::size_t{16} << 20, 'x');  // 1 GiB in all
    return "f.obj: allocated " + std::to_string(blocks.size()) + " blocks";
  });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.obj: Assimp ran out of the 64 MiB memory limit reading it");
  // A bad_alloc that ends in std::terminate (thrown through a noexcept frame) is the limit too.
  e = run_in_child("f.obj", limits, []() -> std::optional<std::string> {
    auto grow = []() noexcept {
      std::vector<std::vector<char>> blocks;
      for (int i = 0; i < 64; ++i) blocks.emplace_back(std::size_t{16} << 20, 'x');
      return blocks.size();
    };
    return "f.obj: allocated " + std::to_string(grow()) + " blocks";
  });
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message, "f.obj: Assimp ran out of the 64 MiB memory limit reading it");
}

}  // namespace
}  // namespace sinew
