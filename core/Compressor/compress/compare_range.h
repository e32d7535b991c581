// The SSIM range a compare unit uses at one node when its config says range="auto": derived from
// the colour transform in front of the node and the channels it compares (docs/compressor.md, "HDR").
#pragma once

#include "btfcut/mlvq/pipeline_layout.h"
#include "compress/compressor_config.h"

#include <cmath>
#include <cstdint>

namespace btf::compress {

// Stops of luminance the range spans on LogLuv's L (one stop is 1/256 of L), for nodes that
// compare L together with chroma (none of the bundled pipelines): 1 .. 8 stops measured alike.
inline constexpr double kLogLuvRangeStops = 8;
// The u'v' extent of the Rec.709 gamut (v' 0.158 .. 0.563): the range of LogLuv's chroma.
inline constexpr double kLogLuvChromaRange = 0.4;
// Luminance domain: the black level below which blocks count as flat (2^-24, the smallest half
// float the tempBTF holds); above it SSIM is a relative measure (constants negligible).
inline constexpr double kLinearLuminanceRange = 0x1p-24;

// The value CompareDomain::kSquareRoot compares of a linear one (the compare unit's input side in
// double, its candidates and the candidate index in float: one definition so that they agree).
template <typename T>
T SignedSquareRoot(T v) {
  return std::copysign(std::sqrt(std::abs(v)), v);
}

struct CompareRange {
  double range = 1.0;
  CompareDomain domain = CompareDomain::kStored;
  bool operator==(const CompareRange&) const = default;
};

// What `node` of a resolved `layout` compares: {1, stored} after YCbCr or identity and above the
// transform of an LDR input (the thesis' setting); above the LogLuv transform of an HDR input
// {1, square roots}; after LogLuv chroma {kLogLuvChromaRange, chroma offset}, L alone
// {kLinearLuminanceRange, luminance}, L with chroma {kLogLuvRangeStops / 256, stored}.
CompareRange AutoCompareRange(const mlvq::PipelineLayout& layout, std::uint32_t node);

}  // namespace btf::compress
