// Pipeline nodes (4.4.2-3, 6.3.5): the interface every node type implements, and the shared
// memory of 6.3.2 (window, layout, backend). Node categories: basic nodes derive from Node,
// nodes with a compare unit from CompareNode, which implements search, locking and the cache.
#pragma once

#include "btfcut/formats/state_btf.h"
#include "btfcut/mlvq/codebook.h"
#include "btfcut/mlvq/pipeline_layout.h"
#include "compress/backend.h"
#include "compress/candidate_index.h"
#include "compress/compare_unit.h"
#include "compress/compressor_config.h"
#include "compress/modifiers.h"
#include "compress/row_cache.h"
#include "compress/window.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace btf::compress {

class Node;

// Memory common to the whole pipeline (6.3.2).
struct PipelineState {
  mlvq::PipelineLayout layout;
  std::uint32_t counts[mlvq::kDimensions] = {};
  Window window;
  Backend* backend = nullptr;
  std::vector<std::unique_ptr<Node>> nodes;  // by layout index
  std::uint64_t BlockSamples(std::uint32_t depth) const { return mlvq::BlockSamples(counts, depth); }
};

// A reconstruction request: write the block of the token into `slot` of the target, starting at
// angular sample `offset` relative to the slot's first sample.
struct ReconTask {
  std::uint32_t slot = 0;
  std::uint32_t offset = 0;
};

// The reconstruct memory region (6.3.2): `slots` blocks of `slotSamples` samples, each sample
// `planeChannels` values of the requesting node's plane. A node writes only its own channels.
struct ReconTarget {
  float* data = nullptr;
  std::uint32_t slots = 0;
  std::uint64_t slotSamples = 0;
  std::uint32_t planeChannels = 0;
  float* At(std::uint32_t slot, std::uint64_t sample) const {
    return data + (std::uint64_t{slot} * slotSamples + sample) * planeChannels;
  }
};

struct NodeStats {
  std::uint64_t tasks = 0;        // compression tasks received
  std::uint64_t matched = 0;      // answered by an existing entry
  std::uint64_t created = 0;      // new entries
  std::uint64_t forced = 0;       // locked codebook: best entry used below the threshold
  std::uint64_t comparisons = 0;  // task x candidate pairs (x variants) handed to the compare unit
  std::uint64_t modified = 0;     // tokens with a rotated or mirrored variant (modifiers)
};

class Node {
 public:
  Node(PipelineState& state, std::uint32_t index) : state_(state), index_(index) {}
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const mlvq::NodeLayout& Layout() const { return state_.layout.nodes[index_]; }
  std::uint32_t Index() const { return index_; }
  std::size_t TokenWords() const { return Layout().token.size(); }

  // Compression (6.3.3.5 compression forward, the children's work, compression return):
  // appends one token of TokenWords() words per task to `tokens`.
  virtual void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) = 0;
  // Reconstruction (reconstruction forward, the children's work, reconstruction return) of
  // `tokens` (TokenWords() each, one per task) into `target`.
  virtual void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                           const ReconTarget& target) = 0;
  // The settings of the stage that begins (nodes with a compare unit).
  virtual void ApplySettings(const NodeSettings&) {}
  virtual const mlvq::Codebook* GetCodebook() const { return nullptr; }
  const NodeStats& Stats() const { return stats_; }
  // stateBTF (6.3.9.1): what decides later results, and its restoration (checked by the caller
  // against the layout; DataError naming `path` when it does not fit this node).
  virtual void SaveState(format::StateBtfNode&) const {}
  virtual void LoadState(const std::string& /*path*/, const format::StateBtfNode&) {}

 protected:
  Node& Child(std::size_t k) const { return *state_.nodes[Layout().children.at(k)]; }
  PipelineState& state_;
  std::uint32_t index_;
  NodeStats stats_;
};

