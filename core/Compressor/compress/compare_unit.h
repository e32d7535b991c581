// Compare units (4.4.4, 6.3.4.5): the similarity of input blocks (from the window) with candidate
// reconstructions of codebook entries. A new metric is one CompareUnit subclass plus one line in
// the factory table (compare_unit.cpp).
#pragma once

#include "btfcut/mlvq/pipeline_layout.h"
#include "compress/backend.h"
#include "compress/candidate_index.h"
#include "compress/compressor_config.h"
#include "compress/modifiers.h"
#include "compress/window.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace btf::compress {

struct Task {
  std::uint32_t offset = 0;  // first angular sample of the block (6.3.1: a task is one index)
};

// The outcome of a search for one task over one or more ranges of rows (6.3.2.2: results and
// best rows). `first` is the lowest row reaching the threshold, `best` the most similar row.
struct SearchResult {
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t first = kNone;
  float firstSimilarity = -2, firstScale = 1;
  std::uint32_t best = kNone;
  float bestSimilarity = -2, bestScale = 1;
  // The modifiers' variant (compress/modifiers.h) of `first` and `best`: 0 without modifiers.
  std::uint32_t firstVariant = 0, bestVariant = 0;
};

// The input side of a batch of tasks as a compare unit precomputed it (6.3.2.2: e.g. the means
// and variances within the SSIM window). Owned by the node that asked, so that nodes sharing one
// compare unit can be in the middle of their searches at the same time (a parent's batch waits
// while its child searches).
class PreparedBlocks {
 public:
  virtual ~PreparedBlocks() = default;
};

class CompareUnit {
 public:
  virtual ~CompareUnit() = default;
  virtual std::string Type() const = 0;
  // True when the unit implements the scaling modifier: tokens of its nodes carry a coefficient.
  virtual bool Scaling() const = 0;
  // True when the unit reads the window texels around the centre (false: the centre only).
  virtual bool UsesWindow() const { return true; }
  // Precomputes the input side of `tasks` for blocks of `blockSamples` samples in `node`'s region,
  // in each of `variants` (the node's modifiers): Compare then searches every variant of every
  // candidate and reports the variant of each result.
  virtual std::unique_ptr<PreparedBlocks> Prepare(const Window& window, const mlvq::NodeLayout& node,
                                                  std::uint64_t blockSamples, std::span<const Task> tasks,
                                                  const Variants& variants) = 0;
  // Without modifiers.
  std::unique_ptr<PreparedBlocks> Prepare(const Window& window, const mlvq::NodeLayout& node,
                                          std::uint64_t blockSamples, std::span<const Task> tasks) {
    return Prepare(window, node, blockSamples, tasks, Variants{});
  }
  // Compares the prepared tasks `which` with `count` candidates (count x samples x channels,
  // channel fastest) that are rows firstRow.. of the codebook, merging into results[which[i]].
  // With `terminateEarly`, pairs that cannot reach `threshold` may stop early (their similarity
  // is then only an upper bound below the threshold).
  virtual void Compare(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                       std::span<const float> candidates, std::uint32_t count, std::uint32_t firstRow, double threshold,
                       bool terminateEarly, std::span<SearchResult> results) = 0;
  // The same with candidate m at rows[m] (rows of the node's cache, not copied together);
  // results name candidates by position firstRow + m as above.
  virtual void CompareRows(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                           std::span<const float* const> rows, std::uint32_t elements, std::uint32_t firstRow,
                           double threshold, bool terminateEarly, std::span<SearchResult> results);
  // The candidate index for a node's codebook of blocks of `samples` x `channels` values, when
  // the unit is configured with one (block units only); null means exhaustive search.
  virtual std::unique_ptr<CandidateIndex> MakeIndex(std::uint64_t /*samples*/, std::uint32_t /*channels*/,
                                                    std::uint64_t /*seed*/) const {
    return nullptr;
  }
  std::uint64_t Comparisons() const { return comparisons_; }
  // Pairs of Comparisons() that candidate pruning decided without the full comparison.
  std::uint64_t Pruned() const { return pruned_; }

 protected:
  std::uint64_t comparisons_ = 0;
  std::uint64_t pruned_ = 0;
};

// SSIM over the spatial window (common/mlvq_ssim.h states exactly how the window enters), with
// or without the scaling modifier ("SSIM", "SSIMScaling"); or, with `block`, SSIM per channel over
// the block's own angular samples, averaged over the channels ("BlockSSIM", "BlockSSIMScaling":
// HFM10's reading, the window is not used; no early termination).
class SsimCompareUnit final : public CompareUnit {
 public:
  SsimCompareUnit(const CompareUnitConfig& config, bool scaling, bool block, Backend& backend);
  std::string Type() const override { return std::string(block_ ? "Block" : "") + (scaling_ ? "SSIMScaling" : "SSIM"); }
  bool Scaling() const override { return scaling_; }
  bool UsesWindow() const override { return !block_; }
  std::unique_ptr<CandidateIndex> MakeIndex(std::uint64_t samples, std::uint32_t channels,
                                            std::uint64_t seed) const override;
  using CompareUnit::Prepare;
  std::unique_ptr<PreparedBlocks> Prepare(const Window& window, const mlvq::NodeLayout& node,
                                          std::uint64_t blockSamples, std::span<const Task> tasks,
                                          const Variants& variants) override;
  void Compare(const PreparedBlocks& prepared, std::span<const std::uint32_t> which, std::span<const float> candidates,
               std::uint32_t count, std::uint32_t firstRow, double threshold, bool terminateEarly,
               std::span<SearchResult> results) override;
  void CompareRows(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                   std::span<const float* const> rows, std::uint32_t elements, std::uint32_t firstRow, double threshold,
                   bool terminateEarly, std::span<SearchResult> results) override;

 private:
  // Compare and CompareRows: candidates back to back, or (rows non-empty) where they are.
  void CompareCandidates(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                         std::span<const float> candidates, std::span<const float* const> rows, std::uint32_t count,
                         std::uint32_t firstRow, double threshold, bool terminateEarly,
                         std::span<SearchResult> results);
  void PruneByBound(const PreparedBlocks& prepared, std::span<const std::uint32_t> which,
                    std::span<const float> candidates, std::uint32_t count, double threshold);
  void SpreadOverVariants(std::size_t tasks, std::uint32_t count, std::uint32_t variants);
  // Whether the scaling coefficient is searched: in the stored values and on square roots (where
  // it maps to a linear one); in the LogLuv domains it would multiply L or u'v' and stays 1.
  bool ScalesInDomain() const {
    return scaling_ && (domain_ == CompareDomain::kStored || domain_ == CompareDomain::kSquareRoot);
  }
  bool scaling_;
  bool block_;
  bool prune_;
  CompareDomain domain_;  // what is compared (compress/compare_range.h)
  CandidateIndexConfig index_;
  Backend& backend_;
  std::vector<double> candidateStats_;
  std::vector<std::uint8_t> skip_;
  std::vector<float> bound_;
  float c1_, c2_;
  std::vector<float> subStats_, subCentre_, subMean_, cutoff_, similarity_, scale_, domainCandidates_, gathered_;
  std::vector<const float*> domainRows_;  // rows in place, converted: pointers into domainCandidates_
};

using CompareUnitMaker = std::function<std::unique_ptr<CompareUnit>(const CompareUnitConfig&, Backend&)>;
// The registered types ("SSIM", "SSIMScaling", ...); nullptr when unknown.
const CompareUnitMaker* FindCompareUnitType(const std::string& type);
std::vector<std::string> CompareUnitTypes();

}  // namespace btf::compress
