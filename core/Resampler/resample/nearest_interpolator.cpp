// Nearest neighbour as a weights matrix with one entry per row, so it shares the product (and its
// speed) with the RBF interpolators.
#include "resample/nearest_interpolator.h"

#include "resample/knn.h"

#include <fmt/format.h>

namespace btf::resample {

std::string NearestInterpolator::Describe() const {
  return fmt::format("nearest viewWeight={} lightWeight={}", config_.space.viewWeight, config_.space.lightWeight);
}

void NearestInterpolator::Prepare(std::span<const Feature> references, const QuerySet& queries,
                                  std::uint32_t channels) {
  channels_ = channels;
  samplesPerTexel_ = references.size() * channels;
  valuesPerTexel_ = queries.Size() * channels;
  const Neighbours neighbours = FindNeighbours(references, queries.features, 1, config_.threads);
  weights_ = SparseWeights();
  const double one = 1.0;
  for (std::size_t q = 0; q < queries.Size(); ++q) {
    if (queries.zero[q]) {
      weights_.AddRow({}, {});
    } else {
      weights_.AddRow({neighbours.Of(q), 1}, {&one, 1});
    }
  }
}

}  // namespace btf::resample
