// Every node type of 6.3.5 and the factory table. Each type implements the four steps of
// 6.3.3.5; nodes with a compare unit share search, locking and caching in CompareNode.
#include "compress/node.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"
#include "common/color_transforms.h"

#include <algorithm>

namespace btf::compress {

using mlvq::FloatToWord;
using mlvq::WordToFloat;

// ---------------------------------------------------------------------------------------------
// CompareNode

CompareNode::CompareNode(PipelineState& state, std::uint32_t index, CompareUnit& unit, const NodeSettings& settings)
    : Node(state, index), unit_(unit), settings_(settings), variants_(Variants::For(Layout(), state.counts)) {
  codebook_.columns = static_cast<std::uint32_t>(Layout().entry.size());
  candidateIndex_ = unit_.MakeIndex(state_.BlockSamples(Layout().depth), Layout().channelCount, index);
}

namespace {

// Restores a codebook from a snapshot: the row width must be the layout's.
void LoadCodebook(const std::string& path, const mlvq::NodeLayout& node, const format::StateBtfNode& state,
                  mlvq::Codebook& codebook) {
  if (state.columns != node.entry.size()) {
    throw DataError(path, fmt::format("node '{}'", node.id),
                    fmt::format("{} columns in the state, {} in the pipeline", state.columns, node.entry.size()));
  }
  codebook.columns = state.columns;
  codebook.words = state.words;
}

}  // namespace

void CompareNode::SaveState(format::StateBtfNode& state) const {
  state.columns = codebook_.columns;
  state.words = codebook_.words;
  state.extra = order_;  // decides later first matches
}

void CompareNode::LoadState(const std::string& path, const format::StateBtfNode& state) {
  LoadCodebook(path, Layout(), state, codebook_);
  // The comparison order must be a permutation of the rows.
  std::vector<std::uint8_t> seen(codebook_.Rows(), 0);
  for (std::uint32_t r : state.extra) {
    if (r >= seen.size() || seen[r]++) throw DataError(path, fmt::format("node '{}'", Layout().id), "comparison order is not a permutation of the rows");
  }
  if (state.extra.size() != seen.size()) throw DataError(path, fmt::format("node '{}'", Layout().id), "comparison order misses rows");
  order_ = state.extra;
  // Reconstructed rows depend only on the (append-only) codebooks: rebuilt on demand, and so is
  // the candidate index (it depends only on the rows).
  cache_.clear();
  cachedRows_ = 0;
  candidateIndex_ = unit_.MakeIndex(state_.BlockSamples(Layout().depth), Layout().channelCount, index_);
}

void CompareNode::ApplySettings(const NodeSettings& settings) {
  settings_ = settings;
  if (!settings_.cache) {
    cache_.clear();
    cache_.shrink_to_fit();
    cachedRows_ = 0;
  }
}

std::span<const float> CompareNode::Candidates(std::uint32_t first, std::uint32_t last) {
  const mlvq::NodeLayout& node = Layout();
  const std::uint64_t samples = state_.BlockSamples(node.depth);
  const std::uint64_t block = samples * node.channelCount;
  // Rows to reconstruct now: the uncached tail when caching, else the requested range.
  const std::uint32_t from = settings_.cache ? cachedRows_ : first;
  const std::uint32_t to = last;
  if (from < to) {
    std::vector<std::uint32_t> rows(to - from);
    std::vector<ReconTask> tasks(to - from);
    for (std::uint32_t i = 0; i < to - from; ++i) {
      rows[i] = from + i;
      tasks[i] = {i, 0};
    }
    scratch_.assign((to - from) * samples * node.planeChannels, 0.0f);
    ReconstructRows(rows, tasks, ReconTarget{scratch_.data(), to - from, samples, node.planeChannels});
    std::vector<float>& dst = settings_.cache ? cache_ : candidates_;
    const std::uint64_t base = settings_.cache ? std::uint64_t{cachedRows_} * block : 0;
    dst.resize(base + (to - from) * block);
    for (std::uint64_t r = 0; r < to - from; ++r) {
      for (std::uint64_t s = 0; s < samples; ++s) {
        const float* src = &scratch_[(r * samples + s) * node.planeChannels + node.channelFirst];
        std::copy_n(src, node.channelCount, &dst[base + (r * samples + s) * node.channelCount]);
      }
    }
    if (settings_.cache) cachedRows_ = to;
  }
  const std::vector<float>& source = settings_.cache ? cache_ : candidates_;
  const std::uint64_t start = settings_.cache ? first * block : 0;
  return std::span<const float>(source).subspan(start, (last - first) * block);
}

void CompareNode::Search(const PreparedBlocks& prepared, std::span<const std::uint32_t> which, std::uint32_t first,
                         std::uint32_t last, bool terminateEarly, std::vector<SearchResult>& results) {
  if (first >= last || which.empty()) return;
  stats_.comparisons += std::uint64_t{which.size()} * (last - first) * variants_.count;
  unit_.Compare(prepared, which, Candidates(first, last), last - first, first, settings_.threshold, terminateEarly, results);
}

std::span<const float> CompareNode::CandidateRows(std::span<const std::uint32_t> rows) {
  const mlvq::NodeLayout& node = Layout();
  const std::uint64_t samples = state_.BlockSamples(node.depth);
  const std::uint64_t block = samples * node.channelCount;
  ordered_.resize(rows.size() * block);
  if (settings_.cache) {
    const std::uint32_t top = *std::max_element(rows.begin(), rows.end()) + 1;
    if (cachedRows_ < top) Candidates(cachedRows_, top);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      std::copy_n(cache_.begin() + static_cast<std::ptrdiff_t>(rows[i] * block), block, ordered_.begin() + static_cast<std::ptrdiff_t>(i * block));
    }
    return ordered_;
  }
  std::vector<ReconTask> tasks(rows.size());
  for (std::uint32_t i = 0; i < rows.size(); ++i) tasks[i] = {i, 0};
  scratch_.assign(rows.size() * samples * node.planeChannels, 0.0f);
  ReconstructRows(rows, tasks, ReconTarget{scratch_.data(), static_cast<std::uint32_t>(rows.size()), samples, node.planeChannels});
  for (std::uint64_t r = 0; r < rows.size(); ++r) {
    for (std::uint64_t s = 0; s < samples; ++s) {
      std::copy_n(&scratch_[(r * samples + s) * node.planeChannels + node.channelFirst], node.channelCount,
                  &ordered_[(r * samples + s) * node.channelCount]);
    }
  }
  return ordered_;
}

