// Host side of rbf.cl: uploads the geometry once, specialises the program for k and the device's
// precision, and either reads back the weights (precomputed) or runs the per-texel kernel per batch.
#include "resample/rbf_opencl_interpolator.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "btfcut/opencl/launch.h"
#include "btfcut/opencl/program_cache.h"
#include "resample/rbf_cpu_interpolator.h"
#include "resampler/rbf_system.h"

#include <fmt/format.h>

namespace btf::resample {
namespace {

template <typename Real>
std::vector<Real> Flatten(std::span<const Feature> features) {
  std::vector<Real> flat(features.size() * kFeatureDim);
  for (std::size_t i = 0; i < features.size(); ++i)
    for (int d = 0; d < kFeatureDim; ++d) flat[i * kFeatureDim + d] = static_cast<Real>(features[i][d]);
  return flat;
}

template <typename T>
cl::Buffer Upload(const cl::Context& context, const std::vector<T>& values) {
  // OpenCL rejects zero-sized buffers; one element keeps every argument valid.
  std::vector<T> copy = values.empty() ? std::vector<T>(1) : values;
  return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, copy.size() * sizeof(T), copy.data());
}

}  // namespace

RbfOpenclInterpolator::RbfOpenclInterpolator(const InterpolatorConfig& config)
    : WeightedInterpolator(config), owned_(std::make_unique<opencl::Context>(config.device)), context_(owned_.get()) {
  doubles_ = context_->Info().doubles;
}

RbfOpenclInterpolator::RbfOpenclInterpolator(const InterpolatorConfig& config, opencl::Context& context)
    : WeightedInterpolator(config), context_(&context) {
  doubles_ = context_->Info().doubles;
}

RbfOpenclInterpolator::~RbfOpenclInterpolator() = default;

std::string RbfOpenclInterpolator::Describe() const {
  return fmt::format("rbf-opencl {} precision={}", DescribeRbf(config_), doubles_ ? "double" : "float");
}

void RbfOpenclInterpolator::SetGeometryArguments(cl::Kernel& kernel) {
  kernel.setArg(0, references_);
  kernel.setArg(1, queries_);
  kernel.setArg(2, neighbourBuffer_);
  kernel.setArg(3, zero_);
  kernel.setArg(4, static_cast<cl_uint>(queryCount_));
  kernel.setArg(5, static_cast<cl_uint>(neighbours_.k));
  if (doubles_) {
    kernel.setArg(6, static_cast<cl_double>(config_.rbf.epsilon));
  } else {
    kernel.setArg(6, static_cast<cl_float>(config_.rbf.epsilon));
  }
  kernel.setArg(7, static_cast<cl_int>(config_.rbf.adaptive ? 1 : 0));
  if (doubles_) {
    kernel.setArg(8, static_cast<cl_double>(config_.rbf.regularization));
  } else {
    kernel.setArg(8, static_cast<cl_float>(config_.rbf.regularization));
  }
  kernel.setArg(9, static_cast<cl_int>(config_.rbf.normalize ? 1 : 0));
}

