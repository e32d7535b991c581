// stateBTF (thesis 6.3.9.1): a snapshot of a Compressor run between two texels, from which
// `compressor --resume` continues as if the run had never stopped. See docs/formats.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace btf::format {

// 2: the fingerprint is derived from the whole effective configuration ("key = value" lines);
// version 1's hand-kept fingerprint missed settings, so its snapshots are refused, not trusted.
inline constexpr std::uint32_t kStateBtfVersion = 2;

// One pipeline node's mutable state: its codebook words and whatever else decides later results
// (Materials: how often each texel was written; compare nodes: the comparison-order cache).
struct StateBtfNode {
  std::uint32_t columns = 0;
  std::vector<std::uint32_t> words;
  std::vector<std::uint32_t> extra;
  bool operator==(const StateBtfNode&) const = default;
};

struct StateBtf {
  // Everything that decides the codeBTF (compress/run_fingerprint.h) as text: a resume with
  // anything else is refused, naming the first setting that differs.
  std::string fingerprint;
  std::uint32_t stage = 0;           // the stage in progress
  std::uint64_t stageTexels = 0;     // texels of that stage already compressed
  std::uint64_t texelsDone = 0;      // all texels compressed so far
  std::vector<StateBtfNode> nodes;   // by pipeline node index
  bool operator==(const StateBtf&) const = default;
};

// Writes atomically (io::AtomicFile): a killed writer leaves the previous snapshot intact.
void WriteStateBtf(const std::string& path, const StateBtf& state);
// Magic "BTFCUTSB", version, sizes and one CRC over the payload; DataError naming the field.
StateBtf ReadStateBtf(const std::string& path);

}  // namespace btf::format
