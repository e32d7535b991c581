// The rotating and mirroring modifiers in the Compressor (docs/compressor.md, "Modifiers"): the
// variants a node compares each candidate in, how the input side of a search holds them, and how
// a reconstruction applies a token's variant.
#pragma once

#include "btfcut/mlvq/pipeline_layout.h"
#include "btfcut/mlvq/symmetry.h"

#include <cstdint>
#include <span>
#include <vector>

namespace btf::compress {

// Every symmetry a node's modifiers allow (all rotations x plain/mirrored), variant 0 the
// identity. A candidate row Y in variant v is the block V_v(Y)[s] = Y[source[v][s]].
struct Variants {
  std::uint32_t count = 1;
  std::uint64_t samples = 0;
  std::vector<mlvq::Symmetry> symmetries;  // per variant
  std::vector<std::uint32_t> source;       // count x samples (empty for the identity alone)

  static Variants For(const mlvq::NodeLayout& node, const std::uint32_t (&counts)[mlvq::kDimensions]);
  // The variant index of a symmetry (rotation-major within plain, then mirrored).
  std::uint32_t IndexOf(mlvq::Symmetry symmetry) const;
  std::span<const std::uint32_t> Source(std::uint32_t variant) const {
    return std::span<const std::uint32_t>(source).subspan(std::uint64_t{variant} * samples, samples);
  }
};

// SSIM(X, V_v(Y)) = SSIM(X_v, Y) with X_v[source[v][s]] = X[s]: the compare units search the
// variants by comparing the input, scattered into each variant, with the stored rows as they are
// (no candidate is materialised V times, and the kernels stay unchanged). `blocks` holds
// `blockCount` blocks of `samples` x `valuesPerSample`; the result blockCount x count blocks,
// block b's variant v at b * count + v.
std::vector<float> ScatterIntoVariants(std::span<const float> blocks, std::size_t blockCount,
                                       std::uint32_t valuesPerSample, const Variants& variants);

// Applies variant `variant` to a reconstructed block in place: values at data[s * stride + c],
// c < channels, become those of sample source[variant][s].
void ApplyVariant(float* data, std::uint64_t stride, std::uint32_t channels, const Variants& variants,
                  std::uint32_t variant);

}  // namespace btf::compress
