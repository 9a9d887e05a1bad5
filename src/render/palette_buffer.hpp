// Where a skinning palette goes for the vertex shader: a uniform block for skins that fit it, a
// texture buffer (RGBA32F, four texels per joint) for bigger ones.
#pragma once

#include <cstddef>
#include <span>

#include <glm/mat4x4.hpp>

#include "sinew/render/gl_object.hpp"

namespace sinew::render::detail {

class PaletteBuffer {
 public:
  // Sizes both stores: the uniform block to `uniform_joints` matrices.
  void create(std::size_t uniform_joints);
  std::size_t uniform_joints() const { return uniform_joints_; }

  // Copies `palette` into the uniform block bound at kPaletteBlockBinding.
  void upload_uniform(std::span<const glm::mat4> palette);
  // Copies `palette` into the texture buffer and binds it on kPaletteTextureUnit.
  void upload_texture(std::span<const glm::mat4> palette);

 private:
  std::size_t uniform_joints_ = 0;
  GlObject uniform_buffer_;
  GlObject texel_buffer_;
  GlObject texel_texture_;
};

}  // namespace sinew::render::detail
