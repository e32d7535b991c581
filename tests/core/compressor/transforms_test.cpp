// The colour transforms against the thesis' equations: what is right (Eq. 3.4/3.5, 3.7/3.8 up to
// the continuous Le), what is wrong (Eq. 3.9 is not the inverse of Eq. 3.6) and the fixes.
#include "common/color_transforms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace btf::shared {
namespace {

using M3 = double[3][3];

void Multiply(const M3& a, const M3& b, M3& out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      out[i][j] = 0;
      for (int k = 0; k < 3; ++k) out[i][j] += a[i][k] * b[k][j];
    }
}

TEST(Transforms, ThesisEq39IsOnlyAnApproximateInverseOfEq36) {
  const M3 eq36 = {{0.497, 0.339, 0.164}, {0.256, 0.678, 0.066}, {0.023, 0.113, 0.864}};
  const M3 eq39 = {{2.690, -1.276, -0.414}, {-1.022, 1.978, 0.044}, {0.061, -0.224, 1.163}};
  const M3 ours = {{2.688025210, -1.275210084, -0.412815126},
                   {-1.020980516, 1.978303711, 0.042676805},
                   {0.061974790, -0.224789916, 1.162815126}};
  M3 thesis, fixed;
  Multiply(eq36, eq39, thesis);
  Multiply(eq36, ours, fixed);
  double thesisError = 0, fixedError = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      thesisError = std::max(thesisError, std::abs(thesis[i][j] - (i == j)));
      fixedError = std::max(fixedError, std::abs(fixed[i][j] - (i == j)));
    }
  EXPECT_GT(thesisError, 5e-4);  // the thesis' matrix: 9e-4 off the identity
  EXPECT_LT(fixedError, 1e-8);
}

TEST(Transforms, YCbCrInverseAgreesWithEq35AndRoundTrips) {
  // Eq. 3.5 in the normalised form: rgb = (298.082 Y' + 408.583 Cr) / 256 - 222.921 with 8-bit
  // values; ours applied to (16, 128, 128) / 255 must give black, (235, 240, 240)-ish bright.
  const BtfColor3 black = BtfYCbCrToRgb(BtfMakeColor3(16.0f / 255, 128.0f / 255, 128.0f / 255));
  EXPECT_NEAR(black.c0, 0.0f, 1e-6f);
  EXPECT_NEAR(black.c1, 0.0f, 1e-6f);
  EXPECT_NEAR(black.c2, 0.0f, 1e-6f);
  std::mt19937 random(3);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 1000; ++i) {
    const BtfColor3 rgb = BtfMakeColor3(unit(random), unit(random), unit(random));
    const BtfColor3 ycc = BtfRgbToYCbCr(rgb);
    // Eq. 3.5 with its 3-decimal constants, on 8-bit values.
    const double y = 255.0 * ycc.c0, cb = 255.0 * ycc.c1, cr = 255.0 * ycc.c2;
    EXPECT_NEAR((298.082 * y + 408.583 * cr) / 256 - 222.921, 255.0 * rgb.c0, 2e-2);
    EXPECT_NEAR((298.082 * y - 100.291 * cb - 208.120 * cr) / 256 + 135.576, 255.0 * rgb.c1, 2e-2);
    EXPECT_NEAR((298.082 * y + 516.412 * cb) / 256 - 276.836, 255.0 * rgb.c2, 2e-2);
    const BtfColor3 back = BtfYCbCrToRgb(ycc);
    EXPECT_NEAR(back.c0, rgb.c0, 2e-6f);
    EXPECT_NEAR(back.c1, rgb.c1, 2e-6f);
    EXPECT_NEAR(back.c2, rgb.c2, 2e-6f);
  }
}

TEST(Transforms, LogLuvRoundTripsOverTheHdrRange) {
  std::mt19937 random(4);
  std::uniform_real_distribution<float> exponent(-4.0f, 4.0f);
  for (int i = 0; i < 1000; ++i) {
    const BtfColor3 rgb = BtfMakeColor3(std::pow(10.0f, exponent(random)), std::pow(10.0f, exponent(random)),
                                        std::pow(10.0f, exponent(random)));
    const BtfColor3 luv = BtfRgbToLogLuv(rgb);
    EXPECT_GE(luv.c0, 0.0f);
    EXPECT_LT(luv.c0, 1.0f);
    const BtfColor3 back = BtfLogLuvToRgb(luv);
    // Relative to the largest channel: the matrix mixes channels, so tiny ones lose precision.
    const float scale = std::max({rgb.c0, rgb.c1, rgb.c2});
    EXPECT_NEAR(back.c0, rgb.c0, 2e-5f * scale);
    EXPECT_NEAR(back.c1, rgb.c1, 2e-5f * scale);
    EXPECT_NEAR(back.c2, rgb.c2, 2e-5f * scale);
  }
}

TEST(Transforms, LogLuvMatchesEq37AndHandlesBlack) {
  // Eq. 3.7: Le = 256 (log2 Y + 64) (continuous here), u' = 4x / (-2x + 12y + 3).
  const BtfColor3 rgb = BtfMakeColor3(0.3f, 0.5f, 0.2f);
  const double X = 0.497 * 0.3 + 0.339 * 0.5 + 0.164 * 0.2, Y = 0.256 * 0.3 + 0.678 * 0.5 + 0.066 * 0.2,
               Z = 0.023 * 0.3 + 0.113 * 0.5 + 0.864 * 0.2;
  const double x = X / (X + Y + Z), y = Y / (X + Y + Z);
  const BtfColor3 luv = BtfRgbToLogLuv(rgb);
  EXPECT_NEAR(luv.c0 * 65536.0, 256.0 * (std::log2(Y) + 64.0), 2e-2);
  EXPECT_NEAR(luv.c1, 4 * x / (-2 * x + 12 * y + 3), 1e-6);
  EXPECT_NEAR(luv.c2, 9 * y / (-2 * x + 12 * y + 3), 1e-6);
  // Black and negative input: finite, reconstructs to (almost) black.
  for (const BtfColor3 dark : {BtfMakeColor3(0, 0, 0), BtfMakeColor3(-0.1f, 0, 0)}) {
    const BtfColor3 l = BtfRgbToLogLuv(dark);
    EXPECT_TRUE(std::isfinite(l.c0) && std::isfinite(l.c1) && std::isfinite(l.c2));
    const BtfColor3 back = BtfLogLuvToRgb(l);
    EXPECT_NEAR(back.c0, 0.0f, 1e-12f);
    EXPECT_NEAR(back.c1, 0.0f, 1e-12f);
  }
}

}  // namespace
}  // namespace btf::shared