void CompareNode::SearchInOrder(const PreparedBlocks& prepared, std::size_t taskCount, bool terminateEarly,
                                std::vector<SearchResult>& results) {
  // Chunks grow 4, 8, 16, ... up to 1024 rows: the recently used rows (the likely matches) come
  // in small chunks, so the search stops early, while a miss costs only log2(rows) launches.
  std::size_t chunk = 4;
  std::vector<std::uint32_t> pending(taskCount);
  for (std::uint32_t i = 0; i < pending.size(); ++i) pending[i] = i;
  std::vector<SearchResult> local(taskCount);
  for (std::size_t at = 0; at < order_.size() && !pending.empty(); at += chunk, chunk = std::min<std::size_t>(chunk * 2, 1024)) {
    const std::span<const std::uint32_t> rows = std::span<const std::uint32_t>(order_).subspan(at, std::min(chunk, order_.size() - at));
    std::fill(local.begin(), local.end(), SearchResult{});
    stats_.comparisons += std::uint64_t{pending.size()} * rows.size() * variants_.count;
    unit_.Compare(prepared, pending, CandidateRows(rows), static_cast<std::uint32_t>(rows.size()), 0, settings_.threshold,
                  terminateEarly, local);
    std::vector<std::uint32_t> still;
    for (std::uint32_t t : pending) {
      SearchResult& r = results[t];
      const SearchResult& l = local[t];
      if (l.first != SearchResult::kNone) {
        r.first = rows[l.first];  // the first in comparison order, not the lowest row
        r.firstSimilarity = l.firstSimilarity;
        r.firstScale = l.firstScale;
        r.firstVariant = l.firstVariant;
      }
      if (l.best != SearchResult::kNone && l.bestSimilarity > r.bestSimilarity) {
        r.best = rows[l.best];
        r.bestSimilarity = l.bestSimilarity;
        r.bestScale = l.bestScale;
        r.bestVariant = l.bestVariant;
      }
      if (r.first == SearchResult::kNone) still.push_back(t);
    }
    pending.swap(still);
  }
}

