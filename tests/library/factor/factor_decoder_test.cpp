// btf::factor::FactorDecoder against the encoder's own decode (DecodeChannel): every sample, grid
// queries, 4D and 6D queries as weighted sums of what they read, both basis storages, threads,
// the colour domains and the errors bad input gets.
#include "btfcut/factor/factor_decoder.h"
#include "btfcut/factor/transform_coding.h"

#include "btfcut/errors.h"
#include "common/onion_slices.h"
#include "evaluator/evaluator_common.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace btf::factor {
namespace {

constexpr std::uint32_t kWidth = 6, kHeight = 5;
constexpr std::uint32_t kCounts[4] = {8, 3, 4, 5};  // 480 samples

std::vector<float> Steps(std::uint32_t n, double lo, double hi) {
  std::vector<float> v(n);
  for (std::uint32_t i = 0; i < n; ++i) v[i] = static_cast<float>(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
  return v;
}

FactorAxes Axes() {
  FactorAxes a;
  a.width = kWidth;
  a.height = kHeight;
  const double pi = std::numbers::pi;
  a.axes[0] = Steps(kCounts[0], 0.0, 2 * pi * (kCounts[0] - 1) / kCounts[0]);  // periodic: no 2 pi twice
  a.axes[1] = Steps(kCounts[1], 0.0, 1.3);
  a.axes[2] = Steps(kCounts[2], -1.4, 1.4);
  a.axes[3] = Steps(kCounts[3], -1.4, 1.4);
  return a;
}

std::uint32_t Samples() { return kCounts[0] * kCounts[1] * kCounts[2] * kCounts[3]; }

// Texels x samples: a mean, rank 3 with decaying singular values and a little noise, in [lo, hi] roughly.
RowMatrix Channel(unsigned seed, float lo, float hi) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  const Eigen::Index t = kWidth * kHeight, s = Samples();
  RowMatrix a(t, 3), b(3, s);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n(rng);
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = n(rng);
  b.row(1) *= 0.3f;
  b.row(2) *= 0.1f;
  RowMatrix x = a * b * (0.05f * (hi - lo));
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += 0.5f * (lo + hi) + 0.002f * (hi - lo) * n(rng);
  return x;
}

std::vector<CodedChannel> Code(double step, std::uint32_t channels = 3) {
  std::vector<CodedChannel> coded;
  TransformCodingOptions o;
  o.step = step;
  for (std::uint32_t c = 0; c < channels; ++c) coded.push_back(EncodeChannel(Channel(11 + c, 0.1f, 0.9f), o));
  return coded;
}

// The reference: DecodeChannel's matrices, per (texel, sample) in the material's channels.
struct Reference {
  std::vector<RowMatrix> channels;
  ColourDomain domain;
  std::vector<float> At(std::uint32_t t, std::uint32_t s) const {
    std::vector<float> v;
    for (const RowMatrix& m : channels) v.push_back(m(t, s));
    FromColourDomain(domain, v);
    return v;
  }
};

Reference MakeReference(const std::vector<CodedChannel>& coded, ColourDomain domain) {
  Reference r{{}, domain};
  for (const CodedChannel& c : coded) r.channels.push_back(DecodeChannel(c));
  return r;
}

std::vector<float> RandomQueries(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float pi = std::numbers::pi_v<float>;
  std::vector<float> q;
  for (std::size_t i = 0; i < count; ++i) {
    q.insert(q.end(), {u(rng), u(rng), 2 * pi * u(rng), std::acos(u(rng)), 2 * pi * u(rng), std::acos(u(rng))});
  }
  return q;
}

// The taps of a query as the Evaluator makes them (evaluator_common.h), for the reference sums.
struct Taps {
  shared::BtfTaps x, y, d[4];
};
Taps MakeTaps(const FactorAxes& a, const float* q, int interpolation) {
  Taps t;
  t.x = shared::BtfTexelTaps(q[0], a.width, BTF_WRAP_TILE, interpolation == BTF_INTERP_FULL);
  t.y = shared::BtfTexelTaps(q[1], a.height, BTF_WRAP_TILE, interpolation == BTF_INTERP_FULL);
  const shared::BtfOnionSlicesF light = shared::BtfSphericalToOnionSlicesFastF(q[2], q[5], q[4]);
  const float c[4] = {q[2], q[3], light.alpha, light.beta};
  for (int j = 0; j < 4; ++j)
    t.d[j] = shared::BtfAxisTaps(a.axes[j].data(), kCounts[j], c[j], j == 0, interpolation == BTF_INTERP_NEAREST);
  return t;
}

// Sum over the 16 corners of w * the texel's value in the material's channels (the onionBTF
// sampler's blend; for the linear domains the same as blending the coded values).
std::vector<float> AngularSum(const Reference& r, std::uint32_t texel, const Taps& t) {
  std::vector<double> sum(r.channels.size(), 0.0);
  std::vector<float> value(r.channels.size());
  for (std::uint32_t corner = 0; corner < 16; ++corner) {
    double w = 1;
    std::uint32_t s = 0;
    for (int j = 0; j < 4; ++j) {
      const bool upper = (corner >> j) & 1u;
      s = s * kCounts[j] + (upper ? t.d[j].i1 : t.d[j].i0);
      w *= upper ? double{t.d[j].w} : 1.0 - double{t.d[j].w};
    }
    for (std::size_t c = 0; c < sum.size(); ++c) value[c] = r.channels[c](texel, s);
    FromColourDomain(r.domain, value);
    for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += w * double{value[c]};
  }
  return std::vector<float>(sum.begin(), sum.end());
}

// Tolerance: the decoder sums in float in another order than DecodeChannel (mean and components
// in one pass, 8 lanes); values are O(1) with up to ~8 terms of O(0.1-1), so float rounding stays
// within a few 1e-6. 2e-5 allows that with margin; a wrong column, scale or corner is >= 1e-3.
constexpr float kTolerance = 2e-5f;

TEST(FactorDecoder, EverySampleIsWhatTheEncoderDecodes) {
  for (ColourDomain domain : {ColourDomain::kIdentity, ColourDomain::kYCbCr, ColourDomain::kSquareRootYCbCr}) {
    const std::vector<CodedChannel> coded = Code(0.01);
    const FactorDecoder d(coded, domain, Axes());
    ASSERT_TRUE(d.IntegerBasis());
    EXPECT_EQ(d.Columns() % FactorDecoder::kLanes, 0u);
    const Reference r = MakeReference(coded, domain);
    std::vector<float> out(3);
    for (std::uint32_t t = 0; t < kWidth * kHeight; ++t) {
      for (std::uint32_t s = 0; s < Samples(); ++s) {
        d.DecodeSample(t, s, out);
        const std::vector<float> want = r.At(t, s);
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[c], want[c], kTolerance) << int(domain) << " " << t << " " << s;
      }
    }
  }
}

