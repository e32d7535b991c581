// Device side: buffers sized from the validated model only, programs named after the file and
// mode so that a failed build says which generated program it was (and where it was written).
#include "opencl_path.h"

#include "query_coords.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "btfcut/opencl/cl_error.h"
#include "btfcut/opencl/launch.h"
#include "btfcut/opencl/program_cache.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace btf::eval {

namespace {

const char* ModeName(int interpolation) {
  return interpolation == BTF_INTERP_NEAREST ? "nearest" : interpolation == BTF_INTERP_ANGULAR ? "4d" : "6d";
}

opencl::DeviceOptions DeviceOptionsOf(const Options& options) {
  opencl::DeviceOptions d;
  d.platform = options.platform;
  d.device = options.device;
  d.profiling = true;  // kernel timings for the benchmark
  d.origin = "btf::eval::Options";
  return d;
}

std::string WriteSource(const std::string& folder, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(folder);
  const std::string path = (std::filesystem::path(folder) / (name + ".cl")).string();
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw IoError(path, "cannot write the generated OpenCL program");
  return path;
}

std::string SafeName(std::string name) {
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
  }
  return name;
}

}  // namespace

OpenClPath::OpenClPath(const Model& model, const Options& options)
    : model_(model), options_(options), context_(DeviceOptionsOf(options)) {
  if (options_.dumpDirectory.empty()) {
    if (const char* dir = std::getenv("BTFCUT_EVALUATOR_DUMP_DIR")) options_.dumpDirectory = dir;
  }
  try {
    books_.resize(model.books.size());
    for (std::size_t i = 0; i < model.books.size(); ++i) {
      if (!mlvq::HasCodebook(model.code.pipeline.nodes[i].type)) continue;
      const auto& words = model.books[i].words;
      // A zero-sized buffer is invalid in OpenCL; an empty codebook is never indexed.
      const std::size_t bytes = std::max<std::size_t>(words.size(), 1) * sizeof(std::uint32_t);
      books_[i] = cl::Buffer(context_.ClContext(), CL_MEM_READ_ONLY, bytes);
      if (!words.empty()) {
        context_.Queue().enqueueWriteBuffer(books_[i], CL_TRUE, 0, words.size() * sizeof(std::uint32_t), words.data());
      }
    }
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "uploading the codebooks of " + model.path);
  }
}

OpenClPath::Variant& OpenClPath::Get(int interpolation) {
  auto found = variants_.find(interpolation);
  if (found != variants_.end()) return found->second;
  Variant v;
  v.generated = GenerateProgram(model_, interpolation, QueriesPerItem());
  const std::string name = SafeName(model_.code.material.name.empty() ? "material" : model_.code.material.name) + "-" +
                           ModeName(interpolation);
  if (!options_.dumpDirectory.empty()) {
    const std::string path = WriteSource(options_.dumpDirectory, name, v.generated.source);
    log::Info("evaluator: generated program written to {}", path);
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    v.program = context_.Programs().BuildSource("evaluator:" + model_.path + ":" + ModeName(interpolation),
                                                v.generated.source, options_.extraBuildOptions);
  } catch (const btf::Error& e) {
    // The build log alone rarely suffices: keep the program it refers to.
    std::string where;
    try {
      const std::filesystem::path folder = options_.dumpDirectory.empty()
                                               ? std::filesystem::temp_directory_path() / "btfcut-evaluator"
                                               : std::filesystem::path(options_.dumpDirectory);
      where = WriteSource(folder.string(), name + "-failed", v.generated.source);
    } catch (const std::exception&) {
      where = "(could not be written)";
    }
    log::Error("{}\ngenerated program: {}", e.what(), where);
    throw OpenCLError("clBuildProgram", -11, fmt::format("{}\ngenerated program: {}", e.what(), where));
  }
  buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  v.buffer = opencl::MakeKernel(v.program, "EvaluateBuffer");
  v.cartesian = opencl::MakeKernel(v.program, "EvaluateBufferCartesian");
  v.image = opencl::MakeKernel(v.program, "EvaluateImage");
  return variants_.emplace(interpolation, std::move(v)).first->second;
}

std::uint32_t OpenClPath::QueriesPerItem() const {
  if (options_.openclQueriesPerWorkItem != 0) return options_.openclQueriesPerWorkItem;
  const bool cpu = (context_.Device().getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU) != 0;
  return cpu ? kCpuQueriesPerWorkItem : 1u;
}

