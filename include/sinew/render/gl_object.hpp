// GlObject: a move-only owner of one OpenGL object name (buffer, vertex array, texture, ...).
#pragma once

#include <cstdint>

namespace sinew::render {

enum class GlKind : std::uint8_t {
  kBuffer,
  kVertexArray,
  kTexture,
  kFramebuffer,
  kRenderbuffer,
  kProgram,
  kShader,
};

// Deletes its name with the matching glDelete* when destroyed. Needs the context that made the
// name to be current at destruction (the renderer's objects die before their context).
class GlObject {
 public:
  GlObject() = default;
  GlObject(GlKind kind, unsigned int name) : kind_(kind), name_(name) {}
  // glGen* (or glCreateProgram) one name of `kind`. Not for kShader (use glCreateShader).
  static GlObject generate(GlKind kind);

  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : kind_(other.kind_), name_(other.name_) { other.name_ = 0; }
  GlObject& operator=(GlObject&& other) noexcept;
  ~GlObject() { reset(); }

  unsigned int get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset();

 private:
  GlKind kind_ = GlKind::kBuffer;
  unsigned int name_ = 0;
};

}  // namespace sinew::render
