// The two SVD methods. Why two: a full SVD of 64 x 64 texels x 13,552 samples (4096 x 13552) costs
// O(T D min(T, D)) with a large constant and ~0.9 GB in double; on 2 shared cores that is minutes
// per channel. The Gram matrix of the smaller side (in double, so that singular values down to
// 1e-8 of the largest keep their directions) is exact and fast while that side is small (512:
// 16 x 32 texels, ~7e9 flops for the product, ~2 s per channel on a busy core; 32 x 32 already
// took 9 s per channel). Beyond that, the randomized range
// finder needs only O(T D (K + p)) per pass in float, a few passes, and a (K + p)-sized eigen-
// problem: ~1 s per channel at 4096 x 13552 with K = 30, and the error of its leading components
// is near the optimum after 3 power iterations for the fast-decaying BTF spectra.
#include "btfcut/factor/truncated_svd.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <random>

namespace btf::factor {
namespace {

// A singular value below this fraction of the largest has no reliable direction: its basis
// column is set to zero (the coefficients then refit to zero), so NaN never escapes.
constexpr double kRelativeZero = 1e-9;

// Eigen-pairs of a symmetric matrix, largest first; eigenvalues clamped at 0 (rounding).
void DescendingEigen(const Eigen::MatrixXd& gram, Eigen::VectorXd& values, Eigen::MatrixXd& vectors) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
  if (solver.info() != Eigen::Success) throw Error("the eigen-decomposition of the Gram matrix did not converge");
  const Eigen::Index n = gram.rows();
  values.resize(n);
  vectors.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    values[i] = std::max(0.0, solver.eigenvalues()[n - 1 - i]);
    vectors.col(i) = solver.eigenvectors().col(n - 1 - i);
  }
}

// basis = a^T u diag(1 / sigma) for the first `components` columns: right singular vectors from
// left ones (a = u sigma v^T), zero where sigma is negligible.
Eigen::MatrixXf RightFromLeft(const Eigen::MatrixXd& aTransposeU, const Eigen::VectorXd& sigma,
                              std::uint32_t components) {
  Eigen::MatrixXf basis = Eigen::MatrixXf::Zero(aTransposeU.rows(), components);
  const double largest = sigma.size() ? sigma[0] : 0.0;
  for (std::uint32_t k = 0; k < components; ++k) {
    if (sigma[k] > kRelativeZero * largest && sigma[k] > 0)
      basis.col(k) = (aTransposeU.col(k) / sigma[k]).cast<float>();
  }
  return basis;
}

SvdResult Gram(const RowMatrix& x, std::uint32_t components) {
  const Eigen::MatrixXd a = x.cast<double>();
  SvdResult result;
  result.method = SvdMethod::kGram;
  Eigen::VectorXd lambda;
  Eigen::MatrixXd vectors;
  if (a.rows() <= a.cols()) {
    DescendingEigen(a * a.transpose(), lambda, vectors);  // texels x texels: left vectors
    result.singularValues = lambda.cwiseSqrt();
    result.basis = RightFromLeft(a.transpose() * vectors.leftCols(components), result.singularValues, components);
  } else {
    DescendingEigen(a.transpose() * a, lambda, vectors);  // samples x samples: right vectors
    result.singularValues = lambda.cwiseSqrt();
    result.basis = vectors.leftCols(components).cast<float>();
    const double largest = result.singularValues.size() ? result.singularValues[0] : 0.0;
    for (std::uint32_t k = 0; k < components; ++k) {
      if (!(result.singularValues[k] > kRelativeZero * largest)) result.basis.col(k).setZero();
    }
  }
  return result;
}

Eigen::MatrixXf Orthonormal(const Eigen::MatrixXf& y) {
  Eigen::HouseholderQR<Eigen::MatrixXf> qr(y);
  return qr.householderQ() * Eigen::MatrixXf::Identity(y.rows(), y.cols());
}

SvdResult Randomized(const RowMatrix& x, std::uint32_t components, std::uint64_t seed) {
  const Eigen::Index side = std::min(x.rows(), x.cols());
  const Eigen::Index width = std::min<Eigen::Index>(side, components + kOversampling);
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Eigen::MatrixXf omega(x.cols(), width);
  for (Eigen::Index j = 0; j < omega.cols(); ++j) {
    for (Eigen::Index i = 0; i < omega.rows(); ++i) omega(i, j) = normal(rng);
  }
  Eigen::MatrixXf q = Orthonormal(x * omega);  // texels x width: the range of x
  for (std::uint32_t i = 0; i < kPowerIterations; ++i) {
    const Eigen::MatrixXf z = Orthonormal(x.transpose() * q);
    q = Orthonormal(x * z);
  }
  // x ~ q b with b = q^T x (width x samples); b b^T is small: its eigen-pairs give b's SVD.
  const Eigen::MatrixXd b = (q.transpose() * x).cast<double>();
  Eigen::VectorXd lambda;
  Eigen::MatrixXd vectors;
  DescendingEigen(b * b.transpose(), lambda, vectors);
  SvdResult result;
  result.method = SvdMethod::kRandomized;
  result.singularValues = lambda.cwiseSqrt().head(components);
  result.basis = RightFromLeft(b.transpose() * vectors.leftCols(components), lambda.cwiseSqrt(), components);
  return result;
}

}  // namespace

const char* ToString(SvdMethod method) {
  switch (method) {
    case SvdMethod::kAuto:
      return "auto";
    case SvdMethod::kGram:
      return "gram";
    case SvdMethod::kRandomized:
      return "randomized";
  }
  return "?";
}

SvdResult TruncatedSvd(const RowMatrix& x, std::uint32_t components, SvdMethod method, std::uint64_t seed) {
  const std::uint64_t side = static_cast<std::uint64_t>(std::min(x.rows(), x.cols()));
  BTF_CHECK(components <= side);
  if (method == SvdMethod::kAuto) {
    // Randomized only pays while its width stays well below the smaller side.
    method = side <= kMaxAutoGramSide || 2 * (components + kOversampling) >= side ? SvdMethod::kGram
                                                                                  : SvdMethod::kRandomized;
  }
  return method == SvdMethod::kGram ? Gram(x, components) : Randomized(x, components, seed);
}

}  // namespace btf::factor
