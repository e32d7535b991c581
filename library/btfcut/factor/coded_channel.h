// One channel of the factor stage as coded (factor/transform_coding.h makes it): an 8-bit mean
// over the samples and K components of integer codes, value(t, s) = Mean(s) + sum_k scales[k] *
// coefficientCodes(k, t) * basisCodes(k, s). What the decoders and the codeBTF reader hold: no Eigen,
// no encoder code.
#pragma once

#include <cstdint>
#include <vector>

namespace btf::factor {

struct CodedChannel {
  std::uint32_t texels = 0;
  std::uint32_t samples = 0;
  double step = 0;
  // The 8-bit mean: value = meanMinimum + code * (meanMaximum - meanMinimum) / 255.
  float meanMinimum = 0;
  float meanMaximum = 0;
  std::vector<std::uint8_t> meanCodes;  // samples
  std::vector<float> scales;            // per component: step^2 / sigma_k
  std::vector<float> singularValues;    // per component, as factored (what the scale came from)
  // Component-major: basisCodes[k * samples + s], coefficientCodes[k * texels + t].
  std::vector<std::int32_t> basisCodes;
  std::vector<std::int32_t> coefficientCodes;

  bool operator==(const CodedChannel&) const = default;
  std::uint32_t Components() const { return static_cast<std::uint32_t>(scales.size()); }
  // The decoded mean, computed in double and rounded once.
  float Mean(std::uint32_t sample) const {
    return static_cast<float>(double{meanMinimum} +
                              meanCodes[sample] * ((double{meanMaximum} - double{meanMinimum}) / 255.0));
  }
};

// How the coded channels relate to the material's: identity (channel c is material channel c),
// YCbCr of linear RGB (thesis Eq. 3.4), or YCbCr of the signed square roots of linear RGB (HDR:
// the error is spread as the tone curve sees it). Stored as u8 in the codeBTF: never renumber.
enum class ColourDomain : std::uint8_t { kIdentity = 0, kYCbCr = 1, kSquareRootYCbCr = 2 };
inline constexpr std::uint8_t kLastColourDomain = 2;

// A whole material as the factor stage codes it: one CodedChannel per material channel, in the domain.
struct FactorCode {
  ColourDomain domain = ColourDomain::kIdentity;
  std::vector<CodedChannel> channels;
  bool operator==(const FactorCode&) const = default;
};

}  // namespace btf::factor