void CompareNode::SearchIndexed(const PreparedBlocks& prepared, Task task, std::uint32_t i, bool terminateEarly,
                                std::vector<SearchResult>& results) {
  const mlvq::NodeLayout& node = Layout();
  const std::uint64_t samples = state_.BlockSamples(node.depth);
  const auto rows = static_cast<std::uint32_t>(codebook_.Rows());
  for (std::uint32_t from = candidateIndex_->Rows(); from < rows;) {
    const std::uint32_t to = std::min(rows, from + 256);
    candidateIndex_->Add(Candidates(from, to), to - from);
    from = to;
  }
  query_.resize(samples * node.channelCount);
  const float* x = state_.window.At(node.plane, state_.window.centre, task.offset);
  for (std::uint64_t s = 0; s < samples; ++s) {
    std::copy_n(x + s * node.planeChannels + node.channelFirst, node.channelCount, &query_[s * node.channelCount]);
  }
  const std::uint32_t k = candidateIndex_->Config().candidates;
  if (variants_.count == 1) {
    candidateIndex_->Nearest(query_, k, nearest_);
  } else {
    // A row matching in variant v is near the input scattered into v (modifiers.h): query each
    // variant for its share of the k candidates (at least 2), the union nearest first per variant.
    const std::uint32_t share = std::max(2u, (k + variants_.count - 1) / variants_.count);
    const std::vector<float> scattered = ScatterIntoVariants(query_, 1, node.channelCount, variants_);
    nearest_.clear();
    for (std::uint32_t v = 0; v < variants_.count; ++v) {
      candidateIndex_->Nearest(std::span<const float>(scattered).subspan(v * query_.size(), query_.size()), share, variantNearest_);
      for (const std::uint32_t row : variantNearest_) {
        if (std::find(nearest_.begin(), nearest_.end(), row) == nearest_.end()) nearest_.push_back(row);
      }
    }
  }
  if (nearest_.empty()) return;
  if (local_.size() < results.size()) local_.resize(results.size());
  local_[i] = SearchResult{};
  const std::uint32_t one[1] = {i};
  stats_.comparisons += std::uint64_t{nearest_.size()} * variants_.count;
  unit_.Compare(prepared, one, CandidateRows(nearest_), static_cast<std::uint32_t>(nearest_.size()), 0,
                settings_.threshold, terminateEarly, local_);
  // Positions in nearest_ (nearest first) back to rows: the first match is the nearest row
  // reaching the threshold.
  SearchResult& r = results[i];
  const SearchResult& l = local_[i];
  if (l.first != SearchResult::kNone) {
    r.first = nearest_[l.first];
    r.firstSimilarity = l.firstSimilarity;
    r.firstScale = l.firstScale;
    r.firstVariant = l.firstVariant;
  }
  if (l.best != SearchResult::kNone) {
    r.best = nearest_[l.best];
    r.bestSimilarity = l.bestSimilarity;
    r.bestScale = l.bestScale;
    r.bestVariant = l.bestVariant;
  }
}

void CompareNode::Touch(std::uint32_t row) {
  if (candidateIndex_) {
    // The index replaces the comparison order; keeping it would cost O(rows) per task. order_
    // stays a permutation of the rows (stateBTF) in creation order.
    if (row == order_.size()) order_.push_back(row);
    return;
  }
  const auto it = std::find(order_.begin(), order_.end(), row);
  if (it == order_.end()) {
    order_.insert(order_.begin(), row);
  } else {
    std::rotate(order_.begin(), it, it + 1);
  }
}

