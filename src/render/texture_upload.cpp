#include "texture_upload.hpp"

#include <epoxy/gl.h>

#include <array>
#include <cstdint>
#include <vector>

namespace sinew::render::detail {
namespace {

GlObject upload_pixels(int width, int height, const std::uint8_t* rgba8, bool smooth) {
  GlObject texture = GlObject::generate(GlKind::kTexture);
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rgba8);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  smooth ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, smooth ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace

GlObject upload_srgb_texture(const Image& image, std::string& problem) {
  if (image.width <= 0 || image.height <= 0) {
    problem = "it has no pixels (not found or not decoded)";
    return {};
  }
  const std::size_t expected = static_cast<std::size_t>(image.width) *
                               static_cast<std::size_t>(image.height) * 4;
  if (image.rgba8.size() != expected) {
    problem = "it holds " + std::to_string(image.rgba8.size()) + " bytes, " +
              std::to_string(image.width) + "x" + std::to_string(image.height) + " RGBA needs " +
              std::to_string(expected);
    return {};
  }
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (image.width > max_size || image.height > max_size) {
    problem = "it is larger than GL_MAX_TEXTURE_SIZE " + std::to_string(max_size);
    return {};
  }
  // glTF images are stored top row first; texture coordinate v = 0 is the top (glTF 2.0 §3.9.4),
  // so uploading rows in file order maps v to GL's t directly.
  return upload_pixels(image.width, image.height, image.rgba8.data(), true);
}

GlObject make_white_texture() {
  const std::array<std::uint8_t, 4> white{255, 255, 255, 255};
  return upload_pixels(1, 1, white.data(), false);
}

GlObject make_missing_texture() {
  constexpr int kSize = 8;
  std::vector<std::uint8_t> pixels;
  pixels.reserve(kSize * kSize * 4);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const bool magenta = ((x / 2) + (y / 2)) % 2 == 0;
      pixels.insert(pixels.end(), {static_cast<std::uint8_t>(magenta ? 255 : 20), 0,
                                   static_cast<std::uint8_t>(magenta ? 255 : 20), 255});
    }
  }
  return upload_pixels(kSize, kSize, pixels.data(), false);
}

}  // namespace sinew::render::detail
