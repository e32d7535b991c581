// Shader compilation and linking with the driver's log in the exception, and the shader source
// lookup (disk override first, then the embedded table).
#include "rasterizer_gl/program.h"

#include "btfcut/errors.h"
#include "rasterizer_gl/shader_sources.h"

#include <epoxy/gl.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace btf::gl {
namespace {

GLuint Compile(GLenum stage, const std::string& name) {
  const std::string source = ShaderSource(name);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw Error(fmt::format("cannot compile shader {}:\n{}", name, log));
  }
  return shader;
}

}  // namespace

std::string ShaderSource(std::string_view name) {
  if (const char* dir = std::getenv(kShaderDirVariable); dir && *dir) {
    const std::filesystem::path path = std::filesystem::path(dir) / name;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path.string(), fmt::format("cannot read the shader (${} is set)", kShaderDirVariable));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  for (const embedded::File& file : embedded::ShaderSources())
    if (file.path == name) return std::string(file.bytes);
  throw InternalError(fmt::format("shader {} is not embedded (data/shaders/)", name));
}

Program::Program(const std::string& vertexShader, const std::string& fragmentShader) {
  const GLuint vs = Compile(GL_VERTEX_SHADER, vertexShader);
  GLuint fs = 0;
  try {
    fs = Compile(GL_FRAGMENT_SHADER, fragmentShader);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(id_, length, nullptr, log.data());
    glDeleteProgram(id_);
    throw Error(fmt::format("cannot link {} + {}:\n{}", vertexShader, fragmentShader, log));
  }
}

Program::~Program() { glDeleteProgram(id_); }

void Program::Use() const { glUseProgram(id_); }

int Program::Uniform(const char* name) const { return glGetUniformLocation(id_, name); }

}  // namespace btf::gl
