// Codebooks in memory (rows of 32-bit words laid out by NodeLayout::entry) and their packed form
// after postprocessing (thesis 6.3.7): float quantization, minimum-bits integer packing and
// canonical Huffman coding of a column group where that is smaller.
#pragma once

#include "btfcut/mlvq/huffman.h"
#include "btfcut/mlvq/pipeline_layout.h"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace btf::mlvq {

// Rows x columns words; floats are stored bit-cast (FieldKind kScale/kValue).
struct Codebook {
  std::uint32_t columns = 0;
  std::vector<std::uint32_t> words;
  std::uint64_t Rows() const { return columns == 0 ? 0 : words.size() / columns; }
  std::span<const std::uint32_t> Row(std::uint64_t row) const {
    return std::span<const std::uint32_t>(words).subspan(row * columns, columns);
  }
  bool operator==(const Codebook&) const = default;
};

// Inline: the decoders call them once per value read.
inline float WordToFloat(std::uint32_t word) { return std::bit_cast<float>(word); }
inline std::uint32_t FloatToWord(float value) { return std::bit_cast<std::uint32_t>(value); }

// How one group of columns is stored. Stored as u8: never renumber.
enum class GroupCoding : std::uint8_t {
  kRaw32 = 0,      // the 32-bit words as they are
  kQuantized = 1,  // floats: q = round((v - min) / (max - min) * (2^bits - 1)), bits 0..16
  kMinBits = 2,    // integers: v - min in `bits` bits, bits = ceil(log2(max - min + 1)), 0..32
};

struct ColumnGroup {
  GroupCoding coding = GroupCoding::kRaw32;
  std::uint8_t bits = 32;
  float minimum = 0.0f;      // kQuantized
  float maximum = 0.0f;      // kQuantized
  std::uint32_t minInt = 0;  // kMinBits
  // Non-empty: the group's codes (the `bits`-bit values above) are stored as canonical Huffman
  // codes of this table instead of `bits` bits each (codeBTF version 2).
  std::vector<HuffmanCode> huffman;
  bool operator==(const ColumnGroup&) const = default;
};

// The stored form: every row is the concatenation of its columns' codes, LSB first, rows
// back to back without padding (docs/formats.md, codeBTF). A Huffman code goes into the stream
// first bit first, so rows have variable length once a group is Huffman coded.
struct PackedCodebook {
  std::uint64_t rows = 0;
  std::vector<std::uint8_t> columnGroup;  // per column
  std::vector<ColumnGroup> groups;
  std::vector<std::byte> bits;
  // Bits of a row when no group is Huffman coded (a Huffman group counts its fixed width).
  std::uint64_t RowBits() const;
  bool Variable() const;  // some column group is Huffman coded
  // Shortest and longest possible row (Huffman groups: their shortest and longest code).
  std::uint64_t MinRowBits() const;
  std::uint64_t MaxRowBits() const;
  bool operator==(const PackedCodebook&) const = default;
};

// Which columns share a coding (thesis 6.3.7: "for each set of input values"): the same field
// position within a child token (an index column, a scale column), or the same plane channel
// (values).
std::vector<std::uint8_t> ColumnGroups(const NodeLayout& node);

// kWhenSmaller: a group is Huffman coded when its codes plus its table (5 bytes per symbol in the
// header) take fewer bits than the fixed width; kAlways: every non-empty group (tests, one-symbol
// alphabets included).
enum class HuffmanMode { kOff, kWhenSmaller, kAlways };

struct PackOptions {
  bool quantizeFloats = true;
  bool packIndices = true;
  HuffmanMode huffman = HuffmanMode::kOff;
  std::uint32_t floatBits = 8;
  // Groups of kValue columns given more bits (HDR luminance leaf): plane channel -> bits.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> valueBits;
};

PackedCodebook Pack(const Codebook& codebook, const NodeLayout& node, const PackOptions& options);
// Inverse of Pack (quantized floats come back as their quantized values). Fixed-width streams of
// the wrong size are InternalError; a Huffman stream that runs out, holds no valid code, leaves
// bytes over or non-zero padding throws DataError (file "codebook": callers name the file).
Codebook Unpack(const PackedCodebook& packed);
// Header bytes a group's Huffman table takes in the codeBTF (per symbol: u32 symbol, u8 length).
inline constexpr std::uint64_t kHuffmanEntryBytes = 5;
// Bytes of the bit stream: ceil(rows * RowBits / 8).
std::uint64_t PackedBytes(std::uint64_t rows, std::uint64_t rowBits);

}  // namespace btf::mlvq
