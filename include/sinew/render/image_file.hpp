// PNG files and image comparisons (goldens, GPU vs CPU skinning, coverage checks).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>

#include <glm/gtc/type_precision.hpp>

#include "sinew/runtime/mesh.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::render {

// Writes `image` (RGBA8, rows top to bottom) as a PNG. Returns the error, or nothing on success.
[[nodiscard]] std::optional<Error> write_png(const std::filesystem::path& file, const Image& image);
// Any format stb_image reads, converted to RGBA8.
Result<Image> read_image_file(const std::filesystem::path& file);

struct ImageDifference {
  std::size_t pixel_count = 0;
  std::size_t differing_pixels = 0;  // some channel differs by more than the tolerance
  int max_channel_delta = 0;         // over all pixels and channels
  bool same_size = true;
  double differing_fraction() const {
    return pixel_count == 0 ? 0.0 : static_cast<double>(differing_pixels) / static_cast<double>(pixel_count);
  }
};
// Per-pixel comparison; a pixel differs when some channel differs by more than
// `channel_tolerance` (0..255). Images of different sizes: same_size = false, all pixels differ.
ImageDifference compare_images(const Image& a, const Image& b, int channel_tolerance);

// Pixels whose RGB differ from `background` by more than `channel_tolerance` in some channel.
std::size_t count_pixels_unlike(const Image& image, const glm::u8vec3& background,
                                int channel_tolerance = 8);

// The top-left pixel's RGB (the clear colour in a render with the model framed in the middle).
glm::u8vec3 corner_color(const Image& image);

}  // namespace sinew::render
