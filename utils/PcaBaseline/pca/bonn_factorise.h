// The baseline's truncated SVD as Bonn DFMF factors: one channel's BTF matrix without centring
// (what btflib's DFMF stores), and a whole texel-major tensor per channel. Shared by the
// Synthesizer's Bonn writer and btfexport, so both write the factors the same way.
#pragma once

#include "btfcut/factor/truncated_svd.h"

#include "btfcut/formats/bonn_dfmf.h"

#include <cstdint>
#include <functional>
#include <span>

namespace btf::pca {

struct BonnFactorOptions {
  std::uint32_t components = 0;  // 0 = full rank: lossless but for the scalars' rounding
  std::uint8_t scalarBytes = 2;  // 2 (half, as btflib writes), 4 or 8
  bool directionsInU = true;     // which factor holds the directions (btflib reads both)
};

// `requested` components of a rows x cols matrix, 0 = its rank min(rows, cols); throws btf::Error
// when more than the rank are asked for.
std::uint32_t ComponentsWithin(std::uint32_t requested, std::size_t rows, std::size_t cols);

// `x` (rows: texels, or (texel, channel) pairs) ~ (x V) V^T, V = the right singular vectors over
// the columns (directions, or (direction, channel) pairs): the direction factor is V, the texel
// factor x V (= U S).
format::bonn::DfmfChannel FactoriseBtfMatrix(const factor::RowMatrix& x, const BonnFactorOptions& options);

// A DFMF file of `header` (colour model RGB; the caller may set another with its mean and matrix)
// from `tensor`, texel-major (y * width + x), then direction (view * lights + light), channel:
// one factorisation per channel. `onChannel` is called after each channel (progress).
format::bonn::DfmfFile FactoriseDfmf(const format::bonn::CommonHeader& header, std::span<const float> tensor,
                                     const BonnFactorOptions& options, const std::function<void()>& onChannel = {});

}  // namespace btf::pca
