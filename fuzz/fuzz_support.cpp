#include "fuzz_support.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"
#include "sinew/runtime/skin.hpp"

namespace sinew::fuzz {
namespace {

std::filesystem::path scratch_dir() {
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec)) return "/dev/shm";
  if (const char* tmp = std::getenv("TMPDIR"); tmp != nullptr && *tmp != '\0') return tmp;
  return "/tmp";
}

}  // namespace

void broken_promise(const char* what) {
  std::fprintf(stderr, "sinew fuzz: broken promise: %s\n", what);
  std::abort();
}

// The scratch file of this process, removed when the process exits normally (libFuzzer's fork
// mode starts a process per job: without this /dev/shm fills up with them).
struct ScratchFile {
  std::filesystem::path path;
  ~ScratchFile() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove(path, ec);
  }
};

std::filesystem::path write_scratch_file(const std::uint8_t* data, std::size_t size, std::string_view extension) {
  static ScratchFile scratch;
  if (scratch.path.empty()) {
    scratch.path = scratch_dir() / ("sinew-fuzz-" + std::to_string(::getpid()) + "." + std::string(extension));
  }
  const std::filesystem::path& path = scratch.path;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) broken_promise("cannot write the scratch file");
  return path;
}

void exercise_asset(const Asset& asset) {
  const Skeleton& skeleton = asset.skeleton;
  const std::size_t joints = skeleton.joint_count();
  if (skeleton.rest_local().size() != joints) broken_promise("rest pose size differs from the joint count");
  for (std::size_t j = 0; j < joints; ++j) {
    const JointIndex parent = skeleton.parents()[j];
    if (parent != kNoJoint && (parent < 0 || static_cast<std::size_t>(parent) >= j)) {
      broken_promise("a joint's parent does not come before it");
    }
  }
  std::vector<Transform> local(joints);
  std::vector<glm::mat4> model(joints);
  std::vector<glm::mat4> palette;
  for (const Clip& clip : asset.clips) {
    SamplingCache cache(clip);
    const float duration = clip.duration_s();
    if (!(duration >= 0.0f) || !std::isfinite(duration)) broken_promise("clip duration is negative or not finite");
    for (float t : {0.0f, 0.5f * duration, duration, 0.25f * duration}) {
      sample_clip(clip, skeleton.rest_local(), t, cache, local);
      local_to_model(skeleton.parents(), local, model);
      for (const Skin& skin : asset.skins) {
        for (JointIndex joint : skin.joints) {
          if (joint < 0 || static_cast<std::size_t>(joint) >= joints) broken_promise("a skin names a joint outside the skeleton");
        }
        if (skin.inverse_bind.size() != skin.joints.size()) broken_promise("a skin's inverse binds differ from its joints");
        palette.resize(skin.joints.size());
        compute_skinning_palette(skin, model, palette);
      }
    }
  }
  if (asset.clips.empty() && joints > 0) local_to_model(skeleton.parents(), skeleton.rest_local(), model);
}

// Default options, but with the limits under libFuzzer's own (-rss_limit_mb=2048, -timeout=10),
// so that an input the importer bounds correctly is not reported as an OOM or a timeout: the
// limits themselves are what the importer must honour, whatever their values.
ImportOptions fuzz_options() {
  ImportOptions options;
  options.limits.max_decoded_bytes = std::uint64_t{256} << 20;
  options.limits.max_elements_without_data = 1 << 20;
  options.limits.max_image_pixels = std::uint64_t{1} << 22;
  options.assimp_time_limit_seconds = 5.0;
  options.assimp_memory_limit_bytes = std::uint64_t{1} << 30;
  return options;
}

int fuzz_import(const std::uint8_t* data, std::size_t size, std::string_view extension) {
  const std::filesystem::path file = write_scratch_file(data, size, extension);
  Result<Asset> asset = import_asset(file, fuzz_options());
  if (asset.ok()) exercise_asset(*asset);
  return 0;
}

}  // namespace sinew::fuzz