void CompareNode::Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) {
  if (tasks.empty()) return;
  const mlvq::NodeLayout& node = Layout();
  stats_.tasks += tasks.size();
  const bool searching = settings_.search != SearchMode::kNone;
  // Only a locked search needs the exact similarity of every row; otherwise rows that cannot
  // reach the threshold may stop early (6.3.4.5).
  const bool terminateEarly = !settings_.lock;
  std::vector<SearchResult> results(tasks.size());
  const auto rowsAtStart = static_cast<std::uint32_t>(codebook_.Rows());
  std::unique_ptr<PreparedBlocks> prepared;
  const bool indexed = searching && candidateIndex_ != nullptr;
  if (searching) {
    prepared = unit_.Prepare(state_.window, node, state_.BlockSamples(node.depth), tasks, variants_);
    if (indexed) {
      // Task by task in the loop below, each over the rows existing when its turn comes.
    } else if (settings_.orderCache && settings_.search == SearchMode::kFirst && !settings_.lock) {
      SearchInOrder(*prepared, tasks.size(), terminateEarly, results);
    } else {
      std::vector<std::uint32_t> all(tasks.size());
      for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
      Search(*prepared, all, 0, rowsAtStart, terminateEarly, results);
    }
  }
  for (std::uint32_t i = 0; i < tasks.size(); ++i) {
    SearchResult& r = results[i];
    const auto rowsNow = static_cast<std::uint32_t>(codebook_.Rows());
    if (indexed) {
      SearchIndexed(*prepared, tasks[i], i, terminateEarly, results);
    } else if (searching && rowsNow > rowsAtStart) {
      const std::uint32_t one[1] = {i};
      Search(*prepared, one, rowsAtStart, rowsNow, terminateEarly, results);
    }
    std::uint32_t pick = SearchResult::kNone;
    float scale = 1.0f;
    std::uint32_t variant = 0;
    if (searching) {
      if (settings_.search == SearchMode::kFirst && r.first != SearchResult::kNone) {
        pick = r.first;
        scale = r.firstScale;
        variant = r.firstVariant;
      } else if (settings_.search == SearchMode::kBest && r.best != SearchResult::kNone &&
                 static_cast<double>(r.bestSimilarity) >= settings_.threshold) {
        pick = r.best;
        scale = r.bestScale;
        variant = r.bestVariant;
      }
    }
    if (pick == SearchResult::kNone && settings_.lock && codebook_.Rows() > 0) {
      if (!searching || r.best == SearchResult::kNone) {
        // A locked node that does not search: its first row stands for everything.
        pick = 0;
        scale = 1.0f;
      } else {
        pick = r.best;
        scale = r.bestScale;
        variant = r.bestVariant;
      }
      ++stats_.forced;
    }
    if (pick != SearchResult::kNone) {
      ++stats_.matched;
    } else {
      if (settings_.lock && log::FirstTime("locked-empty-" + node.id)) {
        log::Warn("node '{}' is locked but its codebook is empty: adding its first entry anyway", node.id);
      }
      CreateEntry(tasks[i]);
      ++stats_.created;
      pick = static_cast<std::uint32_t>(codebook_.Rows() - 1);
    }
    Touch(pick);
    tokens.push_back(pick);
    if (node.scaling) tokens.push_back(FloatToWord(scale));
    if (node.rotate) tokens.push_back(variants_.symmetries[variant].rotation);
    if (node.mirror) tokens.push_back(variants_.symmetries[variant].mirror ? 1u : 0u);
    if (variant != 0) ++stats_.modified;
  }
}

