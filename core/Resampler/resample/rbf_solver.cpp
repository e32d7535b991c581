// Host side of the RBF solve: gathers a query's centers and calls the shared solve in double.
// The same source compiled by PoCL is what rbf_opencl runs, so the two differ only by compilation.
#include "resample/rbf_solver.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "resampler/rbf_system.h"

#include <algorithm>

namespace btf::resample {

void RbfStatusCounts::Add(RbfStatus status) {
  switch (status) {
    case RbfStatus::kSolved:
      ++solved;
      break;
    case RbfStatus::kExact:
      ++exact;
      break;
    case RbfStatus::kRegularized:
      ++regularized;
      break;
    case RbfStatus::kFallback:
      ++fallback;
      break;
  }
}

void RbfStatusCounts::Log(const std::string& who) const {
  const std::uint64_t total = solved + exact + regularized + fallback;
  log::Debug("{}: {} RBF systems: {} solved, {} exactly on a sample, {} regularized, {} fallback", who, total,
             solved.load(), exact.load(), regularized.load(), fallback.load());
  if (regularized > 0 && log::FirstTime(who + ".rbf.regularized"))
    log::Warn(
        "{}: {} of {} RBF systems were (near) singular and solved with a larger diagonal "
        "regularization (near-duplicate samples or epsilon too small)",
        who, regularized.load(), total);
  if (fallback > 0 && log::FirstTime(who + ".rbf.fallback"))
    log::Warn(
        "{}: {} of {} RBF systems could not be used (epsilon far too large or too small) and "
        "fell back to normalized Gaussian or nearest-sample weights",
        who, fallback.load(), total);
}

RbfStatus SolveRbfWeights(std::span<const Feature> references, const std::uint32_t* centers, std::size_t k,
                          const Feature& query, const RbfParams& params, double* weights) {
  if (k == 0 || k > BTF_RBF_MAX_K) throw Error(fmt::format("RBF: k = {} is outside 1..{}", k, BTF_RBF_MAX_K));
  double points[BTF_RBF_MAX_K * kFeatureDim];
  double scratch[2 * BTF_RBF_MAX_K * BTF_RBF_MAX_K];
  for (std::size_t i = 0; i < k; ++i) std::copy_n(references[centers[i]].data(), kFeatureDim, points + i * kFeatureDim);
  const int status =
      shared::BtfRbfWeights(points, query.data(), static_cast<int>(k), params.epsilon, params.adaptive ? 1 : 0,
                            params.regularization, params.normalize ? 1 : 0, scratch, weights);
  return static_cast<RbfStatus>(status);
}

}  // namespace btf::resample
