// Turns errors of the Khronos C++ bindings (cl::Error) into btfcut's OpenCLError.
// Every public function of btf::opencl throws btf::Error subclasses only, never cl::Error.
#pragma once

#include <CL/opencl.hpp>
#include <string>

#include "btfcut/errors.h"

namespace btf::opencl {

// The bindings' what() is the failing call ("clBuildProgram"); err() is the code.
[[noreturn]] void ThrowOpenCLError(const cl::Error& error, const std::string& detail = {});

}  // namespace btf::opencl
