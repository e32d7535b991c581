// btf::factor::EncodeChannel / DecodeChannel / CodedBytes on matrices whose best factorization is
// known: low rank plus noise, constant, black, a single texel; and the errors bad input gets.
#include "btfcut/factor/transform_coding.h"

#include "btfcut/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace btf::factor {
namespace {

constexpr Eigen::Index kTexels = 96;
constexpr Eigen::Index kSamples = 200;

// kTexels x kSamples: a per-sample mean, rank 4 with singular values of order 10, Gaussian noise.
RowMatrix LowRankPlusNoise(double noise, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd a(kTexels, 4), b(4, kSamples);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n(rng) / std::sqrt(double{kTexels});
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = n(rng) / std::sqrt(double{kSamples});
  const Eigen::Vector4d sigma(20, 10, 5, 2.5);
  Eigen::MatrixXd x = a * sigma.asDiagonal() * b;
  for (Eigen::Index s = 0; s < kSamples; ++s) x.col(s).array() += 0.5 + 0.3 * std::sin(0.1 * double(s));
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += noise * n(rng);
  return x.cast<float>();
}

double Rmse(const RowMatrix& a, const RowMatrix& b) {
  return std::sqrt((a.cast<double>() - b.cast<double>()).squaredNorm() / double(a.size()));
}

// The error of the best rank-k approximation of the centred matrix (what no coding can beat).
double TruncationRmse(const RowMatrix& x, Eigen::Index k) {
  const Eigen::MatrixXd c = x.cast<double>().rowwise() - x.cast<double>().colwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(c);
  const Eigen::VectorXd s = svd.singularValues();
  return std::sqrt(s.tail(s.size() - k).squaredNorm() / double(x.size()));
}

TEST(TransformCoding, KeepsTheSignalsComponentsAndMeetsTheRoundingBound) {
  const RowMatrix x = LowRankPlusNoise(1e-4);
  for (double step : {0.02, 0.005, 0.001}) {
    TransformCodingOptions o;
    o.step = step;
    const CodedChannel coded = EncodeChannel(x, o);
    // The noise's components have sigma ~ 1e-4 (sqrt(96) + sqrt(200)) ~ 2.4e-3, so sigma v rounds
    // to zero at every one of these steps: exactly the four of the signal survive.
    EXPECT_EQ(coded.Components(), 4u) << step;
    // Rounding sigma v and the coefficients to `step` adds, per element, step^2 / 12 times
    // K / samples (coefficient errors through the unit basis) plus K / texels (basis errors through
    // the unit coefficients); the 8-bit mean's rounding is refitted away along the basis only, so
    // its quantum^2 / 12 stays. The factor 1.5 covers rounding errors that are not quite uniform and
    // independent at a few codes per element; a scale off by 2 (step^2 / sigma) fails it (a
    // dropped refit fails the monotony and HDR tests below).
    const double quantum = (double{coded.meanMaximum} - double{coded.meanMinimum}) / 255.0;
    const double bound =
        1.5 * std::sqrt(std::pow(TruncationRmse(x, 4), 2) +
                        step * step / 12.0 * 4.0 * (1.0 / kSamples + 1.0 / kTexels) + quantum * quantum / 12.0);
    EXPECT_LE(Rmse(DecodeChannel(coded), x), bound) << "step " << step;
  }
}

TEST(TransformCoding, ACoarserStepGivesFewerBytesAndMoreError) {
  const RowMatrix x = LowRankPlusNoise(0.01);
  double lastError = 0;
  std::uint64_t lastBytes = std::numeric_limits<std::uint64_t>::max();
  std::uint32_t lastComponents = std::numeric_limits<std::uint32_t>::max();
  for (double step : {0.001, 0.004, 0.016, 0.064, 0.256, 2.048}) {
    TransformCodingOptions o;
    o.step = step;
    const CodedChannel coded = EncodeChannel(x, o);
    const double error = Rmse(DecodeChannel(coded), x);
    const std::uint64_t bytes = CodedBytes(coded);
    EXPECT_GT(error, lastError) << step;
    EXPECT_LT(bytes, lastBytes) << step;
    EXPECT_LE(coded.Components(), lastComponents) << step;  // the step chooses K
    lastError = error;
    lastBytes = bytes;
    lastComponents = coded.Components();
  }
  // At 2.048 the smallest signal component (sigma 2.5, sigma v below 0.7) rounds to zero.
  EXPECT_LT(lastComponents, 4u);
}

TEST(TransformCoding, DecodingIsTheDocumentedSumOfCodes) {
  const RowMatrix x = LowRankPlusNoise(0.01);
  const CodedChannel coded = EncodeChannel(x, {});
  const RowMatrix decoded = DecodeChannel(coded);
  for (auto [t, s] : {std::pair<std::uint32_t, std::uint32_t>{0, 0}, {17, 123}, {95, 199}}) {
    double v = double{coded.Mean(s)};
    for (std::uint32_t k = 0; k < coded.Components(); ++k) {
      v += double{coded.scales[k]} * coded.coefficientCodes[std::size_t{k} * coded.texels + t] *
           coded.basisCodes[std::size_t{k} * coded.samples + s];
    }
    EXPECT_NEAR(double{decoded(t, s)}, v, 1e-5) << t << " " << s;  // float sums of 4 terms
    EXPECT_FLOAT_EQ(coded.scales[0], float(coded.step * coded.step / double{coded.singularValues[0]}));
  }
}

TEST(TransformCoding, TheCapLimitsTheComponents) {
  TransformCodingOptions o;
  o.step = 0.001;
  o.maxComponents = 2;
  const RowMatrix x = LowRankPlusNoise(1e-4);
  const CodedChannel coded = EncodeChannel(x, o);
  EXPECT_EQ(coded.Components(), 2u);
  EXPECT_LE(Rmse(DecodeChannel(coded), x), 1.5 * TruncationRmse(x, 2));
}

TEST(TransformCoding, TexelsWithoutVarianceNeedNoComponents) {
  RowMatrix x(kTexels, kSamples);
  for (Eigen::Index s = 0; s < kSamples; ++s) x.col(s).setConstant(0.2f + 0.001f * float(s));
  const CodedChannel coded = EncodeChannel(x, {});
  EXPECT_EQ(coded.Components(), 0u);
  EXPECT_EQ(CodedBytes(coded), std::uint64_t(kSamples) + 8);
  const double quantum = (double{coded.meanMaximum} - double{coded.meanMinimum}) / 255.0;
  const RowMatrix decoded = DecodeChannel(coded);
  EXPECT_TRUE(decoded.allFinite());
  EXPECT_LE(double{(decoded - x).cwiseAbs().maxCoeff()}, 0.5 * quantum + 1e-7);  // the 8-bit mean's rounding
}

TEST(TransformCoding, BlackAndSingleTexelInputsAreExactOrMeanOnly) {
  const RowMatrix black = RowMatrix::Zero(kTexels, kSamples);
  const CodedChannel b = EncodeChannel(black, {});
  EXPECT_EQ(b.Components(), 0u);
  EXPECT_EQ(DecodeChannel(b).cwiseAbs().maxCoeff(), 0.0f);

  const RowMatrix one = LowRankPlusNoise(0.01).topRows(1);
  const CodedChannel c = EncodeChannel(one, {});
  EXPECT_EQ(c.Components(), 0u);  // one texel: the mean is all there is
  const double quantum = (double{c.meanMaximum} - double{c.meanMinimum}) / 255.0;
  EXPECT_LE(double{(DecodeChannel(c) - one).cwiseAbs().maxCoeff()}, 0.5 * quantum + 1e-6);
}

TEST(TransformCoding, HdrRangeStaysFinite) {
  // Eight decades across texels (a lamp's peak beside black): codes of 31 bits at most, no NaN.
  RowMatrix x = LowRankPlusNoise(0.01);
  x.row(0) *= 1e6f;
  x.row(1) *= 1e-2f;
  TransformCodingOptions o;
  o.step = 1.0;
  const CodedChannel coded = EncodeChannel(x, o);
  const RowMatrix decoded = DecodeChannel(coded);
  EXPECT_TRUE(decoded.allFinite());
  EXPECT_LT(Rmse(decoded, x), 1e-3 * double{x.cwiseAbs().maxCoeff()});
}

TEST(TransformCoding, BadStepsAndValuesAreErrorsThatSaySo) {
  const RowMatrix x = LowRankPlusNoise(0.01);
  for (double step : {0.0, -0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    TransformCodingOptions o;
    o.step = step;
    try {
      EncodeChannel(x, o);
      ADD_FAILURE() << "step " << step << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("step"), std::string::npos) << e.what();
    }
  }
  TransformCodingOptions tiny;
  tiny.step = 1e-12;  // codes of 1e13: beyond 31 bits
  EXPECT_THROW(EncodeChannel(x, tiny), Error);
  RowMatrix bad = x;
  bad(5, 7) = std::numeric_limits<float>::quiet_NaN();
  try {
    EncodeChannel(bad, {});
    ADD_FAILURE() << "NaN accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("texel 5 sample 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace btf::factor
