// libFuzzer target: the bytes as a .sinew file through sinew::decode_native (the validation
// import_native runs on a file's bytes), then the runtime path; whatever decodes must encode
// again and decode to the same bytes.
#include <cstdlib>

#include "fuzz_support.hpp"
#include "sinew/import/native.hpp"
#include "sinew/runtime/compressed_clip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  sinew::ImportOptions options;
  options.limits.max_keys = 1 << 16;  // keep each input quick (libFuzzer's time and memory limits)
  options.limits.max_image_pixels = 1 << 16;
  const sinew::Result<sinew::Asset> asset = sinew::decode_native(bytes, "fuzz.sinew", options);
  if (!asset) {
    if (asset.error().message.rfind("fuzz.sinew: ", 0) != 0) sinew::fuzz::broken_promise("an error that does not name the file");
    return 0;
  }
  sinew::fuzz::exercise_asset(*asset);
  // Compressed-clip sections (opaque to decode_native): through the codec's own validation, and
  // whatever it accepts sampled forward and at random.
  if (const auto container = sinew::parse_native_container(bytes, "fuzz.sinew")) {
    const sinew::Skeleton& skeleton = asset->skeleton;
    std::vector<sinew::Transform> pose(skeleton.joint_count());
    for (const sinew::NativeSection& section : container->sections) {
      if (section.kind != static_cast<std::uint32_t>(sinew::NativeSectionKind::kCompressedClip)) continue;
      const auto clip = sinew::CompressedClip::from_bytes(section.payload, skeleton.joint_count());
      if (!clip) {
        if (clip.error().message.rfind("compressed clip: ", 0) != 0) sinew::fuzz::broken_promise("a compressed-clip error without its prefix");
        continue;
      }
      sinew::CompressedSamplingCache cache(*clip);
      for (const float t : {0.0f, 0.25f * clip->duration_s(), clip->duration_s(), 0.5f * clip->duration_s(), -1.0f}) {
        sinew::sample_clip(*clip, skeleton.rest_local(), t, cache, pose);
      }
    }
  }
  const auto again = sinew::encode_native(*asset);
  if (!again) sinew::fuzz::broken_promise("a decoded asset does not encode");
  const auto decoded = sinew::decode_native(*again, "fuzz.sinew", options);
  if (!decoded) sinew::fuzz::broken_promise("an encoded asset does not decode");
  const auto third = sinew::encode_native(*decoded);
  if (!third || *third != *again) sinew::fuzz::broken_promise("encoding is not stable across a round trip");
  return 0;
}