TEST(FactorDecoder, FourDQueriesAreTheWeightedSumOfTheirCorners) {
  for (ColourDomain domain : {ColourDomain::kIdentity, ColourDomain::kYCbCr, ColourDomain::kSquareRootYCbCr}) {
    const std::vector<CodedChannel> coded = Code(0.01);
    const FactorAxes axes = Axes();
    const FactorDecoder d(coded, domain, axes);
    const Reference r = MakeReference(coded, domain);
    constexpr std::size_t kCount = 500;  // not a multiple of the batch: the last batch is partial
    const std::vector<float> q = RandomQueries(kCount, 5);
    std::vector<float> out(kCount * 3);
    d.Evaluate(q, BTF_INTERP_ANGULAR, BTF_WRAP_TILE, out);
    for (std::size_t i = 0; i < kCount; ++i) {
      const Taps t = MakeTaps(axes, &q[i * 6], BTF_INTERP_ANGULAR);
      const std::vector<float> want = AngularSum(r, t.y.i0 * kWidth + t.x.i0, t);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(out[i * 3 + c], want[c], kTolerance) << int(domain) << " query " << i;
    }
  }
}

TEST(FactorDecoder, NearestQueriesAtGridPointsGiveTheSamples) {
  const std::vector<CodedChannel> coded = Code(0.01);
  const FactorAxes axes = Axes();
  const FactorDecoder d(coded, ColourDomain::kYCbCr, axes);
  const Reference r = MakeReference(coded, ColourDomain::kYCbCr);
  std::vector<float> q, want;
  for (std::uint32_t t = 0; t < kWidth * kHeight; t += 7) {
    for (std::uint32_t s = 0; s < Samples(); s += 13) {
      const std::uint32_t ib = s % kCounts[3], ia = s / kCounts[3] % kCounts[2],
                          iv = s / (kCounts[3] * kCounts[2]) % kCounts[1],
                          iz = s / (kCounts[3] * kCounts[2] * kCounts[1]);
      const float viewAzimuth = axes.axes[0][iz];
      const shared::BtfDirectionF light =
          shared::BtfOnionSlicesToLightF(viewAzimuth, shared::BtfOnionSlicesF{axes.axes[2][ia], axes.axes[3][ib]});
      float lightAzimuth = std::atan2(light.y, light.x);
      if (lightAzimuth < 0) lightAzimuth += 2 * std::numbers::pi_v<float>;
      q.insert(q.end(), {(float(t % kWidth) + 0.5f) / kWidth, (float(t / kWidth) + 0.5f) / kHeight, viewAzimuth,
                         axes.axes[1][iv], lightAzimuth, std::atan2(std::hypot(light.x, light.y), light.z)});
      const std::vector<float> v = r.At(t, s);
      want.insert(want.end(), v.begin(), v.end());
    }
  }
  std::vector<float> out(want.size());
  d.Evaluate(q, BTF_INTERP_NEAREST, BTF_WRAP_CLAMP, out);
  // The fast Onion-Slices conversion is within 1e-6 rad of the grid, so nearest finds the sample.
  for (std::size_t i = 0; i < want.size(); ++i) ASSERT_NEAR(out[i], want[i], kTolerance) << i;
}

