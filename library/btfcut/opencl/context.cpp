// Creation of the cl::Context / cl::CommandQueue pair for the selected device.
// Errors of the bindings become OpenCLError naming the device, so logs show which driver failed.
#include "btfcut/opencl/context.h"

#include "btfcut/opencl/cl_error.h"
#include "btfcut/opencl/program_cache.h"

namespace btf::opencl {

Context::Context(const DeviceOptions& options) : Context(SelectDevice(options), options.profiling) {}

Context::Context(const AvailableDevice& device, bool profiling)
    : platform_(device.platform), device_(device.device), info_(device.info), profiling_(profiling) {
  try {
    context_ = cl::Context(device_);
    queue_ = cl::CommandQueue(context_, device_, profiling ? CL_QUEUE_PROFILING_ENABLE : 0);
  } catch (const cl::Error& error) {
    ThrowOpenCLError(error, "creating a context for " + info_.Describe());
  }
  programs_ = std::make_unique<ProgramCache>(context_, device_, info_);
}

Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;
Context::~Context() = default;

}  // namespace btf::opencl
