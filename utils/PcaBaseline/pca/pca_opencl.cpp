// Buffers, arguments and launches of pca_decode.cl; every cl::Error becomes an OpenCLError.
#include "pca/pca_opencl.h"

#include "btfcut/opencl/cl_error.h"
#include "btfcut/opencl/launch.h"
#include "btfcut/opencl/program_cache.h"

#include <algorithm>

namespace btf::pca {
namespace {

template <typename T>
cl::Buffer Upload(const cl::Context& context, const std::vector<T>& values) {
  // A zero-sized buffer is invalid in OpenCL: an empty factor (K = 0) gets one element.
  std::vector<T> data = values.empty() ? std::vector<T>(1) : values;
  return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, data.size() * sizeof(T), data.data());
}

template <typename T>
cl::Buffer UploadSpan(const cl::Context& context, std::span<const T> values) {
  return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                    std::max<std::size_t>(1, values.size()) * sizeof(T),
                    const_cast<T*>(values.empty() ? nullptr : values.data()));
}

}  // namespace

PcaOpenCL::PcaOpenCL(const PcaDecoder& decoder, const opencl::Context& context) : decoder_(decoder), context_(context) {
  try {
    program_ = context_.Programs().Build("pca/pca_decode.cl",
                                         fmt::format("#define BTF_PCA_CHANNELS {}\n", decoder_.Channels()));
    const cl::Context& c = context_.ClContext();
    mean_ = Upload(c, decoder_.Mean());
    basis_ = Upload(c, decoder_.Basis());
    coefficients_ = Upload(c, decoder_.Coefficients());
    prefix_ = Upload(c, decoder_.Prefix());
    limits_ = Upload(c, decoder_.Limits());
    axes_ = Upload(c, decoder_.Axes());
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "uploading the pcaBTF factors");
  }
}

cl_uint PcaOpenCL::SetFactorArguments(cl::Kernel& kernel) const {
  kernel.setArg(0, mean_);
  kernel.setArg(1, basis_);
  kernel.setArg(2, coefficients_);
  kernel.setArg(3, prefix_);
  kernel.setArg(4, limits_);
  kernel.setArg(5, static_cast<cl_uint>(decoder_.Samples()));
  kernel.setArg(6, static_cast<cl_uint>(decoder_.Texels()));
  kernel.setArg(7, static_cast<cl_uint>(decoder_.Transform()));
  return 8;
}

void PcaOpenCL::LaunchAndRead(const cl::Kernel& kernel, std::size_t count, const cl::Buffer& outBuffer,
                              std::span<float> out) {
  const cl::Event event = opencl::Launch1D(context_.Queue(), kernel, count);
  event.wait();
  lastKernelSeconds_ = 0;
  if (context_.Profiling()) {
    lastKernelSeconds_ = static_cast<double>(event.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                             event.getProfilingInfo<CL_PROFILING_COMMAND_START>()) *
                         1e-9;
  }
  context_.Queue().enqueueReadBuffer(outBuffer, CL_TRUE, 0, out.size() * sizeof(float), out.data());
}

void PcaOpenCL::DecodeSamples(std::span<const std::uint32_t> texels, std::span<const std::uint32_t> samples,
                              std::span<float> out) {
  const std::size_t count = texels.size();
  if (samples.size() != count || out.size() != count * decoder_.Channels()) {
    throw UsageError("DecodeSamples: texels, samples and out sizes do not match");
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (texels[i] >= decoder_.Texels() || samples[i] >= decoder_.Samples()) {
      throw UsageError(fmt::format("lookup {}: texel {} / sample {} outside the {} texels / {} samples", i, texels[i],
                                   samples[i], decoder_.Texels(), decoder_.Samples()));
    }
  }
  if (count == 0) return;
  try {
    const cl::Context& c = context_.ClContext();
    cl::Buffer texelBuffer = UploadSpan(c, texels), sampleBuffer = UploadSpan(c, samples);
    cl::Buffer outBuffer(c, CL_MEM_WRITE_ONLY, out.size() * sizeof(float));
    cl::Kernel kernel = opencl::MakeKernel(program_, "PcaDecodeSamples");
    cl_uint next = SetFactorArguments(kernel);
    kernel.setArg(next++, texelBuffer);
    kernel.setArg(next++, sampleBuffer);
    kernel.setArg(next++, static_cast<cl_uint>(count));
    kernel.setArg(next, outBuffer);
    LaunchAndRead(kernel, count, outBuffer, out);
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "PcaDecodeSamples");
  }
}

void PcaOpenCL::Evaluate(std::span<const float> queries, Interpolation interpolation, Wrap wrap, std::span<float> out) {
  if (queries.size() % kQueryFloats != 0) throw UsageError("Evaluate: queries must hold 6 floats each");
  const std::size_t count = queries.size() / kQueryFloats;
  if (out.size() != count * decoder_.Channels()) throw UsageError("Evaluate: out must hold queries x channels floats");
  if (count == 0) return;
  try {
    const cl::Context& c = context_.ClContext();
    cl::Buffer queryBuffer = UploadSpan(c, queries);
    cl::Buffer outBuffer(c, CL_MEM_WRITE_ONLY, out.size() * sizeof(float));
    cl::Kernel kernel = opencl::MakeKernel(program_, "PcaEvaluate");
    cl_uint next = SetFactorArguments(kernel);
    const std::uint32_t* n = decoder_.AxisCounts();
    kernel.setArg(next++, axes_);
    kernel.setArg(next++, cl_uint4{{n[0], n[1], n[2], n[3]}});
    kernel.setArg(next++, static_cast<cl_uint>(decoder_.Width()));
    kernel.setArg(next++, static_cast<cl_uint>(decoder_.Height()));
    kernel.setArg(next++, queryBuffer);
    kernel.setArg(next++, static_cast<cl_uint>(count));
    kernel.setArg(next++, static_cast<cl_int>(interpolation));
    kernel.setArg(next++, static_cast<cl_int>(wrap));
    kernel.setArg(next, outBuffer);
    LaunchAndRead(kernel, count, outBuffer, out);
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "PcaEvaluate");
  }
}

}  // namespace btf::pca
