// Interpolation weights of every query as a sparse matrix (queries x measured samples), so that
// resampling one texel is one product that reads each texel value a few times: I/O bound.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace btf::resample {

class SparseWeights {
 public:
  // Rows are added in query order. Zero weights are dropped; an empty row means value 0.
  void AddRow(std::span<const std::uint32_t> samples, std::span<const double> weights);
  std::size_t Rows() const { return rowStart_.size() - 1; }
  std::size_t Entries() const { return sample_.size(); }
  std::size_t Bytes() const;
  // out[q * channels + c] = sum_e weight[e] * texel[sample[e] * channels + c]; with clampNegative,
  // negative results (RBF overshoot; radiance cannot be negative) become 0.
  void Apply(const float* texel, std::uint32_t channels, bool clampNegative, float* out) const;
  std::span<const std::uint32_t> RowSamples(std::size_t row) const;
  std::span<const float> RowWeights(std::size_t row) const;

 private:
  std::vector<std::uint32_t> rowStart_{0};
  std::vector<std::uint32_t> sample_;
  std::vector<float> weight_;
};

}  // namespace btf::resample
