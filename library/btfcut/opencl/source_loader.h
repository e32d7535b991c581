// Loads OpenCL C sources of data/OpenCL: embedded in the binary, or from $BTFCUT_OPENCL_DIR when
// set (edit kernels without rebuilding). #include "x.h" lines are inlined here: programs get no
// include path.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace btf::opencl {

// Development override: when set and non-empty, sources are read from this directory instead.
inline constexpr const char* kSourceDirVariable = "BTFCUT_OPENCL_DIR";

// The raw text of one source file, `name` relative to data/OpenCL
// ("geometry/onion_slices_smoke.cl"). Throws IoError when it does not exist.
std::string ReadSource(std::string_view name);

// The text of `name` with every `#include "path"` line replaced by that file's text, recursively.
// A path is looked up relative to the including file's folder, then relative to data/OpenCL.
// Each file is inlined once (later includes become comments, so include guards are optional), and
// `#line` directives keep compiler messages pointing at the original file and line.
// `#include <...>` lines are left as they are (a C++-only branch of a shared header may have them).
// Throws IoError naming "file:line" for a missing include, DataError for a path leaving
// data/OpenCL.
std::string LoadSource(std::string_view name);

// LoadSource with another file system: `read` returns a file's text, or nullopt when absent.
using SourceReader = std::function<std::optional<std::string>(const std::string& path)>;
std::string ResolveIncludes(std::string_view name, const SourceReader& read);

}  // namespace btf::opencl
