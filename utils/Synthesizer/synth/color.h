// Transfer functions and colour spaces of the stored formats: gamma (UBO2003 JPEG), sRGB (UTIA
// PNG), and linear Rec.709/sRGB RGB -> CIE XYZ (UTIA EXR option).
#pragma once

#include <array>
#include <cstdint>

namespace btf::synth {

// Linear Rec.709 / sRGB primaries, D65 white -> CIE 1931 XYZ (IEC 61966-2-1; Y row = luminance).
inline constexpr std::array<std::array<double, 3>, 3> kRgbToXyz{{
    {0.4124564, 0.3575761, 0.1804375},
    {0.2126729, 0.7151522, 0.0721750},
    {0.0193339, 0.1191920, 0.9503041},
}};

// value^(1/gamma) for value >= 0; the UBO2003 convention with gamma = 2.2.
double GammaEncode(double linear, double gamma);
// The piecewise sRGB OETF (linear segment below 0.0031308).
double SrgbEncode(double linear);
double SrgbDecode(double encoded);
// Encoded value in [0, 1] (clipped) to 8 bits, rounded to nearest.
std::uint8_t ToU8(double encoded);

}  // namespace btf::synth
