// Compiling and linking GLSL programs, with the driver's log in the error.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "sinew/render/gl_object.hpp"
#include "sinew/runtime/result.hpp"

namespace sinew::render::detail {

struct ShaderSources {
  std::string_view name;        // for messages
  std::string_view vertex;
  std::string_view geometry;    // empty = none
  std::string_view fragment;
  std::string defines;          // inserted after the #version line
  // A vertex shader output recorded by transform feedback when one is active (null = none).
  const char* feedback_varying = nullptr;
};

// Each source starts with its own "#version" line; `defines` go right after it.
Result<GlObject> build_program(const ShaderSources& sources);

// glGetUniformLocation, or -1.
int uniform_location(const GlObject& program, const char* name);

// glGetIntegerv(name) of a size limit (GL_MAX_TEXTURE_BUFFER_SIZE, GL_MAX_UNIFORM_BLOCK_SIZE, ...),
// 0 when the driver reports none.
std::size_t gl_limit(unsigned int name);

// The mesh fragment shader's lights (kMeshFragmentShader) set on `program`, which it binds: a key
// light from the upper front left and a sky/ground ambient. The Renderer's mesh
// programs and the crowd's share them, so a crowd looks like single draws.
void set_mesh_lights(const GlObject& program);

}  // namespace sinew::render::detail
