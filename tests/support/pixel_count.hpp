// Counting the pixels of an RGBA8 image whose colour passes a test, optionally in a band of
// columns (e.g. right of the viewer's panel).
#pragma once

#include <cstddef>
#include <cstdint>

#include "sinew/runtime/mesh.hpp"

namespace sinew::test {

// Pixels in columns [first_column, last_column) (last_column < 0: to the right edge) for which
// `matches(rgba)` is true; `rgba` points at the pixel's four bytes.
template <typename Matches>
std::size_t count_pixels(const Image& image, Matches matches, int first_column = 0, int last_column = -1) {
  const int end = last_column < 0 ? image.width : last_column;
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = first_column; x < end; ++x) {
      if (matches(&image.rgba8[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                                static_cast<std::size_t>(x)) * 4])) {
        ++count;
      }
    }
  }
  return count;
}

// The magenta of the renderer's missing-texture checker.
inline bool is_checker_magenta(const std::uint8_t* p) { return p[0] > 120 && p[2] > 120 && p[1] < 40; }

}  // namespace sinew::test
