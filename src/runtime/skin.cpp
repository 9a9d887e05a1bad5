#include "sinew/runtime/skin.hpp"

#include <cassert>

#include "matrix_kernels.hpp"

namespace sinew {

void compute_skinning_palette(const Skin& skin, std::span<const glm::mat4> model,
                              std::span<glm::mat4> out_palette) {
  const std::size_t n = skin.joints.size();
  assert(out_palette.size() >= n);
  assert(skin.inverse_bind.size() == n);
  kernels::active().skinning_palette(skin.joints.data(), skin.inverse_bind.data(), model.data(), out_palette.data(), n);
}

}  // namespace sinew
