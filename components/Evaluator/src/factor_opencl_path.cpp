// Device side of a factor-coded material: buffers from the validated decoder layout only.
#include "factor_opencl_path.h"

#include "query_coords.h"

#include "btfcut/errors.h"
#include "btfcut/opencl/cl_error.h"
#include "btfcut/opencl/launch.h"
#include "btfcut/opencl/program_cache.h"
#include "btfcut/opencl/source_loader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>

namespace btf::eval {
namespace {

template <typename T>
cl::Buffer Upload(const opencl::Context& context, std::span<const T> data) {
  // A zero-sized buffer is invalid in OpenCL: one element at least (never read beyond the data).
  const std::size_t bytes = std::max<std::size_t>(data.size(), 1) * sizeof(T);
  cl::Buffer buffer(context.ClContext(), CL_MEM_READ_ONLY, bytes);
  if (!data.empty()) context.Queue().enqueueWriteBuffer(buffer, CL_TRUE, 0, data.size() * sizeof(T), data.data());
  return buffer;
}

}  // namespace

std::string FactorProgramSource(const Model& model) {
  const factor::FactorDecoder& d = *model.factor;
  std::string prelude = fmt::format(
      "/* {}: factor-coded, {} channels, {} columns */\n#define BTF_FACTOR_CHANNELS {}u\n#define BTF_FACTOR_COLUMNS "
      "{}u\n#define BTF_FACTOR_FIRST {}u\n#define BTF_FACTOR_DOMAIN {}\n#define BTF_FACTOR_CODE {}\n",
      model.code.material.name, d.Channels(), d.Columns(), d.Channels(), d.Columns(),
      fmt::join(d.FirstColumns(), "u, "), static_cast<int>(d.Domain()), d.IntegerBasis() ? "short" : "float");
  return prelude + opencl::LoadSource("evaluator/factor_decode.cl");
}

FactorOpenClPath::FactorOpenClPath(const Model& model, const Options& options)
    : model_(model), context_([&] {
        opencl::DeviceOptions d;
        d.platform = options.platform;
        d.device = options.device;
        d.profiling = true;
        d.origin = "btf::eval::Options";
        return d;
      }()) {
  const factor::FactorDecoder& d = *model.factor;
  try {
    basis_ = d.IntegerBasis() ? Upload(context_, d.Basis16()) : Upload(context_, d.BasisFloat());
    weights_ = Upload(context_, d.Weights());
    offsets_ = Upload(context_, d.Offsets());
    std::vector<float> axes;
    for (const auto& axis : model.axes) axes.insert(axes.end(), axis.begin(), axis.end());
    axes_ = Upload(context_, std::span<const float>(axes));
    const auto start = std::chrono::steady_clock::now();
    program_ = context_.Programs().BuildSource("evaluator:" + model.path + ":factor", FactorProgramSource(model),
                                               options.extraBuildOptions);
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spherical_ = opencl::MakeKernel(program_, "FactorEvaluate");
    cartesian_ = opencl::MakeKernel(program_, "FactorEvaluateCartesian");
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "uploading the factor code of " + model.path);
  }
}

void FactorOpenClPath::Evaluate(const float* records, std::size_t count, bool cartesian, int interpolation, int wrap,
                                float* out) {
  std::lock_guard lock(mutex_);
  if (count == 0) return;
  const std::size_t inBytes = count * RecordFloats(cartesian) * sizeof(float);
  const std::size_t outBytes = count * model_.channels * sizeof(float);
  try {
    const cl::Buffer& queries = queries_.AtLeast(context_.ClContext(), inBytes);
    const cl::Buffer& results = results_.AtLeast(context_.ClContext(), outBytes);
    const auto& queue = context_.Queue();
    queue.enqueueWriteBuffer(queries, CL_FALSE, 0, inBytes, records);
    cl::Kernel& kernel = cartesian ? cartesian_ : spherical_;
    cl_uint arg = 0;
    kernel.setArg(arg++, basis_);
    kernel.setArg(arg++, weights_);
    kernel.setArg(arg++, offsets_);
    kernel.setArg(arg++, axes_);
    kernel.setArg(arg++, cl_uint4{{model_.counts[0], model_.counts[1], model_.counts[2], model_.counts[3]}});
    kernel.setArg(arg++, cl_float4{{model_.inverseSteps[0], model_.inverseSteps[1], model_.inverseSteps[2],
                                    model_.inverseSteps[3]}});
    kernel.setArg(arg++, static_cast<cl_uint>(model_.width));
    kernel.setArg(arg++, static_cast<cl_uint>(model_.height));
    kernel.setArg(arg++, queries);
    kernel.setArg(arg++, static_cast<cl_uint>(count));
    kernel.setArg(arg++, static_cast<cl_int>(interpolation));
    kernel.setArg(arg++, static_cast<cl_int>(wrap));
    kernel.setArg(arg++, results);
    cl::Event done = opencl::Launch1D(queue, kernel, count);
    queue.enqueueReadBuffer(results, CL_TRUE, 0, outBytes, out);
    lastKernelSeconds_ = 1e-9 * static_cast<double>(done.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                                    done.getProfilingInfo<CL_PROFILING_COMMAND_START>());
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "evaluating " + model_.path);
  }
}

}  // namespace btf::eval
