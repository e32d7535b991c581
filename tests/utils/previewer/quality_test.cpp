// MSSIM / PSNR / RMSE: hand-computed cases, and agreement with scikit-image (an independent
// implementation) on random, blurred, noisy and offset images.
#include "btfcut/errors.h"
#include "btfcut/quality/image_quality.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>

namespace btf::quality {
namespace {

Plane Constant(int w, int h, double v) { return {w, h, std::vector<double>(static_cast<std::size_t>(w) * h, v)}; }

Plane Random(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Plane p = Constant(w, h, 0.0);
  for (double& v : p.values) v = u(rng);
  return p;
}

// A smooth image plus noise: a typical "rendering vs. slightly different rendering" pair.
Plane Smooth(int w, int h, double phase) {
  Plane p = Constant(w, h, 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      p.values[static_cast<std::size_t>(y) * w + x] = 0.5 + 0.4 * std::sin(0.21 * x + phase) * std::cos(0.13 * y);
  return p;
}

Plane Noisy(const Plane& in, double sigma, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  Plane p = in;
  for (double& v : p.values) v += n(rng);
  return p;
}

Plane Offset(const Plane& in, double d) {
  Plane p = in;
  for (double& v : p.values) v += d;
  return p;
}

TEST(Mssim, IdenticalImagesGiveOne) {
  const Plane a = Random(40, 30, 1);
  EXPECT_DOUBLE_EQ(Mssim(a, a), 1.0);
}

TEST(Mssim, ConstantImagesFollowTheLuminanceTerm) {
  // Zero variance: SSIM = (2 a b + C1) / (a^2 + b^2 + C1) * (C2 / C2) at every position.
  const double a = 0.3, b = 0.5, c1 = 0.01 * 0.01;
  EXPECT_NEAR(Mssim(Constant(16, 16, a), Constant(16, 16, b)), (2 * a * b + c1) / (a * a + b * b + c1), 1e-12);
  // With L = 255 the constants scale: C1 = (0.01 * 255)^2.
  SsimOptions o;
  o.dynamicRange = 255.0;
  const double A = 80, B = 100, C1 = std::pow(0.01 * 255, 2);
  EXPECT_NEAR(Mssim(Constant(16, 16, A), Constant(16, 16, B), o), (2 * A * B + C1) / (A * A + B * B + C1), 1e-12);
}

TEST(Mssim, OffsetKeepsStructureAndLowersLuminanceTerm) {
  // b = a + d leaves variances and covariance equal: only the luminance term drops below 1.
  const Plane a = Smooth(48, 48, 0.0);
  const double m = Mssim(a, Offset(a, 0.1));
  EXPECT_LT(m, 1.0);
  EXPECT_GT(m, 0.9);
  // Negated structure around the same mean: contrast-structure term about -1.
  Plane neg = a;
  for (double& v : neg.values) v = 1.0 - v;
  EXPECT_LT(Mssim(a, neg), -0.5);
}

TEST(Mssim, IsSymmetricAndRejectsBadInput) {
  const Plane a = Random(20, 20, 2), b = Random(20, 20, 3);
  EXPECT_DOUBLE_EQ(Mssim(a, b), Mssim(b, a));
  EXPECT_THROW(Mssim(Random(10, 10, 1), Random(10, 10, 2)), Error);  // smaller than the window
  EXPECT_THROW(Mssim(Random(20, 20, 1), Random(21, 20, 2)), Error);
  SsimOptions bad;
  bad.dynamicRange = 0;
  EXPECT_THROW(Mssim(a, b, bad), Error);
  EXPECT_EQ(SsimMap(a, b).width, 10);  // 20 - 11 + 1 valid positions
}

TEST(Psnr, HandComputed) {
  const std::vector<float> a(100, 0.5f);
  std::vector<float> b(100, 0.6f);
  EXPECT_NEAR(Rmse(a, b), 0.1, 1e-6);
  EXPECT_NEAR(Psnr(a, b), 20.0, 1e-4);  // 10 log10(1 / 0.01)
  EXPECT_NEAR(Psnr(a, b, 255.0), 20.0 + 20 * std::log10(255.0), 1e-3);
  EXPECT_TRUE(std::isinf(Psnr(a, a)));
  EXPECT_FLOAT_EQ(AbsoluteDifference(a, b, 4.0f)[0], 0.4f);
}

TEST(Luminance, Rec709WeightsAndChannelRules) {
  const std::vector<float> rgb{1, 0, 0, 0, 1, 0, 0, 0, 1};
  const Plane y = Luminance(rgb, 3, 1, 3);
  EXPECT_NEAR(y.values[0], 0.2126, 1e-7);
  EXPECT_NEAR(y.values[1], 0.7152, 1e-7);
  EXPECT_NEAR(y.values[2], 0.0722, 1e-7);
  EXPECT_NEAR(Luminance(std::vector<float>{1, 2, 3, 6, 0, 0, 0, 0, 0, 0}, 2, 1, 5).values[0], 2.4, 1e-6);
}

// Runs scikit-image through the venv the ctest fixture previewer_skimage_venv creates; the test
// entry previewer_mssim_vs_skimage sets BTFCUT_SKIMAGE_PYTHON (a plain gtest run skips it).
TEST(MssimReference, MatchesScikitImage) {
  const char* python = std::getenv("BTFCUT_SKIMAGE_PYTHON");
  const char* script = std::getenv("BTFCUT_SKIMAGE_SCRIPT");
  if (!python || !script)
    GTEST_SKIP() << "run through ctest -R previewer_mssim_vs_skimage (needs the scikit-image venv)";
  btf::test::TempDir dir;
  const auto write = [&](const Plane& p, const std::string& name) {
    std::ofstream out(dir.File(name), std::ios::binary);
    out.write(reinterpret_cast<const char*>(p.values.data()),
              static_cast<std::streamsize>(p.values.size() * sizeof(double)));
    return dir.File(name);
  };
  struct Case {
    const char* name;
    Plane a, b;
    double range;
  };
  const Plane smooth = Smooth(64, 48, 0.0);
  std::vector<Case> cases;
  cases.push_back({"random pair", Random(37, 29, 5), Random(37, 29, 6), 1.0});
  cases.push_back({"smooth + noise", smooth, Noisy(smooth, 0.05, 7), 1.0});
  cases.push_back({"smooth + offset", smooth, Offset(smooth, 0.08), 1.0});
  cases.push_back({"shifted phase", smooth, Smooth(64, 48, 0.4), 1.0});
  cases.push_back({"8-bit range", Offset(Noisy(smooth, 0.02, 8), 0.0), Noisy(smooth, 0.1, 9), 1.0});
  Plane scaled = Noisy(smooth, 0.03, 10);
  for (double& v : scaled.values) v *= 255.0;
  Plane scaledRef = smooth;
  for (double& v : scaledRef.values) v *= 255.0;
  cases.push_back({"L = 255", scaledRef, scaled, 255.0});
  for (const Case& c : cases) {
    const std::string a = write(c.a, "a.f64"), b = write(c.b, "b.f64");
    const std::string command = std::string(python) + " " + script + " " + std::to_string(c.a.width) + " " +
                                std::to_string(c.a.height) + " " + std::to_string(c.range) + " " + a + " " + b;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    ASSERT_TRUE(pipe) << command;
    char buffer[128] = {};
    ASSERT_TRUE(std::fgets(buffer, sizeof buffer, pipe.get())) << command;
    const double reference = std::strtod(buffer, nullptr);
    SsimOptions o;
    o.dynamicRange = c.range;
    const double ours = Mssim(c.a, c.b, o);
    // Both compute in double over the same positions; only summation order differs.
    EXPECT_NEAR(ours, reference, 1e-9) << c.name;
    std::printf("[ mssim ] %-16s ours %.9f  scikit-image %.9f\n", c.name, ours, reference);
  }
}

}  // namespace
}  // namespace btf::quality
