// GLFW initialisation and context creation; GLFW's errors become the message of the exception, so
// "no display" reads as such rather than as a null window.
#include "rasterizer_gl/gl_context.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"

// epoxy first: GLFW's header includes the system GL header unless a loader's came before.
#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <mutex>

namespace btf::gl {
namespace {

std::mutex gGlfwMutex;
bool gGlfwReady = false;
std::string gLastGlfwError;

void OnGlfwError(int code, const char* description) {
  gLastGlfwError = fmt::format("GLFW error 0x{:x}: {}", code, description ? description : "?");
}

// Initialised once and kept for the life of the process: terminating GLFW closes the X connection,
// and an X server (Xvfb) that loses its last client resets, refusing the next context for a moment.
void InitGlfw() {
  const std::lock_guard lock(gGlfwMutex);
  if (gGlfwReady) return;
  glfwSetErrorCallback(OnGlfwError);
  if (!glfwInit())
    throw Error(
        fmt::format("cannot initialise GLFW ({}); OpenGL needs an X display: run under `xvfb-run -a`", gLastGlfwError));
  gGlfwReady = true;
}

}  // namespace

Context::Context(const ContextOptions& options) {
  InitGlfw();
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);  // the evaluated image has the scene's size
  // sRGB conversion is done on the CPU (the Previewer's tone map); the window must not add its own.
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
  window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!window_) {
    throw Error(fmt::format("cannot create an OpenGL 3.3 core context ({})", gLastGlfwError));
  }
  MakeCurrent();
  log::Debug("OpenGL context: {}", Description());
}

Context::~Context() { glfwDestroyWindow(window_); }

void Context::MakeCurrent() const { glfwMakeContextCurrent(window_); }

std::string Context::Description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return fmt::format("{}, {}", renderer ? renderer : "?", version ? version : "?");
}

void CheckGl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw Error(fmt::format("OpenGL error 0x{:x} in {}", error, what));
}

}  // namespace btf::gl
