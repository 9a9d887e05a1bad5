// libFuzzer target (issue 25, class 1): images in bufferViews. A GLB whose JSON names images by
// bufferView, with every number of the buffers, buffer views and images taken from the input
// (offsets, lengths, the image's view index, the buffer's byteLength, the BIN chunk's size), and
// the BIN chunk's bytes from the input too. Through import_asset: every view must be checked
// against its buffer before a byte is read (ASan reports any over-read), and an error must name
// the file.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "fuzz_support_numbers.hpp"

namespace {

// An integer for a JSON field: small ones mostly, the edges (2^32 - 1, 2^63, 2^64 - 1) often.
std::string json_integer(sinew::fuzz::InputReader& in, std::uint32_t small_bound) {
  const std::uint8_t k = in.byte();
  switch (k % 8) {
    case 0: return "4294967295";
    case 1: return "18446744073709551615";
    case 2: return "9223372036854775808";
    case 3: return std::to_string(in.u32());
    case 4: return "-1";
    default: return std::to_string(in.u32() % (small_bound + 1));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::InputReader in({data, size});
  const std::uint32_t bin_size = in.byte() % 128;  // the BIN chunk's real size
  const std::string buffer_length = json_integer(in, 160);
  std::string views;
  const int view_count = 1 + in.byte() % 3;
  for (int v = 0; v < view_count; ++v) {
    views += std::string(v ? "," : "") + R"({"buffer":)" + (in.byte() % 8 == 0 ? json_integer(in, 2) : "0") +
             R"(,"byteOffset":)" + json_integer(in, 160) + R"(,"byteLength":)" + json_integer(in, 160) + "}";
  }
  std::string images;
  const int image_count = 1 + in.byte() % 3;
  for (int i = 0; i < image_count; ++i) {
    images += std::string(i ? "," : "") + R"({"bufferView":)" + json_integer(in, static_cast<std::uint32_t>(view_count)) +
              R"(,"mimeType":")" + (in.byte() % 2 ? "image/png" : "image/jpeg") + "\"}";
  }
  std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + buffer_length + R"(}],"bufferViews":[)" +
                     views + R"(],"images":[)" + images + R"(],"textures":[{"source":0}],"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}]})";
  while (json.size() % 4 != 0) json += ' ';
  std::vector<std::uint8_t> bin(bin_size);
  for (std::uint8_t& b : bin) b = in.byte();
  std::vector<std::uint8_t> glb;
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) glb.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(json.size()) + (bin_size ? 8 + bin_size : 0);
  glb.insert(glb.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(total);
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534Au);
  glb.insert(glb.end(), json.begin(), json.end());
  if (bin_size) {
    u32(bin_size);
    u32(0x004E4942u);
    glb.insert(glb.end(), bin.begin(), bin.end());
  }
  return sinew::fuzz::fuzz_import(glb.data(), glb.size(), "glb");
}
