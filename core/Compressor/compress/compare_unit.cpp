// The SSIM compare units: window statistics precomputed once per input block in double, the N x M
// comparison on the backend (kernel or reference), then first/best selection per task.
#include "compress/compare_unit.h"

#include "btfcut/errors.h"
#include "compress/compare_range.h"

#include "common/mlvq_ssim.h"
#include "compressor/block_ssim.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace btf::compress {
namespace {

struct SsimPrepared final : PreparedBlocks {
  std::uint32_t elements = 0;
  float centreWeight = 1;
  std::vector<float> stats, centre, mean;  // per task: E x 4, E, 1 (window mode)
  std::uint32_t channels = 1;
  std::vector<float> blockStats;  // per task: K x 2 (block mode; centre: x - mu_x)
  // The modifiers' variants: stats and centre hold task i's variant v at i * variants + v (the
  // input scattered, compress/modifiers.h); blockStats and mean, invariant, one per task.
  std::uint32_t variants = 1;
  std::uint32_t channelFirst = 0, channelCount = 1;  // the node's channels of its plane
};

// Scatters the per-sample arrays of `tasks` into every variant.
void IntoVariants(SsimPrepared& prepared, std::size_t tasks, std::uint32_t channels, const Variants& variants) {
  prepared.variants = variants.count;
  if (variants.count == 1) return;
  prepared.centre = ScatterIntoVariants(prepared.centre, tasks, channels, variants);
  if (!prepared.stats.empty()) prepared.stats = ScatterIntoVariants(prepared.stats, tasks, 4 * channels, variants);
}

// The value a unit compares of channel `channel` of its plane (compare_range.h): the stored one,
// the luminance of LogLuv's L (color_transforms.h; L capped at 2^40 = 1e12 so that the squares
// the SSIM sums stay finite in float), u'v' less the white point LogLuv gives black, or the
// signed square root of linear RGB.
double Compared(float value, CompareDomain domain, std::uint32_t channel) {
  const double v = value;
  if (domain == CompareDomain::kLuminance) return std::exp2(256.0 * std::min(v, (40.0 + 64.0) / 256.0) - 64.0);
  if (domain == CompareDomain::kChromaOffset) return v - (channel == 1 ? 4.0 / 19.0 : 9.0 / 19.0);
  if (domain == CompareDomain::kSquareRoot) return SignedSquareRoot(v);
  return v;
}

// Block mode: the moments of the centre texel's own block, per channel, in double.
void PrepareBlocks(const Window& window, const mlvq::NodeLayout& node, std::uint64_t blockSamples,
                   std::span<const Task> tasks, CompareDomain domain, SsimPrepared& prepared) {
  const std::uint32_t k = node.channelCount;
  const std::uint32_t e = prepared.elements;
  prepared.channels = k;
  prepared.centre.assign(tasks.size() * e, 0.0f);
  prepared.blockStats.assign(tasks.size() * k * 2, 0.0f);
  prepared.mean.assign(tasks.size(), 0.0f);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const float* x = window.At(node.plane, window.centre, tasks[i].offset);
    double total = 0;
    for (std::uint32_t c = 0; c < k; ++c) {
      double sum = 0;
      const std::uint32_t channel = node.channelFirst + c;
      for (std::uint64_t s = 0; s < blockSamples; ++s)
        sum += Compared(x[s * node.planeChannels + channel], domain, channel);
      const double mu = sum / static_cast<double>(blockSamples);
      double var = 0;
      for (std::uint64_t s = 0; s < blockSamples; ++s) {
        const double d = Compared(x[s * node.planeChannels + channel], domain, channel) - mu;
        var += d * d;
        prepared.centre[i * e + s * k + c] = static_cast<float>(d);
      }
      prepared.blockStats[(i * k + c) * 2] = static_cast<float>(mu);
      prepared.blockStats[(i * k + c) * 2 + 1] = static_cast<float>(var / static_cast<double>(blockSamples));
      total += sum;
    }
    prepared.mean[i] = static_cast<float>(total / e);
  }
}

// C = (k L)^2 [WBSS04]; a unit still "auto" (before the pipeline resolved it) uses L = 1.
float SsimConstant(double k, std::optional<double> range) {
  const double l = range.value_or(1.0);
  return static_cast<float>((k * l) * (k * l));
}

}  // namespace

