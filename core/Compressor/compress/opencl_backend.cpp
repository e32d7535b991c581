// The OpenCL backend: the kernels of data/OpenCL/compressor/compressor.cl with buffers that only
// grow, and the CPU reference for calls too small to be worth a launch.
#include "compress/backend.h"

#include "btfcut/errors.h"
#include "btfcut/opencl/context.h"
#include "btfcut/opencl/launch.h"
#include "btfcut/opencl/program_cache.h"

#include <CL/opencl.hpp>

#include <algorithm>
#include <vector>

namespace btf::compress {
namespace {

class DeviceBuffer {
 public:
  // A buffer of at least `bytes`, reallocated (doubling) when too small.
  cl::Buffer& Get(const cl::Context& context, std::size_t bytes) {
    bytes = std::max<std::size_t>(bytes, 16);
    if (bytes > size_) {
      size_ = std::max(bytes, size_ * 2);
      buffer_ = cl::Buffer(context, CL_MEM_READ_WRITE, size_);
    }
    return buffer_;
  }

 private:
  cl::Buffer buffer_;
  std::size_t size_ = 0;
};

class OpenCLBackend final : public Backend {
 public:
  OpenCLBackend(const opencl::Context& context, std::uint64_t minWork) : context_(context), minWork_(minWork) {
    const cl::Program program = context.Programs().Build("compressor/compressor.cl");
    compare_ = opencl::MakeKernel(program, "SsimCompare");
    blockCompare_ = opencl::MakeKernel(program, "BlockSsimCompare");
    gather_ = opencl::MakeKernel(program, "GatherScale");
    transform_ = opencl::MakeKernel(program, "ColorTransform");
  }
  std::string Name() const override { return "opencl"; }

  void Compare(const CompareInput& in, std::span<float> similarity, std::span<float> scale) override {
    const std::uint64_t pairs = std::uint64_t{in.tasks} * in.candidateCount;
    if (pairs == 0) return;
    if (pairs * in.elements < minWork_) return cpu_.Compare(in, similarity, scale);
    // Rows in place are the candidate index's few nearest rows of one task, scattered through the
    // host cache: copying them together and to the device costs more than comparing them here
    // (measured: the kernel took 15 % of a 32 x 32 run this way, the CPU path less than half that).
    if (!in.candidateRows.empty()) return cpu_.Compare(in, similarity, scale);
    if (in.mode == CompareMode::kBlock) return CompareBlocks(in, similarity, scale);
    const auto& q = context_.Queue();
    cl::Buffer& stats = Upload(0, in.stats);
    cl::Buffer& centre = Upload(1, in.centre);
    cl::Buffer& mean = Upload(2, in.inputMean);
    cl::Buffer& cutoff = Upload(3, in.cutoff);
    cl::Buffer& candidates = Upload(4, in.candidates);
    cl::Buffer& sim = buffers_[5].Get(context_.ClContext(), pairs * sizeof(float));
    cl::Buffer& scl = buffers_[6].Get(context_.ClContext(), pairs * sizeof(float));
    compare_.setArg(0, stats);
    compare_.setArg(1, centre);
    compare_.setArg(2, mean);
    compare_.setArg(3, cutoff);
    compare_.setArg(4, candidates);
    compare_.setArg(5, sim);
    compare_.setArg(6, scl);
    compare_.setArg(7, in.tasks);
    compare_.setArg(8, in.candidateCount);
    compare_.setArg(9, in.elements);
    compare_.setArg(10, in.centreWeight);
    compare_.setArg(11, in.c1);
    compare_.setArg(12, in.c2);
    compare_.setArg(13, static_cast<cl_uint>(in.scaling ? 1 : 0));
    opencl::Launch1D(q, compare_, pairs);
    q.enqueueReadBuffer(sim, CL_FALSE, 0, pairs * sizeof(float), similarity.data());
    q.enqueueReadBuffer(scl, CL_TRUE, 0, pairs * sizeof(float), scale.data());
  }

