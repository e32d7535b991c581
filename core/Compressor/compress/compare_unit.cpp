// The SSIM compare units: window statistics precomputed once per input block in double, the N x M
// comparison on the backend (kernel or reference), then first/best selection per task.
#include "compress/compare_unit.h"

#include "btfcut/errors.h"

#include <map>

namespace btf::compress {
namespace {

struct SsimPrepared final : PreparedBlocks {
  std::uint32_t elements = 0;
  float centreWeight = 1;
  std::vector<float> stats, centre, mean;  // per task: E x 4, E, 1
};

}  // namespace

SsimCompareUnit::SsimCompareUnit(const CompareUnitConfig& config, bool scaling, Backend& backend)
    : scaling_(scaling), backend_(backend),
      c1_(static_cast<float>((config.k1 * config.range) * (config.k1 * config.range))),
      c2_(static_cast<float>((config.k2 * config.range) * (config.k2 * config.range))) {}

std::unique_ptr<PreparedBlocks> SsimCompareUnit::Prepare(const Window& window, const mlvq::NodeLayout& node,
                                                         std::uint64_t blockSamples, std::span<const Task> tasks) {
  auto prepared = std::make_unique<SsimPrepared>();
  const std::uint32_t k = node.channelCount;
  const auto elements_ = static_cast<std::uint32_t>(blockSamples * k);
  const float centreWeight_ = window.weights[window.centre];
  const double wc = centreWeight_;
  prepared->elements = elements_;
  prepared->centreWeight = centreWeight_;
  std::vector<float>& stats_ = prepared->stats;
  std::vector<float>& centre_ = prepared->centre;
  std::vector<float>& mean_ = prepared->mean;
  stats_.assign(tasks.size() * elements_ * 4, 0.0f);
  centre_.assign(tasks.size() * elements_, 0.0f);
  mean_.assign(tasks.size(), 0.0f);
  std::vector<double> mu(elements_), b(elements_);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    std::fill(mu.begin(), mu.end(), 0.0);
    std::fill(b.begin(), b.end(), 0.0);
    for (std::uint32_t t = 0; t < window.texels; ++t) {
      const double w = window.weights[t];
      const float* x = window.At(node.plane, t, tasks[i].offset);
      for (std::uint64_t s = 0; s < blockSamples; ++s) {
        for (std::uint32_t c = 0; c < k; ++c) mu[s * k + c] += w * static_cast<double>(x[s * node.planeChannels + node.channelFirst + c]);
      }
    }
    const float* xc = window.At(node.plane, window.centre, tasks[i].offset);
    for (std::uint32_t t = 0; t < window.texels; ++t) {
      if (t == window.centre) continue;
      const double w = window.weights[t];
      const float* x = window.At(node.plane, t, tasks[i].offset);
      for (std::uint64_t s = 0; s < blockSamples; ++s) {
        for (std::uint32_t c = 0; c < k; ++c) {
          const double d = static_cast<double>(x[s * node.planeChannels + node.channelFirst + c]) - mu[s * k + c];
          b[s * k + c] += w * d * d;
        }
      }
    }
    double sum = 0;
    for (std::uint64_t s = 0; s < blockSamples; ++s) {
      for (std::uint32_t c = 0; c < k; ++c) {
        const std::uint64_t j = s * k + c;
        const double value = xc[s * node.planeChannels + node.channelFirst + c];
        const double e = value - mu[j];
        float* st = &stats_[(i * elements_ + j) * 4];
        st[0] = static_cast<float>(mu[j]);
        st[1] = static_cast<float>(b[j] + wc * e * e);  // sigma_x^2
        st[2] = static_cast<float>(-wc * e);            // a: the weighted rest sums to -w_c e
        st[3] = static_cast<float>(b[j]);
        centre_[i * elements_ + j] = static_cast<float>(e);
        sum += value;
      }
    }
    mean_[i] = static_cast<float>(sum / elements_);
  }
  return prepared;
}

void SsimCompareUnit::Compare(const PreparedBlocks& preparedBlocks, std::span<const std::uint32_t> which,
                              std::span<const float> candidates, std::uint32_t count, std::uint32_t firstRow,
                              double threshold, bool terminateEarly, std::span<SearchResult> results) {
  if (which.empty() || count == 0) return;
  const auto& prepared = dynamic_cast<const SsimPrepared&>(preparedBlocks);
  const std::uint32_t elements_ = prepared.elements;
  const float centreWeight_ = prepared.centreWeight;
  const std::vector<float>& stats_ = prepared.stats;
  const std::vector<float>& centre_ = prepared.centre;
  const std::vector<float>& mean_ = prepared.mean;
  const std::size_t n = which.size();
  subStats_.resize(n * elements_ * 4);
  subCentre_.resize(n * elements_);
  subMean_.resize(n);
  cutoff_.assign(n, terminateEarly ? static_cast<float>(threshold) : -2.0f);
  for (std::size_t i = 0; i < n; ++i) {
    std::copy_n(stats_.begin() + static_cast<std::ptrdiff_t>(which[i] * elements_ * 4), elements_ * 4,
                subStats_.begin() + static_cast<std::ptrdiff_t>(i * elements_ * 4));
    std::copy_n(centre_.begin() + static_cast<std::ptrdiff_t>(which[i] * elements_), elements_,
                subCentre_.begin() + static_cast<std::ptrdiff_t>(i * elements_));
    subMean_[i] = mean_[which[i]];
  }
  similarity_.resize(n * count);
  scale_.resize(n * count);
  CompareInput in;
  in.stats = subStats_;
  in.centre = subCentre_;
  in.inputMean = subMean_;
  in.cutoff = cutoff_;
  in.candidates = candidates.first(std::uint64_t{count} * elements_);
  in.tasks = static_cast<std::uint32_t>(n);
  in.candidateCount = count;
  in.elements = elements_;
  in.centreWeight = centreWeight_;
  in.c1 = c1_;
  in.c2 = c2_;
  in.scaling = scaling_;
  backend_.Compare(in, similarity_, scale_);
  comparisons_ += n * count;
  for (std::size_t i = 0; i < n; ++i) {
    SearchResult& r = results[which[i]];
    for (std::uint32_t m = 0; m < count; ++m) {
      const float sim = similarity_[i * count + m];
      const float scale = scale_[i * count + m];
      if (r.first == SearchResult::kNone && static_cast<double>(sim) >= threshold) {
        r.first = firstRow + m;
        r.firstSimilarity = sim;
        r.firstScale = scale;
      }
      if (sim > r.bestSimilarity) {
        r.best = firstRow + m;
        r.bestSimilarity = sim;
        r.bestScale = scale;
      }
    }
  }
}

namespace {

// The factory table: one line per compare unit type.
const std::map<std::string, CompareUnitMaker>& Registry() {
  static const std::map<std::string, CompareUnitMaker> registry = {
      {"SSIM", [](const CompareUnitConfig& c, Backend& b) { return std::make_unique<SsimCompareUnit>(c, false, b); }},
      {"SSIMScaling", [](const CompareUnitConfig& c, Backend& b) { return std::make_unique<SsimCompareUnit>(c, true, b); }},
  };
  return registry;
}

}  // namespace

const CompareUnitMaker* FindCompareUnitType(const std::string& type) {
  const auto it = Registry().find(type);
  return it == Registry().end() ? nullptr : &it->second;
}

std::vector<std::string> CompareUnitTypes() {
  std::vector<std::string> names;
  for (const auto& [name, maker] : Registry()) names.push_back(name);
  return names;
}

}  // namespace btf::compress
