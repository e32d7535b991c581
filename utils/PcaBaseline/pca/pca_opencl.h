// The OpenCL decode path of a pcaBTF (data/OpenCL/pca/pca_decode.cl): the decoder's dequantized
// factors uploaded once, then batches of (texel, sample) lookups or continuous queries.
#pragma once

#include "pca/pca_decoder.h"

#include "btfcut/opencl/context.h"

#include <CL/opencl.hpp>

#include <cstdint>
#include <span>

namespace btf::pca {

class PcaOpenCL {
 public:
  // `decoder` must outlive this object. Builds the program (specialised to the channel count).
  PcaOpenCL(const PcaDecoder& decoder, const opencl::Context& context);

  // The same contracts as PcaDecoder's functions (indices checked on the host).
  void DecodeSamples(std::span<const std::uint32_t> texels, std::span<const std::uint32_t> samples,
                     std::span<float> out);
  void Evaluate(std::span<const float> queries, Interpolation interpolation, Wrap wrap, std::span<float> out);
  // Device time of the last call's kernel (profiling queues), else 0.
  double LastKernelSeconds() const { return lastKernelSeconds_; }

 private:
  // Sets the arguments every kernel starts with; returns the index of the next one.
  cl_uint SetFactorArguments(cl::Kernel& kernel) const;
  // Runs `kernel` over `count` items, records its device time, reads `outBuffer` into `out`.
  void LaunchAndRead(const cl::Kernel& kernel, std::size_t count, const cl::Buffer& outBuffer, std::span<float> out);
  const PcaDecoder& decoder_;
  const opencl::Context& context_;
  cl::Program program_;
  cl::Buffer mean_, basis_, coefficients_, prefix_, limits_, axes_;
  double lastKernelSeconds_ = 0;
};

}  // namespace btf::pca
