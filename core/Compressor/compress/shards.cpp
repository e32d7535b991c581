// Shares of the last stage and the join of the shards' states. The join only renumbers: rows are
// copied word for word, so a merged run decodes exactly what each shard compressed.
#include "compress/shards.h"

#include "btfcut/errors.h"
#include "compress/run_fingerprint.h"

#include <fmt/format.h>

#include <charconv>
#include <numeric>
#include <unordered_map>

namespace btf::compress {

namespace {

std::uint64_t Rows(const format::StateBtfNode& node) {
  return node.columns == 0 ? 0 : node.words.size() / node.columns;
}

std::string NodeName(const mlvq::PipelineLayout& layout, std::size_t node) {
  return fmt::format("node '{}'", layout.nodes[node].id);
}

// Children before parents: a row's indices are final before the row itself is compared.
void PostOrder(const mlvq::PipelineLayout& layout, std::uint32_t node, std::vector<std::uint32_t>& order) {
  for (std::uint32_t child : layout.nodes[node].children) PostOrder(layout, child, order);
  order.push_back(node);
}

// The merged run's comparison order (compare nodes keep one): any permutation will do, nothing is
// compressed after a merge.
void ResetOrder(format::StateBtfNode& node) {
  if (node.extra.empty()) return;
  node.extra.resize(Rows(node));
  std::iota(node.extra.begin(), node.extra.end(), 0u);
}

}  // namespace

std::pair<std::uint32_t, std::uint32_t> ParseShard(const std::string& text, const std::string& option) {
  const std::size_t slash = text.find('/');
  std::uint32_t index = 0, count = 0;
  const auto parse = [](std::string_view part, std::uint32_t& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  if (slash == std::string::npos || !parse(std::string_view(text).substr(0, slash), index) ||
      !parse(std::string_view(text).substr(slash + 1), count) || count == 0 || index >= count) {
    throw UsageError(fmt::format("{} '{}': expected i/N with 0 <= i < N (e.g. 0/3)", option, text));
  }
  return {index, count};
}

std::pair<std::uint64_t, std::uint64_t> ShareOf(std::uint64_t size, std::uint32_t index, std::uint32_t count) {
  const auto boundary = [&](std::uint64_t i) { return size / count * i + std::min<std::uint64_t>(i, size % count); };
  return {boundary(index), boundary(std::uint64_t{index} + 1)};
}

format::StateBtf MergeShards(const mlvq::PipelineLayout& layout, const std::vector<std::string>& paths,
                             const std::vector<format::StateBtf>& shards) {
  if (shards.empty() || shards.size() != paths.size())
    throw InternalError("MergeShards: no shards, or paths do not match");
  const format::StateBtf& first = shards[0];
  const std::uint32_t count = first.shard.count;
  if (count == 0) throw DataError(paths[0], "shard", "not a shard's state (compressor --shard i/N writes one)");
  if (shards.size() != count) {
    throw DataError(paths[0], "shard count",
                    fmt::format("it is one of {} shards, {} were given", count, shards.size()));
  }
  const std::size_t nodes = layout.nodes.size();
  const std::vector<std::uint64_t>& seed = first.shard.seedRows;
  std::vector<std::size_t> byIndex(count, shards.size());  // shard index -> position in `shards`
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const format::StateBtf& s = shards[k];
    if (s.shard.count != count)
      throw DataError(paths[k], "shard count", fmt::format("{}, but {} in {}", s.shard.count, count, paths[0]));
    if (const std::string d = FingerprintDifference(first.fingerprint, s.fingerprint); !d.empty()) {
      throw DataError(paths[k], "fingerprint", fmt::format("a shard of another run than {}: {}", paths[0], d));
    }
    if (s.shard.seedRows != seed)
      throw DataError(paths[k], "shard seed rows", fmt::format("another seed than {}'s", paths[0]));
    if (s.nodes.size() != nodes || seed.size() != nodes) {
      throw DataError(paths[k], "node count", fmt::format("{} nodes, the pipeline has {}", s.nodes.size(), nodes));
    }
    if (byIndex[s.shard.index] != shards.size()) {
      throw DataError(paths[k], "shard index",
                      fmt::format("shard {} is also {}", s.shard.index, paths[byIndex[s.shard.index]]));
    }
    byIndex[s.shard.index] = k;
    for (std::size_t n = 0; n < nodes; ++n) {
      const format::StateBtfNode& mine = s.nodes[n];
      const format::StateBtfNode& theirs = first.nodes[n];
      if (mine.columns != theirs.columns || Rows(mine) < seed[n] ||
          (n == 0 && mine.words.size() != theirs.words.size())) {
        throw DataError(paths[k], NodeName(layout, n), fmt::format("does not fit {}'s (columns or rows)", paths[0]));
      }
      const std::size_t seedWords = n == 0 ? 0 : seed[n] * mine.columns;
      if (!std::equal(mine.words.begin(), mine.words.begin() + static_cast<std::ptrdiff_t>(seedWords),
                      theirs.words.begin())) {
        throw DataError(paths[k], NodeName(layout, n), fmt::format("its seed rows differ from {}'s", paths[0]));
      }
    }
  }
  // offsets[j][n]: where shard j's own rows of node n begin in the merged codebook.
  std::vector<std::vector<std::uint64_t>> offsets(count, std::vector<std::uint64_t>(nodes));
  for (std::size_t n = 0; n < nodes; ++n) {
    std::uint64_t next = seed[n];
    for (std::uint32_t j = 0; j < count; ++j) {
      offsets[j][n] = next;
      next += Rows(shards[byIndex[j]].nodes[n]) - seed[n];
    }
    if (next > 0xffffffffull)
      throw DataError(paths[0], NodeName(layout, n), "the merged codebook would pass 2^32 rows");
  }
  // Shard j's row `row` of node n, its indices renumbered, appended to `out`.
  const auto append = [&](std::uint32_t j, std::size_t n, std::uint64_t row, std::vector<std::uint32_t>& out) {
    const format::StateBtf& s = shards[byIndex[j]];
    const format::StateBtfNode& node = s.nodes[n];
    const std::size_t begin = out.size();
    out.insert(out.end(), node.words.begin() + static_cast<std::ptrdiff_t>(row * node.columns),
               node.words.begin() + static_cast<std::ptrdiff_t>((row + 1) * node.columns));
    const std::vector<mlvq::Field>& fields = layout.nodes[n].entry;
    for (std::size_t c = 0; c < fields.size() && c < node.columns; ++c) {
      if (fields[c].kind != mlvq::FieldKind::kIndex) continue;
      const std::uint32_t target = fields[c].node;
      std::uint32_t& v = out[begin + c];
      if (v >= Rows(s.nodes.at(target))) {
        throw DataError(paths[byIndex[j]], fmt::format("{} row {}", NodeName(layout, n), row),
                        "index outside its target codebook");
      }
      if (v >= seed[target]) v = static_cast<std::uint32_t>(offsets[j][target] + (v - seed[target]));
    }
  };
  format::StateBtf merged;
  merged.fingerprint = first.fingerprint;
  merged.stage = first.stage;
  merged.nodes.resize(nodes);
  for (std::size_t n = 1; n < nodes; ++n) {
    format::StateBtfNode& out = merged.nodes[n];
    out.columns = first.nodes[n].columns;
    out.extra = first.nodes[n].extra;
    for (std::uint64_t r = 0; r < seed[n]; ++r) append(0, n, r, out.words);
    for (std::uint32_t j = 0; j < count; ++j) {
      for (std::uint64_t r = seed[n]; r < Rows(shards[byIndex[j]].nodes[n]); ++r) append(j, n, r, out.words);
    }
    ResetOrder(out);
  }
  // The root: each texel's token from the shard that wrote it (a seed texel: every shard).
  format::StateBtfNode& root = merged.nodes[0];
  root.columns = first.nodes[0].columns;
  const std::uint64_t texels = Rows(first.nodes[0]);
  if (first.nodes[0].extra.size() != texels)
    throw DataError(paths[0], "node 'Materials'", "write counts do not match its rows");
  for (std::uint64_t t = 0; t < texels; ++t) {
    std::vector<std::uint32_t> writers;
    for (std::uint32_t j = 0; j < count; ++j) {
      const std::vector<std::uint32_t>& written = shards[byIndex[j]].nodes[0].extra;
      if (written.size() != texels)
        throw DataError(paths[byIndex[j]], "node 'Materials'", "write counts do not match its rows");
      if (written[t] != 0) writers.push_back(j);
    }
    if (writers.empty()) {
      throw DataError(paths[0], "node 'Materials'",
                      fmt::format("texel {} was compressed by no shard (one missing or unfinished?)", t));
    }
    if (writers.size() != 1 && writers.size() != count) {
      throw DataError(paths[byIndex[writers[1]]], "node 'Materials'",
                      fmt::format("texel {} was also compressed by {}", t, paths[byIndex[writers[0]]]));
    }
    append(writers[0], 0, t, root.words);
    merged.texelsDone += 1;
  }
  root.extra.assign(texels, 1);
  return merged;
}

std::uint64_t DeduplicateRows(const mlvq::PipelineLayout& layout, format::StateBtf& state) {
  std::vector<std::uint32_t> order;
  PostOrder(layout, 0, order);
  std::vector<std::vector<std::uint32_t>> renumbered(layout.nodes.size());  // old row -> new row
  std::uint64_t dropped = 0;
  for (std::uint32_t n : order) {
    format::StateBtfNode& node = state.nodes.at(n);
    const std::vector<mlvq::Field>& fields = layout.nodes[n].entry;
    if (fields.empty() || node.columns == 0) continue;
    for (std::uint64_t r = 0; r < Rows(node); ++r) {
      for (std::size_t c = 0; c < fields.size() && c < node.columns; ++c) {
        if (fields[c].kind != mlvq::FieldKind::kIndex || renumbered[fields[c].node].empty()) continue;
        std::uint32_t& v = node.words[r * node.columns + c];
        v = renumbered[fields[c].node].at(v);
      }
    }
    if (n == 0) continue;  // one row per texel: nothing to join
    std::unordered_map<std::string, std::uint32_t> firstRow;
    std::vector<std::uint32_t> words;
    std::vector<std::uint32_t>& map = renumbered[n];
    for (std::uint64_t r = 0; r < Rows(node); ++r) {
      const std::uint32_t* row = node.words.data() + r * node.columns;
      const std::string key(reinterpret_cast<const char*>(row), node.columns * sizeof(std::uint32_t));
      const auto [it, added] = firstRow.emplace(key, static_cast<std::uint32_t>(words.size() / node.columns));
      if (added)
        words.insert(words.end(), row, row + node.columns);
      else
        ++dropped;
      map.push_back(it->second);
    }
    node.words = std::move(words);
    ResetOrder(node);
  }
  return dropped;
}

}  // namespace btf::compress
