#include "image_decode.hpp"

#include <climits>
#include <string>

#include <stb/stb_image.h>

namespace sinew {

Result<DecodedImage> decode_image(const unsigned char* bytes, std::size_t size, std::uint64_t max_pixels) {
  if (size == 0 || size > static_cast<std::size_t>(INT_MAX)) return Error{"empty or oversized image data"};
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, static_cast<int>(size), &w, &h, &channels)) {
    return Error{std::string("stb_image: ") + stbi_failure_reason()};
  }
  if (w <= 0 || h <= 0 || static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) > max_pixels) {
    return Error{std::to_string(w) + " x " + std::to_string(h) + " pixels, over the limit of " +
                 std::to_string(max_pixels) + " (ImportLimits::max_image_pixels)"};
  }
  unsigned char* pixels = stbi_load_from_memory(bytes, static_cast<int>(size), &w, &h, &channels, 4);
  if (pixels == nullptr) return Error{std::string("stb_image: ") + stbi_failure_reason()};
  DecodedImage out;
  out.width = w;
  out.height = h;
  out.rgba8.assign(pixels, pixels + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(pixels);
  return out;
}

}  // namespace sinew