void CompareNode::Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                              const ReconTarget& target) {
  const mlvq::NodeLayout& node = Layout();
  const std::size_t width = TokenWords();
  const std::uint64_t samples = state_.BlockSamples(node.depth);
  std::vector<std::uint32_t> rows(tasks.size());
  std::vector<float> factors(tasks.size(), 1.0f);
  std::vector<std::uint32_t> variants(node.HasSymmetry() ? tasks.size() : 0);
  std::uint32_t maxRow = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    rows[i] = tokens[i * width];
    if (rows[i] >= codebook_.Rows()) throw InternalError(fmt::format("node '{}': token row {} out of range", node.id, rows[i]));
    if (node.scaling) factors[i] = WordToFloat(tokens[i * width + 1]);
    if (node.HasSymmetry()) variants[i] = variants_.IndexOf(mlvq::TokenSymmetry(node, tokens.subspan(i * width, width)));
    maxRow = std::max(maxRow, rows[i] + 1);
  }
  if (settings_.cache) {
    // Reconstruction return from the cache: a gather times each token's coefficient.
    if (cachedRows_ < maxRow) Candidates(cachedRows_, maxRow);
    std::vector<std::uint32_t> sourceOffset(tasks.size()), targetOffset(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      sourceOffset[i] = static_cast<std::uint32_t>(rows[i] * samples * node.channelCount);
      targetOffset[i] = static_cast<std::uint32_t>((tasks[i].slot * target.slotSamples + tasks[i].offset) *
                                                       target.planeChannels + node.channelFirst);
    }
    GatherInput in{cache_, sourceOffset, factors, targetOffset, static_cast<std::uint32_t>(samples), node.channelCount,
                   target.planeChannels, variants_.source, variants};
    state_.backend->Gather(in, std::span<float>(target.data, std::uint64_t{target.slots} * target.slotSamples * target.planeChannels));
    return;
  }
  ReconstructRows(rows, tasks, target);
  for (std::size_t i = 0; i < variants.size(); ++i) {  // reconstruction return: the symmetry
    ApplyVariant(target.At(tasks[i].slot, tasks[i].offset) + node.channelFirst, target.planeChannels, node.channelCount,
                 variants_, variants[i]);
  }
  if (!node.scaling) return;
  for (std::size_t i = 0; i < tasks.size(); ++i) {  // reconstruction return: the modifier
    for (std::uint64_t s = 0; s < samples; ++s) {
      float* v = target.At(tasks[i].slot, tasks[i].offset + s) + node.channelFirst;
      for (std::uint32_t c = 0; c < node.channelCount; ++c) v[c] = factors[i] * v[c];
    }
  }
}

namespace {

// ---------------------------------------------------------------------------------------------
// FindOrSave (6.3.5.2): terminal; a new entry is the raw block of the centre texel.

class FindOrSaveNode final : public CompareNode {
 public:
  using CompareNode::CompareNode;

 protected:
  void CreateEntry(Task task) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t samples = state_.BlockSamples(node.depth);
    const Window& w = state_.window;
    for (std::uint64_t s = 0; s < samples; ++s) {
      const float* x = w.At(node.plane, w.centre, task.offset + s) + node.channelFirst;
      for (std::uint32_t c = 0; c < node.channelCount; ++c) codebook_.words.push_back(FloatToWord(x[c]));
    }
  }
  void ReconstructRows(std::span<const std::uint32_t> rows, std::span<const ReconTask> tasks,
                       const ReconTarget& target) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t samples = state_.BlockSamples(node.depth);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto row = codebook_.Row(rows[i]);
      for (std::uint64_t s = 0; s < samples; ++s) {
        float* v = target.At(tasks[i].slot, tasks[i].offset + s) + node.channelFirst;
        for (std::uint32_t c = 0; c < node.channelCount; ++c) v[c] = WordToFloat(row[s * node.channelCount + c]);
      }
    }
  }
};

// FindOrPass (6.3.5.1): a new entry is the child's token for the whole block.
class FindOrPassNode final : public CompareNode {
 public:
  using CompareNode::CompareNode;

