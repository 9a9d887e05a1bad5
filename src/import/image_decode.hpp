// Decoding PNG / JPEG / ... bytes into RGBA8 with stb_image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sinew/import/asset.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew {

struct DecodedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;
};

// Refuses images whose header declares more than `max_pixels` (width x height) before decoding,
// so a small file cannot make stb_image allocate gigabytes.
Result<DecodedImage> decode_image(const unsigned char* bytes, std::size_t size,
                                  std::uint64_t max_pixels = ImportLimits{}.max_image_pixels);

}  // namespace sinew
