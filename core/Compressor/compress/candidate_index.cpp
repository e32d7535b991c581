// The candidate index: descriptors whose squared distance approximates 1 - block SSIM, a
// seeded random projection, and a FLANN k-means tree grown row by row.
#include "compress/candidate_index.h"

#include "compress/compare_range.h"
#include "compress/vector_types.h"

#include "btfcut/errors.h"
#include "btfcut/util/thread_pool.h"

#include <flann/flann.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace btf::compress {
namespace {

constexpr std::uint32_t kChunkRows = 1024;
constexpr std::uint64_t kProjectionChunk = 2048;  // elements per partial sum of the projection

// N(0, 1) by Box-Muller on mt19937_64 (std::normal_distribution is not the same on every standard
// library; the projection must be, or a stateBTF would resume with another index).
double Gaussian(std::mt19937_64& random) {
  const double u1 = (static_cast<double>(random() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(random() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// SplitMix64: a well-mixed seed for the rebuild that follows row `row`.
unsigned int RebuildSeed(std::uint64_t seed, std::uint64_t row) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (row + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return static_cast<unsigned int>((z ^ (z >> 31)) & 0x7fffffffu);
}

// out[d] += p_i[d] u_i over elements [begin, end) in element order, u_i = a[c] x_i + b[c] (c the
// element's channel), p_i the element's row of the projection. The default 32 dimensions stay in
// four vector registers for the whole chunk (the general loop stored them back per element,
// unsure whether `out` aliases the projection); the same products and sums in the same order, so
// the descriptor is the same bits either way (vector_types.h).
BTFCUT_AVX2_CLONES void ProjectChunk(const float* block, const float* projection, const float* a, const float* b,
                                     std::uint32_t channels, std::uint64_t begin, std::uint64_t end, std::uint32_t dims,
                                     float* out) {
  auto c = static_cast<std::uint32_t>(begin % channels);
  if (dims == 32) {
    Float8 sum[4];
    for (std::uint32_t q = 0; q < 4; ++q) sum[q] = LoadFloat8(out + 8 * q);
    for (std::uint64_t i = begin; i < end; ++i, c = c + 1 == channels ? 0 : c + 1) {
      const float u = a[c] * block[i] + b[c];
      const float* p = projection + i * 32;
      for (std::uint32_t q = 0; q < 4; ++q) sum[q] += LoadFloat8(p + 8 * q) * u;
    }
    for (std::uint32_t q = 0; q < 4; ++q) StoreFloat8(sum[q], out + 8 * q);
    return;
  }
  for (std::uint64_t i = begin; i < end; ++i, c = c + 1 == channels ? 0 : c + 1) {
    const float u = a[c] * block[i] + b[c];
    const float* p = projection + i * dims;
    for (std::uint32_t d = 0; d < dims; ++d) out[d] += p[d] * u;
  }
}

}  // namespace

CandidateIndex::CandidateIndex(std::uint64_t samples, std::uint32_t channels, bool scaling, double c1, double c2,
                               const CandidateIndexConfig& config, std::uint64_t seed, bool squareRoot)
    : samples_(samples),
      channels_(channels),
      scaling_(scaling),
      c1_(c1),
      c2_(c2),
      squareRoot_(squareRoot),
      config_(config),
      seed_(seed) {
  if (samples_ == 0 || channels_ == 0 || config_.candidates == 0 || config_.dimensions == 0) {
    throw InternalError("CandidateIndex: empty blocks or zero candidates/dimensions");
  }
  const std::uint64_t elements = samples_ * channels_;
  // Short blocks (e.g. the beta rows of the leaves) are used as they are; longer ones projected.
  if (elements <= config_.dimensions) {
    dimensions_ = static_cast<std::uint32_t>(elements) + channels_;
  } else {
    dimensions_ = config_.dimensions + channels_;
    // Gaussian entries N(0, 1/D). Cheaper ones were tried on the default weave at 64 x 64 and lost:
    // random signs (Achlioptas 2003, the same JL bound) +18 % bytes, Gaussians rounded to bytes
    // +4 % (docs/compressor.md, "Threads").
    std::mt19937_64 random(seed_);
    projection_.resize(std::uint64_t{config_.dimensions} * elements);
    const double sd = 1.0 / std::sqrt(static_cast<double>(config_.dimensions));
    for (float& p : projection_) p = static_cast<float>(sd * Gaussian(random));
  }
  query_.resize(dimensions_);
}

CandidateIndex::~CandidateIndex() = default;

// Per channel c with mean mu_c and variance s_c^2 (after division by the block mean when
// scaling, with C1, C2 divided by its square: SSIM(a x, a y; a^2 C) = SSIM(x, y; C)):
//   structure u_s = (x_s - mu_c) / sqrt(n (2 s_c^2 + C2) k): |u_x - u_y|^2 = 1 - cs when the two
//   variances are equal;
//   mean g = asinh(mu_c sqrt(2 / C1)) / sqrt(2 k): (g_x - g_y)^2 ~ (mu_x - mu_y)^2 / (2 mu^2 + C1)
//   = 1 - l near mu_x = mu_y.
// So the squared distance is about the mean over channels of (1 - l) + (1 - cs) ~ 1 - SSIM.
void CandidateIndex::Describe(const float* block, float* descriptor) const {
  const std::uint64_t n = samples_;
  const std::uint32_t k = channels_;
  std::vector<float> roots;
  if (squareRoot_) {
    roots.resize(n * k);
    for (std::uint64_t i = 0; i < n * k; ++i) roots[i] = SignedSquareRoot(block[i]);
    block = roots.data();
  }
  // Per channel sum and sum of squares in double, one pass (the variance only scales the
  // descriptor; double keeps E[y^2] - mu^2 exact enough for blocks of up to 10^6 values).
  std::vector<double> sum(k, 0.0), sum2(k, 0.0);
  for (std::uint64_t s = 0; s < n; ++s) {
    for (std::uint32_t c = 0; c < k; ++c) {
      const double v = block[s * k + c];
      sum[c] += v;
      sum2[c] += v * v;
    }
  }
  double scale = 1.0;
  if (scaling_) {
    double all = 0;
    for (std::uint32_t c = 0; c < k; ++c) all += sum[c];
    const double mean = all / static_cast<double>(n * k);
    if (mean > 1e-12) scale = 1.0 / mean;
  }
  const double c1 = std::max(c1_ * scale * scale, 1e-30), c2 = c2_ * scale * scale;
  const std::uint32_t structureDims = dimensions_ - k;
  // u_s = (scale x_s - mu) / norm = a x_s + b per channel.
  std::vector<float> a(k), b(k);
  for (std::uint32_t c = 0; c < k; ++c) {
    const double mu = scale * sum[c] / static_cast<double>(n);
    const double var = std::max(0.0, scale * scale * sum2[c] / static_cast<double>(n) - mu * mu);
    const double norm = std::sqrt(static_cast<double>(n) * (2 * var + c2) * k);
    a[c] = norm > 0 ? static_cast<float>(scale / norm) : 0.0f;
    b[c] = norm > 0 ? static_cast<float>(-mu / norm) : 0.0f;
    descriptor[structureDims + c] = static_cast<float>(std::asinh(mu * std::sqrt(2.0 / c1)) / std::sqrt(2.0 * k));
  }
  if (projection_.empty()) {
    for (std::uint64_t s = 0; s < n; ++s) {
      for (std::uint32_t c = 0; c < k; ++c) descriptor[s * k + c] = a[c] * block[s * k + c] + b[c];
    }
    return;
  }
  // Element-major projection (the inner loop runs over the output dimensions, contiguous, so it
  // vectorises), in chunks of kProjectionChunk elements whose partial sums are added in chunk
  // order: the descriptor is the same on any number of threads.
  const std::uint64_t elements = n * k;
  const std::uint64_t chunks = (elements + kProjectionChunk - 1) / kProjectionChunk;
  std::vector<float> partial(chunks * structureDims, 0.0f);
  const auto project = [&](std::size_t first, std::size_t last) {
    for (std::size_t chunk = first; chunk < last; ++chunk) {
      const std::uint64_t begin = chunk * kProjectionChunk, end = std::min(elements, begin + kProjectionChunk);
      ProjectChunk(block, projection_.data(), a.data(), b.data(), k, begin, end, structureDims,
                   &partial[chunk * structureDims]);
    }
  };
  if (chunks >= 4) {
    util::ParallelFor(chunks, project);
  } else {
    project(0, chunks);
  }
  std::fill(descriptor, descriptor + structureDims, 0.0f);
  for (std::uint64_t chunk = 0; chunk < chunks; ++chunk) {
    for (std::uint32_t d = 0; d < structureDims; ++d) descriptor[d] += partial[chunk * structureDims + d];
  }
}

float* CandidateIndex::NewRow() {
  if (rows_ % kChunkRows == 0) chunks_.push_back(std::make_unique<float[]>(std::size_t{kChunkRows} * dimensions_));
  return chunks_.back().get() + std::size_t{rows_ % kChunkRows} * dimensions_;
}

void CandidateIndex::Add(std::span<const float> blocks, std::uint32_t count) {
  const std::uint64_t elements = samples_ * channels_;
  if (blocks.size() < count * elements) throw InternalError("CandidateIndex::Add: fewer values than blocks");
  for (std::uint32_t b = 0; b < count; ++b) {
    float* row = NewRow();
    Describe(blocks.data() + b * elements, row);
    const flann::Matrix<float> point(row, 1, dimensions_);
    // One row per call and a seed per row count: the k-means tree (rebuilt when it doubles)
    // depends only on the rows so far.
    flann::seed_random(RebuildSeed(seed_, rows_));
    if (!index_) {
      index_ =
          std::make_unique<FlannIndex>(point, flann::KMeansIndexParams(16, 7, flann::FLANN_CENTERS_KMEANSPP, 0.2f));
      index_->buildIndex();
    } else {
      index_->addPoints(point, 2.0f);
    }
    ++rows_;
  }
}

void CandidateIndex::Nearest(std::span<const float> block, std::uint32_t k, std::vector<std::uint32_t>& rows) {
  rows.clear();
  if (rows_ == 0 || k == 0) return;
  k = std::min(k, rows_);
  Describe(block.data(), query_.data());
  found_.assign(k, 0);
  distances_.assign(k, 0.0f);
  flann::Matrix<float> query(query_.data(), 1, dimensions_);
  flann::Matrix<std::size_t> found(found_.data(), 1, k);
  flann::Matrix<float> distances(distances_.data(), 1, k);
  flann::SearchParams params(static_cast<int>(std::max(config_.checks, 2 * k)));
  params.sorted = true;
  const int n = index_->knnSearch(query, found, distances, k, params);
  for (int i = 0; i < std::min<int>(n, static_cast<int>(k)); ++i) {
    if (found_[i] < rows_ && std::isfinite(distances_[i])) rows.push_back(static_cast<std::uint32_t>(found_[i]));
  }
}

}  // namespace btf::compress