TEST(FactorDecoder, SixDLerpsTheFourTexelsInTheMaterialsChannels) {
  const std::vector<CodedChannel> coded = Code(0.01);
  const FactorAxes axes = Axes();
  const ColourDomain domain = ColourDomain::kSquareRootYCbCr;  // not linear: the lerp's place shows
  const FactorDecoder d(coded, domain, axes);
  const Reference r = MakeReference(coded, domain);
  constexpr std::size_t kCount = 200;
  const std::vector<float> q = RandomQueries(kCount, 8);
  std::vector<float> out(kCount * 3);
  d.Evaluate(q, BTF_INTERP_FULL, BTF_WRAP_TILE, out);
  for (std::size_t i = 0; i < kCount; ++i) {
    const Taps t = MakeTaps(axes, &q[i * 6], BTF_INTERP_FULL);
    const std::vector<float> a = AngularSum(r, t.y.i0 * kWidth + t.x.i0, t),
                             b = AngularSum(r, t.y.i0 * kWidth + t.x.i1, t),
                             e = AngularSum(r, t.y.i1 * kWidth + t.x.i0, t),
                             f = AngularSum(r, t.y.i1 * kWidth + t.x.i1, t);
    for (int c = 0; c < 3; ++c) {
      const float top = a[c] + t.x.w * (b[c] - a[c]), bottom = e[c] + t.x.w * (f[c] - e[c]);
      ASSERT_NEAR(out[i * 3 + c], top + t.y.w * (bottom - top), kTolerance) << i;
    }
  }
}

