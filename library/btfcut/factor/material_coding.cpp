// The factor stage over a whole material (material_coding.h).
#include "btfcut/factor/material_coding.h"

#include "btfcut/errors.h"
#include "btfcut/factor/factor_decoder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace btf::factor {

ColourDomain DefaultColourDomain(const MaterialInfo& material) {
  if (material.Channels() != 3) return ColourDomain::kIdentity;
  return material.dynamicRange == DynamicRange::kHdr ? ColourDomain::kSquareRootYCbCr : ColourDomain::kYCbCr;
}

ColourDomain ParseColourDomain(const std::string& name, const MaterialInfo& material) {
  if (name == "auto") return DefaultColourDomain(material);
  if (name == "identity") return ColourDomain::kIdentity;
  if (name != "ycbcr" && name != "sqrt-ycbcr") {
    throw UsageError(fmt::format("colour domain '{}': expected auto, identity, ycbcr or sqrt-ycbcr", name));
  }
  if (material.Channels() != 3) {
    throw UsageError(
        fmt::format("colour domain '{}' needs 3 channels; the material has {}", name, material.Channels()));
  }
  return name == "ycbcr" ? ColourDomain::kYCbCr : ColourDomain::kSquareRootYCbCr;
}

std::vector<double> StepScales(ColourDomain domain, std::uint32_t channels) {
  if (domain == ColourDomain::kIdentity) return std::vector<double>(channels, 1.0);
  // The inverse matrix's columns from BtfYCbCrToRgb itself (affine: the image of a unit step from
  // the origin of YCbCr, less the origin's image), so the steps follow common/color_transforms.h.
  const float origin[3] = {16.0f / 255.0f, 128.0f / 255.0f, 128.0f / 255.0f};
  const shared::BtfColor3 base = shared::BtfYCbCrToRgb(shared::BtfMakeColor3(origin[0], origin[1], origin[2]));
  double squared[3];
  for (int j = 0; j < 3; ++j) {
    float v[3] = {origin[0], origin[1], origin[2]};
    v[j] += 1.0f;
    const shared::BtfColor3 c = shared::BtfYCbCrToRgb(shared::BtfMakeColor3(v[0], v[1], v[2]));
    const double d[3] = {double{c.c0} - double{base.c0}, double{c.c1} - double{base.c1},
                         double{c.c2} - double{base.c2}};
    squared[j] = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  }
  return {1.0, std::sqrt(squared[0] / squared[1]), std::sqrt(squared[0] / squared[2])};
}

FactorCode EncodeMaterial(std::span<const float> values, std::uint32_t texels, std::uint32_t samples,
                          std::uint32_t channels, ColourDomain domain, const TransformCodingOptions& options) {
  if (channels == 0 || values.size() != std::size_t{texels} * samples * channels) {
    throw UsageError(fmt::format("factor coding: {} values for {} texels x {} samples x {} channels", values.size(),
                                 texels, samples, channels));
  }
  if (domain != ColourDomain::kIdentity && channels != 3) throw UsageError("factor coding: YCbCr needs 3 channels");
  std::vector<RowMatrix> x(channels, RowMatrix(Eigen::Index(texels), Eigen::Index(samples)));
  std::vector<float> v(channels);
  for (std::uint32_t t = 0; t < texels; ++t) {
    for (std::uint32_t s = 0; s < samples; ++s) {
      std::copy_n(values.data() + (std::size_t{t} * samples + s) * channels, channels, v.begin());
      ToColourDomain(domain, v);
      for (std::uint32_t c = 0; c < channels; ++c) x[c](Eigen::Index(t), Eigen::Index(s)) = v[c];
    }
  }
  const std::vector<double> scales = StepScales(domain, channels);
  FactorCode code;
  code.domain = domain;
  for (std::uint32_t c = 0; c < channels; ++c) {
    TransformCodingOptions o = options;
    o.step = options.step * scales[c];
    code.channels.push_back(EncodeChannel(x[c], o));
  }
  return code;
}

}  // namespace btf::factor
