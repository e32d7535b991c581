// An OpenGL 3.3 core context through GLFW: a hidden window for offscreen work (the Previewer's
// type="opengl") or a visible one (previewer_int). Needs an X display; under CI that is Xvfb.
#pragma once

#include <string>

struct GLFWwindow;

namespace btf::gl {

struct ContextOptions {
  int width = 64;
  int height = 64;
  bool visible = false;
  std::string title = "btfcut";
};

// Initialises GLFW on first use (kept until exit) and owns one window whose context is made
// current on construction. Not thread-safe: GLFW wants the main thread.
class Context {
 public:
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  GLFWwindow* Window() const { return window_; }
  void MakeCurrent() const;
  // "renderer, version" of the driver, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  std::string Description() const;

 private:
  GLFWwindow* window_ = nullptr;
};

// Throws btf::Error naming the GL call and the error code when glGetError reports one.
void CheckGl(const char* what);

}  // namespace btf::gl