TEST(FactorDecoder, CodesBeyondSixteenBitsGoToAFloatBasisWithTheSameValues) {
  // Step 1e-6 on values of order 0.1: basis codes of order 1e5 do not fit int16.
  const std::vector<CodedChannel> coded = Code(1e-6, 1);
  const FactorDecoder d(coded, ColourDomain::kIdentity, Axes());
  EXPECT_FALSE(d.IntegerBasis());
  const Reference r = MakeReference(coded, ColourDomain::kIdentity);
  std::vector<float> out(1);
  for (std::uint32_t s = 0; s < Samples(); s += 3) {
    d.DecodeSample(4, s, out);
    ASSERT_NEAR(out[0], r.At(4, s)[0], kTolerance) << s;
  }
}

TEST(FactorDecoder, ThreadsGiveTheSameBits) {
  const std::vector<CodedChannel> coded = Code(0.01);
  const FactorDecoder d(coded, ColourDomain::kYCbCr, Axes());
  const std::vector<float> q = RandomQueries(5000, 3);
  std::vector<float> one(5000 * 3), two(5000 * 3);
  for (int mode : {BTF_INTERP_NEAREST, BTF_INTERP_ANGULAR, BTF_INTERP_FULL}) {
    d.Evaluate(q, mode, BTF_WRAP_TILE, one, 1);
    d.Evaluate(q, mode, BTF_WRAP_TILE, two, 2);
    EXPECT_EQ(one, two) << mode;
    for (float v : one) ASSERT_TRUE(std::isfinite(v));
  }
}

TEST(FactorDecoder, ColourDomainsRoundTripOverTheHdrRange) {
  for (ColourDomain domain : {ColourDomain::kYCbCr, ColourDomain::kSquareRootYCbCr}) {
    for (float v : {0.0f, 1e-6f, 0.01f, 0.5f, 1.0f, 40.0f, 3000.0f}) {
      std::vector<float> rgb = {v, 0.5f * v, 2.0f * v}, x = rgb;
      ToColourDomain(domain, x);
      FromColourDomain(domain, x);
      // float: the 3x3 matrices' rounding, relative to the largest channel (square root: doubled).
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(x[c], rgb[c], 2e-6f * (1.0f + 2.0f * v)) << int(domain) << " " << v;
    }
  }
  std::vector<float> negative = {-0.25f, 0.0f, 0.0f};
  ToColourDomain(ColourDomain::kSquareRootYCbCr, negative);
  FromColourDomain(ColourDomain::kSquareRootYCbCr, negative);
  EXPECT_NEAR(negative[0], -0.25f, 1e-6f) << "signed square roots keep a negative value's sign";
}

TEST(FactorDecoder, BadInputIsAUsageError) {
  std::vector<CodedChannel> coded = Code(0.01);
  EXPECT_THROW(FactorDecoder(std::span(coded).first(1), ColourDomain::kYCbCr, Axes()), UsageError);
  EXPECT_THROW(FactorDecoder({}, ColourDomain::kIdentity, Axes()), UsageError);
  FactorAxes small = Axes();
  small.width = 3;
  EXPECT_THROW(FactorDecoder(coded, ColourDomain::kYCbCr, small), UsageError);
  FactorAxes empty = Axes();
  empty.axes[2].clear();
  EXPECT_THROW(FactorDecoder(coded, ColourDomain::kYCbCr, empty), UsageError);
  const FactorDecoder d(coded, ColourDomain::kYCbCr, Axes());
  std::vector<float> out(3), q(6, 0.5f);
  EXPECT_THROW(d.DecodeSample(kWidth * kHeight, 0, out), UsageError);
  EXPECT_THROW(d.DecodeSample(0, Samples(), out), UsageError);
  EXPECT_THROW(d.Evaluate(q, 7, BTF_WRAP_TILE, out), UsageError);
  EXPECT_THROW(d.Evaluate(std::span(q).first(5), BTF_INTERP_ANGULAR, BTF_WRAP_TILE, out), UsageError);
  coded[1].basisCodes.pop_back();
  EXPECT_THROW(FactorDecoder(coded, ColourDomain::kYCbCr, Axes()), UsageError);
}

}  // namespace
}  // namespace btf::factor