void RbfOpenclInterpolator::Prepare(std::span<const Feature> references, const QuerySet& queries,
                                    std::uint32_t channels) {
  if (config_.k > BTF_RBF_MAX_K)
    throw Error(fmt::format("RBF: k = {} is above the maximum {}", config_.k, BTF_RBF_MAX_K));
  if (!doubles_ && log::FirstTime("resample.opencl.float"))
    log::Warn("rbf-opencl: the device has no double precision; RBF systems are solved in float");
  channels_ = channels;
  queryCount_ = queries.Size();
  referenceCount_ = references.size();
  samplesPerTexel_ = references.size() * channels;
  valuesPerTexel_ = queries.Size() * channels;
  neighbours_ = FindNeighbours(references, queries.features, config_.k, config_.threads);

  const cl::Context& clContext = context_->ClContext();
  if (doubles_) {
    references_ = Upload(clContext, Flatten<cl_double>(references));
    queries_ = Upload(clContext, Flatten<cl_double>(queries.features));
  } else {
    references_ = Upload(clContext, Flatten<cl_float>(references));
    queries_ = Upload(clContext, Flatten<cl_float>(queries.features));
  }
  neighbourBuffer_ = Upload(clContext, neighbours_.indices);
  zero_ = Upload(clContext, queries.zero);
  // Specialised per k (private arrays) and precision; the cache key includes the prelude.
  const std::string prelude = doubles_
                                  ? fmt::format(
                                        "#pragma OPENCL EXTENSION cl_khr_fp64 : enable\n#define BTF_RBF_REAL double\n"
                                        "#define BTF_RBF_MAX_K {}\n",
                                        neighbours_.k)
                                  : fmt::format(
                                        "#define BTF_RBF_REAL float\n#define BTF_RBF_MAX_K {}\n"
                                        "#define BTF_RBF_PIVOT_FLOOR ((BTF_RBF_REAL)1e-5f)\n",
                                        neighbours_.k);
  program_ = context_->Programs().Build("resampler/rbf.cl", prelude);
  if (config_.mode == WeightsMode::kPerTexel || queryCount_ == 0) return;

  const std::size_t k = neighbours_.k;
  cl::Buffer weightBuffer(clContext, CL_MEM_WRITE_ONLY, std::max<std::size_t>(1, queryCount_ * k) * sizeof(cl_float));
  cl::Buffer statusBuffer(clContext, CL_MEM_WRITE_ONLY, queryCount_ * sizeof(cl_int));
  cl::Kernel kernel = opencl::MakeKernel(program_, "RbfWeights");
  SetGeometryArguments(kernel);
  kernel.setArg(10, weightBuffer);
  kernel.setArg(11, statusBuffer);
  const cl::CommandQueue& queue = context_->Queue();
  opencl::Launch1D(queue, kernel, queryCount_);
  kernelWeights_.resize(queryCount_ * k);
  kernelStatus_.resize(queryCount_);
  queue.enqueueReadBuffer(weightBuffer, CL_TRUE, 0, kernelWeights_.size() * sizeof(cl_float), kernelWeights_.data());
  queue.enqueueReadBuffer(statusBuffer, CL_TRUE, 0, kernelStatus_.size() * sizeof(cl_int), kernelStatus_.data());

  weights_ = SparseWeights();
  std::vector<double> row(k);
  for (std::size_t q = 0; q < queryCount_; ++q) {
    if (kernelStatus_[q] >= 0) counts_.Add(static_cast<RbfStatus>(kernelStatus_[q]));
    for (std::size_t i = 0; i < k; ++i) row[i] = kernelWeights_[q * k + i];
    if (queries.zero[q]) {
      weights_.AddRow({}, {});
    } else {
      weights_.AddRow({neighbours_.Of(q), k}, row);
    }
  }
  counts_.Log("rbf-opencl");
}

void RbfOpenclInterpolator::Resample(std::span<const float> texels, std::size_t count, std::span<float> out) {
  if (config_.mode == WeightsMode::kPrecomputed) {
    WeightedInterpolator::Resample(texels, count, out);
    return;
  }
  BTF_CHECK(texels.size() >= count * samplesPerTexel_);
  BTF_CHECK(out.size() >= count * valuesPerTexel_);
  if (count == 0) return;
  const cl::Context& clContext = context_->ClContext();
  if (count > batchCapacity_) {
    texelBuffer_ = cl::Buffer(clContext, CL_MEM_READ_ONLY, count * samplesPerTexel_ * sizeof(float));
    outBuffer_ = cl::Buffer(clContext, CL_MEM_WRITE_ONLY, count * valuesPerTexel_ * sizeof(float));
    batchCapacity_ = count;
  }
  const cl::CommandQueue& queue = context_->Queue();
  queue.enqueueWriteBuffer(texelBuffer_, CL_FALSE, 0, count * samplesPerTexel_ * sizeof(float), texels.data());
  cl::Kernel kernel = opencl::MakeKernel(program_, "RbfResamplePerTexel");
  SetGeometryArguments(kernel);
  kernel.setArg(10, texelBuffer_);
  kernel.setArg(11, static_cast<cl_uint>(count));
  kernel.setArg(12, static_cast<cl_uint>(referenceCount_));
  kernel.setArg(13, static_cast<cl_uint>(channels_));
  kernel.setArg(14, static_cast<cl_int>(config_.clampNegative ? 1 : 0));
  kernel.setArg(15, outBuffer_);
  opencl::Launch1D(queue, kernel, count * queryCount_);
  queue.enqueueReadBuffer(outBuffer_, CL_TRUE, 0, count * valuesPerTexel_ * sizeof(float), out.data());
}

}  // namespace btf::resample