SsimCompareUnit::SsimCompareUnit(const CompareUnitConfig& config, bool scaling, bool block, Backend& backend)
    : scaling_(scaling),
      block_(block),
      prune_(config.prune),
      domain_(config.domain),
      index_(config.index),
      backend_(backend),
      c1_(SsimConstant(config.k1, config.range)),
      c2_(SsimConstant(config.k2, config.range)) {}

std::unique_ptr<CandidateIndex> SsimCompareUnit::MakeIndex(std::uint64_t samples, std::uint32_t channels,
                                                           std::uint64_t seed) const {
  // The descriptors approximate the block SSIM; the window SSIM is another metric.
  if (!block_ || !index_.enabled) return nullptr;
  if (domain_ == CompareDomain::kSquareRoot)
    return std::make_unique<CandidateIndex>(samples, channels, scaling_, c1_, c2_, index_, seed, true);
  if (domain_ != CompareDomain::kStored) {
    // The index describes the stored rows. Relative SSIM on luminance depends on differences of
    // L, SSIM on chroma offsets on differences of u'v' (near neutral), not on their ratios, so the
    // rows are described by their plain values: constants of 1, above every mean and variance of
    // L and u'v' (< 0.65; asinh then within 7 % of linear), make the descriptor distance about the
    // mean squared difference. No scaling: the coefficient stays 1 in these domains.
    constexpr double kEuclidean = 1.0;
    return std::make_unique<CandidateIndex>(samples, channels, false, kEuclidean, kEuclidean, index_, seed);
  }
  return std::make_unique<CandidateIndex>(samples, channels, scaling_, c1_, c2_, index_, seed);
}

