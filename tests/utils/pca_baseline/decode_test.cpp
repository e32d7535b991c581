// Decoding: full rank is near-lossless, the 8-bit error stays inside the bound the file's ranges
// imply, continuous queries hit the samples at grid points, and the OpenCL kernels (PoCL) agree
// with the C++ path for every transform and interpolation mode.
#include "pca_test_data.h"

#include "pca/pca_bench.h"
#include "pca/pca_decoder.h"
#include "pca/pca_opencl.h"

#include "btfcut/formats/pca_btf.h"
#include "btfcut/opencl/context.h"
#include "common/onion_slices.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 3, 4};  // 144 samples

TEST(PcaDecode, FullRankIsNearLossless) {
  test::TempDir dir;
  // 4 x 3 texels: rank of the centred matrix <= 11, K = 12 = min(texels, samples) is full.
  const format::OnionBtfHeader h = test::TinyOnionHeader(4, 3, kCounts);
  const std::vector<float> values = test::LowRankValues(h, 11, 0.0f, 1.0f);
  test::WriteOnion(dir.File("m.onionBTF"), h, values);
  for (const char* transform : {"none", "ycbcr"}) {
    pca::CompressOptions o;
    o.components = {12};
    o.bits = 16;
    o.transform = transform;
    test::CompressFile(dir.File("m.onionBTF"), dir.File("m.pcaBTF"), o);
    // 16-bit codes: each factor within 1/131070 of its range; summed over 12 components of
    // values in [0, 1] the worst case stays below 1e-3 (measured ~1e-5 RMSE).
    const std::vector<float> decoded = test::DecodeAll(dir.File("m.pcaBTF"));
    EXPECT_LT(test::Rmse(decoded, values), 1e-4) << transform;
    EXPECT_LT(test::MaxAbs(decoded, values), 1e-3) << transform;
  }
}

TEST(PcaDecode, EightBitErrorStaysInsideTheBoundOfTheRanges) {
  test::TempDir dir;
  pca::CompressOptions o;
  o.components = {3};
  o.transform = "none";
  const std::vector<float> values =
      test::WriteAndCompress(dir.Path(), test::TinyOnionHeader(6, 5, kCounts), 3, 0.05f, 0.9f, o);
  const format::PcaBtf pca = format::ReadPcaBtf(dir.File("m.pcaBTF"));
  // The data have rank 3, so the only error is quantization. With half steps d(.) of each range
  // and magnitudes |.| of the stored vectors, first order per value:
  //   |error| <= d(mean) + sum_k (|c_k| d(b_k) + |b_k| d(c_k) + d(b_k) d(c_k)).
  // The least-squares refit keeps the RMS error at or below this worst-case sum.
  double bound = 0;
  for (const format::PcaChannel& c : pca.channels) {
    const auto half = [](format::QuantizedRange r) { return (double{r.maximum} - double{r.minimum}) / (2.0 * 255.0); };
    const auto magnitude = [](format::QuantizedRange r) {
      return static_cast<double>(std::max(std::abs(r.minimum), std::abs(r.maximum)));
    };
    double b = half(c.ranges[0]);
    for (std::uint32_t k = 0; k < c.components; ++k) {
      const auto basis = c.ranges[1 + k], coefficient = c.ranges[1 + c.components + k];
      b +=
          magnitude(coefficient) * half(basis) + magnitude(basis) * half(coefficient) + half(basis) * half(coefficient);
    }
    bound = std::max(bound, b);
  }
  const std::vector<float> decoded = test::DecodeAll(dir.File("m.pcaBTF"));
  const double rmse = test::Rmse(decoded, values);
  EXPECT_LE(rmse, bound);
  EXPECT_GT(rmse, 0.0) << "8-bit codes cannot be exact on random data";
  // Sanity: the bound is a few 8-bit steps of the data's range, not vacuous.
  EXPECT_LT(bound, 0.05);
}

// A light direction whose Onion-Slices coordinates are exactly the grid's (alpha, beta).
void GridQuery(const pca::PcaDecoder& d, std::uint32_t texel, std::uint32_t sample, float* q) {
  const std::uint32_t* n = d.AxisCounts();
  const std::uint32_t ib = sample % n[3], ia = sample / n[3] % n[2], iv = sample / (n[3] * n[2]) % n[1],
                      iz = sample / (n[3] * n[2] * n[1]);
  const float* axes = d.Axes().data();
  const float viewAzimuth = axes[iz], viewElevation = axes[n[0] + iv], alpha = axes[n[0] + n[1] + ia],
              beta = axes[n[0] + n[1] + n[2] + ib];
  const shared::BtfDirectionF light = shared::BtfOnionSlicesToLightF(viewAzimuth, shared::BtfOnionSlicesF{alpha, beta});
  float lightAzimuth = std::atan2(light.y, light.x);
  if (lightAzimuth < 0) lightAzimuth += 2 * 3.14159265f;
  q[0] = (static_cast<float>(texel % d.Width()) + 0.5f) / static_cast<float>(d.Width());
  q[1] = (static_cast<float>(texel / d.Width()) + 0.5f) / static_cast<float>(d.Height());
  q[2] = viewAzimuth;
  q[3] = viewElevation;
  q[4] = lightAzimuth;
  q[5] = std::atan2(std::hypot(light.x, light.y), light.z);
}

