// A device buffer for per-call data (queries, results) that grows to the largest call and is then
// reused: the OpenCL paths allocate once per size step, not once per Evaluate.
#pragma once

#include <CL/opencl.hpp>

#include <cstddef>

namespace btf::eval {

class GrowingBuffer {
 public:
  explicit GrowingBuffer(cl_mem_flags flags) : flags_(flags) {}
  // The buffer, reallocated when it holds fewer than `bytes`.
  const cl::Buffer& AtLeast(const cl::Context& context, std::size_t bytes) {
    if (bytes > bytes_) {
      buffer_ = cl::Buffer(context, flags_, bytes);
      bytes_ = bytes;
    }
    return buffer_;
  }

 private:
  cl_mem_flags flags_;
  cl::Buffer buffer_;
  std::size_t bytes_ = 0;
};

}  // namespace btf::eval
