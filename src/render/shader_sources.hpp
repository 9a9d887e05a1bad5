// The GLSL 3.30 sources of the renderer's programs.
#pragma once

#include <string_view>

namespace sinew::render::detail {

// Attribute locations shared by the mesh shader and the vertex array setup.
inline constexpr unsigned int kPositionAttribute = 0;
inline constexpr unsigned int kNormalAttribute = 1;
inline constexpr unsigned int kUvAttribute = 2;
inline constexpr unsigned int kJointsAttribute = 3;
inline constexpr unsigned int kWeightsAttribute = 4;
inline constexpr unsigned int kDebugPositionAttribute = 0;
inline constexpr unsigned int kDebugColorAttribute = 1;

// Texture units and the uniform block binding.
inline constexpr int kBaseColorTextureUnit = 0;
inline constexpr int kPaletteTextureUnit = 1;
inline constexpr int kMorphTextureUnit = 2;
inline constexpr unsigned int kPaletteBlockBinding = 0;

// Mesh: lit, base colour factor x sRGB texture, linear blend or dual-quaternion skinning
// (u_dual_quaternion; the palette then holds packed dual quaternions) with the palette in a
// uniform block (PALETTE_IN_UNIFORM_BLOCK, PALETTE_JOINTS) or a texture buffer, output encoded
// to sRGB in the shader.
extern const std::string_view kMeshVertexShader;
extern const std::string_view kMeshFragmentShader;
// Debug lines (expanded to screen-space quads by the geometry shader) and points.
extern const std::string_view kDebugVertexShader;
extern const std::string_view kDebugLineGeometryShader;
extern const std::string_view kDebugPointGeometryShader;
extern const std::string_view kDebugFragmentShader;
// The crowd's instanced skinning: the mesh shader's skinning without morph targets, its matrices
// read per instance: world_from_bind = world_from_model * palette[joint], premultiplied on the
// CPU and stored as three rows, so a vertex fetches 12 texels, not 20 (crowd_renderer.cpp).
extern const std::string_view kCrowdVertexShader;

}  // namespace sinew::render::detail