// Nodes with an attached compare unit (FindOrPass, FindOrSave, FindOrSplit): search the codebook
// for every task at once (N x M), then take the unmatched tasks one by one, searching the rows
// added meanwhile first, so that one block of a batch can match another (thesis 4.1).
class CompareNode : public Node {
 public:
  CompareNode(PipelineState& state, std::uint32_t index, CompareUnit& unit, const NodeSettings& settings);
  void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) final;
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) final;
  void ApplySettings(const NodeSettings& settings) override;
  const mlvq::Codebook* GetCodebook() const override { return &codebook_; }
  const NodeSettings& Settings() const { return settings_; }
  void SaveState(format::StateBtfNode& state) const override;
  void LoadState(const std::string& path, const format::StateBtfNode& state) override;
  // The row cache under a memory budget (Pipeline::ShedMemory): its bytes; no more rows from now
  // on; none at all. Rows past the cache are reconstructed from the children when needed, to the
  // same values, so the codeBTF does not change.
  std::uint64_t CacheBytes() const;
  void FreezeCache();
  void DropCache();

 protected:
  // A block no entry matched: compression forward, the children's compression, compression
  // return. Appends exactly one row to codebook_.
  virtual void CreateEntry(Task task) = 0;
  // Reconstruction forward and the children's reconstruction of whole rows (scale 1).
  virtual void ReconstructRows(std::span<const std::uint32_t> rows, std::span<const ReconTask> tasks,
                               const ReconTarget& target) = 0;
  mlvq::Codebook codebook_;

 private:
  // Candidate blocks (samples x node channels) of rows [first, last): a view of the cache, or
  // of candidates_ when the stage disables caching.
  std::span<const float> Candidates(std::uint32_t first, std::uint32_t last);
  void Search(const PreparedBlocks& prepared, std::span<const std::uint32_t> which, std::uint32_t first,
              std::uint32_t last, bool terminateEarly, std::vector<SearchResult>& results);
  // First-match search over the rows in comparison order (6.3.6.1), chunk by chunk, until every
  // task has a row reaching the threshold.
  void SearchInOrder(const PreparedBlocks& prepared, std::size_t taskCount, bool terminateEarly,
                     std::vector<SearchResult>& results);
  // Candidate blocks of arbitrary rows, back to back (into ordered_).
  std::span<const float> CandidateRows(std::span<const std::uint32_t> rows);
  // Where each of `rows` is: in cache_, or reconstructed into uncached_ (rows past the cache).
  std::span<const float* const> RowPointers(std::span<const std::uint32_t> rows);
  // Reconstructs `rows` (or rows first..last-1) into `out`, packed (samples x node channels each).
  void ReconstructInto(std::span<const std::uint32_t> rows, float* out);
  void ReconstructRange(std::uint32_t first, std::uint32_t last, float* out);
  // Extends the cache to min(rows, cacheLimit_) rows when the stage caches.
  void CacheUpTo(std::uint32_t rows);
  // The end of the run of rows from `first` (before `last`) that lie back to back in the cache;
  // `first` when row `first` is not cached.
  std::uint32_t CachedRun(std::uint32_t first, std::uint32_t last) const;
  void Touch(std::uint32_t row);  // `row` was just used: it goes to the front of order_
  // Task i's search through the candidate index: the rows created since the last query join it,
  // then the exact comparison runs on the nearest rows only (compress/candidate_index.h).
  void SearchIndexed(const PreparedBlocks& prepared, Task task, std::uint32_t i, bool terminateEarly,
                     std::vector<SearchResult>& results);
  CompareUnit& unit_;
  NodeSettings settings_;
  RowCache cache_;  // reconstructed rows (6.3.6.2), while the stage enables it
  std::uint32_t cacheLimit_ = std::numeric_limits<std::uint32_t>::max();  // rows past it are never cached
  std::vector<float> uncached_;
  std::vector<std::uint32_t> uncachedRows_;
  std::vector<float> candidates_, scratch_, ordered_;
  std::vector<std::uint32_t> order_;  // every row, most recently used first (kept always)
  Variants variants_;                 // the rotating/mirroring modifiers' variants (one without modifiers)
  std::unique_ptr<CandidateIndex> candidateIndex_;  // null: exhaustive search
  std::vector<float> query_;
  std::vector<std::uint32_t> nearest_, variantNearest_;
  std::vector<const float*> rowPointers_;  // nearest_'s rows in cache_
  std::vector<SearchResult> local_;
};

using NodeMaker = std::unique_ptr<Node> (*)(PipelineState&, std::uint32_t index, const NodeConfig*, CompareUnit*);
// The factory table (nodes/node_factory.cpp): one line per node type; nullptr when the type has no maker.
NodeMaker FindNodeType(mlvq::NodeType type);

// The automatic root (6.3.5.5): one token per texel, written when the texel is compressed. A set
// of materials sharing the codebooks below (3.6) stacks one root codebook per material, material
// after material; CompressTexel and Reconstruct address texels of the selected material.
class MaterialsNode final : public Node {
 public:
  MaterialsNode(PipelineState& state, std::uint64_t texels);
  // Texels of each material of the set (clears every row); material 0 is selected.
  void SetMaterials(const std::vector<std::uint64_t>& texels);
  void SelectMaterial(std::size_t material) { current_ = material; }
  std::size_t MaterialCount() const { return offsets_.size() - 1; }
  // The row of texel `texel` of the selected material in the stacked codebook.
  std::uint64_t RowOf(std::uint64_t texel) const { return offsets_.at(current_) + texel; }
  // Material `material`'s own rows: its root codebook.
  mlvq::Codebook MaterialCodebook(std::size_t material) const;
  void Compress(std::span<const Task>, std::vector<std::uint32_t>&) override;
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) override;
  const mlvq::Codebook* GetCodebook() const override { return &codebook_; }
  void SaveState(format::StateBtfNode& state) const override;
  void LoadState(const std::string& path, const format::StateBtfNode& state) override;
  void CompressTexel(std::uint64_t texel);
  // By stacked row (RowOf).
  bool Written(std::uint64_t row) const { return written_.at(row) != 0; }
  std::uint64_t WriteCount(std::uint64_t row) const { return written_.at(row); }

 private:
  mlvq::Codebook codebook_;
  std::vector<std::uint64_t> offsets_;  // first row of each material, then the total
  std::size_t current_ = 0;
  std::vector<std::uint32_t> written_;  // times each texel's row was written (must end at 1)
};

}  // namespace btf::compress