 protected:
  void CreateEntry(Task task) override {
    const Task one[1] = {task};
    Child(0).Compress(one, codebook_.words);
  }
  void ReconstructRows(std::span<const std::uint32_t> rows, std::span<const ReconTask> tasks,
                       const ReconTarget& target) override {
    std::vector<std::uint32_t> childTokens;
    for (std::uint32_t r : rows) {
      const auto row = codebook_.Row(r);
      childTokens.insert(childTokens.end(), row.begin(), row.end());
    }
    Child(0).Reconstruct(tasks, childTokens, target);
  }
};

// FindOrSplit (6.3.5.3): a new entry is the child's tokens of the n sub-blocks along the
// dimension of this node's depth (thetaV, phiV, alpha, beta in that order).
class FindOrSplitNode final : public CompareNode {
 public:
  using CompareNode::CompareNode;

 protected:
  void CreateEntry(Task task) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t sub = state_.BlockSamples(node.depth + 1);
    std::vector<Task> subTasks(state_.counts[node.depth]);
    for (std::uint32_t i = 0; i < subTasks.size(); ++i) subTasks[i].offset = static_cast<std::uint32_t>(task.offset + i * sub);
    Child(0).Compress(subTasks, codebook_.words);
  }
  void ReconstructRows(std::span<const std::uint32_t> rows, std::span<const ReconTask> tasks,
                       const ReconTarget& target) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t sub = state_.BlockSamples(node.depth + 1);
    const std::uint32_t n = state_.counts[node.depth];
    std::vector<ReconTask> childTasks;
    std::vector<std::uint32_t> childTokens;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto row = codebook_.Row(rows[i]);
      childTokens.insert(childTokens.end(), row.begin(), row.end());
      for (std::uint32_t j = 0; j < n; ++j) childTasks.push_back({tasks[i].slot, static_cast<std::uint32_t>(tasks[i].offset + j * sub)});
    }
    Child(0).Reconstruct(childTasks, childTokens, target);
  }
};

// ---------------------------------------------------------------------------------------------
// Lookup (6.3.5.4): transparent on the way down, stores every child token on the way up.

class LookupNode final : public Node {
 public:
  LookupNode(PipelineState& state, std::uint32_t index) : Node(state, index) {
    codebook_.columns = static_cast<std::uint32_t>(Layout().entry.size());
  }
  void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) override {
    stats_.tasks += tasks.size();
    std::vector<std::uint32_t> childTokens;
    Child(0).Compress(tasks, childTokens);  // compression forward: the tasks as they are
    for (std::size_t i = 0; i < tasks.size(); ++i) {  // compression return: one row per token
      tokens.push_back(static_cast<std::uint32_t>(codebook_.Rows()));
      codebook_.words.insert(codebook_.words.end(), childTokens.begin() + static_cast<std::ptrdiff_t>(i * codebook_.columns),
                             childTokens.begin() + static_cast<std::ptrdiff_t>((i + 1) * codebook_.columns));
      ++stats_.created;
    }
  }
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) override {
    std::vector<std::uint32_t> childTokens;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const auto row = codebook_.Row(tokens[i]);
      childTokens.insert(childTokens.end(), row.begin(), row.end());
    }
    Child(0).Reconstruct(tasks, childTokens, target);
  }
  const mlvq::Codebook* GetCodebook() const override { return &codebook_; }
  void SaveState(format::StateBtfNode& state) const override {
    state.columns = codebook_.columns;
    state.words = codebook_.words;
  }
  void LoadState(const std::string& path, const format::StateBtfNode& state) override {
    LoadCodebook(path, Layout(), state, codebook_);
  }

 private:
  mlvq::Codebook codebook_;
};

