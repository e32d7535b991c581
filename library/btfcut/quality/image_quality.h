// Image quality metrics shared by every tool: MSSIM (Wang et al. 2004), PSNR and RMSE.
// Pure computation on float images (no image I/O), so the Previewer, benchmarks and tests can share it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace btf::quality {

// A single-channel image, row-major, top row first.
struct Plane {
  int width = 0;
  int height = 0;
  std::vector<double> values;
};

// Luminance of an interleaved image with `channels` values per pixel: Rec. 709 / sRGB weights
// (0.2126, 0.7152, 0.0722) for 3 or 4 channels (a 4th is alpha and ignored), the value itself for
// 1 or 2 channels (2: grey + alpha), the plain mean for any other count (multispectral: no
// colorimetric weights are known, and the mean treats every band alike).
Plane Luminance(std::span<const float> pixels, int width, int height, int channels);

// Parameters of the SSIM index exactly as Wang, Bovik, Sheikh, Simoncelli (2004) define them.
struct SsimOptions {
  double dynamicRange = 1.0;  // L: the range of the values (1 for [0,1] images, 255 for 8-bit)
  double k1 = 0.01;           // C1 = (k1 L)^2
  double k2 = 0.03;           // C2 = (k2 L)^2
  int window = 11;            // Gaussian window side (odd)
  double sigma = 1.5;         // its standard deviation in pixels
};

// Mean SSIM over every position where the whole window fits inside the image (the paper's and
// the reference MATLAB code's 'valid' filtering; scikit-image's structural_similarity with
// gaussian_weights=True, sigma=1.5, use_sample_covariance=False crops to the same positions).
// Local statistics are Gaussian-weighted; variances are the biased (weighted population) form.
// Throws btf::Error when the sizes differ, the image is smaller than the window or L <= 0.
double Mssim(const Plane& a, const Plane& b, const SsimOptions& options = {});
// The SSIM map behind Mssim: (width - window + 1) x (height - window + 1) values.
Plane SsimMap(const Plane& a, const Plane& b, const SsimOptions& options = {});

// Over every value of two interleaved images of the same size (all channels alike).
double MeanSquaredError(std::span<const float> a, std::span<const float> b);
double Rmse(std::span<const float> a, std::span<const float> b);
// 10 log10(L^2 / MSE) in dB; +infinity for identical images.
double Psnr(std::span<const float> a, std::span<const float> b, double dynamicRange = 1.0);

// |a - b| * scale per value, the "difference (x4)" images of the thesis' Appendix B.
std::vector<float> AbsoluteDifference(std::span<const float> a, std::span<const float> b, float scale);

}  // namespace btf::quality
