// Random access into a factor-coded material (issue 11): continuous (x, y, view, light) queries
// with the Evaluator's conventions and interpolation modes, decoded straight from the integer
// codes of every channel (factor/coded_channel.h).
//
// The layout is made for the 4D query, whose cost is 16 angular corners times every component:
//   - one row per angular sample holds every channel's basis codes side by side (int16, or float
//     when a code does not fit), with the channel's 8-bit mean code as one more column, so the
//     16 corners read 16 short rows (3 cache lines at 88 columns) instead of one per channel;
//   - one row per texel holds the matching weights (scale_k * coefficient code, and the mean's
//     quantum), so a channel's value is offset + sum_j weight_j * (sum_corners w * row_j);
//   - every channel's columns are padded to a multiple of kLanes, so the blend over corners (16
//     columns at a time, the corners inner: the sums stay in registers) and the weighing run as
//     independent sums the compiler vectorises without fast-math;
//   - the square-root domain is not linear: there the 16 corners are decoded and blended as values
//     (16 weighings a texel), as the onionBTF's sampler blends them;
//   - queries go in batches: a batch's rows are prefetched before any of them is decoded, so the
//     misses of kBatch queries are in flight together instead of one query's at a time.
#pragma once

#include "btfcut/factor/coded_channel.h"
#include "btfcut/mlvq/reference_decoder.h"

#include <cstdint>
#include <span>
#include <vector>

namespace btf::factor {

// In place over one value per channel (three for the YCbCr domains): material -> coded, and back.
void ToColourDomain(ColourDomain domain, std::span<float> values);
void FromColourDomain(ColourDomain domain, std::span<float> values);

struct FactorAxes {
  std::uint32_t width = 0, height = 0;  // texels
  // thetaV, phiV, alpha, beta sample coordinates (radians), as the onionBTF's discretization.
  std::vector<float> axes[4];
};

class FactorDecoder {
 public:
  static constexpr std::uint32_t kLanes = 8;
  static constexpr std::size_t kBatch = 8;
  static constexpr std::size_t kQueryFloats = 6;  // x, y, view azimuth, view elevation, light azimuth, light elevation

  // Throws UsageError when the channels do not fit each other or the axes (texels, samples, one
  // channel per material channel, three for a YCbCr domain).
  FactorDecoder(std::span<const CodedChannel> channels, ColourDomain domain, FactorAxes axes);

  std::uint32_t Channels() const { return channels_; }
  std::uint32_t Columns() const { return columns_; }  // per row, padding included
  bool IntegerBasis() const { return !basis16_.empty(); }
  std::uint64_t Bytes() const;  // the decode layout in memory
  // The layout itself, for a device copy (the Evaluator's OpenCL path): the basis (samples x
  // Columns(), int16 when IntegerBasis() else float; the other is empty), the weights (texels x
  // Columns()), each channel's offset and first column (Channels() + 1 entries, the last = Columns()).
  std::span<const std::int16_t> Basis16() const { return basis16_; }
  std::span<const float> BasisFloat() const { return basisFloat_; }
  std::span<const float> Weights() const { return weights_; }
  std::span<const float> Offsets() const { return offsets_; }
  std::span<const std::uint32_t> FirstColumns() const { return first_; }
  ColourDomain Domain() const { return domain_; }

  // The material's value (every channel) at texel t and angular sample s, in [thetaV][phiV][alpha][beta] order.
  void DecodeSample(std::uint32_t texel, std::uint32_t sample, std::span<float> out) const;
  // Every sample of texel t, in the same order (out: samples x Channels(), the onionBTF's layout).
  void DecodeTexelSamples(std::uint32_t texel, std::span<float> out) const;
  // queries: kQueryFloats each (the Evaluator's Query); interpolation BTF_INTERP_*, wrap BTF_WRAP_*;
  // out: queries x Channels(). `threads` > 1 splits the queries.
  void Evaluate(std::span<const float> queries, int interpolation, int wrap, std::span<float> out,
                unsigned threads = 1) const;
  // The same from taps computed by the caller (the Evaluator's, which also serve Cartesian
  // queries); out: taps.size() x Channels(). One thread. UsageError for taps outside the grids.
  void EvaluateTaps(std::span<const mlvq::QueryTaps> taps, int interpolation, std::span<float> out) const;

 private:
  struct Corners;
  template <typename Code>
  void EvaluateRange(const Code* basis, const mlvq::QueryTaps* taps, std::size_t count, int interpolation,
                     float* out) const;
  void EvaluateTapsUnchecked(const mlvq::QueryTaps* taps, std::size_t count, int interpolation, float* out) const;
  mlvq::QueryTaps MakeTaps(const float* query, int interpolation, int wrap) const;
  void MakeCorners(const mlvq::QueryTaps& taps, int interpolation, Corners& corners) const;
  void DecodeTexel(const float* blend, std::uint32_t texel, float* out) const;
  void SampleRow(std::uint32_t sample, float* row) const;  // one basis row as floats
  // The Evaluator's bilinear lerp of four texels' values (x first, then y) into out.
  void Lerp(const float* texels, const float* weights, float* out) const;

  ColourDomain domain_;
  FactorAxes axes_;
  std::uint32_t channels_ = 0, columns_ = 0, texels_ = 0, samples_ = 0;
  std::uint32_t counts_[4] = {};
  std::vector<std::uint32_t> first_;   // per channel + 1: its first column (multiples of kLanes)
  std::vector<float> offsets_;         // per channel: the mean's minimum
  std::vector<std::int16_t> basis16_;  // samples x columns, when every code fits 16 bits
  std::vector<float> basisFloat_;      // otherwise
  std::vector<float> weights_;         // texels x columns
};

}  // namespace btf::factor
