// HeadlessContext: EGL with no surface (Mesa surfaceless platform, or a device), GL 3.3 core.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "sinew/render/context.hpp"
#include "sinew/render/gl_debug.hpp"

namespace sinew::render {

namespace {

// eglGetPlatformDisplayEXT returns the same display to every caller and eglTerminate is not
// reference counted: terminate only when the last context made on a display goes. Never
// destroyed, so that contexts held by other statics can still be released at exit.
struct DisplayUsers {
  std::mutex mutex;
  std::map<EGLDisplay, int> count;
};
DisplayUsers& display_users() {
  static auto* users = new DisplayUsers;
  return *users;
}

void add_display_user(EGLDisplay display) {
  DisplayUsers& users = display_users();
  std::lock_guard lock(users.mutex);
  ++users.count[display];
}

void remove_display_user(EGLDisplay display) {
  DisplayUsers& users = display_users();
  std::lock_guard lock(users.mutex);
  if (--users.count[display] == 0) {
    users.count.erase(display);
    eglTerminate(display);
  }
}

}  // namespace

struct HeadlessContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  ~State() {
    if (display == EGL_NO_DISPLAY) return;
    if (eglGetCurrentContext() == context) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    remove_display_user(display);
  }
};

namespace {

bool has_client_extension(const char* name) {
  const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  return extensions != nullptr && std::string(extensions).find(name) != std::string::npos;
}

// Surfaceless Mesa first (no DRM device needed, llvmpipe included), then the first EGL device.
EGLDisplay open_display() {
  if (has_client_extension("EGL_MESA_platform_surfaceless")) {
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
  }
  if (has_client_extension("EGL_EXT_platform_device")) {
    std::vector<EGLDeviceEXT> devices(8);
    EGLint device_count = 0;
    if (eglQueryDevicesEXT(static_cast<EGLint>(devices.size()), devices.data(), &device_count)) {
      for (EGLint i = 0; i < device_count; ++i) {
        EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
      }
    }
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

HeadlessContext::HeadlessContext(std::unique_ptr<State> state) : state_(std::move(state)) {}
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;
HeadlessContext::~HeadlessContext() = default;

Result<HeadlessContext> HeadlessContext::create(const ContextOptions& options) {
  auto state = std::make_unique<State>();
  const EGLDisplay display = open_display();
  if (display == EGL_NO_DISPLAY) {
    return Error{"EGL: no surfaceless platform or device display could be initialised"};
  }
  add_display_user(display);
  state->display = display;
  if (!eglBindAPI(EGL_OPENGL_API)) return Error{"EGL: desktop OpenGL is not available"};

  // A config only when the display needs one (EGL_KHR_no_config_context is usual on Mesa).
  EGLConfig config = EGL_NO_CONFIG_KHR;
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLint config_count = 0;
  if (!epoxy_has_egl_extension(state->display, "EGL_KHR_no_config_context") &&
      !(eglChooseConfig(state->display, config_attributes, &config, 1, &config_count) &&
        config_count > 0)) {
    return Error{"EGL: no config renders desktop OpenGL"};
  }
  const EGLint context_attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION, 3,
      EGL_CONTEXT_MINOR_VERSION, 3,
      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
      EGL_CONTEXT_OPENGL_DEBUG, options.debug ? EGL_TRUE : EGL_FALSE,
      EGL_NONE};
  state->context = eglCreateContext(state->display, config, EGL_NO_CONTEXT, context_attributes);
  if (state->context == EGL_NO_CONTEXT) {
    return Error{"EGL: could not create an OpenGL 3.3 core context (error 0x" +
                 std::to_string(eglGetError()) + ")"};
  }
  if (!eglMakeCurrent(state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state->context)) {
    return Error{"EGL: the context cannot be made current without a surface"};
  }
  if (epoxy_gl_version() < 33) return Error{"EGL: the context is older than OpenGL 3.3"};
  if (options.debug) install_gl_debug_output();
  return HeadlessContext(std::move(state));
}

bool HeadlessContext::make_current() const {
  return state_ != nullptr &&
         eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state_->context);
}

ContextInfo current_context_info() {
  const auto text = [](GLenum name) {
    const auto* value = reinterpret_cast<const char*>(glGetString(name));
    return std::string(value != nullptr ? value : "?");
  };
  return {text(GL_RENDERER), text(GL_VERSION)};
}

void finish_gl_work() { glFinish(); }

}  // namespace sinew::render
