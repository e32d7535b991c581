// Nearest-neighbour interpolator: each query takes the value of the closest measured sample in the
// sample space (weight 1), the cheapest baseline of docs/accuracy-vs-time.md.
#pragma once

#include "resample/weighted_interpolator.h"

namespace btf::resample {

class NearestInterpolator : public WeightedInterpolator {
 public:
  using WeightedInterpolator::WeightedInterpolator;
  std::string Describe() const override;
  void Prepare(std::span<const Feature> references, const QuerySet& queries, std::uint32_t channels) override;
};

}  // namespace btf::resample
