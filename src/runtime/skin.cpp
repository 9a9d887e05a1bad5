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
  // out = m * ib two columns at a time: [out_c | out_c+1] = sum_r [m_r | m_r] * [ib_c[r] | ib_c+1[r]].
  using simd::f8;
  for (std::size_t k = 0; k < n; ++k) {
    const float* m = &model_data[static_cast<std::size_t>(joints[k])][0].x;
    const f8 m0 = simd::load_dup(m);
    const f8 m1 = simd::load_dup(m + 4);
    const f8 m2 = simd::load_dup(m + 8);
    const f8 m3 = simd::load_dup(m + 12);
    for (int c = 0; c < 4; c += 2) {
      const f8 ib = simd::load8(&inverse_bind[k][c].x);
      simd::store8(&out[k][c].x, m0 * simd::shuffle_halves<0, 0, 0, 0>(ib) + m1 * simd::shuffle_halves<1, 1, 1, 1>(ib) +
                                     m2 * simd::shuffle_halves<2, 2, 2, 2>(ib) + m3 * simd::shuffle_halves<3, 3, 3, 3>(ib));
    }
  }
}

}  // namespace sinew
