// Canonical Huffman codes for the codeBTF's column groups (thesis 6.3.7): code lengths from symbol
// counts, the canonical code assignment, and a table-driven decoder that is safe on untrusted bits.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace btf::mlvq {

// Longest code the writer produces and the reader accepts (keeps codes in one 32-bit word).
inline constexpr std::uint32_t kMaxHuffmanLength = 24;

// One symbol of a group's alphabet and the length of its code; the table is sorted by symbol,
// each symbol once, every length 1..kMaxHuffmanLength.
struct HuffmanCode {
  std::uint32_t symbol = 0;
  std::uint8_t length = 0;
  bool operator==(const HuffmanCode&) const = default;
};

// Code lengths for the (symbol, count) pairs with count > 0, limited to kMaxHuffmanLength by
// halving the counts until the tree is shallow enough. A one-symbol alphabet gets length 1 (a
// decoder needs at least one bit to tell it from nothing). Returns the table sorted by symbol.
std::vector<HuffmanCode> HuffmanLengths(const std::vector<std::pair<std::uint32_t, std::uint64_t>>& counts);

// Why a table cannot be a canonical prefix code (unsorted, repeated symbol, bad length, the Kraft
// sum above 1); nullopt when it can.
std::optional<std::string> CheckHuffmanTable(const std::vector<HuffmanCode>& table);

// Canonical codes: shorter codes first, equal lengths by symbol, consecutive values.
class HuffmanCoder {
 public:
  explicit HuffmanCoder(const std::vector<HuffmanCode>& table);  // table must pass CheckHuffmanTable
  // The code of `symbol` (MSB of `length` bits is sent first); length 0 when not in the table.
  std::pair<std::uint32_t, std::uint32_t> Code(std::uint32_t symbol) const;
  // Decoding one bit at a time: Start(), then Next(bit) until it returns true; the symbol is in
  // *symbol. Throws nothing: a bit sequence that is no code leaves Failed() true.
  void Start() { code_ = 0, length_ = 0, failed_ = false; }
  bool Next(unsigned bit, std::uint32_t* symbol);
  bool Failed() const { return failed_; }

 private:
  std::vector<std::uint32_t> sorted_;                // symbols in canonical order
  std::uint32_t first_[kMaxHuffmanLength + 1] = {};  // first code of each length
  std::uint32_t count_[kMaxHuffmanLength + 1] = {};  // codes of each length
  std::uint32_t index_[kMaxHuffmanLength + 1] = {};  // position in sorted_ of the first code
  std::vector<HuffmanCode> table_;
  std::vector<std::uint32_t> codes_;  // by table position
  std::uint32_t code_ = 0, length_ = 0;
  bool failed_ = false;
};

}  // namespace btf::mlvq
