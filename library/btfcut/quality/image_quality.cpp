// MSSIM, PSNR and RMSE. The Gaussian statistics are separable 'valid' convolutions in double, so
// the result does not depend on how the image borders are padded.
#include "btfcut/quality/image_quality.h"

#include "btfcut/errors.h"

#include <cmath>
#include <limits>
#include <numeric>

namespace btf::quality {
namespace {

// Normalized 1D Gaussian; the 2D window of the paper is its outer product (also normalized).
std::vector<double> GaussianKernel(int size, double sigma) {
  std::vector<double> kernel(static_cast<std::size_t>(size));
  const int radius = size / 2;
  double sum = 0.0;
  for (int i = 0; i < size; ++i) {
    const double d = i - radius;
    sum += kernel[static_cast<std::size_t>(i)] = std::exp(-0.5 * d * d / (sigma * sigma));
  }
  for (double& k : kernel) k /= sum;
  return kernel;
}

// Valid separable convolution: output (w - n + 1) x (h - n + 1).
Plane Filter(const Plane& in, const std::vector<double>& kernel) {
  const int n = static_cast<int>(kernel.size());
  const int ow = in.width - n + 1, oh = in.height - n + 1;
  std::vector<double> rows(static_cast<std::size_t>(ow) * in.height);
  for (int y = 0; y < in.height; ++y) {
    const double* src = in.values.data() + static_cast<std::size_t>(y) * in.width;
    for (int x = 0; x < ow; ++x) {
      double acc = 0.0;
      for (int k = 0; k < n; ++k) acc += kernel[static_cast<std::size_t>(k)] * src[x + k];
      rows[static_cast<std::size_t>(y) * ow + x] = acc;
    }
  }
  Plane out{ow, oh, std::vector<double>(static_cast<std::size_t>(ow) * oh)};
  for (int y = 0; y < oh; ++y) {
    for (int x = 0; x < ow; ++x) {
      double acc = 0.0;
      for (int k = 0; k < n; ++k)
        acc += kernel[static_cast<std::size_t>(k)] * rows[static_cast<std::size_t>(y + k) * ow + x];
      out.values[static_cast<std::size_t>(y) * ow + x] = acc;
    }
  }
  return out;
}

Plane Product(const Plane& a, const Plane& b) {
  Plane out{a.width, a.height, std::vector<double>(a.values.size())};
  for (std::size_t i = 0; i < a.values.size(); ++i) out.values[i] = a.values[i] * b.values[i];
  return out;
}

void CheckSameSize(std::span<const float> a, std::span<const float> b) {
  if (a.size() != b.size()) throw Error(fmt::format("images differ in size ({} vs {} values)", a.size(), b.size()));
  if (a.empty()) throw Error("cannot compare empty images");
}

}  // namespace

Plane Luminance(std::span<const float> pixels, int width, int height, int channels) {
  if (width < 1 || height < 1 || channels < 1 || pixels.size() != static_cast<std::size_t>(width) * height * channels)
    throw Error(
        fmt::format("luminance: {} values do not make a {}x{}x{} image", pixels.size(), width, height, channels));
  Plane out{width, height, std::vector<double>(static_cast<std::size_t>(width) * height)};
  for (std::size_t p = 0; p < out.values.size(); ++p) {
    const float* v = pixels.data() + p * channels;
    if (channels == 3 || channels == 4) {
      out.values[p] = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
    } else if (channels <= 2) {
      out.values[p] = v[0];
    } else {
      double sum = 0.0;
      for (int c = 0; c < channels; ++c) sum += v[c];
      out.values[p] = sum / channels;
    }
  }
  return out;
}

Plane SsimMap(const Plane& a, const Plane& b, const SsimOptions& options) {
  if (a.width != b.width || a.height != b.height)
    throw Error(fmt::format("SSIM: image sizes differ ({}x{} vs {}x{})", a.width, a.height, b.width, b.height));
  if (options.window < 1 || options.window % 2 == 0 || !(options.sigma > 0))
    throw Error(fmt::format("SSIM: the window must be odd and sigma positive (window {}, sigma {})", options.window,
                            options.sigma));
  if (a.width < options.window || a.height < options.window)
    throw Error(fmt::format("SSIM: a {}x{} image is smaller than the {}x{} window", a.width, a.height, options.window,
                            options.window));
  if (!(options.dynamicRange > 0) || !std::isfinite(options.dynamicRange))
    throw Error(fmt::format("SSIM: the dynamic range L must be positive (got {})", options.dynamicRange));
  const std::vector<double> kernel = GaussianKernel(options.window, options.sigma);
  const Plane muA = Filter(a, kernel), muB = Filter(b, kernel);
  const Plane aa = Filter(Product(a, a), kernel), bb = Filter(Product(b, b), kernel),
              ab = Filter(Product(a, b), kernel);
  const double c1 = std::pow(options.k1 * options.dynamicRange, 2), c2 = std::pow(options.k2 * options.dynamicRange, 2);
  Plane map{muA.width, muA.height, std::vector<double>(muA.values.size())};
  for (std::size_t i = 0; i < map.values.size(); ++i) {
    const double ma = muA.values[i], mb = muB.values[i];
    const double va = aa.values[i] - ma * ma, vb = bb.values[i] - mb * mb, cov = ab.values[i] - ma * mb;
    map.values[i] = ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
  }
  return map;
}

double Mssim(const Plane& a, const Plane& b, const SsimOptions& options) {
  const Plane map = SsimMap(a, b, options);
  return std::accumulate(map.values.begin(), map.values.end(), 0.0) / static_cast<double>(map.values.size());
}

double MeanSquaredError(std::span<const float> a, std::span<const float> b) {
  CheckSameSize(a, b);
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    sum += d * d;
  }
  return sum / static_cast<double>(a.size());
}

double Rmse(std::span<const float> a, std::span<const float> b) { return std::sqrt(MeanSquaredError(a, b)); }

double Psnr(std::span<const float> a, std::span<const float> b, double dynamicRange) {
  const double mse = MeanSquaredError(a, b);
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(dynamicRange * dynamicRange / mse);
}

std::vector<float> AbsoluteDifference(std::span<const float> a, std::span<const float> b, float scale) {
  CheckSameSize(a, b);
  std::vector<float> out(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = std::abs(a[i] - b[i]) * scale;
  return out;
}

}  // namespace btf::quality
