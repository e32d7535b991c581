// One material in shards (docs/scale-out.md): the seed stages once, then the last stage's texels
// split into N contiguous shares compressed independently against the seed codebooks, and the
// shards' states joined into one (their own rows appended shard after shard, indices renumbered).
#pragma once

#include "btfcut/formats/state_btf.h"
#include "btfcut/mlvq/pipeline_layout.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace btf::compress {

// "i/N" with 0 <= i < N (UsageError naming `option` otherwise).
std::pair<std::uint32_t, std::uint32_t> ParseShard(const std::string& text, const std::string& option);

// Shard `index` of `count` takes positions [first, second) of a queue of `size` texels: contiguous
// shares (neighbouring texels find each other's entries), sizes differing by at most one.
std::pair<std::uint64_t, std::uint64_t> ShareOf(std::uint64_t size, std::uint32_t index, std::uint32_t count);

// Joins the states of shards 0..N-1 (any order; `paths` name them in errors) into the state of one
// run: every codebook holds the seed rows, then shard 0's own rows, shard 1's, ...; index columns
// and each texel's root token are renumbered to match. DataError unless the shards are exactly the
// N shares of one seed (same fingerprint, seed rows and seed words; each texel written once).
format::StateBtf MergeShards(const mlvq::PipelineLayout& layout, const std::vector<std::string>& paths,
                             const std::vector<format::StateBtf>& shards);

// Rows equal to an earlier row of the same codebook (after renumbering their children, leaves
// first) are dropped and every index to them points at the earlier row: shards that each created
// the same entry keep one. Returns the rows dropped.
std::uint64_t DeduplicateRows(const mlvq::PipelineLayout& layout, format::StateBtf& state);

}  // namespace btf::compress
