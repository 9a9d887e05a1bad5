#include "shader_program.hpp"

#include <epoxy/gl.h>

#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/vec3.hpp>

namespace sinew::render::detail {
namespace {

std::string with_defines(std::string_view source, const std::string& defines) {
  const std::size_t line_end = source.find('\n');
  std::string text(source.substr(0, line_end + 1));
  text += defines;
  text += source.substr(line_end + 1);
  return text;
}

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) {
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  }
  std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
  if (is_program) {
    glGetProgramInfoLog(object, length, nullptr, log.data());
  } else {
    glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  return log.data();
}

Result<GlObject> compile(GLenum stage, std::string_view source, const ShaderSources& sources,
                         const char* stage_name) {
  GlObject shader(GlKind::kShader, glCreateShader(stage));
  const std::string text = with_defines(source, sources.defines);
  const char* text_pointer = text.c_str();
  glShaderSource(shader.get(), 1, &text_pointer, nullptr);
  glCompileShader(shader.get());
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &compiled);
  if (compiled != GL_TRUE) {
    return Error{std::string(sources.name) + ": " + stage_name + " shader does not compile:\n" +
                 info_log(shader.get(), false)};
  }
  return shader;
}

}  // namespace

Result<GlObject> build_program(const ShaderSources& sources) {
  auto vertex = compile(GL_VERTEX_SHADER, sources.vertex, sources, "vertex");
  if (!vertex) return vertex.error();
  auto fragment = compile(GL_FRAGMENT_SHADER, sources.fragment, sources, "fragment");
  if (!fragment) return fragment.error();
  GlObject program = GlObject::generate(GlKind::kProgram);
  glAttachShader(program.get(), vertex->get());
  glAttachShader(program.get(), fragment->get());
  GlObject geometry;
  if (!sources.geometry.empty()) {
    auto compiled = compile(GL_GEOMETRY_SHADER, sources.geometry, sources, "geometry");
    if (!compiled) return compiled.error();
    geometry = std::move(*compiled);
    glAttachShader(program.get(), geometry.get());
  }
  if (sources.feedback_varying != nullptr) {
    glTransformFeedbackVaryings(program.get(), 1, &sources.feedback_varying, GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program.get());
  GLint linked = GL_FALSE;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    return Error{std::string(sources.name) + ": program does not link:\n" +
                 info_log(program.get(), true)};
  }
  return program;
}

int uniform_location(const GlObject& program, const char* name) {
  return glGetUniformLocation(program.get(), name);
}

std::size_t gl_limit(unsigned int name) {
  GLint value = 0;
  glGetIntegerv(static_cast<GLenum>(name), &value);
  return value > 0 ? static_cast<std::size_t>(value) : 0;
}

void set_mesh_lights(const GlObject& program) {
  glUseProgram(program.get());
  const glm::vec3 towards_light = glm::normalize(glm::vec3(0.45f, 0.8f, 0.55f));
  glUniform3fv(uniform_location(program, "u_light_direction_world"), 1, glm::value_ptr(towards_light));
  glUniform3f(uniform_location(program, "u_light_color"), 0.85f, 0.82f, 0.78f);
  glUniform3f(uniform_location(program, "u_sky_color"), 0.38f, 0.40f, 0.45f);
  glUniform3f(uniform_location(program, "u_ground_color"), 0.16f, 0.14f, 0.13f);
}

}  // namespace sinew::render::detail