// SplitChannels (6.3.5.6): the same tasks to every child, their tokens concatenated.
class SplitChannelsNode final : public Node {
 public:
  using Node::Node;
  void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) override {
    stats_.tasks += tasks.size();
    const auto& children = Layout().children;
    std::vector<std::vector<std::uint32_t>> parts(children.size());
    for (std::size_t k = 0; k < children.size(); ++k) Child(k).Compress(tasks, parts[k]);
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      for (std::size_t k = 0; k < children.size(); ++k) {
        const std::size_t w = Child(k).TokenWords();
        tokens.insert(tokens.end(), parts[k].begin() + static_cast<std::ptrdiff_t>(i * w),
                      parts[k].begin() + static_cast<std::ptrdiff_t>((i + 1) * w));
      }
    }
  }
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) override {
    const std::size_t width = TokenWords();
    std::size_t at = 0;
    for (std::size_t k = 0; k < Layout().children.size(); ++k) {
      const std::size_t w = Child(k).TokenWords();
      std::vector<std::uint32_t> part;
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        part.insert(part.end(), tokens.begin() + static_cast<std::ptrdiff_t>(i * width + at),
                    tokens.begin() + static_cast<std::ptrdiff_t>(i * width + at + w));
      }
      Child(k).Reconstruct(tasks, part, target);
      at += w;
    }
  }
};

// Transform (6.3.5.7): forward on the window (lazily, once per texel, every sample of its
// channels), backward on reconstructed blocks.
class TransformNode final : public Node {
 public:
  using Node::Node;
  void Compress(std::span<const Task> tasks, std::vector<std::uint32_t>& tokens) override {
    stats_.tasks += tasks.size();
    const mlvq::NodeLayout& node = Layout();
    Window& w = state_.window;
    Window::Plane& out = w.planes[node.outputPlane];
    if (out.generation != w.generation) {
      const Window::Plane& in = w.planes[node.plane];
      out.channels = node.outputChannels;
      out.data.resize(std::uint64_t{w.texels} * w.samples * out.channels);
      const std::uint64_t pixels = std::uint64_t{w.texels} * w.samples;
      if (node.transform == BTF_TRANSFORM_IDENTITY) {
        for (std::uint64_t p = 0; p < pixels; ++p) {
          std::copy_n(&in.data[p * in.channels + node.channelFirst], node.channelCount, &out.data[p * out.channels]);
        }
      } else {
        TransformInput t{in.data, pixels, in.channels, node.channelFirst, out.channels, 0, node.transform, false};
        state_.backend->Transform(t, out.data);
      }
      out.generation = w.generation;
    }
    Child(0).Compress(tasks, tokens);
  }
  void Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                   const ReconTarget& target) override {
    const mlvq::NodeLayout& node = Layout();
    const std::uint64_t samples = state_.BlockSamples(node.depth);
    std::vector<float> temp(std::uint64_t{target.slots} * target.slotSamples * node.outputChannels, 0.0f);
    const ReconTarget childTarget{temp.data(), target.slots, target.slotSamples, node.outputChannels};
    Child(0).Reconstruct(tasks, tokens, childTarget);
    for (const ReconTask& task : tasks) {  // reconstruction return: back to the parent's space
      const float* src = childTarget.At(task.slot, task.offset);
      float* dst = target.At(task.slot, task.offset);
      if (node.transform == BTF_TRANSFORM_IDENTITY) {
        for (std::uint64_t s = 0; s < samples; ++s) {
          std::copy_n(src + s * node.outputChannels, node.channelCount, dst + s * target.planeChannels + node.channelFirst);
        }
        continue;
      }
      TransformInput t{std::span<const float>(src, samples * node.outputChannels), samples, node.outputChannels, 0,
                       target.planeChannels, node.channelFirst, node.transform, true};
      state_.backend->Transform(t, std::span<float>(dst, (samples - 1) * target.planeChannels + node.channelFirst + 3));
    }
  }
};

