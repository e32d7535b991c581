// The Pipeline (6.3.3.1, 6.3.4.7): assembles nodes and compare units from the configuration,
// resolves connections, split dimensions and channel regions, applies stage settings and drives
// the compression of one texel at a time.
#pragma once

#include "btfcut/formats/onion_btf.h"
#include "compress/backend.h"
#include "compress/compare_unit.h"
#include "compress/compressor_config.h"
#include "compress/node.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace btf::compress {

class Pipeline {
 public:
  // Throws ConfigError at the offending element (unknown compare unit, dangling or duplicate id,
  // a cycle, a node used twice or never, wrong child counts, channel mismatches...) before any
  // work starts.
  Pipeline(const PipelineConfig& config, const format::OnionBtfHeader& header, Backend& backend);

  // Stage settings: the pipeline's defaults, then the stage's lock, then its <Node> overrides.
  void ApplyStage(const StageConfig& stage);
  // Compresses one texel whose window (plane 0) is already in Window().
  void CompressTexel(std::uint64_t texel);
  // Reconstructs texel `texel` (already compressed) from the codebooks: [sample][channel].
  void ReconstructTexel(std::uint64_t texel, std::span<float> out);

  Window& GetWindow() { return state_.window; }
  // Whether a node compares with a unit that reads the spatial window (SSIM over the window);
  // without one, only the centre texel needs loading (the block units).
  bool UsesWindow() const { return usesWindow_; }
  const mlvq::PipelineLayout& Layout() const { return state_.layout; }
  // Samples along each angular dimension, in split order.
  const std::uint32_t (&Counts() const)[mlvq::kDimensions] { return state_.counts; }
  const Node& GetNode(std::uint32_t index) const { return *state_.nodes.at(index); }
  MaterialsNode& Materials() { return *materials_; }
  std::uint32_t NodeCount() const { return static_cast<std::uint32_t>(state_.nodes.size()); }
  const NodeSettings* SettingsOf(std::uint32_t index) const;
  // Every node's state into `state.nodes`; restoring checks row widths and every index against
  // its target codebook (DataError naming `path`).
  void SaveState(format::StateBtf& state) const;
  void LoadState(const std::string& path, const format::StateBtf& state);

  // The row caches (6.3.6.2) under a memory budget (compress/memory_budget.h): their bytes; no new
  // cached rows in any node; the largest remaining cache freed (its node id, or empty when none is
  // left); all freed (after the search, nothing reads them). None of it changes the codeBTF.
  std::uint64_t CacheBytes() const;
  void FreezeCaches();
  std::string DropLargestCache();
  void DropCaches();

  // Pairs decided by candidate pruning so far, over every compare unit.
  std::uint64_t PrunedPairs() const {
    std::uint64_t total = 0;
    for (const auto& u : units_) total += u->Pruned();
    return total;
  }

 private:
  // f(CompareNode&) for every node with a compare unit, in node order.
  template <typename F>
  void ForEachCompareNode(F&& f) const;
  PipelineState state_;
  std::vector<std::unique_ptr<CompareUnit>> units_;

  std::vector<NodeSettings> defaults_;  // by node index
  std::vector<config::Node> elements_;  // config element of each node (errors)
  MaterialsNode* materials_ = nullptr;
  bool usesWindow_ = false;
  std::vector<float> scratch_;
};

}  // namespace btf::compress
