// Common base of interpolators whose result is a fixed weights matrix: Prepare computes it, and
// Resample is the sparse product per texel (spread over the configured threads).
#pragma once

#include "resample/interpolator.h"
#include "resample/sparse_weights.h"

namespace btf::resample {

class WeightedInterpolator : public Interpolator {
 public:
  explicit WeightedInterpolator(const InterpolatorConfig& config) : config_(config) {}
  void Resample(std::span<const float> texels, std::size_t count, std::span<float> out) override;
  const SparseWeights& Weights() const { return weights_; }

 protected:
  InterpolatorConfig config_;
  SparseWeights weights_;
  std::size_t samplesPerTexel_ = 0;  // references * channels
  std::size_t valuesPerTexel_ = 0;   // queries * channels
  std::uint32_t channels_ = 0;
};

}  // namespace btf::resample
