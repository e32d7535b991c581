// Reads the config, plans batches, prepares the interpolator on the geometry and streams texels:
// the next batch is read while the current one is resampled, and written while the next is read.
#include "resample/resampler.h"

#include "btfcut/cli/progress.h"
#include "btfcut/cli/tool.h"
#include "btfcut/errors.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/log.h"
#include "btfcut/opencl/options_from_config.h"
#include "btfcut/util/memory.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <numbers>
#include <thread>
#include <vector>

namespace btf::resample {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// The reader and the writer each hold about one block of the container (~4 MiB) besides our buffers.
constexpr std::uint64_t kContainerBytes = 16ull << 20;
// Batches above this give no more throughput, only coarser progress.
constexpr std::uint64_t kMaxBatchTexels = 4096;

OutsideTreatment ParseOutside(const config::Node& node, const char* attribute) {
  return node.GetEnum<OutsideTreatment>(attribute,
                                        {{"clamp", OutsideTreatment::kClamp},
                                         {"zero", OutsideTreatment::kZero},
                                         {"extrapolate", OutsideTreatment::kExtrapolate}},
                                        OutsideTreatment::kClamp);
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ResamplerConfig ParseConfig(const config::Node& tool) {
  ResamplerConfig config;
  const config::Node input = tool.RequiredChild("Input");
  config.input = input.Get<std::string>("file");
  const config::Node output = tool.RequiredChild("Output");
  config.output = output.Get<std::string>("file");
  config.encoding =
      output.GetEnum<SampleType>("encoding", {{"f32", SampleType::kF32}, {"f16", SampleType::kF16}}, SampleType::kF32);
  config.texelsPerBlock = output.GetInRange<unsigned>("texelsPerBlock", 0u, 1u << 24, 0u);

  if (const config::Node grid = tool.Child("Discretization")) {
    DiscretizationParams& d = config.discretization;
    d.viewAzimuths = grid.GetInRange<unsigned>("viewAzimuths", 1u, 4096u, d.viewAzimuths);
    d.viewElevations = grid.GetInRange<unsigned>("viewElevations", 1u, 4096u, d.viewElevations);
    d.alphas = grid.GetInRange<unsigned>("alphas", 1u, 4096u, d.alphas);
    d.betas = grid.GetInRange<unsigned>("betas", 1u, 4096u, d.betas);
    d.maxViewElevation = grid.GetInRange<double>("maxViewElevationDeg", 1e-3, 90.0, 90.0) * kDegree;
    d.maxAlpha = grid.GetInRange<double>("maxAlphaDeg", 1e-3, 90.0, 90.0) * kDegree;
    d.maxBeta = grid.GetInRange<double>("maxBetaDeg", 1e-3, 90.0, 90.0) * kDegree;
    if (d.maxViewElevation > geometry::kHalfPi) d.maxViewElevation = geometry::kHalfPi;  // 90 deg rounding
    if (d.maxAlpha > geometry::kHalfPi) d.maxAlpha = geometry::kHalfPi;
    if (d.maxBeta > geometry::kHalfPi) d.maxBeta = geometry::kHalfPi;
  }
  if (const config::Node outside = tool.Child("Outside")) {
    config.outside.view = ParseOutside(outside, "view");
    config.outside.light = ParseOutside(outside, "light");
  }

  InterpolatorConfig& ip = config.interpolator;
  const config::Node interp = tool.RequiredChild("Interpolator");
  ip.type = interp.GetEnum<InterpolatorType>("type", {{"nearest", InterpolatorType::kNearest},
                                                      {"rbf-cpu", InterpolatorType::kRbfCpu},
                                                      {"rbf-opencl", InterpolatorType::kRbfOpenCL}});
  ip.k = interp.GetInRange<unsigned>("k", 1u, 32u, 8u);
  ip.space.viewWeight = interp.GetInRange<double>("viewWeight", 1e-6, 1e6, 1.0);
  ip.space.lightWeight = interp.GetInRange<double>("lightWeight", 1e-6, 1e6, 1.0);
  ip.rbf.epsilon = interp.GetInRange<double>("epsilon", 1e-12, 1e12, 1.0);
  ip.rbf.adaptive = interp.GetEnum<bool>("shape", {{"adaptive", true}, {"fixed", false}}, true);
  ip.rbf.regularization = interp.GetInRange<double>("regularization", 0.0, 1.0, 1e-10);
  ip.rbf.normalize = interp.Get<bool>("normalize", true);
  ip.clampNegative = interp.Get<bool>("clampNegative", true);
  ip.mode = interp.GetEnum<WeightsMode>(
      "weights", {{"precomputed", WeightsMode::kPrecomputed}, {"per-texel", WeightsMode::kPerTexel}},
      WeightsMode::kPrecomputed);
  if (ip.type == InterpolatorType::kNearest) ip.k = 1;

  if (const config::Node memory = tool.Child("Memory")) {
    config.memoryBudget = memory.Get<config::ByteSize>("budget", config::ByteSize{config.memoryBudget}).bytes;
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const unsigned threads = memory.GetInRange<unsigned>("threads", 0u, 256u, 2u);
    ip.threads = threads == 0 ? hardware : threads;
  }
  ip.device = opencl::DeviceOptionsFromConfig(tool.Child("OpenCL"));
  return config;
}

BatchPlan PlanBatches(std::uint64_t budget, const format::TempBtfHeader& input, std::uint64_t valuesPerTexel,
                      SampleType encoding, std::uint64_t fixedBytes, std::uint64_t texelCount,
                      std::uint64_t deviceBytesPerTexel) {
  BatchPlan plan;
  plan.fixedBytes = fixedBytes + kContainerBytes;
  // Two batches in flight (one being resampled, one being read or written): linear input floats and
  // output floats twice, plus the reader's raw records and the writer's encoded records once each.
  plan.bytesPerTexel = 2 * input.SamplesPerTexel() * sizeof(float) + input.TexelBytes() +
                       2 * valuesPerTexel * sizeof(float) + valuesPerTexel * BytesPerSample(encoding) +
                       deviceBytesPerTexel;
  if (budget < plan.fixedBytes + plan.bytesPerTexel)
    throw Error(fmt::format("memory budget of {} bytes is too small: the geometry needs {} bytes and one texel {} more",
                            budget, plan.fixedBytes, plan.bytesPerTexel));
  plan.texels = std::min<std::uint64_t>(
      {(budget - plan.fixedBytes) / plan.bytesPerTexel, kMaxBatchTexels, std::max<std::uint64_t>(1, texelCount)});
  return plan;
}

ResampleResult RunResampler(const ResamplerConfig& config, cli::Report* report) {
  cli::Report scratchReport;
  cli::Report& figures = report ? *report : scratchReport;
  ResampleResult result;
  const auto prepareStart = std::chrono::steady_clock::now();

  format::TempBtfReader reader(config.input);
  const format::TempBtfHeader& in = reader.Header();
  if (in.views.empty() || in.lights.empty()) throw DataError(config.input, "views", "no measured directions");
  const format::OnionDiscretization grid = MakeDiscretization(config.discretization);
  const MeasuredRange range = MeasuredRange::Of(in);
  const QuerySet queries = MakeQueries(grid, range, config.outside, config.interpolator.space);
  const std::vector<Feature> references = MakeReferences(in, config.interpolator.space);
  if (queries.viewOutside > 0 || queries.lightOutside > 0)
    log::Info(
        "{} of {} grid points have a view above the highest measured elevation ({:.1f} deg), {} a light above "
        "{:.1f} deg: treated as view={}, light={}",
        queries.viewOutside, queries.Size(), range.maxViewElevation / kDegree, queries.lightOutside,
        range.maxLightElevation / kDegree, ToString(config.outside.view), ToString(config.outside.light));

  std::unique_ptr<Interpolator> interpolator = MakeInterpolator(config.interpolator);
  {
    auto phase = figures.Phase("prepare");
    interpolator->Prepare(references, queries, in.material.Channels());
  }
  result.prepareSeconds = Seconds(prepareStart);

  format::OnionBtfHeader header;
  header.material = in.material;
  header.encoding = SampleEncoding{config.encoding, Transfer::kLinear, 2.2f};
  header.discretization = grid;
  header.resampler = fmt::format("{}; outside view={} light={}", interpolator->Describe(),
                                 ToString(config.outside.view), ToString(config.outside.light));
  header.sourceViews = static_cast<std::uint32_t>(in.views.size());
  header.sourceLights = static_cast<std::uint32_t>(in.lights.size());
  header.texelsPerBlock = config.texelsPerBlock;
  const std::uint64_t texelCount = in.material.TexelCount();
  const std::uint64_t valuesPerTexel = header.ValuesPerTexel();
  const std::uint64_t fixedBytes = references.size() * sizeof(Feature) * 2 + queries.Size() * (sizeof(Feature) + 1) +
                                   queries.Size() * config.interpolator.k * 16;
  const bool deviceBatches =
      config.interpolator.type == InterpolatorType::kRbfOpenCL && config.interpolator.mode == WeightsMode::kPerTexel;
  const std::uint64_t deviceBytesPerTexel = deviceBatches ? (in.SamplesPerTexel() + valuesPerTexel) * sizeof(float) : 0;
  result.plan = PlanBatches(config.memoryBudget, in, valuesPerTexel, config.encoding, fixedBytes, texelCount,
                            deviceBytesPerTexel);
  log::Info(
      "resampling {} texels ({}x{}, {} channels) from {} samples to {} values per texel with {}, {} texels "
      "per batch",
      texelCount, in.material.width, in.material.height, in.material.Channels(), in.SamplesPerTexel(), valuesPerTexel,
      interpolator->Describe(), result.plan.texels);

  const auto resampleStart = std::chrono::steady_clock::now();
  format::OnionBtfWriter writer(config.output, header);
  const std::uint64_t batch = result.plan.texels;
  std::vector<float> inBuffers[2], outBuffers[2];
  for (int i = 0; i < 2; ++i) {
    inBuffers[i].resize(batch * in.SamplesPerTexel());
    outBuffers[i].resize(batch * valuesPerTexel);
  }
  cli::Progress progress("resampling", texelCount, "texels");
  auto readBatch = [&](std::uint64_t first, int slot) {
    const std::uint64_t count = std::min(batch, texelCount - first);
    reader.ReadLinear(first, count, {inBuffers[slot].data(), count * in.SamplesPerTexel()});
    // A NaN would spread through every RBF weight it meets; name it here, not as an onionBTF value.
    const std::vector<float>& values = inBuffers[slot];
    for (std::uint64_t i = 0; i < count * in.SamplesPerTexel(); ++i) {
      if (std::isfinite(values[i])) continue;
      const std::uint64_t texel = first + i / in.SamplesPerTexel(), sample = i % in.SamplesPerTexel();
      const std::uint64_t channels = in.material.Channels(), perView = in.lights.size() * channels;
      throw DataError(config.input, "samples",
                      fmt::format("texel {} (x {}, y {}), view {}, light {}, channel {} is {}: not a finite value",
                                  texel, texel % in.material.width, texel / in.material.width, sample / perView,
                                  sample % perView / channels, sample % channels, values[i]));
    }
  };
  std::future<void> reading, writing;
  if (texelCount > 0) reading = std::async(std::launch::async, readBatch, 0, 0);
  for (std::uint64_t first = 0, b = 0; first < texelCount; first += batch, ++b) {
    const int slot = static_cast<int>(b % 2);
    const std::uint64_t count = std::min(batch, texelCount - first);
    reading.get();
    if (first + batch < texelCount) reading = std::async(std::launch::async, readBatch, first + batch, 1 - slot);
    // The write of two batches ago used outBuffers[slot]; the previous write uses the other slot.
    interpolator->Resample({inBuffers[slot].data(), count * in.SamplesPerTexel()}, count,
                           {outBuffers[slot].data(), count * valuesPerTexel});
    if (writing.valid()) writing.get();
    writing = std::async(std::launch::async, [&, slot, count] {
      writer.AppendLinear({outBuffers[slot].data(), count * valuesPerTexel});
      progress.Advance(count);
    });
  }
  if (writing.valid()) writing.get();
  writer.Commit();
  progress.Finish();
  result.resampleSeconds = Seconds(resampleStart);
  interpolator->Counts().Log(ToString(config.interpolator.type));

  result.texels = texelCount;
  result.bytesWritten = texelCount * header.TexelBytes();
  result.peakRssBytes = util::PeakRssBytes();
  const double megabytes = static_cast<double>(result.bytesWritten) / 1e6;
  const double mbPerSecond = result.resampleSeconds > 0 ? megabytes / result.resampleSeconds : 0.0;
  const double texelsPerSecond =
      result.resampleSeconds > 0 ? static_cast<double>(texelCount) / result.resampleSeconds : 0.0;
  figures.AddPhaseSeconds("resample", result.resampleSeconds);
  figures.Set("interpolator", interpolator->Describe());
  figures.Set("output.bytes", result.bytesWritten);
  figures.Set("output.texels", texelCount);
  figures.Set("output.valuesPerTexel", valuesPerTexel);
  figures.Set("throughput.mbPerSecond", mbPerSecond);
  figures.Set("throughput.texelsPerSecond", texelsPerSecond);
  figures.Set("memory.budgetBytes", config.memoryBudget);
  figures.Set("memory.plannedBytes", result.plan.PlannedBytes());
  figures.Set("memory.batchTexels", result.plan.texels);
  figures.Set("memory.peakRssBytes", result.peakRssBytes);
  const RbfStatusCounts& counts = interpolator->Counts();
  figures.Set("rbf.solved", counts.solved.load());
  figures.Set("rbf.exact", counts.exact.load());
  figures.Set("rbf.regularized", counts.regularized.load());
  figures.Set("rbf.fallback", counts.fallback.load());
  figures.Set("queries.viewOutside", queries.viewOutside);
  figures.Set("queries.lightOutside", queries.lightOutside);
  log::Info("wrote {} ({:.1f} MB) in {:.2f} s: {:.1f} MB/s, {:.0f} texels/s, prepare {:.2f} s, peak memory {:.1f} MiB",
            config.output, megabytes, result.resampleSeconds, mbPerSecond, texelsPerSecond, result.prepareSeconds,
            static_cast<double>(result.peakRssBytes) / 1048576.0);
  return result;
}

int Main(int argc, char** argv) {
  cli::Tool tool(cli::ToolSpec{
      .name = "resampler",
      .summary = "Resamples a tempBTF into the Onion-Slices parameterization (onionBTF).",
      .arguments = "IN.tempBTF OUT.onionBTF",
      .configElement = "Resampler",
      .usesOpenCL = true,
  });
  return tool.Run(argc, argv, [](cli::RunContext& context) {
    ResamplerConfig config = ParseConfig(context.ToolConfig());
    config.interpolator.device =
        opencl::ApplyDeviceOverrides(config.interpolator.device, context.Options().platform, context.Options().device);
    context.FinishConfig();
    io::CheckOutputCreatable(config.output);  // a read-only output folder fails before the resampling
    RunResampler(config, &context.GetReport());
  });
}

}  // namespace btf::resample
