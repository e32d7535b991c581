// The texel product: the hot loop of the precomputed path. The channel count of RGB gets its own
// loop so that the compiler keeps the three sums in registers.
#include "resample/sparse_weights.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <limits>

namespace btf::resample {

void SparseWeights::AddRow(std::span<const std::uint32_t> samples, std::span<const double> weights) {
  BTF_CHECK_EQ(samples.size(), weights.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const float w = static_cast<float>(weights[i]);
    if (w == 0.0f) continue;
    sample_.push_back(samples[i]);
    weight_.push_back(w);
  }
  rowStart_.push_back(static_cast<std::uint32_t>(sample_.size()));
}

std::size_t SparseWeights::Bytes() const {
  return rowStart_.size() * sizeof(std::uint32_t) + sample_.size() * (sizeof(std::uint32_t) + sizeof(float));
}

std::span<const std::uint32_t> SparseWeights::RowSamples(std::size_t row) const {
  return {sample_.data() + rowStart_[row], sample_.data() + rowStart_[row + 1]};
}
std::span<const float> SparseWeights::RowWeights(std::size_t row) const {
  return {weight_.data() + rowStart_[row], weight_.data() + rowStart_[row + 1]};
}

void SparseWeights::Apply(const float* texel, std::uint32_t channels, bool clampNegative, float* out) const {
  const std::size_t rows = Rows();
  const float floor = clampNegative ? 0.0f : -std::numeric_limits<float>::infinity();
  if (channels == 3) {
    for (std::size_t q = 0; q < rows; ++q) {
      float r = 0.0f, g = 0.0f, b = 0.0f;
      for (std::uint32_t e = rowStart_[q]; e < rowStart_[q + 1]; ++e) {
        const float* value = texel + std::size_t{sample_[e]} * 3;
        const float w = weight_[e];
        r += w * value[0];
        g += w * value[1];
        b += w * value[2];
      }
      out[q * 3 + 0] = std::max(r, floor);
      out[q * 3 + 1] = std::max(g, floor);
      out[q * 3 + 2] = std::max(b, floor);
    }
    return;
  }
  for (std::size_t q = 0; q < rows; ++q) {
    float* result = out + q * channels;
    std::fill_n(result, channels, 0.0f);
    for (std::uint32_t e = rowStart_[q]; e < rowStart_[q + 1]; ++e) {
      const float* value = texel + std::size_t{sample_[e]} * channels;
      const float w = weight_[e];
      for (std::uint32_t c = 0; c < channels; ++c) result[c] += w * value[c];
    }
    for (std::uint32_t c = 0; c < channels; ++c) result[c] = std::max(result[c], floor);
  }
}

}  // namespace btf::resample
