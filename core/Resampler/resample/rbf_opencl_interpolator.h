// Gaussian-RBF interpolator in OpenCL (data/OpenCL/resampler/rbf.cl): kNN on the CPU, one
// work-item per query system. Precomputed weights by default; per-texel solving as in the thesis.
#pragma once

#include "btfcut/opencl/context.h"
#include "resample/knn.h"
#include "resample/weighted_interpolator.h"

#include <CL/opencl.hpp>

#include <memory>

namespace btf::resample {

class RbfOpenclInterpolator : public WeightedInterpolator {
 public:
  // Creates the device context (DeviceNotFoundError / OpenCLError when there is none).
  explicit RbfOpenclInterpolator(const InterpolatorConfig& config);
  // Shares an existing context (tests build one per process: PoCL compiles slowly).
  RbfOpenclInterpolator(const InterpolatorConfig& config, opencl::Context& context);
  ~RbfOpenclInterpolator() override;
  std::string Describe() const override;
  void Prepare(std::span<const Feature> references, const QuerySet& queries, std::uint32_t channels) override;
  void Resample(std::span<const float> texels, std::size_t count, std::span<float> out) override;
  // Precomputed mode: the raw per-query weights (queries x k) and statuses read back from the kernel.
  const std::vector<float>& KernelWeights() const { return kernelWeights_; }
  const std::vector<int>& KernelStatus() const { return kernelStatus_; }

 private:
  void SetGeometryArguments(cl::Kernel& kernel);
  std::unique_ptr<opencl::Context> owned_;
  opencl::Context* context_ = nullptr;
  bool doubles_ = false;
  Neighbours neighbours_;
  std::size_t queryCount_ = 0;
  std::size_t referenceCount_ = 0;
  cl::Program program_;
  cl::Buffer references_, queries_, neighbourBuffer_, zero_;
  cl::Buffer texelBuffer_, outBuffer_;
  std::size_t batchCapacity_ = 0;
  std::vector<float> kernelWeights_;
  std::vector<int> kernelStatus_;
};

}  // namespace btf::resample
