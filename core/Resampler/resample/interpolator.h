// The one interface of the Resampler's interpolators (nearest neighbour, RBF on the CPU, RBF in
// OpenCL): prepared once for the geometry, then asked for batches of texels.
#pragma once

#include "btfcut/opencl/device_options.h"
#include "resample/query_set.h"
#include "resample/rbf_solver.h"
#include "resample/sample_space.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace btf::resample {

enum class InterpolatorType { kNearest, kRbfCpu, kRbfOpenCL };
// precomputed: solve each query's system once, then a sparse weights x texel product per texel.
// perTexel: solve every system again for every texel, as thesis 6.2.2 describes (for comparison).
enum class WeightsMode { kPrecomputed, kPerTexel };

struct InterpolatorConfig {
  InterpolatorType type = InterpolatorType::kRbfCpu;
  std::size_t k = 8;  // neighbours per query (nearest neighbour: always 1)
  SampleSpace space;
  RbfParams rbf;
  WeightsMode mode = WeightsMode::kPrecomputed;
  bool clampNegative = true;  // RBF overshoot below 0 becomes 0
  unsigned threads = 2;
  opencl::DeviceOptions device;  // kRbfOpenCL only
};

class Interpolator {
 public:
  virtual ~Interpolator() = default;
  // Provenance for the onionBTF header, e.g. "rbf-cpu k=8 eps=1 adaptive ...".
  virtual std::string Describe() const = 0;
  // Geometry only: references (index = view * lights + light) and queries. Called once.
  virtual void Prepare(std::span<const Feature> references, const QuerySet& queries, std::uint32_t channels) = 0;
  // texels: count records of references * channels floats ([view][light][channel]);
  // out: count records of queries * channels floats ([query][channel]).
  virtual void Resample(std::span<const float> texels, std::size_t count, std::span<float> out) = 0;
  // Counts of the RBF systems solved so far (zero for nearest neighbour).
  virtual const RbfStatusCounts& Counts() const { return counts_; }

 protected:
  RbfStatusCounts counts_;
};

std::unique_ptr<Interpolator> MakeInterpolator(const InterpolatorConfig& config);
const char* ToString(InterpolatorType type);
const char* ToString(WeightsMode mode);

}  // namespace btf::resample
