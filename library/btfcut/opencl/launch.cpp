// Kernel lookup and the rounded-up 1D launch helper.
// Errors carry the kernel's name, because "CL_INVALID_WORK_GROUP_SIZE" alone does not say which
// launch.
#include "btfcut/opencl/launch.h"

#include <algorithm>

#include "btfcut/errors.h"
#include "btfcut/opencl/cl_error.h"

namespace btf::opencl {

std::size_t RoundUpToMultiple(std::size_t value, std::size_t multiple) {
  BTF_CHECK(multiple > 0);
  return (value + multiple - 1) / multiple * multiple;
}

cl::Kernel MakeKernel(const cl::Program& program, const std::string& name) {
  try {
    return cl::Kernel(program, name.c_str());
  } catch (const cl::Error& error) {
    ThrowOpenCLError(error, "kernel '" + name + "'");
  }
}

cl::Event Launch1D(const cl::CommandQueue& queue, const cl::Kernel& kernel, std::size_t count, std::size_t localSize,
                   const std::vector<cl::Event>* waitFor) {
  std::string name = "?";
  std::size_t global = 0;
  try {
    name = kernel.getInfo<CL_KERNEL_FUNCTION_NAME>().c_str();  // drivers may count the NUL
    cl::Event event;
    if (count == 0) {
      queue.enqueueMarkerWithWaitList(waitFor, &event);
      return event;
    }
    if (localSize == 0) {
      const cl::Device device = queue.getInfo<CL_QUEUE_DEVICE>();
      localSize = std::min(kDefaultLocalSize, kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device));
    }
    global = RoundUpToMultiple(count, localSize);
    queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(global), cl::NDRange(localSize), waitFor, &event);
    return event;
  } catch (const cl::Error& error) {
    ThrowOpenCLError(error, fmt::format("launching kernel '{}' over {} items (global {}, local {})", name, count,
                                        global, localSize));
  }
}

}  // namespace btf::opencl
