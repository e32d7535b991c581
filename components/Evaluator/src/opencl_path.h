// The OpenCL decode path: the codebooks uploaded once, one generated program per interpolation
// mode (built on first use through the context's ProgramCache), buffer and image kernels.
#pragma once

#include "code_generator.h"
#include "growing_buffer.h"
#include "model.h"

#include "btfcut/evaluator.h"
#include "btfcut/opencl/context.h"

#include <CL/opencl.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace btf::eval {

class OpenClPath {
 public:
  OpenClPath(const Model& model, const Options& options);
  std::string DeviceName() const { return context_.Info().deviceName; }
  // Queries per work-item of every program built (Options, else by device type and codebook size).
  std::uint32_t QueriesPerItem() const;
  // records: count x (6 or 8) floats; out: count x channels.
  void Evaluate(const float* records, std::size_t count, bool cartesian, int interpolation, int wrap, float* out);
  void EvaluateImage(std::uint32_t width, std::uint32_t height, const float* a, const float* b, int interpolation,
                     int wrap, float* out);
  double BuildSeconds() const { return buildSeconds_; }
  double LastKernelSeconds() const { return lastKernelSeconds_; }

 private:
  struct Variant {
    GeneratedProgram generated;
    cl::Program program;
    cl::Kernel buffer, cartesian, image;  // EvaluateBuffer, EvaluateBufferCartesian, EvaluateImage
  };
  Variant& Get(int interpolation);
  void SetCodebookArgs(const Variant& v, cl::Kernel& kernel);

  const Model& model_;
  Options options_;
  opencl::Context context_;
  std::vector<cl::Buffer> books_;  // by node (empty handle for nodes without a codebook)
  std::map<int, Variant> variants_;
  GrowingBuffer queries_{CL_MEM_READ_ONLY}, results_{CL_MEM_WRITE_ONLY};
  std::vector<float> planar_;  // the buffer kernels' channel-major results, before interleaving
  double buildSeconds_ = 0;
  double lastKernelSeconds_ = 0;
  std::mutex mutex_;
};

}  // namespace btf::eval
