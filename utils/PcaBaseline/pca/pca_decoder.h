// The C++ decode path of a pcaBTF: the factors dequantized once, then random access by (texel,
// sample) or by continuous (x, y, view, light) queries through pca/pca_decode.h (the kernels' code).
#pragma once

#include "btfcut/formats/pca_btf.h"

#include <cstdint>
#include <span>
#include <vector>

namespace btf::pca {

// Floats per continuous query: x, y, view azimuth, view elevation, light azimuth, light elevation
// (the Evaluator's Query order and conventions, docs/coordinates.md).
inline constexpr std::size_t kQueryFloats = 6;

// Interpolation and wrap numbers of the Evaluator (BTF_INTERP_*, BTF_WRAP_*).
enum class Interpolation : int { kNearest = 0, kAngular4D = 1, kFull6D = 2 };
enum class Wrap : int { kTile = 0, kClamp = 1 };

class PcaDecoder {
 public:
  // `pca` as ReadPcaBtf returns it (validated).
  explicit PcaDecoder(const format::PcaBtf& pca);

  std::uint32_t Channels() const { return channels_; }
  std::uint64_t Samples() const { return samples_; }
  std::uint64_t Texels() const { return texels_; }
  std::uint32_t Width() const { return width_; }
  std::uint32_t Height() const { return height_; }
  std::uint32_t Transform() const { return transform_; }

  // out: texels.size() x Channels(). Throws UsageError for an index out of range.
  void DecodeSamples(std::span<const std::uint32_t> texels, std::span<const std::uint32_t> samples,
                     std::span<float> out) const;
  // One whole texel in the onionBTF's record order ([sample][channel]).
  void DecodeTexel(std::uint32_t texel, std::span<float> out) const;
  // queries: kQueryFloats each; out: queries x Channels(). Single-threaded; `threads` > 1 splits.
  void Evaluate(std::span<const float> queries, Interpolation interpolation, Wrap wrap, std::span<float> out,
                unsigned threads = 1) const;

  // The dequantized factors in pca_decode.h's layout (the OpenCL path uploads them as they are).
  const std::vector<float>& Mean() const { return mean_; }
  const std::vector<float>& Basis() const { return basis_; }
  const std::vector<float>& Coefficients() const { return coefficients_; }
  const std::vector<std::uint32_t>& Prefix() const { return prefix_; }
  const std::vector<float>& Limits() const { return limits_; }  // per channel: min, max
  const std::vector<float>& Axes() const { return axes_; }
  const std::uint32_t* AxisCounts() const { return counts_; }
  // Bytes of the dequantized factors in memory (and on the device).
  std::uint64_t FactorBytes() const;

 private:
  std::uint32_t channels_ = 0, width_ = 0, height_ = 0, transform_ = 0;
  std::uint64_t samples_ = 0, texels_ = 0;
  std::vector<float> mean_, basis_, coefficients_, axes_, limits_;
  std::vector<std::uint32_t> prefix_;
  std::uint32_t counts_[4] = {};
};

}  // namespace btf::pca
