// Colour models of Bonn DFMF files: the matrices are btflib's (YUV of BT.601, YCoCg), applied as
// rgb = M * stored; the PCA model is rgb = stored * M + mean with the file's row-major M.
#include "btfcut/formats/bonn_color.h"

#include <cmath>

namespace btf::format::bonn {
namespace {

using Matrix3 = std::array<double, 9>;

constexpr Matrix3 kYuvToRgb = {1, 0, 1.13983, 1, -0.39465, -0.5806, 1, 2.03211, 0};
constexpr Matrix3 kYcocgToRgb = {1, 1, -1, 1, 0, 1, 1, -1, -1};

Matrix3 Inverse(const Matrix3& m) {
  const double det =
      m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  const double s = 1.0 / det;
  return {(m[4] * m[8] - m[5] * m[7]) * s, (m[2] * m[7] - m[1] * m[8]) * s, (m[1] * m[5] - m[2] * m[4]) * s,
          (m[5] * m[6] - m[3] * m[8]) * s, (m[0] * m[8] - m[2] * m[6]) * s, (m[2] * m[3] - m[0] * m[5]) * s,
          (m[3] * m[7] - m[4] * m[6]) * s, (m[1] * m[6] - m[0] * m[7]) * s, (m[0] * m[4] - m[1] * m[3]) * s};
}

// out = m * in (column vector).
void Apply(const Matrix3& m, float* p) {
  const double a = p[0], b = p[1], c = p[2];
  for (int r = 0; r < 3; ++r) p[r] = static_cast<float>(m[3 * r] * a + m[3 * r + 1] * b + m[3 * r + 2] * c);
}

// out = in (row vector) * m.
void ApplyRow(const Matrix3& m, float* p) {
  const double a = p[0], b = p[1], c = p[2];
  for (int col = 0; col < 3; ++col) p[col] = static_cast<float>(a * m[col] + b * m[3 + col] + c * m[6 + col]);
}

Matrix3 Widen(const std::array<float, 9>& m) {
  Matrix3 w{};
  for (int i = 0; i < 9; ++i) w[i] = m[i];
  return w;
}

float Sign(float v) { return static_cast<float>((v > 0) - (v < 0)); }

}  // namespace

bool IsSupportedColorModel(std::int32_t model) {
  switch (static_cast<ColorModel>(model)) {
    case ColorModel::kRgb:
    case ColorModel::kYuv:
    case ColorModel::kPca:
    case ColorModel::kYcocg:
    case ColorModel::kYlogUv:
    case ColorModel::kYlogUlogVlog:
    case ColorModel::kYlogUdivYVdivY:
    case ColorModel::kLogRgb:
      return true;
  }
  return false;
}

const char* ToString(ColorModel model) {
  switch (model) {
    case ColorModel::kRgb:
      return "rgb";
    case ColorModel::kYuv:
      return "yuv";
    case ColorModel::kPca:
      return "pca";
    case ColorModel::kYcocg:
      return "ycocg";
    case ColorModel::kYlogUv:
      return "ylog-uv";
    case ColorModel::kYlogUlogVlog:
      return "ylog-ulog-vlog";
    case ColorModel::kYlogUdivYVdivY:
      return "ylog-u/y-v/y";
    case ColorModel::kLogRgb:
      return "log-rgb";
  }
  return "unknown";
}

bool IsLogModel(ColorModel model) {
  return model == ColorModel::kYlogUv || model == ColorModel::kYlogUlogVlog || model == ColorModel::kYlogUdivYVdivY ||
         model == ColorModel::kLogRgb;
}

void Undecorrelate(const ColorDecoding& d, std::uint32_t channels, std::span<float> values) {
  const auto eps = static_cast<float>(d.epsilon);
  const float logEps = std::log(eps);
  const Matrix3 pca = Widen(d.matrix);
  for (std::size_t i = 0; i + channels <= values.size(); i += channels) {
    float* p = values.data() + i;
    switch (d.model) {
      case ColorModel::kRgb:
        break;
      case ColorModel::kYuv:
        Apply(kYuvToRgb, p);
        break;
      case ColorModel::kPca:
        ApplyRow(pca, p);
        for (int c = 0; c < 3; ++c) p[c] += d.mean[c];
        break;
      case ColorModel::kYcocg:
        Apply(kYcocgToRgb, p);
        break;
      case ColorModel::kYlogUv:
        p[0] = std::exp(p[0]) - eps;
        Apply(kYuvToRgb, p);
        break;
      case ColorModel::kYlogUlogVlog:
        p[0] = std::exp(p[0]) - eps;
        for (int c = 1; c < 3; ++c) p[c] = Sign(p[c]) * std::exp(std::abs(p[c]) + logEps);
        Apply(kYuvToRgb, p);
        break;
      case ColorModel::kYlogUdivYVdivY:
        p[0] = std::exp(p[0]) - eps;
        p[1] *= p[0] + eps;
        p[2] *= p[0] + eps;
        Apply(kYuvToRgb, p);
        break;
      case ColorModel::kLogRgb:
        for (std::uint32_t c = 0; c < channels; ++c) p[c] = std::exp(p[c]) - eps;
        break;
    }
    if (d.logDynamicRange)
      for (std::uint32_t c = 0; c < channels; ++c) p[c] = std::exp(p[c]) - eps;
  }
}

void Decorrelate(const ColorDecoding& d, std::uint32_t channels, std::span<float> values) {
  const auto eps = static_cast<float>(d.epsilon);
  const float logEps = std::log(eps);
  static const Matrix3 rgbToYuv = Inverse(kYuvToRgb);
  static const Matrix3 rgbToYcocg = Inverse(kYcocgToRgb);
  const Matrix3 pcaInverse = Inverse(Widen(d.matrix));
  for (std::size_t i = 0; i + channels <= values.size(); i += channels) {
    float* p = values.data() + i;
    if (d.logDynamicRange)
      for (std::uint32_t c = 0; c < channels; ++c) p[c] = std::log(p[c] + eps);
    switch (d.model) {
      case ColorModel::kRgb:
        break;
      case ColorModel::kYuv:
        Apply(rgbToYuv, p);
        break;
      case ColorModel::kPca:
        for (int c = 0; c < 3; ++c) p[c] -= d.mean[c];
        ApplyRow(pcaInverse, p);
        break;
      case ColorModel::kYcocg:
        Apply(rgbToYcocg, p);
        break;
      case ColorModel::kYlogUv:
        Apply(rgbToYuv, p);
        p[0] = std::log(p[0] + eps);
        break;
      case ColorModel::kYlogUlogVlog:
        Apply(rgbToYuv, p);
        p[0] = std::log(p[0] + eps);
        for (int c = 1; c < 3; ++c)
          p[c] = std::abs(p[c]) < eps ? 0.0f : Sign(p[c]) * (std::log(std::abs(p[c])) - logEps);
        break;
      case ColorModel::kYlogUdivYVdivY:
        Apply(rgbToYuv, p);
        p[1] /= p[0] + eps;
        p[2] /= p[0] + eps;
        p[0] = std::log(p[0] + eps);
        break;
      case ColorModel::kLogRgb:
        for (std::uint32_t c = 0; c < channels; ++c) p[c] = std::log(p[c] + eps);
        break;
    }
  }
}

}  // namespace btf::format::bonn
