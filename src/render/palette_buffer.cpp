#include "palette_buffer.hpp"

#include <epoxy/gl.h>

#include <algorithm>

#include "shader_sources.hpp"

namespace sinew::render::detail {

bool pack_dual_quat_palette(std::span<const DualQuatJoint> joints, std::span<glm::mat4> out) {
  bool stretch = false;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const DualQuatJoint& j = joints[k];
    const glm::mat3& s = j.stretch;
    out[k] = glm::mat4(glm::vec4(j.real.x, j.real.y, j.real.z, j.real.w), glm::vec4(j.dual.x, j.dual.y, j.dual.z, j.dual.w),
                       glm::vec4(s[0][0], s[0][1], s[0][2], s[1][1]), glm::vec4(s[1][2], s[2][2], 0.0f, 0.0f));
    stretch = stretch || !j.rigid;
  }
  return stretch;
}

void PaletteBuffer::create(std::size_t uniform_joints) {
  uniform_joints_ = uniform_joints;
  uniform_buffer_ = GlObject::generate(GlKind::kBuffer);
  glBindBuffer(GL_UNIFORM_BUFFER, uniform_buffer_.get());
  glBufferData(GL_UNIFORM_BUFFER,
               static_cast<GLsizeiptr>(std::max<std::size_t>(uniform_joints, 1) * sizeof(glm::mat4)),
               nullptr, GL_STREAM_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  texel_buffer_ = GlObject::generate(GlKind::kBuffer);
  texel_texture_ = GlObject::generate(GlKind::kTexture);
  glBindBuffer(GL_TEXTURE_BUFFER, texel_buffer_.get());
  glBufferData(GL_TEXTURE_BUFFER, sizeof(glm::mat4), nullptr, GL_STREAM_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, texel_texture_.get());
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, texel_buffer_.get());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void PaletteBuffer::upload_uniform(std::span<const glm::mat4> palette) {
  glBindBuffer(GL_UNIFORM_BUFFER, uniform_buffer_.get());
  // Orphan the previous contents so a draw still reading them does not stall this upload.
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(uniform_joints_ * sizeof(glm::mat4)),
               nullptr, GL_STREAM_DRAW);
  glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(palette.size_bytes()),
                  palette.data());
  glBindBufferBase(GL_UNIFORM_BUFFER, kPaletteBlockBinding, uniform_buffer_.get());
}

void PaletteBuffer::upload_texture(std::span<const glm::mat4> palette) {
  glBindBuffer(GL_TEXTURE_BUFFER, texel_buffer_.get());
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(palette.size_bytes()), palette.data(),
               GL_STREAM_DRAW);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  glActiveTexture(GL_TEXTURE0 + kPaletteTextureUnit);
  glBindTexture(GL_TEXTURE_BUFFER, texel_texture_.get());
  glActiveTexture(GL_TEXTURE0 + kBaseColorTextureUnit);
}

}  // namespace sinew::render::detail
