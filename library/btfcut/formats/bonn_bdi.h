// Bonn BDI files ("!BDIF06R2!"): the uncompressed tensor, one ABRDF per texel (half floats, channel
// fastest, then light, then view), texels in chunks of scan lines, absent texels left out (mask).
#pragma once

#include "btfcut/formats/bonn_btf.h"

namespace btf::format::bonn {

// btflib's compression byte; it reads (and we support) only kSparseUncompressed.
enum class BdiCompression : std::uint8_t { kFullUncompressed = 0, kFullBzip2 = 1, kSparseUncompressed = 2 };

struct BdiLayout {
  CommonHeader header;
  std::uint32_t scanLinesPerChunk = 4;
  std::vector<std::uint8_t> mask;           // width*height, texel y*width+x; 0 = not stored
  std::vector<std::uint64_t> storageIndex;  // per texel: its rank among stored ones, or kAbsent
  std::vector<std::uint64_t> chunkOffsets;  // of each chunk's first ABRDF
  std::uint64_t storedTexels = 0;
  static constexpr std::uint64_t kAbsent = ~std::uint64_t{0};

  std::uint64_t AbrdfSamples() const { return header.Directions() * header.Channels(); }
  std::uint64_t TexelsPerChunk() const { return std::uint64_t{header.width} * scanLinesPerChunk; }
  // File offset of a stored texel's ABRDF.
  std::uint64_t OffsetOf(std::uint64_t storage) const {
    return chunkOffsets[storage / TexelsPerChunk()] + (storage % TexelsPerChunk()) * AbrdfSamples() * 2;
  }
};

// Reads the header, the mask and walks the chunk table (every chunk's size is checked against its
// texel count, and the chunks must end exactly at the end of the file).
BdiLayout ReadBdiLayout(io::FileCursor& in);

// Writes a BDI atomically: `abrdfs` holds every texel's ABRDF (texel-major, half floats as raw
// 16-bit patterns); texels whose mask byte is 0 are left out of the chunks.
void WriteBdi(const std::string& path, const CommonHeader& header, std::uint32_t scanLinesPerChunk,
              const std::vector<std::uint8_t>& mask, std::span<const std::uint16_t> abrdfs);

}  // namespace btf::format::bonn