  void CompareBlocks(const CompareInput& in, std::span<float> similarity, std::span<float> scale) {
    const std::uint64_t pairs = std::uint64_t{in.tasks} * in.candidateCount;
    const auto& q = context_.Queue();
    cl::Buffer& centre = Upload(0, in.centre);
    cl::Buffer& stats = Upload(1, in.blockStats);
    cl::Buffer& mean = Upload(2, in.inputMean);
    cl::Buffer& candidates = Upload(4, in.candidates);
    cl::Buffer& sim = buffers_[5].Get(context_.ClContext(), pairs * sizeof(float));
    cl::Buffer& scl = buffers_[6].Get(context_.ClContext(), pairs * sizeof(float));
    blockCompare_.setArg(0, centre);
    blockCompare_.setArg(1, stats);
    blockCompare_.setArg(2, mean);
    blockCompare_.setArg(3, candidates);
    blockCompare_.setArg(4, sim);
    blockCompare_.setArg(5, scl);
    blockCompare_.setArg(6, in.tasks);
    blockCompare_.setArg(7, in.candidateCount);
    blockCompare_.setArg(8, in.elements);
    blockCompare_.setArg(9, in.channels);
    blockCompare_.setArg(10, in.c1);
    blockCompare_.setArg(11, in.c2);
    blockCompare_.setArg(12, static_cast<cl_uint>(in.scaling ? 1 : 0));
    blockCompare_.setArg(13, Upload(3, in.skip));
    blockCompare_.setArg(14, static_cast<cl_uint>(in.skip.empty() ? 0 : 1));
    opencl::Launch1D(q, blockCompare_, pairs);
    q.enqueueReadBuffer(sim, CL_FALSE, 0, pairs * sizeof(float), similarity.data());
    q.enqueueReadBuffer(scl, CL_TRUE, 0, pairs * sizeof(float), scale.data());
  }

  void Gather(const GatherInput& in, std::span<float> target) override {
    const std::uint64_t items = in.sourceOffset.size() * std::uint64_t{in.samples} * in.channels;
    if (items == 0) return;
    if (items < minWork_) return cpu_.Gather(in, target);
    const auto& q = context_.Queue();
    cl::Buffer& source = Upload(0, in.source);
    cl::Buffer& sourceOffset = Upload(1, in.sourceOffset);
    cl::Buffer& factor = Upload(2, in.factor);
    cl::Buffer& targetOffset = Upload(3, in.targetOffset);
    cl::Buffer& out = Upload(4, std::span<const float>(target));  // untouched values must survive
    gather_.setArg(0, source);
    gather_.setArg(1, sourceOffset);
    gather_.setArg(2, factor);
    gather_.setArg(3, out);
    gather_.setArg(4, targetOffset);
    gather_.setArg(5, static_cast<cl_uint>(in.sourceOffset.size()));
    gather_.setArg(6, in.samples);
    gather_.setArg(7, in.channels);
    gather_.setArg(8, in.targetStride);
    gather_.setArg(9, Upload(5, in.sampleMap));
    gather_.setArg(10, Upload(6, in.variant));
    gather_.setArg(11, static_cast<cl_uint>(in.variant.empty() ? 0 : 1));
    opencl::Launch1D(q, gather_, items);
    q.enqueueReadBuffer(out, CL_TRUE, 0, target.size_bytes(), target.data());
  }

  void Transform(const TransformInput& in, std::span<float> target) override {
    if (in.count == 0) return;
    if (in.count * 3 < minWork_) return cpu_.Transform(in, target);
    const auto& q = context_.Queue();
    cl::Buffer& source = Upload(0, in.source);
    cl::Buffer& out = Upload(1, std::span<const float>(target));
    transform_.setArg(0, source);
    transform_.setArg(1, out);
    transform_.setArg(2, static_cast<cl_uint>(in.count));
    transform_.setArg(3, in.sourceStride);
    transform_.setArg(4, in.sourceFirst);
    transform_.setArg(5, in.targetStride);
    transform_.setArg(6, in.targetFirst);
    transform_.setArg(7, in.kind);
    transform_.setArg(8, static_cast<cl_int>(in.inverse ? 1 : 0));
    opencl::Launch1D(q, transform_, in.count);
    q.enqueueReadBuffer(out, CL_TRUE, 0, target.size_bytes(), target.data());
  }

 private:
  template <typename T>
  cl::Buffer& Upload(int slot, std::span<const T> data) {
    cl::Buffer& buffer = buffers_[slot].Get(context_.ClContext(), data.size_bytes());
    if (!data.empty()) context_.Queue().enqueueWriteBuffer(buffer, CL_FALSE, 0, data.size_bytes(), data.data());
    return buffer;
  }

  const opencl::Context& context_;
  std::uint64_t minWork_;
  CpuBackend cpu_;
  cl::Kernel compare_, blockCompare_, gather_, transform_;
  DeviceBuffer buffers_[7];
};

}  // namespace

std::unique_ptr<Backend> MakeOpenCLBackend(const opencl::Context& context, std::uint64_t minWork) {
  return std::make_unique<OpenCLBackend>(context, minWork);
}

}  // namespace btf::compress
