// Morph targets on the GPU (glTF 2.0 §3.7.2.2): every target's displacements in one buffer
// texture per mesh, two RGBA32F texels per vertex and target (position, normal) at texel
// 2 * (target * vertex_count + vertex); per draw, only the targets with a non-zero weight go to
// the vertex shader, as index and weight uniforms.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "sinew/render/gl_object.hpp"
#include "sinew/runtime/mesh.hpp"

namespace sinew::render::detail {

// The most targets one draw applies on the GPU; a draw with more non-zero weights is morphed on
// the CPU instead (exactly, every target).
inline constexpr std::size_t kMaxGpuMorphTargets = 32;

struct MorphTexture {
  GlObject buffer;
  GlObject texture;  // GL_TEXTURE_BUFFER over `buffer`, RGBA32F
};

// Uploads `targets` of a mesh with `vertex_count` vertices. Returns empty objects when there are
// no targets, or when they need more texels than `max_texels` (GL_MAX_TEXTURE_BUFFER_SIZE): such
// a mesh is morphed on the CPU.
MorphTexture upload_morph_targets(std::span<const MorphTarget> targets, std::size_t vertex_count, std::size_t max_texels);

// The targets of non-zero weight, at most kMaxGpuMorphTargets of them; false when there are more.
struct ActiveMorphs {
  int count = 0;
  int target[kMaxGpuMorphTargets] = {};
  float weight[kMaxGpuMorphTargets] = {};
};
bool active_morphs(std::span<const float> weights, ActiveMorphs& out);

}  // namespace sinew::render::detail