std::unique_ptr<PreparedBlocks> SsimCompareUnit::Prepare(const Window& window, const mlvq::NodeLayout& node,
                                                         std::uint64_t blockSamples, std::span<const Task> tasks,
                                                         const Variants& variants) {
  if (variants.count > 1 && variants.samples != blockSamples)
    throw InternalError("Prepare: variants of another block size");
  auto prepared = std::make_unique<SsimPrepared>();
  const std::uint32_t k = node.channelCount;
  const auto elements_ = static_cast<std::uint32_t>(blockSamples * k);
  const float centreWeight_ = window.weights[window.centre];
  const double wc = centreWeight_;
  prepared->elements = elements_;
  prepared->centreWeight = centreWeight_;
  prepared->channelFirst = node.channelFirst;
  prepared->channelCount = k;
  if (block_) {
    PrepareBlocks(window, node, blockSamples, tasks, domain_, *prepared);
    IntoVariants(*prepared, tasks.size(), k, variants);
    return prepared;
  }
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
        for (std::uint32_t c = 0; c < k; ++c) {
          mu[s * k + c] +=
              w * Compared(x[s * node.planeChannels + node.channelFirst + c], domain_, node.channelFirst + c);
        }
      }
    }
    const float* xc = window.At(node.plane, window.centre, tasks[i].offset);
    for (std::uint32_t t = 0; t < window.texels; ++t) {
      if (t == window.centre) continue;
      const double w = window.weights[t];
      const float* x = window.At(node.plane, t, tasks[i].offset);
      for (std::uint64_t s = 0; s < blockSamples; ++s) {
        for (std::uint32_t c = 0; c < k; ++c) {
          const double d = Compared(x[s * node.planeChannels + node.channelFirst + c], domain_, node.channelFirst + c) -
                           mu[s * k + c];
          b[s * k + c] += w * d * d;
        }
      }
    }
    double sum = 0;
    for (std::uint64_t s = 0; s < blockSamples; ++s) {
      for (std::uint32_t c = 0; c < k; ++c) {
        const std::uint64_t j = s * k + c;
        const double value =
            Compared(xc[s * node.planeChannels + node.channelFirst + c], domain_, node.channelFirst + c);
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
  IntoVariants(*prepared, tasks.size(), k, variants);
  return prepared;
}

void CompareUnit::CompareRows(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                              std::span<const float* const> rows, std::uint32_t elements, std::uint32_t firstRow,
                              double threshold, bool terminateEarly, std::span<SearchResult> results) {
  std::vector<float> together(rows.size() * std::size_t{elements});
  for (std::size_t m = 0; m < rows.size(); ++m)
    std::copy_n(rows[m], elements, together.begin() + static_cast<std::ptrdiff_t>(m * elements));
  Compare(prepared, which, together, static_cast<std::uint32_t>(rows.size()), firstRow, threshold, terminateEarly,
          results);
}

void SsimCompareUnit::Compare(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                              std::span<const float> candidates, std::uint32_t count, std::uint32_t firstRow,
                              double threshold, bool terminateEarly, std::span<SearchResult> results) {
  CompareCandidates(prepared, which, candidates, {}, count, firstRow, threshold, terminateEarly, results);
}

void SsimCompareUnit::CompareRows(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                                  std::span<const float* const> rows, std::uint32_t elements, std::uint32_t firstRow,
                                  double threshold, bool terminateEarly, std::span<SearchResult> results) {
  if (elements != dynamic_cast<const SsimPrepared&>(prepared).elements)
    throw InternalError("CompareRows: rows of another block size");
  CompareCandidates(prepared, which, {}, rows, static_cast<std::uint32_t>(rows.size()), firstRow, threshold,
                    terminateEarly, results);
}

void SsimCompareUnit::CompareCandidates(const PreparedBlocks& preparedBlocks, std::span<const std::uint32_t> which,
                                        std::span<const float> candidates, std::span<const float* const> rows,
                                        std::uint32_t count, std::uint32_t firstRow, double threshold,
                                        bool terminateEarly, std::span<SearchResult> results) {
  if (which.empty() || count == 0) return;
  const auto& prepared = dynamic_cast<const SsimPrepared&>(preparedBlocks);
  // With an index the candidates are the nearest rows: the bound (two passes over each candidate)
  // would cost more than the comparisons it saves.
  const bool pruning = block_ && prune_ && !index_.enabled && terminateEarly;
  const std::uint32_t e = prepared.elements;
  if (domain_ != CompareDomain::kStored) {
    // The candidates in the domain Prepare put the input in (channel fastest), read from where
    // they lie. Square roots in float (a square root rounded once, as the index takes them),
    // without the per-value domain dispatch of Compared (P4 converts 16 rows of
    // 40,656 values per task). Rows given in place stay rows (pointers into the converted copy), so
    // the index's few nearest rows keep the C++ path, as in the stored domain (opencl_backend.cpp).
    domainCandidates_.resize(std::size_t{count} * e);
    for (std::uint32_t m = 0; m < count; ++m) {
      const float* y = rows.empty() ? candidates.data() + std::size_t{m} * e : rows[m];
      float* out = domainCandidates_.data() + std::size_t{m} * e;
      if (domain_ == CompareDomain::kSquareRoot) {
        for (std::uint32_t i = 0; i < e; ++i) out[i] = SignedSquareRoot(y[i]);
      } else {
        for (std::uint32_t i = 0; i < e; ++i)
          out[i] = static_cast<float>(Compared(y[i], domain_, prepared.channelFirst + i % prepared.channelCount));
      }
    }
    candidates = domainCandidates_;
    if (!rows.empty() && !pruning) {
      domainRows_.resize(count);
      for (std::uint32_t m = 0; m < count; ++m) domainRows_[m] = domainCandidates_.data() + std::size_t{m} * e;
      rows = domainRows_;
    } else {
      rows = {};
    }
  } else if (!rows.empty() && pruning) {
    // The bound reads the candidates back to back.
    gathered_.resize(std::size_t{count} * e);
    for (std::uint32_t m = 0; m < count; ++m)
      std::copy_n(rows[m], e, gathered_.begin() + static_cast<std::ptrdiff_t>(std::size_t{m} * e));
    candidates = gathered_;
    rows = {};
  }
  const std::uint32_t elements_ = prepared.elements;
  const float centreWeight_ = prepared.centreWeight;
  const std::vector<float>& stats_ = prepared.stats;
  const std::vector<float>& centre_ = prepared.centre;
  const std::vector<float>& mean_ = prepared.mean;
  // The backend sees every variant of every task as a task of its own: nv = n x variants.
  const std::size_t n = which.size();
  const std::uint32_t variants = prepared.variants;
  const std::size_t nv = n * variants;
  const std::uint32_t k = prepared.channels;
  // The tasks' input side: slices of the prepared arrays when `which` is one run of tasks without
  // variants (the indexed search asks for one task at a time), else copied together.
  bool run = variants == 1;
  for (std::size_t i = 1; run && i < n; ++i) run = which[i] == which[0] + i;
  std::span<const float> stats, centre, mean;
  if (run) {
    const std::size_t w = which.front();
    stats = block_ ? std::span<const float>(prepared.blockStats).subspan(w * k * 2, n * k * 2)
                   : std::span<const float>(stats_).subspan(w * elements_ * 4, n * elements_ * 4);
    centre = std::span<const float>(centre_).subspan(w * elements_, n * elements_);
    mean = std::span<const float>(mean_).subspan(w, n);
  } else {
    if (block_) {
      subStats_.resize(nv * k * 2);
      for (std::size_t i = 0; i < nv; ++i) {
        std::copy_n(prepared.blockStats.begin() + static_cast<std::ptrdiff_t>(which[i / variants] * k * 2), k * 2,
                    subStats_.begin() + static_cast<std::ptrdiff_t>(i * k * 2));
      }
    } else {
      subStats_.resize(nv * elements_ * 4);
    }
    subCentre_.resize(nv * elements_);
    subMean_.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      const std::size_t from = std::size_t{which[i / variants]} * variants + i % variants;
      if (!block_) {
        std::copy_n(stats_.begin() + static_cast<std::ptrdiff_t>(from * elements_ * 4), elements_ * 4,
                    subStats_.begin() + static_cast<std::ptrdiff_t>(i * elements_ * 4));
      }
      std::copy_n(centre_.begin() + static_cast<std::ptrdiff_t>(from * elements_), elements_,
                  subCentre_.begin() + static_cast<std::ptrdiff_t>(i * elements_));
      subMean_[i] = mean_[which[i / variants]];
    }
    stats = subStats_;
    centre = subCentre_;
    mean = subMean_;
  }
  cutoff_.assign(nv, terminateEarly ? static_cast<float>(threshold) : -2.0f);
  similarity_.resize(nv * count);
  scale_.resize(nv * count);
  CompareInput in;
  if (block_) {
    in.mode = CompareMode::kBlock;
    in.blockStats = stats;
    in.channels = k;
  } else {
    in.stats = stats;
  }
  in.centre = centre;
  in.inputMean = mean;
  in.cutoff = cutoff_;
  if (rows.empty()) {
    in.candidates = candidates.first(std::uint64_t{count} * elements_);
  } else {
    in.candidateRows = rows;
  }
  in.tasks = static_cast<std::uint32_t>(nv);
  in.candidateCount = count;
  in.elements = elements_;
  in.centreWeight = centreWeight_;
  in.c1 = c1_;
  in.c2 = c2_;
  // Outside the stored domain the coefficient stays 1 (compare_range.h: it multiplies stored values).
  in.scaling = ScalesInDomain();
  if (pruning) {
    PruneByBound(prepared, which, candidates, count, threshold);
    if (variants > 1) SpreadOverVariants(n, count, variants);
    in.skip = skip_;
  }
  backend_.Compare(in, similarity_, scale_);
  if (domain_ == CompareDomain::kSquareRoot) {
    // f on square roots is f |f| on the linear values the token's coefficient multiplies.
    for (float& f : scale_) f *= std::abs(f);
  }
  if (pruning) {
    for (std::size_t p = 0; p < skip_.size(); ++p) {
      if (skip_[p]) similarity_[p] = bound_[p];
    }
  }
  comparisons_ += nv * count;
  for (std::size_t i = 0; i < n; ++i) {
    SearchResult& r = results[which[i]];
    // Rows in order, each row's variants in order: the first match is the lowest row, in its
    // lowest variant (the identity first).
    for (std::uint32_t m = 0; m < count; ++m) {
      for (std::uint32_t v = 0; v < variants; ++v) {
        const std::size_t pair = (i * variants + v) * count + m;
        const float sim = similarity_[pair];
        const float scale = scale_[pair];
        if (r.first == SearchResult::kNone && static_cast<double>(sim) >= threshold) {
          r.first = firstRow + m;
          r.firstSimilarity = sim;
          r.firstScale = scale;
          r.firstVariant = v;
        }
        if (sim > r.bestSimilarity) {
          r.best = firstRow + m;
          r.bestSimilarity = sim;
          r.bestScale = scale;
          r.bestVariant = v;
        }
      }
    }
  }
}

