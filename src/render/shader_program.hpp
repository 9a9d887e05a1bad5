// Compiling and linking GLSL programs, with the driver's log in the error.
#pragma once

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
};

// Each source starts with its own "#version" line; `defines` go right after it.
Result<GlObject> build_program(const ShaderSources& sources);

// glGetUniformLocation, or -1.
int uniform_location(const GlObject& program, const char* name);

}  // namespace sinew::render::detail
