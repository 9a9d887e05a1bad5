#include "sinew/runtime/skin.hpp"

#include <cassert>

#include "simd4.hpp"

namespace sinew {

void compute_skinning_palette(const Skin& skin, std::span<const glm::mat4> model,
                              std::span<glm::mat4> out_palette) {
  const std::size_t n = skin.joints.size();
  assert(out_palette.size() >= n);
  assert(skin.inverse_bind.size() == n);
  const JointIndex* __restrict joints = skin.joints.data();
  const glm::mat4* __restrict inverse_bind = skin.inverse_bind.data();
  const glm::mat4* __restrict model_data = model.data();
  glm::mat4* __restrict out = out_palette.data();
  for (std::size_t k = 0; k < n; ++k) {
    const glm::mat4& m = model_data[static_cast<std::size_t>(joints[k])];
    const glm::mat4& ib = inverse_bind[k];
    const simd::f4 m0 = simd::load(&m[0].x), m1 = simd::load(&m[1].x);
    const simd::f4 m2 = simd::load(&m[2].x), m3 = simd::load(&m[3].x);
    for (int c = 0; c < 4; ++c) {
      simd::store(&out[k][c].x, m0 * ib[c].x + m1 * ib[c].y + m2 * ib[c].z + m3 * ib[c].w);
    }
  }
}

}  // namespace sinew
