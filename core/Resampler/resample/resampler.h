// The Resampler's driver (thesis 6.2.2): tempBTF -> interpolator -> onionBTF in texel batches that
// fit the memory budget, reading, resampling and writing overlapped. Main() is the executable.
#pragma once

#include "btfcut/cli/report.h"
#include "btfcut/config/config.h"
#include "btfcut/formats/temp_btf.h"
#include "resample/discretization.h"
#include "resample/interpolator.h"
#include "resample/query_set.h"

#include <cstdint>
#include <string>

namespace btf::resample {

struct ResamplerConfig {
  std::string input;
  std::string output;
  SampleType encoding = SampleType::kF32;  // kF32 or kF16
  std::uint32_t texelsPerBlock = 0;
  DiscretizationParams discretization;
  OutsidePolicy outside;
  InterpolatorConfig interpolator;
  std::uint64_t memoryBudget = 512ull << 20;
};

// <Resampler> of a config (data/configs/resample.xml documents every attribute).
ResamplerConfig ParseConfig(const config::Node& tool);

// How many texels one batch holds so that the buffers stay under the budget.
struct BatchPlan {
  std::uint64_t texels = 0;      // per batch
  std::uint64_t fixedBytes = 0;  // geometry and weights, independent of the batch
  std::uint64_t bytesPerTexel = 0;
  std::uint64_t PlannedBytes() const { return fixedBytes + texels * bytesPerTexel; }
};
// Throws btf::Error when not even one texel fits.
// deviceBytesPerTexel: what the interpolator itself holds per texel of a batch (the per-texel
// OpenCL kernel's buffers, which live in host memory on PoCL).
BatchPlan PlanBatches(std::uint64_t budget, const format::TempBtfHeader& input, std::uint64_t valuesPerTexel,
                      SampleType encoding, std::uint64_t fixedBytes, std::uint64_t texelCount,
                      std::uint64_t deviceBytesPerTexel = 0);

struct ResampleResult {
  std::uint64_t texels = 0;
  std::uint64_t bytesWritten = 0;  // onionBTF texel payload (values x bytes per value)
  double prepareSeconds = 0.0;     // kNN and weights
  double resampleSeconds = 0.0;    // the batch loop: read, interpolate, write
  std::uint64_t peakRssBytes = 0;
  BatchPlan plan;
};

ResampleResult RunResampler(const ResamplerConfig& config, cli::Report* report = nullptr);

int Main(int argc, char** argv);

}  // namespace btf::resample
