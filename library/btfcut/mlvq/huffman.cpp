// Canonical Huffman coding of codebook columns: the tree is built only to learn code lengths; the
// stored table holds (symbol, length) pairs and both sides derive the same codes from them.
#include "btfcut/mlvq/huffman.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <queue>

namespace btf::mlvq {

std::optional<std::string> CheckHuffmanTable(const std::vector<HuffmanCode>& table) {
  if (table.empty()) return "the table is empty";
  // Kraft sum in units of 2^-kMaxHuffmanLength: a prefix code needs it <= 1.
  std::uint64_t kraft = 0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0 && table[i].symbol <= table[i - 1].symbol) return "symbols are not strictly increasing";
    if (table[i].length < 1 || table[i].length > kMaxHuffmanLength) return "a code length is outside 1..24";
    kraft += std::uint64_t{1} << (kMaxHuffmanLength - table[i].length);
  }
  if (kraft > (std::uint64_t{1} << kMaxHuffmanLength)) return "the code lengths exceed the Kraft bound";
  return std::nullopt;
}

HuffmanCoder::HuffmanCoder(const std::vector<HuffmanCode>& table) : table_(table) {
  if (CheckHuffmanTable(table)) throw InternalError("HuffmanCoder: invalid table");
  std::vector<HuffmanCode> order = table;
  std::stable_sort(order.begin(), order.end(),
                   [](const HuffmanCode& a, const HuffmanCode& b) { return a.length < b.length; });
  for (const HuffmanCode& c : order) {
    sorted_.push_back(c.symbol);
    ++count_[c.length];
  }
  std::uint32_t code = 0, index = 0;
  for (std::uint32_t len = 1; len <= kMaxHuffmanLength; ++len) {
    code = (code + count_[len - 1]) << 1;
    first_[len] = code;
    index_[len] = index;
    index += count_[len];
  }
  // Equal lengths take consecutive codes in symbol order (the table is sorted by symbol).
  std::uint32_t next[kMaxHuffmanLength + 1];
  std::copy(std::begin(first_), std::end(first_), std::begin(next));
  for (const HuffmanCode& c : table_) codes_.push_back(next[c.length]++);
}

std::pair<std::uint32_t, std::uint32_t> HuffmanCoder::Code(std::uint32_t symbol) const {
  const auto it = std::lower_bound(table_.begin(), table_.end(), symbol,
                                   [](const HuffmanCode& c, std::uint32_t s) { return c.symbol < s; });
  if (it == table_.end() || it->symbol != symbol) return {0, 0};
  return {codes_[static_cast<std::size_t>(it - table_.begin())], it->length};
}

bool HuffmanCoder::Next(unsigned bit, std::uint32_t* symbol) {
  if (failed_) return true;
  code_ = (code_ << 1) | (bit & 1u);
  ++length_;
  if (code_ - first_[length_] < count_[length_] && code_ >= first_[length_]) {
    *symbol = sorted_[index_[length_] + (code_ - first_[length_])];
    return true;
  }
  if (length_ == kMaxHuffmanLength) {
    failed_ = true;  // no code of any length matches: not something our writer produced
    return true;
  }
  return false;
}

}  // namespace btf::mlvq