// The bound behind candidate pruning. Per channel SSIM = l * cs with the luminance term
// l = (2 mu_x mu_y + C1) / (mu_x^2 + mu_y^2 + C1), |l| <= 1, and by Cauchy-Schwarz
// |sigma_xy| <= sigma_x sigma_y, so |cs| <= (2 sigma_x sigma_y + C2) / (sigma_x^2 + sigma_y^2 + C2).
// Both need only the two blocks' means and variances: O(channels) per pair instead of
// O(samples x channels), and the scaling modifier multiplies mu_y by f and sigma_y by |f|.
void SsimCompareUnit::PruneByBound(const PreparedBlocks& preparedBlocks, std::span<const std::uint32_t> which,
                                   std::span<const float> candidates, std::uint32_t count, double threshold) {
  const auto& prepared = dynamic_cast<const SsimPrepared&>(preparedBlocks);
  const std::uint32_t k = prepared.channels, e = prepared.elements, samples = e / k;
  candidateStats_.assign(std::size_t{count} * (k * 2 + 1), 0.0);
  for (std::uint32_t m = 0; m < count; ++m) {
    const float* y = candidates.data() + std::uint64_t{m} * e;
    double* st = &candidateStats_[std::size_t{m} * (k * 2 + 1)];
    for (std::uint32_t c = 0; c < k; ++c) {
      double sum = 0, sum2 = 0;
      for (std::uint32_t s = 0; s < samples; ++s) sum += y[s * k + c];
      const double mu = sum / samples;
      for (std::uint32_t s = 0; s < samples; ++s) sum2 += (y[s * k + c] - mu) * (y[s * k + c] - mu);
      st[2 * c] = mu;
      st[2 * c + 1] = std::sqrt(sum2 / samples);
    }
    // The candidate mean summed in float as the kernel does, so that the scaling coefficient of
    // the bound is the one the exact comparison would use.
    float fsum = 0.0f;
    for (std::uint32_t i = 0; i < e; ++i) fsum += y[i];
    st[2 * k] = fsum / static_cast<float>(e);
  }
  const double c1 = c1_, c2 = c2_;
  const double limit = threshold - 1e-4;  // float rounding in the exact path must not matter
  skip_.assign(which.size() * count, 0);
  bound_.assign(which.size() * count, 0.0f);
  for (std::size_t i = 0; i < which.size(); ++i) {
    const float* bs = &prepared.blockStats[std::size_t{which[i]} * k * 2];
    const float inputMean = prepared.mean[which[i]];
    for (std::uint32_t m = 0; m < count; ++m) {
      const double* st = &candidateStats_[std::size_t{m} * (k * 2 + 1)];
      const double f = ScalesInDomain() ? shared::BtfScalingCoefficient(inputMean, static_cast<float>(st[2 * k])) : 1.0;
      double bound = 0;
      for (std::uint32_t c = 0; c < k; ++c) {
        const double muX = bs[2 * c], varX = std::max(0.0f, bs[2 * c + 1]), sdX = std::sqrt(varX);
        const double muY = f * st[2 * c], sdY = std::abs(f) * st[2 * c + 1];
        const double l = (2 * muX * muY + c1) / (muX * muX + muY * muY + c1);
        const double cs = (2 * sdX * sdY + c2) / (varX + sdY * sdY + c2);
        bound += std::abs(l) * cs;
      }
      bound /= k;
      if (bound < limit) {
        skip_[i * count + m] = 1;
        bound_[i * count + m] = static_cast<float>(bound);
        ++pruned_;
      }
    }
  }
}

