// Base colour textures: sRGB storage, mipmapped, repeat-wrapped; and the renderer's fallbacks.
#pragma once

#include <string>

#include "sinew/render/gl_object.hpp"
#include "sinew/runtime/mesh.hpp"

namespace sinew::render::detail {

// Empty when `image` is unusable (no pixels, or a pixel count not matching its size), with the
// reason in `problem`.
GlObject upload_srgb_texture(const Image& image, std::string& problem);

// 1x1 white: the texture of materials that have none.
GlObject make_white_texture();
// An 8x8 magenta/black checker: the texture of materials whose image is missing or broken.
GlObject make_missing_texture();

}  // namespace sinew::render::detail
