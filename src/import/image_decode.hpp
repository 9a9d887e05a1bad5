// Decoding PNG / JPEG / ... bytes into RGBA8 with stb_image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sinew/runtime/result.hpp"

namespace sinew {

struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;
};

Result<DecodedImage> decode_image(const unsigned char* bytes, std::size_t size);

}  // namespace sinew
