#include "sinew/render/image_file.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>

namespace sinew::render {

std::optional<Error> write_png(const std::filesystem::path& file, const Image& image) {
  const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
  if (image.width <= 0 || image.height <= 0 || image.rgba8.size() != expected) {
    return Error{file.string() + ": not a complete RGBA image to write"};
  }
  if (stbi_write_png(file.string().c_str(), image.width, image.height, 4, image.rgba8.data(),
                     image.width * 4) == 0) {
    return Error{file.string() + ": cannot write the PNG"};
  }
  return std::nullopt;
}

Result<Image> read_image_file(const std::filesystem::path& file) {
  int width = 0;
  int height = 0;
  int channels = 0;
  stbi_uc* pixels = stbi_load(file.string().c_str(), &width, &height, &channels, 4);
  if (pixels == nullptr) {
    return Error{file.string() + ": cannot read the image (" + stbi_failure_reason() + ")"};
  }
  Image image;
  image.name = file.filename().string();
  image.width = width;
  image.height = height;
  image.rgba8.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return image;
}

ImageDifference compare_images(const Image& a, const Image& b, int channel_tolerance) {
  ImageDifference difference;
  difference.pixel_count = static_cast<std::size_t>(std::max(a.width, 0)) * static_cast<std::size_t>(std::max(a.height, 0));
  if (a.width != b.width || a.height != b.height || a.rgba8.size() != b.rgba8.size()) {
    difference.same_size = false;
    difference.differing_pixels = difference.pixel_count;
    difference.max_channel_delta = 255;
    return difference;
  }
  for (std::size_t pixel = 0; pixel * 4 < a.rgba8.size(); ++pixel) {
    int pixel_delta = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      pixel_delta = std::max(pixel_delta, std::abs(int{a.rgba8[pixel * 4 + c]} - int{b.rgba8[pixel * 4 + c]}));
    }
    difference.max_channel_delta = std::max(difference.max_channel_delta, pixel_delta);
    if (pixel_delta > channel_tolerance) ++difference.differing_pixels;
  }
  return difference;
}

std::size_t count_pixels_unlike(const Image& image, const glm::u8vec3& background, int channel_tolerance) {
  std::size_t count = 0;
  for (std::size_t i = 0; i + 3 < image.rgba8.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      if (std::abs(int{image.rgba8[i + c]} - int{background[static_cast<glm::length_t>(c)]}) > channel_tolerance) {
        ++count;
        break;
      }
    }
  }
  return count;
}

glm::u8vec3 corner_color(const Image& image) {
  if (image.rgba8.size() < 4) return glm::u8vec3(0);
  return {image.rgba8[0], image.rgba8[1], image.rgba8[2]};
}

}  // namespace sinew::render
