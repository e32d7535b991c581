// Gaussian-RBF interpolation weights of one query from its k nearest samples (thesis 4.3, 6.2.2),
// the C++ side of data/OpenCL/resampler/rbf_system.h, which holds the one definition of the solve.
#pragma once

#include "resample/knn.h"
#include "resample/sample_space.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace btf::resample {

struct RbfParams {
  // phi(r) = exp(-(eps r)^2). adaptive: eps = epsilon / (mean distance of the query to its k
  // samples), which keeps the system's conditioning independent of how densely a region was measured.
  double epsilon = 1.0;
  bool adaptive = true;
  double regularization = 1e-10;  // lambda0 added to the Gram diagonal; raised x1000 on failure
  bool normalize = true;          // weights sum to 1: constants are reproduced exactly
};

// The kinds of rbf_system.h's BTF_RBF_* statuses.
enum class RbfStatus : int { kSolved = 0, kExact = 1, kRegularized = 2, kFallback = 3 };

// Thread-safe counters of statuses; Log() reports the unusual ones once per process and key.
struct RbfStatusCounts {
  std::atomic<std::uint64_t> solved{0}, exact{0}, regularized{0}, fallback{0};
  void Add(RbfStatus status);
  void Log(const std::string& who) const;
};

// weights: k values out. centers: the k neighbours' reference indices.
RbfStatus SolveRbfWeights(std::span<const Feature> references, const std::uint32_t* centers, std::size_t k,
                          const Feature& query, const RbfParams& params, double* weights);

}  // namespace btf::resample
