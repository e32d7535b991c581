// The truncated SVD on matrices of known rank: both methods reconstruct them within float
// tolerance, agree on the singular values, and stay finite for ranks below K and zero matrices.
#include "btfcut/factor/truncated_svd.h"

#include <gtest/gtest.h>

#include <random>

namespace btf::factor {
namespace {

// rows x cols of rank `rank`: a product of Gaussian factors, fixed seed.
RowMatrix LowRank(Eigen::Index rows, Eigen::Index cols, Eigen::Index rank, unsigned seed = 5) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  Eigen::MatrixXf a(rows, rank), b(rank, cols);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n(rng);
  for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = n(rng);
  return a * b;
}

// Relative Frobenius error of projecting x onto the basis: x - x V V^T.
double ProjectionError(const RowMatrix& x, const Eigen::MatrixXf& basis) {
  const Eigen::MatrixXf residual = x - (x * basis) * basis.transpose();
  return residual.norm() / x.norm();
}

// Float data and float products: relative errors of a few 1e-7 per operation over sums of ~100
// terms; 1e-4 leaves room for the Gram matrix's squared condition and stays far below any
// truncation error (a missing component of these matrices costs > 10 %).
constexpr double kTolerance = 1e-4;

TEST(TruncatedSvd, ExactRankIsReconstructedByBothMethodsAndBothOrientations) {
  for (auto [rows, cols] : {std::pair<Eigen::Index, Eigen::Index>{40, 90}, {90, 40}}) {
    const RowMatrix x = LowRank(rows, cols, 5);
    for (SvdMethod method : {SvdMethod::kGram, SvdMethod::kRandomized}) {
      const SvdResult r = TruncatedSvd(x, 5, method);
      EXPECT_EQ(r.method, method);
      ASSERT_EQ(r.basis.cols(), 5);
      EXPECT_LT(ProjectionError(x, r.basis), kTolerance) << ToString(method) << " " << rows << "x" << cols;
      // Orthonormal basis.
      const Eigen::MatrixXf gram = r.basis.transpose() * r.basis;
      EXPECT_LT((gram - Eigen::MatrixXf::Identity(5, 5)).cwiseAbs().maxCoeff(), kTolerance);
    }
  }
}

TEST(TruncatedSvd, MethodsAgreeOnSingularValuesAndTheTruncationIsOptimal) {
  // Full rank 30 with decaying scales: truncating to K keeps the K largest directions.
  RowMatrix x = LowRank(60, 80, 30, 9);
  Eigen::JacobiSVD<Eigen::MatrixXd> reference(x.cast<double>(), Eigen::ComputeThinV);
  const SvdResult gram = TruncatedSvd(x, 6, SvdMethod::kGram);
  const SvdResult randomized = TruncatedSvd(x, 6, SvdMethod::kRandomized);
  for (int k = 0; k < 6; ++k) {
    const double s = reference.singularValues()[k];
    EXPECT_NEAR(gram.singularValues[k], s, 1e-6 * s) << k;
    // The randomized range finder on a flat spectrum (worst case): within 2 % after 3 power passes.
    EXPECT_NEAR(randomized.singularValues[k], s, 2e-2 * s) << k;
  }
  // Optimal rank-6 error (Eckart-Young): sqrt(sum of the remaining squared singular values).
  double tail = 0;
  for (Eigen::Index k = 6; k < reference.singularValues().size(); ++k)
    tail += std::pow(reference.singularValues()[k], 2);
  const double optimal = std::sqrt(tail) / x.cast<double>().norm();
  EXPECT_NEAR(ProjectionError(x, gram.basis), optimal, 1e-4);
  EXPECT_LT(ProjectionError(x, randomized.basis), optimal * 1.05);
}

TEST(TruncatedSvd, KAboveTheRankGivesZeroColumnsAndStaysFinite) {
  const RowMatrix x = LowRank(30, 50, 3);
  for (SvdMethod method : {SvdMethod::kGram, SvdMethod::kRandomized}) {
    const SvdResult r = TruncatedSvd(x, 10, method);
    ASSERT_TRUE(r.basis.allFinite());
    ASSERT_TRUE(r.singularValues.allFinite());
    EXPECT_LT(ProjectionError(x, r.basis), kTolerance);
    for (int k = 3; k < 10; ++k) EXPECT_LT(r.singularValues[k], 1e-3 * r.singularValues[0]) << k;
  }
}

TEST(TruncatedSvd, ZeroMatrixAndSingleRowAreFinite) {
  const RowMatrix zero = RowMatrix::Zero(8, 20);
  const SvdResult z = TruncatedSvd(zero, 4, SvdMethod::kAuto);
  EXPECT_TRUE(z.basis.allFinite());
  EXPECT_EQ(z.basis.cwiseAbs().maxCoeff(), 0.0f);
  const RowMatrix one = RowMatrix::Zero(1, 20);
  const SvdResult o = TruncatedSvd(one, 1, SvdMethod::kAuto);
  EXPECT_TRUE(o.basis.allFinite());
}

}  // namespace
}  // namespace btf::factor
