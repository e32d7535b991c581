// The interpolator factory and the names the config and the onionBTF provenance use.
// Adding an interpolator means one class and one line here.
#include "resample/interpolator.h"

#include "resample/nearest_interpolator.h"
#include "resample/rbf_cpu_interpolator.h"
#include "resample/rbf_opencl_interpolator.h"

namespace btf::resample {

std::unique_ptr<Interpolator> MakeInterpolator(const InterpolatorConfig& config) {
  switch (config.type) {
    case InterpolatorType::kNearest:
      return std::make_unique<NearestInterpolator>(config);
    case InterpolatorType::kRbfCpu:
      return std::make_unique<RbfCpuInterpolator>(config);
    case InterpolatorType::kRbfOpenCL:
      return std::make_unique<RbfOpenclInterpolator>(config);
  }
  return nullptr;
}

const char* ToString(InterpolatorType type) {
  switch (type) {
    case InterpolatorType::kNearest:
      return "nearest";
    case InterpolatorType::kRbfCpu:
      return "rbf-cpu";
    case InterpolatorType::kRbfOpenCL:
      return "rbf-opencl";
  }
  return "?";
}

const char* ToString(WeightsMode mode) { return mode == WeightsMode::kPrecomputed ? "precomputed" : "per-texel"; }

}  // namespace btf::resample
