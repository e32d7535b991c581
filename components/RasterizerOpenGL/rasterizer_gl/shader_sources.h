// GLSL sources of data/shaders/, embedded into the binaries (cmake/BtfcutEmbed.cmake) and, for
// development, read from $BTFCUT_SHADER_DIR instead when that is set.
#pragma once

#include "btfcut/util/embedded_files.h"

#include <span>
#include <string>
#include <string_view>

namespace btf::embedded {

// data/shaders/*.vert, *.frag, *.glsl
std::span<const File> ShaderSources();

}  // namespace btf::embedded

namespace btf::gl {

inline constexpr const char* kShaderDirVariable = "BTFCUT_SHADER_DIR";

// The text of data/shaders/<name>: from $BTFCUT_SHADER_DIR when set, else the embedded copy.
std::string ShaderSource(std::string_view name);

}  // namespace btf::gl
