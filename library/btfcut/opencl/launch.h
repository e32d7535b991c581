// Kernel creation and 1D launches with the global size rounded up to the work-group size.
// OpenCL 1.2 has no non-uniform work-groups, so every kernel guards `if (gid >= count) return;`.
#pragma once

#include <CL/opencl.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace btf::opencl {

// Work-group size used when the caller passes 0 (capped at what the kernel allows on the device).
inline constexpr std::size_t kDefaultLocalSize = 64;

// Smallest multiple of `multiple` (> 0) that is >= value.
std::size_t RoundUpToMultiple(std::size_t value, std::size_t multiple);

// cl::Kernel of `name` in `program`; OpenCLError naming the kernel when it does not exist.
cl::Kernel MakeKernel(const cl::Program& program, const std::string& name);

// Enqueues `kernel` (arguments already set) over `count` work-items in groups of `localSize`
// (0: kDefaultLocalSize, reduced to the kernel's limit). count == 0 enqueues only a marker, so the
// returned event is always valid. Errors name the kernel and the sizes.
cl::Event Launch1D(const cl::CommandQueue& queue, const cl::Kernel& kernel, std::size_t count,
                   std::size_t localSize = 0, const std::vector<cl::Event>* waitFor = nullptr);

}  // namespace btf::opencl
