// stateBTF (thesis 6.3.9.1): a snapshot of a Compressor run between two texels, from which
// `compressor --resume` continues as if the run had never stopped. See docs/formats.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace btf::format {

// 2: the fingerprint is derived from the whole effective configuration ("key = value" lines);
// version 1's hand-kept fingerprint missed settings, so its snapshots are refused, not trusted.
// 3: a shard record follows the nodes (compressor --shard i/N; version 2 files read as no shard).
// 4: the checked preamble and header of the other formats (checked_header.h), the nodes after the
// header with their own CRC; versions 2 and 3 still read.
inline constexpr std::uint32_t kStateBtfVersion = 4;

// One pipeline node's mutable state: its codebook words and whatever else decides later results
// (Materials: how often each texel was written; compare nodes: the comparison-order cache).
struct StateBtfNode {
  std::uint32_t columns = 0;
  std::vector<std::uint32_t> words;
  std::vector<std::uint32_t> extra;
  bool operator==(const StateBtfNode&) const = default;
};

// What `compressor --shard i/N` adds to its state, so that `compressor merge` can join the
// shards without the seed state: which share it is, the input it read, and how many rows of each
// codebook came from the seed (shared by every shard; the rows after them are the shard's own).
struct StateBtfShard {
  std::uint32_t index = 0;
  std::uint32_t count = 0;              // 0: not a shard
  std::string input;                    // the onionBTF, as an absolute path
  std::vector<std::uint64_t> seedRows;  // by pipeline node index
  bool operator==(const StateBtfShard&) const = default;
};

struct StateBtf {
  // Everything that decides the codeBTF (compress/run_fingerprint.h) as text: a resume with
  // anything else is refused, naming the first setting that differs.
  std::string fingerprint;
  std::uint32_t stage = 0;          // the stage in progress
  std::uint64_t stageTexels = 0;    // texels of that stage already compressed
  std::uint64_t texelsDone = 0;     // all texels compressed so far
  std::vector<StateBtfNode> nodes;  // by pipeline node index
  StateBtfShard shard;
  bool operator==(const StateBtf&) const = default;
};

// Writes atomically (io::AtomicFile): a killed writer leaves the previous snapshot intact.
void WriteStateBtf(const std::string& path, const StateBtf& state);
// Magic "BTFCUTSB", version, header size and CRC, node bytes and CRC, every count against the
// bytes left; DataError naming the field. Reads versions 2..4, refuses 1 saying why.
StateBtf ReadStateBtf(const std::string& path);

}  // namespace btf::format
