// GLSL programs built from data/shaders/ (embedded or $BTFCUT_SHADER_DIR); a failed compile or
// link throws with the driver's log and the shader's name.
#pragma once

#include <string>

namespace btf::gl {

// Owns one linked program; needs the context that built it to be current when destroyed.
class Program {
 public:
  Program(const std::string& vertexShader, const std::string& fragmentShader);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  unsigned Id() const { return id_; }
  void Use() const;
  int Uniform(const char* name) const;  // -1 when the linker removed it

 private:
  unsigned id_ = 0;
};

}  // namespace btf::gl
