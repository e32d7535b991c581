// Gaussian-RBF interpolator on the CPU (thesis 6.2.2): k nearest samples per query, Cholesky of
// the regularized Gram matrix. Precomputed weights by default; per-texel solving for comparison.
#pragma once

#include "resample/knn.h"
#include "resample/weighted_interpolator.h"

namespace btf::resample {

class RbfCpuInterpolator : public WeightedInterpolator {
 public:
  using WeightedInterpolator::WeightedInterpolator;
  std::string Describe() const override;
  void Prepare(std::span<const Feature> references, const QuerySet& queries, std::uint32_t channels) override;
  void Resample(std::span<const float> texels, std::size_t count, std::span<float> out) override;

 private:
  std::vector<Feature> references_;
  std::vector<Feature> queries_;
  std::vector<std::uint8_t> zero_;
  Neighbours neighbours_;
};

// "k=8 eps=1 adaptive reg=1e-10 normalize=1 viewWeight=1 lightWeight=1 mode=precomputed".
std::string DescribeRbf(const InterpolatorConfig& config);

}  // namespace btf::resample
