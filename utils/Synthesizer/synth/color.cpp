// Transfer functions for the stored 8-bit formats. The inverses exist for the tests, which check
// a written file against the ground truth.
#include "synth/color.h"

#include <algorithm>
#include <cmath>

namespace btf::synth {

double GammaEncode(double linear, double gamma) { return std::pow(std::max(0.0, linear), 1.0 / gamma); }

double SrgbEncode(double linear) {
  const double v = std::max(0.0, linear);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double SrgbDecode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

std::uint8_t ToU8(double encoded) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(encoded, 0.0, 1.0) * 255.0));
}

}  // namespace btf::synth