TEST(PcaDecode, QueriesAtGridPointsGiveTheSamples) {
  test::TempDir dir;
  pca::CompressOptions o;
  o.components = {2};
  test::WriteAndCompress(dir.Path(), test::TinyOnionHeader(3, 2, kCounts), 2, 0.1f, 0.8f, o);
  const format::PcaBtf pca = format::ReadPcaBtf(dir.File("m.pcaBTF"));
  const pca::PcaDecoder d(pca);
  std::vector<std::uint32_t> texels, samples;
  std::vector<float> queries;
  for (std::uint32_t t = 0; t < d.Texels(); ++t) {
    for (std::uint32_t s = 0; s < d.Samples(); s += 5) {
      texels.push_back(t);
      samples.push_back(s);
      queries.resize(queries.size() + pca::kQueryFloats);
      GridQuery(d, t, s, queries.data() + queries.size() - pca::kQueryFloats);
    }
  }
  std::vector<float> expected(texels.size() * 3), nearest(expected.size()), angular(expected.size()),
      full(expected.size());
  d.DecodeSamples(texels, samples, expected);
  d.Evaluate(queries, pca::Interpolation::kNearest, pca::Wrap::kTile, nearest);
  d.Evaluate(queries, pca::Interpolation::kAngular4D, pca::Wrap::kTile, angular);
  d.Evaluate(queries, pca::Interpolation::kFull6D, pca::Wrap::kTile, full);
  EXPECT_EQ(nearest, expected) << "nearest at a grid point is that sample";
  // 4D/6D: the float round trip through (azimuth, elevation) moves alpha/beta by ~1e-6 rad, a
  // weight of ~1e-5 on a neighbour; 6D at texel centres has spatial weight 0.
  EXPECT_LT(test::MaxAbs(angular, expected), 1e-4);
  EXPECT_LT(test::MaxAbs(full, expected), 1e-4);
}

class PcaOpenCLTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    opencl::DeviceOptions options;
    options.preferredType = opencl::DeviceType::kCpu;
    context_ = new opencl::Context(options);
  }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static opencl::Context* context_;
};
opencl::Context* PcaOpenCLTest::context_ = nullptr;

// The kernels run pca_decode.h's code, so the paths differ only by the compilers: PoCL may
// contract a * b + c into an FMA and its sin/cos/atan2 (Onion-Slices conversion) may differ by a
// few ulp. Values are O(1) sums of <= 64 x K products: 1e-5 absolute covers that with margin.
constexpr double kOpenCLTolerance = 1e-5;

TEST_F(PcaOpenCLTest, KernelsAgreeWithTheCppPathForEveryTransformAndMode) {
  test::TempDir dir;
  struct Case {
    const char* transform;
    std::uint32_t channels;
    bool hdr;
    float lo, hi;
    std::vector<std::uint32_t> components;
  };
  const Case cases[] = {{"ycbcr", 3, false, 0.0f, 1.0f, {3, 1, 0}},
                        {"logluv", 3, true, 1e-3f, 50.0f, {4}},
                        {"none", 4, false, 0.0f, 1.0f, {2}}};
  for (const Case& c : cases) {
    pca::CompressOptions o;
    o.components = c.components;
    o.transform = c.transform;
    test::WriteAndCompress(dir.Path(), test::TinyOnionHeader(5, 4, kCounts, c.channels, c.hdr), 4, c.lo, c.hi, o);
    const format::PcaBtf pca = format::ReadPcaBtf(dir.File("m.pcaBTF"));
    const pca::PcaDecoder d(pca);
    pca::PcaOpenCL gpu(d, *context_);
    constexpr std::size_t kCount = 3000;
    std::vector<std::uint32_t> texels, samples;
    pca::RandomLookups(d, kCount, texels, samples, 77);
    std::vector<float> cpp(kCount * c.channels), cl(kCount * c.channels);
    d.DecodeSamples(texels, samples, cpp);
    gpu.DecodeSamples(texels, samples, cl);
    const double scale = c.hdr ? double{c.hi} : 1.0;  // HDR: relative to the data's magnitude
    EXPECT_LT(test::MaxAbs(cpp, cl), kOpenCLTolerance * scale) << c.transform << " samples";
    const std::vector<float> queries = pca::RandomQueries(kCount, 99);
    for (auto mode : {pca::Interpolation::kNearest, pca::Interpolation::kAngular4D, pca::Interpolation::kFull6D}) {
      for (auto wrap : {pca::Wrap::kTile, pca::Wrap::kClamp}) {
        d.Evaluate(queries, mode, wrap, cpp);
        gpu.Evaluate(queries, mode, wrap, cl);
        for (float v : cl) ASSERT_TRUE(std::isfinite(v));
        EXPECT_LT(test::MaxAbs(cpp, cl), kOpenCLTolerance * scale)
            << c.transform << " mode " << int(mode) << " wrap " << int(wrap);
      }
    }
  }
}

TEST_F(PcaOpenCLTest, OutOfRangeLookupsAreRefusedOnBothPaths) {
  test::TempDir dir;
  pca::CompressOptions o;
  o.components = {1};
  test::WriteAndCompress(dir.Path(), test::TinyOnionHeader(2, 2, kCounts), 1, 0.0f, 1.0f, o);
  const format::PcaBtf pca = format::ReadPcaBtf(dir.File("m.pcaBTF"));
  const pca::PcaDecoder d(pca);
  pca::PcaOpenCL gpu(d, *context_);
  const std::vector<std::uint32_t> texels = {4}, samples = {0};
  std::vector<float> out(3);
  EXPECT_THROW(d.DecodeSamples(texels, samples, out), UsageError);
  EXPECT_THROW(gpu.DecodeSamples(texels, samples, out), UsageError);
}

}  // namespace
}  // namespace btf
