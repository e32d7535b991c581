// Sample maps and grid checks of the rotating and mirroring modifiers: one definition of the
// index maps (common/azimuth_symmetry.h) for the Compressor, the reference decoder and the checks.
#include "btfcut/mlvq/symmetry.h"

#include "common/azimuth_symmetry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btf::mlvq {

Symmetry TokenSymmetry(const NodeLayout& node, std::span<const std::uint32_t> token) {
  Symmetry s;
  if (node.rotate) s.rotation = token[node.RotationWord()];
  if (node.mirror) s.mirror = token[node.MirrorWord()] != 0;
  return s;
}

std::vector<std::uint32_t> SourceSamples(const std::uint32_t (&counts)[kDimensions], std::uint32_t depth,
                                         Symmetry symmetry) {
  // Per remaining dimension, the source index of each index; then the product map.
  std::vector<std::vector<std::uint32_t>> axis;
  for (std::uint32_t d = depth; d < kDimensions; ++d) {
    std::vector<std::uint32_t> map(counts[d]);
    for (std::uint32_t i = 0; i < counts[d]; ++i) {
      const unsigned mirror = symmetry.mirror ? 1u : 0u;
      map[i] = d == 0   ? shared::BtfAzimuthSource(i, counts[d], symmetry.rotation % counts[d], mirror)
               : d == 2 ? shared::BtfAlphaSource(i, counts[d], mirror)
                        : i;
    }
    axis.push_back(std::move(map));
  }
  std::vector<std::uint32_t> source{0};
  for (const auto& map : axis) {
    const auto n = static_cast<std::uint32_t>(map.size());
    std::vector<std::uint32_t> next;
    next.reserve(source.size() * n);
    for (std::uint32_t outer : source) {
      for (std::uint32_t i = 0; i < n; ++i) next.push_back(outer * n + map[i]);
    }
    source.swap(next);
  }
  return source;
}

void ApplySourceSamples(float* data, std::uint64_t stride, std::uint32_t channels,
                        std::span<const std::uint32_t> source) {
  std::vector<float> copy(source.size() * channels);
  for (std::uint64_t s = 0; s < source.size(); ++s) std::copy_n(data + s * stride, channels, &copy[s * channels]);
  for (std::uint64_t s = 0; s < source.size(); ++s) {
    std::copy_n(&copy[std::uint64_t{source[s]} * channels], channels, data + s * stride);
  }
}

std::string SymmetryGridProblem(const NodeLayout& node, const std::vector<double>& viewAzimuths,
                                const std::vector<double>& alphas) {
  constexpr double kTolerance = 1e-9;
  if (node.rotate || (node.mirror && node.depth == 0)) {
    const std::size_t n = viewAzimuths.size();
    for (std::size_t k = 0; k < n; ++k) {
      const double expected = 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
      if (std::abs(viewAzimuths[k] - expected) > kTolerance) {
        return fmt::format("{} needs view azimuths k * 360 / {} degrees, but sample {} is {} rad instead of {}",
                           node.rotate ? "rotate" : "mirror", n, k, viewAzimuths[k], expected);
      }
    }
  }
  if (node.mirror) {
    const std::size_t n = alphas.size();
    for (std::size_t j = 0; j < n; ++j) {
      if (std::abs(alphas[j] + alphas[n - 1 - j]) > kTolerance) {
        return fmt::format("mirror needs alphas symmetric about 0, but samples {} and {} are {} and {} rad", j,
                           n - 1 - j, alphas[j], alphas[n - 1 - j]);
      }
    }
  }
  return {};
}

}  // namespace btf::mlvq
