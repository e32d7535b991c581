// CompareNode: what every node with a compare unit shares (6.3.6): the search over the codebook,
// locking, the cache of reconstructed rows, the comparison order and the snapshot of all that.
#include "compress/nodes/node_makers.h"

#include "btfcut/errors.h"
#include "btfcut/log.h"

#include <algorithm>

namespace btf::compress {

using mlvq::FloatToWord;
using mlvq::WordToFloat;

CompareNode::CompareNode(PipelineState& state, std::uint32_t index, CompareUnit& unit, const NodeSettings& settings)
    : Node(state, index), unit_(unit), settings_(settings), variants_(Variants::For(Layout(), state.counts)) {
  codebook_.columns = static_cast<std::uint32_t>(Layout().entry.size());
  candidateIndex_ = unit_.MakeIndex(state_.BlockSamples(Layout().depth), Layout().channelCount, index);
  cache_.Reset(state_.BlockSamples(Layout().depth) * Layout().channelCount);
}

void LoadCodebook(const std::string& path, const mlvq::NodeLayout& node, const format::StateBtfNode& state,
                  mlvq::Codebook& codebook) {
  if (state.columns != node.entry.size()) {
    throw DataError(path, fmt::format("node '{}'", node.id),
                    fmt::format("{} columns in the state, {} in the pipeline", state.columns, node.entry.size()));
  }
  codebook.columns = state.columns;
  codebook.words = state.words;
}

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
    if (r >= seen.size() || seen[r]++)
      throw DataError(path, fmt::format("node '{}'", Layout().id), "comparison order is not a permutation of the rows");
  }
  if (state.extra.size() != seen.size())
    throw DataError(path, fmt::format("node '{}'", Layout().id), "comparison order misses rows");
  order_ = state.extra;
  // Reconstructed rows depend only on the (append-only) codebooks: rebuilt on demand, and so is
  // the candidate index (it depends only on the rows).
  cache_.Clear();
  candidateIndex_ = unit_.MakeIndex(state_.BlockSamples(Layout().depth), Layout().channelCount, index_);
}

void CompareNode::ApplySettings(const NodeSettings& settings) {
  settings_ = settings;
  if (!settings_.cache) cache_.Clear();
}

namespace {

// The node's channels of `samples` reconstructed samples of its plane, packed (channel fastest).
// One bulk copy when the node reads the whole plane; a copy_n per sample cost as much as the
// reconstruction (3 floats per call).
void CopyNodeChannels(const float* plane, std::uint64_t samples, const mlvq::NodeLayout& node, float* out) {
  if (node.channelFirst == 0 && node.channelCount == node.planeChannels) {
    std::copy_n(plane, samples * node.channelCount, out);
    return;
  }
  for (std::uint64_t s = 0; s < samples; ++s) {
    const float* from = plane + s * node.planeChannels + node.channelFirst;
    float* to = out + s * node.channelCount;
    for (std::uint32_t c = 0; c < node.channelCount; ++c) to[c] = from[c];
  }
}

}  // namespace

void CompareNode::ReconstructInto(std::span<const std::uint32_t> rows, float* out) {
  const mlvq::NodeLayout& node = Layout();
  const std::uint64_t samples = state_.BlockSamples(node.depth);
  std::vector<ReconTask> tasks(rows.size());
  for (std::uint32_t i = 0; i < rows.size(); ++i) tasks[i] = {i, 0};
  scratch_.assign(rows.size() * samples * node.planeChannels, 0.0f);
  ReconstructRows(rows, tasks,
                  ReconTarget{scratch_.data(), static_cast<std::uint32_t>(rows.size()), samples, node.planeChannels});
  CopyNodeChannels(scratch_.data(), rows.size() * samples, node, out);
}

void CompareNode::ReconstructRange(std::uint32_t first, std::uint32_t last, float* out) {
  std::vector<std::uint32_t> rows(last - first);
  for (std::uint32_t i = 0; i < rows.size(); ++i) rows[i] = first + i;
  ReconstructInto(rows, out);
}

void CompareNode::CacheUpTo(std::uint32_t rows) {
  const std::uint32_t to = std::min(rows, cacheLimit_);
  if (!settings_.cache) return;
  while (cache_.Rows() < to) {
    float* at = nullptr;
    const std::uint32_t n = cache_.Room(to - cache_.Rows(), at);
    ReconstructRange(cache_.Rows(), cache_.Rows() + n, at);
    cache_.Commit(n);
  }
}

std::uint32_t CompareNode::CachedRun(std::uint32_t first, std::uint32_t last) const {
  if (!settings_.cache || first >= cache_.Rows()) return first;
  std::uint32_t end = first + 1;
  while (end < std::min(last, cache_.Rows()) && cache_.Row(end) == cache_.Row(end - 1) + cache_.Values()) ++end;
  return end;
}

std::span<const float> CompareNode::Candidates(std::uint32_t first, std::uint32_t last) {
  const std::uint64_t block = state_.BlockSamples(Layout().depth) * Layout().channelCount;
  CacheUpTo(last);
  if (first < last && CachedRun(first, last) == last)
    return std::span<const float>(cache_.Row(first), std::uint64_t{last - first} * block);
  // Rows across chunks or past the cache (or no cache): cached rows copied, the rest reconstructed.
  candidates_.resize(std::uint64_t{last - first} * block);
  std::uint32_t row = first;
  for (; row < last && settings_.cache && row < cache_.Rows(); ++row) {
    std::copy_n(cache_.Row(row), block,
                candidates_.begin() + static_cast<std::ptrdiff_t>(std::uint64_t{row - first} * block));
  }
  if (row < last) ReconstructRange(row, last, candidates_.data() + std::uint64_t{row - first} * block);
  return candidates_;
}

