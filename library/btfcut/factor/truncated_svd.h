// Truncated SVD of one channel's centred texel x sample matrix (Eigen): the leading right singular
// vectors (the angular basis) and the singular values, by the Gram matrix or a randomized method.
// Shared by the PCA baseline (utils/PcaBaseline) and the factor stage's encoder (factor/).
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <string>

namespace btf::factor {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

enum class SvdMethod { kAuto, kGram, kRandomized };
const char* ToString(SvdMethod method);

struct SvdResult {
  // Descending; the Gram method gives all min(texels, samples), the randomized one `components`.
  Eigen::VectorXd singularValues;
  // samples x components, orthonormal columns (a column is zero where the singular value is 0:
  // a rank below `components` leaves nothing to span).
  Eigen::MatrixXf basis;
  SvdMethod method = SvdMethod::kGram;
};

// Oversampling and power iterations of the randomized method (Halko, Martinsson, Tropp 2011).
inline constexpr std::uint32_t kOversampling = 10;
inline constexpr std::uint32_t kPowerIterations = 3;
// kAuto uses the Gram matrix up to this size of its smaller side.
inline constexpr std::uint64_t kMaxAutoGramSide = 512;

// `x`: texels x samples, already centred. components <= min(rows, columns). Deterministic (seed).
SvdResult TruncatedSvd(const RowMatrix& x, std::uint32_t components, SvdMethod method, std::uint64_t seed = 1);

}  // namespace btf::factor
