// The colour models and dynamic-range reduction of Bonn DFMF files (btflib's undecorrelate and
// restore_dynamic_range): stored channel values -> linear RGB, and the inverse for our writers.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace btf::format::bonn {

// btflib's numbers. 2 (Lab) and 5, 6 (spectral) are not supported: btflib needs MATLAB's colour
// toolbox for Lab, and no published file uses the spectral ones.
enum class ColorModel : std::int32_t {
  kRgb = 0,
  kYuv = 1,
  kPca = 3,  // the file's 3x3 matrix and mean
  kYcocg = 4,
  kYlogUv = 9,
  kYlogUlogVlog = 10,
  kYlogUdivYVdivY = 11,
  kLogRgb = 12,
};
// Throws nothing; false for a number we do not support.
bool IsSupportedColorModel(std::int32_t model);
const char* ToString(ColorModel model);
bool IsLogModel(ColorModel model);  // uses the epsilon

// btflib's default epsilon of the log models, which the file does not store.
inline constexpr double kDefaultLogEpsilon = 1e-5;

struct ColorDecoding {
  ColorModel model = ColorModel::kRgb;
  std::array<float, 3> mean{0, 0, 0};                      // kPca
  std::array<float, 9> matrix{1, 0, 0, 0, 1, 0, 0, 0, 1};  // kPca, row-major as stored
  double epsilon = kDefaultLogEpsilon;                     // log models and logDynamicRange
  bool logDynamicRange = false;  // values were stored as log(x + epsilon) (btflib's drr method)
};

// In place, `values` interleaved by `channels`. Models other than kRgb and kLogRgb need 3
// channels (checked by the caller when it reads the header).
void Undecorrelate(const ColorDecoding& decoding, std::uint32_t channels, std::span<float> values);
// The inverse, for writers: linear RGB -> stored values. kYlogUlogVlog cannot hold a |U|, |V|
// below epsilon: those become 0 (an error of at most epsilon).
void Decorrelate(const ColorDecoding& decoding, std::uint32_t channels, std::span<float> values);

}  // namespace btf::format::bonn
