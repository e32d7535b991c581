// The rotating and mirroring modifiers on the decode side: a token's symmetry, the sample map of a
// whole block (common/azimuth_symmetry.h per axis), and which grids make the maps exact.
#pragma once

#include "btfcut/mlvq/pipeline_layout.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::mlvq {

// The view azimuth turned by `rotation` steps after the reflection y -> -y when `mirror`
// (common/azimuth_symmetry.h gives the exact index maps).
struct Symmetry {
  std::uint32_t rotation = 0;
  bool mirror = false;
  bool Identity() const { return rotation == 0 && !mirror; }
  bool operator==(const Symmetry&) const = default;
};

// The symmetry a token of `node` carries (identity for nodes without modifiers).
Symmetry TokenSymmetry(const NodeLayout& node, std::span<const std::uint32_t> token);

// source[s]: the sample of the stored block (at `depth`, `counts` thetaV, phiV, alpha, beta) that
// sample s of the block a token with `symmetry` stands for takes. A permutation of 0..samples-1.
std::vector<std::uint32_t> SourceSamples(const std::uint32_t (&counts)[kDimensions], std::uint32_t depth,
                                         Symmetry symmetry);

// Rearranges one block in place: the values at data[s * stride + c], c < channels, become those of
// sample source[s] (source: a permutation from SourceSamples).
void ApplySourceSamples(float* data, std::uint64_t stride, std::uint32_t channels,
                        std::span<const std::uint32_t> source);

// Empty when the sampled coordinates make the modifiers of `node` exact: rotation needs view
// azimuths k 2 pi / n (k = 0..n-1), mirror view azimuths so (at depth 0) and alphas symmetric
// about 0. Otherwise the reason, naming the axis. Tolerance 1e-9 rad (the grids are computed).
std::string SymmetryGridProblem(const NodeLayout& node, const std::vector<double>& viewAzimuths,
                                const std::vector<double>& alphas);

}  // namespace btf::mlvq
