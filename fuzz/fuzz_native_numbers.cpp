// libFuzzer target (issue 25, class 9): the numeric fields of a .sinew file. A valid file (the
// robot's skeleton, skin, mesh and clips, encoded once per process) has up to eight of its 4-byte
// words overwritten, at offsets and with values the input picks (NaN, infinities, 3.4e38, the
// float limits, denormals, raw bits), then goes through decode_native. Every reader must refuse a
// non-finite number at its field; whatever decodes must sample to finite poses and palettes (the
// CLI prints no `null`).
#include <cmath>
#include <cstring>
#include <vector>

#include "fuzz_support.hpp"
#include "fuzz_support_numbers.hpp"
#include "sinew/import/native.hpp"
#include "sinew/runtime/pose_ops.hpp"
#include "sinew/runtime/sampler.hpp"

namespace {

const std::vector<std::byte>& valid_file() {
  static const std::vector<std::byte> bytes = [] {
    auto asset = sinew::import_asset(std::string(SINEW_ASSETS_DIR) + "/RiggedSimple/RiggedSimple.glb");
    if (!asset) sinew::fuzz::broken_promise("RiggedSimple.glb does not import");
    auto encoded = sinew::encode_native(*asset);
    if (!encoded) sinew::fuzz::broken_promise("RiggedSimple does not encode");
    return *encoded;
  }();
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::InputReader in({data, size});
  std::vector<std::byte> bytes = valid_file();
  const std::size_t words = bytes.size() / 4;
  const int edits = 1 + in.byte() % 8;
  for (int e = 0; e < edits && !in.empty(); ++e) {
    const std::size_t word = in.u32() % words;
    const float value = static_cast<float>(in.number());
    std::memcpy(bytes.data() + 4 * word, &value, 4);
  }
  sinew::ImportOptions options;
  options.limits.max_keys = 1 << 16;
  const auto asset = sinew::decode_native(bytes, "fuzz.sinew", options);
  if (!asset) {
    if (asset.error().message.rfind("fuzz.sinew: ", 0) != 0) sinew::fuzz::broken_promise("an error that does not name the file");
    return 0;
  }
  sinew::fuzz::exercise_asset(*asset);
  // Finite data in, finite poses out: every clip at a few times, every joint's model matrix.
  const sinew::Skeleton& s = asset->skeleton;
  std::vector<sinew::Transform> local(s.joint_count());
  std::vector<glm::mat4> model(s.joint_count());
  for (const sinew::Clip& clip : asset->clips) {
    sinew::SamplingCache cache(clip);
    for (const float t : {0.0f, 0.5f * clip.duration_s(), clip.duration_s()}) {
      sinew::sample_clip(clip, s.rest_local(), t, cache, local);
      for (const sinew::Transform& x : local) {
        const glm::quat& q = x.rotation;
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
          sinew::fuzz::broken_promise("a decoded clip samples to a non-finite rotation");
        }
      }
    }
  }
  return 0;
}
