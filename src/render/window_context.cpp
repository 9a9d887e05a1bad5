// WindowContext: a GLFW window with an OpenGL 3.3 core context.
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <utility>

#include "sinew/render/context.hpp"
#include "sinew/render/gl_debug.hpp"

namespace sinew::render {
namespace {

void print_glfw_error(int code, const char* description) {
  std::fprintf(stderr, "sinew view: GLFW error %d: %s\n", code, description);
}

}  // namespace

WindowContext::WindowContext(GLFWwindow* window) : window_(window) {}
WindowContext::WindowContext(WindowContext&& other) noexcept
    : window_(std::exchange(other.window_, nullptr)) {}
WindowContext& WindowContext::operator=(WindowContext&& other) noexcept {
  std::swap(window_, other.window_);
  return *this;
}
WindowContext::~WindowContext() {
  if (window_ == nullptr) return;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

Result<WindowContext> WindowContext::create(const std::string& title, int width_px, int height_px,
                                            const ContextOptions& options) {
  glfwSetErrorCallback(print_glfw_error);
  if (!glfwInit()) return Error{"GLFW could not initialise (is there a display? DISPLAY unset?)"};
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(width_px, height_px, title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    return Error{"GLFW could not open an OpenGL 3.3 core window"};
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);
  if (epoxy_gl_version() < 33) {
    glfwDestroyWindow(window);
    glfwTerminate();
    return Error{"the window's context is older than OpenGL 3.3"};
  }
  if (options.debug) install_gl_debug_output();
  return WindowContext(window);
}

GLFWwindow* WindowContext::window() const { return window_; }
bool WindowContext::should_close() const { return glfwWindowShouldClose(window_) != 0; }
void WindowContext::framebuffer_size(int& width_px, int& height_px) const {
  glfwGetFramebufferSize(window_, &width_px, &height_px);
}
void WindowContext::swap_buffers() const { glfwSwapBuffers(window_); }

}  // namespace sinew::render
