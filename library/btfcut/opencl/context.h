// One OpenCL device with its context, in-order command queue and program cache.
// Tools create one Context at start-up (from DeviceOptions) and pass it to every GPU stage.
#pragma once

#include <CL/opencl.hpp>
#include <memory>

#include "btfcut/opencl/device_options.h"
#include "btfcut/opencl/device_selection.h"

namespace btf::opencl {

class ProgramCache;

// Move-only: the program cache belongs to exactly one cl::Context (programs cannot cross contexts).
class Context {
 public:
  // Selects the device (SelectDevice) and creates context and queue. Throws DeviceNotFoundError or
  // OpenCLError.
  explicit Context(const DeviceOptions& options = {});
  Context(const AvailableDevice& device, bool profiling);
  Context(Context&&) noexcept;
  Context& operator=(Context&&) noexcept;
  ~Context();

  const cl::Context& ClContext() const { return context_; }
  const cl::Device& Device() const { return device_; }
  const cl::Platform& Platform() const { return platform_; }
  // In-order; with CL_QUEUE_PROFILING_ENABLE when created with profiling.
  const cl::CommandQueue& Queue() const { return queue_; }
  const DeviceInfo& Info() const { return info_; }
  bool Profiling() const { return profiling_; }
  // Programs built for this context's device; building is logically const (a cache).
  ProgramCache& Programs() const { return *programs_; }

 private:
  cl::Platform platform_;
  cl::Device device_;
  cl::Context context_;
  cl::CommandQueue queue_;
  DeviceInfo info_;
  bool profiling_ = false;
  std::unique_ptr<ProgramCache> programs_;
};

}  // namespace btf::opencl
