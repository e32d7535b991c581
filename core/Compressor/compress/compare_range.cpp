// range="auto": SSIM's constants C = (k L)^2 must match the span of the values compared, which
// the transform in front of the node decides (1 for RGB and YCbCr of LDR data: the thesis' setting).
#include "compress/compare_range.h"

#include "common/color_transforms.h"

namespace btf::compress {

CompareRange AutoCompareRange(const mlvq::PipelineLayout& layout, std::uint32_t node) {
  const mlvq::NodeLayout& n = layout.nodes.at(node);
  std::uint32_t transform = BTF_TRANSFORM_IDENTITY;
  bool hdr = false;  // the input goes through LogLuv
  for (const mlvq::NodeLayout& t : layout.nodes) {
    if (t.type != mlvq::NodeType::kTransform) continue;
    if (n.plane != 0 && t.outputPlane == n.plane) transform = t.transform;
    hdr = hdr || t.transform == BTF_TRANSFORM_LOGLUV;
  }
  // Plane 0 of an HDR input (the levels above its LogLuv transform: linear RGB spanning decades).
  // Compared as stored, a block is judged by its peaks: texels whose darker directions differ
  // pass 0.97, and the renders (tone-mapped) are grainy. On square roots (a gamma-2 tone curve
  // that keeps a physical zero, so SSIM's luminance term still compares ratios, and commutes with
  // scaling: f on roots is f^2 in linear) the dark samples count as the images count them.
  // Measured on slate_hdr at 64 x 64 (docs/accuracy-vs-time.md, "HDR: the upper levels on square
  // roots"): +0.45 .. +2.5 dB rendered at the same thresholds (-4 .. +21 % bytes), which turns
  // the PCA's lead at equal bytes into MLVQ's (+0.75 dB at 1:345, +2.7 dB at 1:118). On LDR
  // stone_rough it cost 48 % more bytes for +0.3 dB, so LDR inputs keep the stored values.
  if (n.plane == 0) return hdr ? CompareRange{1.0, CompareDomain::kSquareRoot} : CompareRange{};
  // Identity and YCbCr: values of order 1, unchanged from the thesis. YCbCr's chroma compared as
  // its offset from grey (as u'v' below) was measured and does not pay: stone_rough at the
  // default, range 1: 322,692 B, 39.54 dB against 324,413 B, 39.41 dB; range 0.25: 413,952 B,
  // 39.55 dB (docs/accuracy-vs-time.md).
  if (transform != BTF_TRANSFORM_LOGLUV) return {};
  // Chroma only. The same luminance term cannot see offsets from a mean far from 0 (u' ~ 0.2,
  // v' ~ 0.47: 0.97 allowed about 0.05 in u'v', ten times a visible step), so chroma is compared
  // as its offset from the white point, where 0 is neutral (measured on the synthetic HDR test
  // onion: relative RMSE 0.17 -> 0.02; docs/compressor.md, "HDR"). Its span: the gamut's.
  if (n.channelFirst >= 1) return {kLogLuvChromaRange, CompareDomain::kChromaOffset};
  // L = (log2 Y + 64) / 256 has an arbitrary zero (Y = 2^-64), so SSIM's luminance term
  // (2 mu_x mu_y + C1) / (mu_x^2 + mu_y^2 + C1), which assumes a physical zero, cannot see mean
  // offsets on L: at mu = 0.25 (Y = 1) two blocks 15 stops apart still reach 0.97, whatever the
  // range. And black (L = 0, 64 stops down) dominates the structure term of any block holding a
  // shadow. So L is compared as luminance, where the luminance term is a ratio (0.97 alone allows
  // about 0.36 stops) and dark samples weigh what they weigh in the image, as SSIM was made for.
  // A scaling unit's coefficient would multiply L (an exponent on luminance, which no SSIM on
  // luminance can judge): in this mode it stays 1 (measured: scaling on L with a range of stops
  // kept relative RMSE at 0.86 on the grazing case and 0.94 on hdr_atrium; docs/compressor.md).
  // A node holding L and chroma together cannot be linearised channel by channel: it compares L
  // with a range of kLogLuvRangeStops (the offset blindness stays; split L from chroma for HDR).
  if (n.channelCount > 1) return {kLogLuvRangeStops / 256.0, CompareDomain::kStored};
  return {kLinearLuminanceRange, CompareDomain::kLuminance};
}

}  // namespace btf::compress
