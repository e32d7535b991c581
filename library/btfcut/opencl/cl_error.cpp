// cl::Error -> btf::OpenCLError, keeping the call name and the numeric code.
// Kept out of line so that the bindings' exception type does not leak into callers' catch blocks.
#include "btfcut/opencl/cl_error.h"

namespace btf::opencl {

void ThrowOpenCLError(const cl::Error& error, const std::string& detail) {
  const char* call = error.what();
  throw OpenCLError(call != nullptr && *call != '\0' ? call : "OpenCL", error.err(), detail);
}

}  // namespace btf::opencl
