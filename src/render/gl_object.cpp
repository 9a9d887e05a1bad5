#include "sinew/render/gl_object.hpp"

#include <epoxy/gl.h>

namespace sinew::render {

GlObject GlObject::generate(GlKind kind) {
  GLuint name = 0;
  switch (kind) {
    case GlKind::kBuffer: glGenBuffers(1, &name); break;
    case GlKind::kVertexArray: glGenVertexArrays(1, &name); break;
    case GlKind::kTexture: glGenTextures(1, &name); break;
    case GlKind::kFramebuffer: glGenFramebuffers(1, &name); break;
    case GlKind::kRenderbuffer: glGenRenderbuffers(1, &name); break;
    case GlKind::kProgram: name = glCreateProgram(); break;
    case GlKind::kShader: break;  // glCreateShader needs a stage
  }
  return GlObject(kind, name);
}

GlObject& GlObject::operator=(GlObject&& other) noexcept {
  if (this != &other) {
    reset();
    kind_ = other.kind_;
    name_ = other.name_;
    other.name_ = 0;
  }
  return *this;
}

void GlObject::reset() {
  if (name_ == 0) return;
  switch (kind_) {
    case GlKind::kBuffer: glDeleteBuffers(1, &name_); break;
    case GlKind::kVertexArray: glDeleteVertexArrays(1, &name_); break;
    case GlKind::kTexture: glDeleteTextures(1, &name_); break;
    case GlKind::kFramebuffer: glDeleteFramebuffers(1, &name_); break;
    case GlKind::kRenderbuffer: glDeleteRenderbuffers(1, &name_); break;
    case GlKind::kProgram: glDeleteProgram(name_); break;
    case GlKind::kShader: glDeleteShader(name_); break;
  }
  name_ = 0;
}

}  // namespace sinew::render
