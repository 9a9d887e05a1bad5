#include "sinew/runtime/skin.hpp"

#include <cassert>

#include "simd4.hpp"

namespace sinew {

void compute_skinning_palette(const Skin& skin, std::span<const glm::mat4> model,
                              std::span<glm::mat4> out_palette) {
  assert(out_palette.size() >= skin.joints.size());
  assert(skin.inverse_bind.size() == skin.joints.size());
  for (std::size_t k = 0; k < skin.joints.size(); ++k) {
    const glm::mat4& m = model[static_cast<std::size_t>(skin.joints[k])];
    const glm::mat4& ib = skin.inverse_bind[k];
    const simd::f4 m0 = simd::load(&m[0].x), m1 = simd::load(&m[1].x);
    const simd::f4 m2 = simd::load(&m[2].x), m3 = simd::load(&m[3].x);
    for (int c = 0; c < 4; ++c) {
      const simd::f4 col = m0 * ib[c].x + m1 * ib[c].y + m2 * ib[c].z + m3 * ib[c].w;
      simd::store(&out_palette[k][c].x, col);
    }
  }
}

}  // namespace sinew
