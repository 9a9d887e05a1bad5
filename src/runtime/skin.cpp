#include "sinew/runtime/skin.hpp"

#include <cassert>

namespace sinew {

void compute_skinning_palette(const Skin& skin, std::span<const glm::mat4> model,
                              std::span<glm::mat4> out_palette) {
  assert(out_palette.size() >= skin.joints.size());
  assert(skin.inverse_bind.size() == skin.joints.size());
  for (std::size_t k = 0; k < skin.joints.size(); ++k) {
    const glm::mat4& m = model[static_cast<std::size_t>(skin.joints[k])];
    const glm::mat4& ib = skin.inverse_bind[k];
    glm::mat4& out = out_palette[k];
    for (int c = 0; c < 4; ++c) out[c] = m[0] * ib[c].x + m[1] * ib[c].y + m[2] * ib[c].z + m[3] * ib[c].w;
  }
}

}  // namespace sinew
