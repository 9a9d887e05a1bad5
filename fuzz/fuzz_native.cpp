// libFuzzer target: the bytes as a .sinew file through sinew::decode_native (the validation
// import_native runs on a file's bytes), then the runtime path; whatever decodes must encode
// again and decode to the same bytes.
#include <cstdlib>

#include "fuzz_support.hpp"
#include "sinew/import/native.hpp"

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
  const auto again = sinew::encode_native(*asset);
  if (!again) sinew::fuzz::broken_promise("a decoded asset does not encode");
  const auto decoded = sinew::decode_native(*again, "fuzz.sinew", options);
  if (!decoded) sinew::fuzz::broken_promise("an encoded asset does not decode");
  const auto third = sinew::encode_native(*decoded);
  if (!third || *third != *again) sinew::fuzz::broken_promise("encoding is not stable across a round trip");
  return 0;
}
