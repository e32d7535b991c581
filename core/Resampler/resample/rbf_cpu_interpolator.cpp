// Weights of all queries solved in parallel once (precomputed), or every system solved again for
// each texel and applied directly (perTexel, the thesis' scheme, kept to measure what it costs).
#include "resample/rbf_cpu_interpolator.h"

#include "btfcut/errors.h"
#include "resample/parallel.h"
#include "resampler/rbf_system.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace btf::resample {

std::string DescribeRbf(const InterpolatorConfig& config) {
  return fmt::format("k={} eps={} {} reg={} normalize={} clampNegative={} viewWeight={} lightWeight={} mode={}",
                     config.k, config.rbf.epsilon, config.rbf.adaptive ? "adaptive" : "fixed",
                     config.rbf.regularization, config.rbf.normalize ? 1 : 0, config.clampNegative ? 1 : 0,
                     config.space.viewWeight, config.space.lightWeight, ToString(config.mode));
}

std::string RbfCpuInterpolator::Describe() const { return "rbf-cpu " + DescribeRbf(config_); }

void RbfCpuInterpolator::Prepare(std::span<const Feature> references, const QuerySet& queries, std::uint32_t channels) {
  if (config_.k > BTF_RBF_MAX_K)
    throw Error(fmt::format("RBF: k = {} is above the maximum {}", config_.k, BTF_RBF_MAX_K));
  channels_ = channels;
  samplesPerTexel_ = references.size() * channels;
  valuesPerTexel_ = queries.Size() * channels;
  neighbours_ = FindNeighbours(references, queries.features, config_.k, config_.threads);
  if (config_.mode == WeightsMode::kPerTexel) {
    references_.assign(references.begin(), references.end());
    queries_ = queries.features;
    zero_ = queries.zero;
    return;
  }
  const std::size_t k = neighbours_.k;
  std::vector<double> all(queries.Size() * k);
  ParallelFor(queries.Size(), config_.threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t q = begin; q < end; ++q) {
      if (queries.zero[q]) continue;
      counts_.Add(SolveRbfWeights(references, neighbours_.Of(q), k, queries.features[q], config_.rbf, &all[q * k]));
    }
  });
  counts_.Log("rbf-cpu");
  weights_ = SparseWeights();
  for (std::size_t q = 0; q < queries.Size(); ++q) {
    if (queries.zero[q]) {
      weights_.AddRow({}, {});
    } else {
      weights_.AddRow({neighbours_.Of(q), k}, {&all[q * k], k});
    }
  }
}

void RbfCpuInterpolator::Resample(std::span<const float> texels, std::size_t count, std::span<float> out) {
  if (config_.mode == WeightsMode::kPrecomputed) {
    WeightedInterpolator::Resample(texels, count, out);
    return;
  }
  BTF_CHECK(texels.size() >= count * samplesPerTexel_);
  BTF_CHECK(out.size() >= count * valuesPerTexel_);
  const std::size_t k = neighbours_.k;
  const float floor = config_.clampNegative ? 0.0f : -std::numeric_limits<float>::infinity();
  ParallelFor(count, config_.threads, [&](std::size_t begin, std::size_t end) {
    double weights[BTF_RBF_MAX_K];
    for (std::size_t t = begin; t < end; ++t) {
      const float* texel = texels.data() + t * samplesPerTexel_;
      float* result = out.data() + t * valuesPerTexel_;
      for (std::size_t q = 0; q < queries_.size(); ++q) {
        float* value = result + q * channels_;
        std::fill_n(value, channels_, 0.0f);
        if (zero_[q]) continue;
        const std::uint32_t* centers = neighbours_.Of(q);
        counts_.Add(SolveRbfWeights(references_, centers, k, queries_[q], config_.rbf, weights));
        for (std::size_t i = 0; i < k; ++i) {
          const float w = static_cast<float>(weights[i]);
          const float* sample = texel + std::size_t{centers[i]} * channels_;
          for (std::uint32_t c = 0; c < channels_; ++c) value[c] += w * sample[c];
        }
        for (std::uint32_t c = 0; c < channels_; ++c) value[c] = std::max(value[c], floor);
      }
    }
  });
}

}  // namespace btf::resample
