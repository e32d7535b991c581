// The SSIM range a compare unit uses at one node when its config says range="auto": derived from
// the colour transform in front of the node and the channels it compares (docs/compressor.md, "HDR").
#pragma once

#include "btfcut/mlvq/pipeline_layout.h"

#include <cstdint>

namespace btf::compress {

// Stops of luminance the range spans on LogLuv's L (one stop is 1/256 of L), for nodes that
// compare L together with chroma (none of the bundled pipelines): 1 .. 8 stops measured alike.
inline constexpr double kLogLuvRangeStops = 8;
// The u'v' extent of the Rec.709 gamut (v' 0.158 .. 0.563): the range of LogLuv's chroma.
inline constexpr double kLogLuvChromaRange = 0.4;
// Linear-luminance mode: the black level below which blocks count as flat (2^-24, the smallest
// half float the tempBTF holds); above it SSIM is a relative measure (constants negligible).
inline constexpr double kLinearLuminanceRange = 0x1p-24;

struct CompareRange {
  double range = 1.0;
  // Compare exp2(256 L - 64), the luminance, instead of L; a scaling unit's coefficient stays 1.
  bool linearLuminance = false;
  bool operator==(const CompareRange&) const = default;
};

// What `node` of a resolved `layout` compares: {1, false} above any transform and after YCbCr
// or identity (the thesis' setting, LDR unchanged); after LogLuv chroma {kLogLuvChromaRange},
// L alone {kLinearLuminanceRange, linear}, L with chroma {kLogLuvRangeStops / 256}.
CompareRange AutoCompareRange(const mlvq::PipelineLayout& layout, std::uint32_t node);

}  // namespace btf::compress
