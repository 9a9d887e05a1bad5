#include "morph_buffer.hpp"

#include <epoxy/gl.h>

#include <glm/vec4.hpp>

namespace sinew::render::detail {

MorphTexture upload_morph_targets(std::span<const MorphTarget> targets, std::size_t vertex_count, std::size_t max_texels) {
  MorphTexture out;
  const std::size_t texels = 2 * targets.size() * vertex_count;
  if (targets.empty() || vertex_count == 0 || texels > max_texels) return out;
  std::vector<glm::vec4> data(texels, glm::vec4(0.0f));
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const MorphTarget& target = targets[t];
    for (std::size_t v = 0; v < vertex_count; ++v) {
      glm::vec4* texel = &data[2 * (t * vertex_count + v)];
      if (v < target.position_deltas.size()) texel[0] = glm::vec4(target.position_deltas[v], 0.0f);
      if (v < target.normal_deltas.size()) texel[1] = glm::vec4(target.normal_deltas[v], 0.0f);
    }
  }
  out.buffer = GlObject::generate(GlKind::kBuffer);
  out.texture = GlObject::generate(GlKind::kTexture);
  glBindBuffer(GL_TEXTURE_BUFFER, out.buffer.get());
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(glm::vec4)), data.data(), GL_STATIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, out.texture.get());
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, out.buffer.get());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  return out;
}

bool active_morphs(std::span<const float> weights, ActiveMorphs& out) {
  out.count = 0;
  for (std::size_t t = 0; t < weights.size(); ++t) {
    if (weights[t] == 0.0f) continue;
    if (static_cast<std::size_t>(out.count) == kMaxGpuMorphTargets) return false;
    out.target[out.count] = static_cast<int>(t);
    out.weight[out.count] = weights[t];
    ++out.count;
  }
  return true;
}

}  // namespace sinew::render::detail
