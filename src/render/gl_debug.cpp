#include "sinew/render/gl_debug.hpp"

#include <atomic>
#include <cstdio>

#include <epoxy/gl.h>

namespace sinew::render {
namespace {

std::atomic<std::size_t> g_error_count{0};

const char* severity_name(GLenum severity) {
  switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH: return "high";
    case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
    case GL_DEBUG_SEVERITY_LOW: return "low";
    default: return "notification";
  }
}

void GLAPIENTRY on_debug_message(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                                 GLsizei /*length*/, const GLchar* message, const void* /*user*/) {
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  const bool is_error = type == GL_DEBUG_TYPE_ERROR;
  if (is_error) ++g_error_count;
  std::fprintf(stderr, "sinew render: GL %s (%s, id %u): %s\n", is_error ? "error" : "message",
               severity_name(severity), id, message);
}

const char* error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

}  // namespace

bool install_gl_debug_output() {
  if (epoxy_gl_version() < 43 && !epoxy_has_gl_extension("GL_KHR_debug")) return false;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(on_debug_message, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                        GL_FALSE);
  return true;
}

std::size_t gl_error_count() { return g_error_count.load(); }

std::size_t check_gl_errors(const char* where) {
  std::size_t count = 0;
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
    std::fprintf(stderr, "sinew render: %s after %s\n", error_name(error), where);
    ++count;
    if (count > 16) break;  // a lost context can report forever
  }
  g_error_count += count;
  return count;
}

}  // namespace sinew::render
