// range="auto": SSIM's constants C = (k L)^2 must match the span of the values compared, which
// the transform in front of the node decides (1 for RGB and YCbCr of LDR data: the thesis' setting).
#include "compress/compare_range.h"

#include "common/color_transforms.h"

namespace btf::compress {

CompareRange AutoCompareRange(const mlvq::PipelineLayout& layout, std::uint32_t node) {
  const mlvq::NodeLayout& n = layout.nodes.at(node);
  std::uint32_t transform = BTF_TRANSFORM_IDENTITY;
  for (const mlvq::NodeLayout& t : layout.nodes) {
    if (t.type == mlvq::NodeType::kTransform && n.plane != 0 && t.outputPlane == n.plane) transform = t.transform;
  }
  // Plane 0 (the input), identity and YCbCr: values of order 1, unchanged from the thesis. (Linear
  // HDR RGB has no fixed span; the bundled pipelines send HDR data through LogLuv.)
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