void OpenClPath::SetCodebookArgs(const Variant& v, cl::Kernel& kernel) {
  cl_uint arg = 0;
  for (std::uint32_t node : v.generated.bufferNodes) kernel.setArg(arg++, books_[node]);
}

void OpenClPath::Evaluate(const float* records, std::size_t count, bool cartesian, int interpolation, int wrap,
                          float* out) {
  std::lock_guard lock(mutex_);
  if (count == 0) return;
  Variant& v = Get(interpolation);
  const std::size_t stride = RecordFloats(cartesian);
  const std::size_t inBytes = count * stride * sizeof(float);
  const std::size_t outBytes = count * model_.channels * sizeof(float);
  try {
    const cl::Buffer& queries = queries_.AtLeast(context_.ClContext(), inBytes);
    const cl::Buffer& results = results_.AtLeast(context_.ClContext(), outBytes);
    const auto& queue = context_.Queue();
    queue.enqueueWriteBuffer(queries, CL_FALSE, 0, inBytes, records);
    cl::Kernel& kernel = cartesian ? v.cartesian : v.buffer;
    SetCodebookArgs(v, kernel);
    cl_uint arg = static_cast<cl_uint>(v.generated.bufferNodes.size());
    kernel.setArg(arg++, queries);
    kernel.setArg(arg++, static_cast<cl_uint>(count));
    kernel.setArg(arg++, static_cast<cl_int>(wrap));
    kernel.setArg(arg++, results);
    const std::size_t perItem = v.generated.queriesPerItem;
    cl::Event done = opencl::Launch1D(queue, kernel, (count + perItem - 1) / perItem);
    // The kernels write channel-major (see evaluate_btf.cl): interleave on the host, a few
    // percent of the kernel time, against a kernel that vectorises only with that layout.
    planar_.resize(count * model_.channels);
    queue.enqueueReadBuffer(results, CL_TRUE, 0, outBytes, planar_.data());
    const std::size_t channels = model_.channels;
    for (std::size_t k = 0; k < channels; ++k) {
      const float* from = planar_.data() + k * count;
      for (std::size_t i = 0; i < count; ++i) out[i * channels + k] = from[i];
    }
    lastKernelSeconds_ = 1e-9 * static_cast<double>(done.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                                    done.getProfilingInfo<CL_PROFILING_COMMAND_START>());
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "evaluating " + model_.path);
  }
}

void OpenClPath::EvaluateImage(std::uint32_t width, std::uint32_t height, const float* a, const float* b,
                               int interpolation, int wrap, float* out) {
  std::lock_guard lock(mutex_);
  if (width == 0 || height == 0) return;
  Variant& v = Get(interpolation);
  try {
    const cl::ImageFormat format(CL_RGBA, CL_FLOAT);
    cl::Image2D imageA(context_.ClContext(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, format, width, height, 0,
                       const_cast<float*>(a));
    cl::Image2D imageB(context_.ClContext(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, format, width, height, 0,
                       const_cast<float*>(b));
    cl::Image2D result(context_.ClContext(), CL_MEM_WRITE_ONLY, format, width, height);
    SetCodebookArgs(v, v.image);
    cl_uint arg = static_cast<cl_uint>(v.generated.bufferNodes.size());
    v.image.setArg(arg++, imageA);
    v.image.setArg(arg++, imageB);
    v.image.setArg(arg++, result);
    v.image.setArg(arg++, static_cast<cl_int>(wrap));
    const std::size_t local = 8;
    const auto& queue = context_.Queue();
    queue.enqueueNDRangeKernel(
        v.image, cl::NullRange,
        cl::NDRange(
            opencl::RoundUpToMultiple((width + v.generated.queriesPerItem - 1) / v.generated.queriesPerItem, local),
            opencl::RoundUpToMultiple(height, local)),
        cl::NDRange(local, local));
    cl::array<cl::size_type, 3> origin = {0, 0, 0};
    cl::array<cl::size_type, 3> region = {width, height, 1};
    queue.enqueueReadImage(result, CL_TRUE, origin, region, 0, 0, out);
  } catch (const cl::Error& e) {
    opencl::ThrowOpenCLError(e, "evaluating images of " + model_.path);
  }
}

}  // namespace btf::eval
