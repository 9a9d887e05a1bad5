// GL contexts the renderer draws into: EGL without any display server (headless, CI) and a GLFW
// window (the viewer). Both give an OpenGL 3.3 core context with functions loaded by libepoxy.
#pragma once

#include <memory>
#include <string>

#include "sinew/runtime/result.hpp"

struct GLFWwindow;

namespace sinew::render {

struct ContextOptions {
  // Ask for a debug context and route KHR_debug messages to stderr (see gl_debug.hpp). On by
  // default in debug builds.
#ifdef NDEBUG
  bool debug = false;
#else
  bool debug = true;
#endif
};

// What the driver says about the current context, for logs and reports.
struct ContextInfo {
  std::string renderer;  // GL_RENDERER
  std::string version;   // GL_VERSION
};
ContextInfo current_context_info();
// glFinish on the current context: waits until every command so far has run (for timing).
void finish_gl_work();

// An EGL context with no surface: EGL_MESA_platform_surfaceless first, then the first
// EGL_EXT_platform_device device. Draw into an OffscreenTarget. Needs no DISPLAY.
class HeadlessContext {
 public:
  static Result<HeadlessContext> create(const ContextOptions& options = {});
  HeadlessContext(HeadlessContext&&) noexcept;
  HeadlessContext& operator=(HeadlessContext&&) noexcept;
  ~HeadlessContext();
  // Makes this context current on the calling thread.
  bool make_current() const;

 private:
  struct State;
  explicit HeadlessContext(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// A GLFW window with a current GL 3.3 core context and v-sync off (frames as fast as they come).
class WindowContext {
 public:
  static Result<WindowContext> create(const std::string& title, int width_px, int height_px,
                                      const ContextOptions& options = {});
  WindowContext(WindowContext&&) noexcept;
  WindowContext& operator=(WindowContext&&) noexcept;
  ~WindowContext();

  GLFWwindow* window() const;
  bool should_close() const;
  // Framebuffer size in pixels (may differ from the window size on high-DPI screens).
  void framebuffer_size(int& width_px, int& height_px) const;
  void swap_buffers() const;

 private:
  explicit WindowContext(GLFWwindow* window);
  GLFWwindow* window_ = nullptr;
};

}  // namespace sinew::render
