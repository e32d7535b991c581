// The OpenCL path of a factor-coded codeBTF (issue 11): the factor decoder's layout uploaded once,
// one program specialised to the file (data/OpenCL/evaluator/factor_decode.cl behind a prelude of
// its sizes), spherical and Cartesian buffer kernels; the interpolation mode is an argument.
#pragma once

#include "growing_buffer.h"
#include "model.h"

#include "btfcut/evaluator.h"
#include "btfcut/opencl/context.h"

#include <CL/opencl.hpp>

#include <mutex>
#include <string>
#include <vector>

namespace btf::eval {

// The program text for `model` (a factor-coded one): what GeneratedSource shows, and what is built.
std::string FactorProgramSource(const Model& model);

class FactorOpenClPath {
 public:
  FactorOpenClPath(const Model& model, const Options& options);
  std::string DeviceName() const { return context_.Info().deviceName; }
  // records: count x (6 or 8) floats; out: count x channels.
  void Evaluate(const float* records, std::size_t count, bool cartesian, int interpolation, int wrap, float* out);
  double BuildSeconds() const { return buildSeconds_; }
  double LastKernelSeconds() const { return lastKernelSeconds_; }

 private:
  const Model& model_;
  opencl::Context context_;
  cl::Buffer basis_, weights_, offsets_, axes_;
  cl::Program program_;
  cl::Kernel spherical_, cartesian_;
  GrowingBuffer queries_{CL_MEM_READ_ONLY}, results_{CL_MEM_WRITE_ONLY};
  double buildSeconds_ = 0;
  double lastKernelSeconds_ = 0;
  std::mutex mutex_;
};

}  // namespace btf::eval
