// Where a skinning palette goes for the vertex shader: a uniform block for skins that fit it, a
// texture buffer (RGBA32F, four texels per joint) for bigger ones.
#pragma once

#include <cstddef>
#include <span>

#include <glm/mat4x4.hpp>

#include "sinew/render/gl_object.hpp"
#include "sinew/runtime/skin_dqs.hpp"

namespace sinew::render::detail {

// A dual-quaternion palette in the mesh shader's layout, one mat4 per joint: column 0 the real
// part (x, y, z, w), column 1 the dual part (x, y, z, w), columns 2 and 3 the symmetric stretch
// (s00, s01, s02, s11) and (s12, s22, 0, 0). Returns whether some joint is not rigid.
bool pack_dual_quat_palette(std::span<const DualQuatJoint> joints, std::span<glm::mat4> out);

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