// The bound depends on means and variances only, which no permutation of samples changes: one
// check per (task, row) decides every variant of the pair.
void SsimCompareUnit::SpreadOverVariants(std::size_t tasks, std::uint32_t count, std::uint32_t variants) {
  std::vector<std::uint8_t> skip(tasks * variants * count);
  std::vector<float> bound(skip.size());
  std::uint64_t pruned = 0;
  for (std::size_t i = 0; i < tasks; ++i) {
    for (std::uint32_t v = 0; v < variants; ++v) {
      std::copy_n(&skip_[i * count], count, &skip[(i * variants + v) * count]);
      std::copy_n(&bound_[i * count], count, &bound[(i * variants + v) * count]);
    }
    for (std::uint32_t m = 0; m < count; ++m) pruned += skip_[i * count + m];
  }
  pruned_ += pruned * (variants - 1);
  skip_.swap(skip);
  bound_.swap(bound);
}

namespace {

// The factory table: one line per compare unit type.
const std::map<std::string, CompareUnitMaker>& Registry() {
  static const std::map<std::string, CompareUnitMaker> registry = {
      {"SSIM",
       [](const CompareUnitConfig& c, Backend& b) { return std::make_unique<SsimCompareUnit>(c, false, false, b); }},
      {"SSIMScaling",
       [](const CompareUnitConfig& c, Backend& b) { return std::make_unique<SsimCompareUnit>(c, true, false, b); }},
      {"BlockSSIM",
       [](const CompareUnitConfig& c, Backend& b) { return std::make_unique<SsimCompareUnit>(c, false, true, b); }},
      {"BlockSSIMScaling",
       [](const CompareUnitConfig& c, Backend& b) { return std::make_unique<SsimCompareUnit>(c, true, true, b); }},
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