void CompareNode::Search(const PreparedBlocks& prepared, std::span<const std::uint32_t> which, std::uint32_t first,
                         std::uint32_t last, bool terminateEarly, std::vector<SearchResult>& results) {
  if (first >= last || which.empty()) return;
  stats_.comparisons += std::uint64_t{which.size()} * (last - first) * variants_.count;
  CacheUpTo(last);
  // A call per run of rows that lie together in the cache (per chunk), the rest in one call: the
  // results merge in row order, so the first and best rows are those of one call over all.
  for (std::uint32_t from = first; from < last;) {
    const std::uint32_t run = CachedRun(from, last);
    const std::uint32_t to = run > from ? run : last;
    unit_.Compare(prepared, which, Candidates(from, to), to - from, from, settings_.threshold, terminateEarly, results);
    from = to;
  }
}

std::span<const float* const> CompareNode::RowPointers(std::span<const std::uint32_t> rows) {
  const std::uint64_t block = state_.BlockSamples(Layout().depth) * Layout().channelCount;
  CacheUpTo(*std::max_element(rows.begin(), rows.end()) + 1);
  uncachedRows_.clear();
  for (const std::uint32_t row : rows) {
    if (!settings_.cache || row >= cache_.Rows()) uncachedRows_.push_back(row);
  }
  uncached_.resize(uncachedRows_.size() * block);
  if (!uncachedRows_.empty()) ReconstructInto(uncachedRows_, uncached_.data());
  rowPointers_.resize(rows.size());
  for (std::size_t j = 0, u = 0; j < rows.size(); ++j) {
    rowPointers_[j] =
        settings_.cache && rows[j] < cache_.Rows() ? cache_.Row(rows[j]) : uncached_.data() + (u++) * block;
  }
  return rowPointers_;
}

std::span<const float> CompareNode::CandidateRows(std::span<const std::uint32_t> rows) {
  const std::uint64_t block = state_.BlockSamples(Layout().depth) * Layout().channelCount;
  const std::span<const float* const> pointers = RowPointers(rows);
  ordered_.resize(rows.size() * block);
  for (std::size_t i = 0; i < rows.size(); ++i)
    std::copy_n(pointers[i], block, ordered_.begin() + static_cast<std::ptrdiff_t>(i * block));
  return ordered_;
}

std::uint64_t CompareNode::CacheBytes() const { return cache_.Bytes(); }

void CompareNode::FreezeCache() { cacheLimit_ = std::min(cacheLimit_, cache_.Rows()); }

void CompareNode::DropCache() {
  cacheLimit_ = 0;
  cache_.Clear();
}

void CompareNode::SearchInOrder(const PreparedBlocks& prepared, std::size_t taskCount, bool terminateEarly,
                                std::vector<SearchResult>& results) {
  // Chunks grow 4, 8, 16, ... up to 1024 rows: the recently used rows (the likely matches) come
  // in small chunks, so the search stops early, while a miss costs only log2(rows) launches.
  std::size_t chunk = 4;
  std::vector<std::uint32_t> pending(taskCount);
  for (std::uint32_t i = 0; i < pending.size(); ++i) pending[i] = i;
  std::vector<SearchResult> local(taskCount);
  for (std::size_t at = 0; at < order_.size() && !pending.empty();
       at += chunk, chunk = std::min<std::size_t>(chunk * 2, 1024)) {
    const std::span<const std::uint32_t> rows =
        std::span<const std::uint32_t>(order_).subspan(at, std::min(chunk, order_.size() - at));
    std::fill(local.begin(), local.end(), SearchResult{});
    stats_.comparisons += std::uint64_t{pending.size()} * rows.size() * variants_.count;
    unit_.Compare(prepared, pending, CandidateRows(rows), static_cast<std::uint32_t>(rows.size()), 0,
                  settings_.threshold, terminateEarly, local);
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
  CopyNodeChannels(x, samples, node, query_.data());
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
      candidateIndex_->Nearest(std::span<const float>(scattered).subspan(v * query_.size(), query_.size()), share,
                               variantNearest_);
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
  // Compared where they are in the cache: copying 16 rows together cost as much as comparing.
  unit_.CompareRows(prepared, one, RowPointers(nearest_), static_cast<std::uint32_t>(samples * node.channelCount), 0,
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
    if (rows[i] >= codebook_.Rows())
      throw InternalError(fmt::format("node '{}': token row {} out of range", node.id, rows[i]));
    if (node.scaling) factors[i] = WordToFloat(tokens[i * width + 1]);
    if (node.HasSymmetry())
      variants[i] = variants_.IndexOf(mlvq::TokenSymmetry(node, tokens.subspan(i * width, width)));
    maxRow = std::max(maxRow, rows[i] + 1);
  }
  if (settings_.cache) {
    // Reconstruction return from the cache: the tasks' rows together, a gather times each token's
    // coefficient (rows past a frozen cache are reconstructed into the same place).
    const std::span<const float> source = CandidateRows(rows);
    std::vector<std::uint32_t> sourceOffset(tasks.size()), targetOffset(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      sourceOffset[i] = static_cast<std::uint32_t>(i * samples * node.channelCount);
      targetOffset[i] = static_cast<std::uint32_t>(
          (tasks[i].slot * target.slotSamples + tasks[i].offset) * target.planeChannels + node.channelFirst);
    }
    GatherInput in{source,
                   sourceOffset,
                   factors,
                   targetOffset,
                   static_cast<std::uint32_t>(samples),
                   node.channelCount,
                   target.planeChannels,
                   variants_.source,
                   variants};
    state_.backend->Gather(
        in, std::span<float>(target.data, std::uint64_t{target.slots} * target.slotSamples * target.planeChannels));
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

}  // namespace btf::compress