template <typename T>
std::unique_ptr<Node> MakeCompareNode(PipelineState& state, std::uint32_t index, const NodeConfig* config, CompareUnit* unit) {
  return std::make_unique<T>(state, index, *unit, config->settings);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Materials (6.3.5.5)

MaterialsNode::MaterialsNode(PipelineState& state, std::uint64_t texels) : Node(state, 0) {
  codebook_.columns = static_cast<std::uint32_t>(Layout().entry.size());
  SetMaterials({texels});
}

void MaterialsNode::SetMaterials(const std::vector<std::uint64_t>& texels) {
  offsets_.assign(1, 0);
  for (std::uint64_t t : texels) offsets_.push_back(offsets_.back() + t);
  current_ = 0;
  codebook_.words.assign(offsets_.back() * codebook_.columns, 0);
  written_.assign(offsets_.back(), 0);
}

mlvq::Codebook MaterialsNode::MaterialCodebook(std::size_t material) const {
  mlvq::Codebook book;
  book.columns = codebook_.columns;
  const auto first = static_cast<std::ptrdiff_t>(offsets_.at(material) * codebook_.columns);
  const auto last = static_cast<std::ptrdiff_t>(offsets_.at(material + 1) * codebook_.columns);
  book.words.assign(codebook_.words.begin() + first, codebook_.words.begin() + last);
  return book;
}

void MaterialsNode::Compress(std::span<const Task>, std::vector<std::uint32_t>&) {
  throw InternalError("Materials is the root: use CompressTexel");
}

void MaterialsNode::CompressTexel(std::uint64_t texel) {
  std::vector<std::uint32_t> tokens;
  const Task whole[1] = {{0}};
  Child(0).Compress(whole, tokens);
  if (tokens.size() != codebook_.columns) throw InternalError("Materials: the child returned a token of the wrong size");
  const std::uint64_t row = RowOf(texel);
  std::copy(tokens.begin(), tokens.end(), codebook_.words.begin() + static_cast<std::ptrdiff_t>(row * codebook_.columns));
  ++written_.at(row);
  ++stats_.tasks;
}

void MaterialsNode::Reconstruct(std::span<const ReconTask> tasks, std::span<const std::uint32_t> tokens,
                                const ReconTarget& target) {
  std::vector<std::uint32_t> childTokens;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto row = codebook_.Row(RowOf(tokens[i]));
    childTokens.insert(childTokens.end(), row.begin(), row.end());
  }
  Child(0).Reconstruct(tasks, childTokens, target);
}

void MaterialsNode::SaveState(format::StateBtfNode& state) const {
  state.columns = codebook_.columns;
  state.words = codebook_.words;
  state.extra = written_;
}

void MaterialsNode::LoadState(const std::string& path, const format::StateBtfNode& state) {
  if (state.words.size() != codebook_.words.size() || state.extra.size() != written_.size() ||
      state.columns != codebook_.columns) {
    throw DataError(path, "node 'Materials'", "the state is for a material of another size");
  }
  for (std::uint32_t w : state.extra) {
    if (w > 1) throw DataError(path, "node 'Materials'", "a texel was compressed more than once");
  }
  codebook_.words = state.words;
  written_ = state.extra;
}

NodeMaker FindNodeType(mlvq::NodeType type) {
  using mlvq::NodeType;
  // The factory table: one line per node type (Materials is created by the Pipeline itself).
  switch (type) {
    case NodeType::kFindOrSave: return &MakeCompareNode<FindOrSaveNode>;
    case NodeType::kFindOrPass: return &MakeCompareNode<FindOrPassNode>;
    case NodeType::kFindOrSplit: return &MakeCompareNode<FindOrSplitNode>;
    case NodeType::kLookup:
      return [](PipelineState& s, std::uint32_t i, const NodeConfig*, CompareUnit*) -> std::unique_ptr<Node> {
        return std::make_unique<LookupNode>(s, i);
      };
    case NodeType::kSplitChannels:
      return [](PipelineState& s, std::uint32_t i, const NodeConfig*, CompareUnit*) -> std::unique_ptr<Node> {
        return std::make_unique<SplitChannelsNode>(s, i);
      };
    case NodeType::kTransform:
      return [](PipelineState& s, std::uint32_t i, const NodeConfig*, CompareUnit*) -> std::unique_ptr<Node> {
        return std::make_unique<TransformNode>(s, i);
      };
    case NodeType::kMaterials: return nullptr;
  }
  return nullptr;
}

}  // namespace btf::compress
