// Postprocessing of codebooks (thesis 6.3.7): per-group float quantization and minimum-bits
// integer packing into one LSB-first bit stream, and its exact inverse for readers.
#include "btfcut/mlvq/codebook.h"

#include "btfcut/errors.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

namespace btf::mlvq {

std::uint64_t PackedCodebook::RowBits() const {
  std::uint64_t bitsPerRow = 0;
  for (std::uint8_t g : columnGroup) bitsPerRow += g < groups.size() ? groups[g].bits : 0;
  return bitsPerRow;
}

bool PackedCodebook::Variable() const {
  for (const ColumnGroup& g : groups) {
    if (!g.huffman.empty()) return true;
  }
  return false;
}

namespace {

std::uint64_t RowBitsWith(const PackedCodebook& packed, bool longest) {
  std::uint64_t bitsPerRow = 0;
  for (std::uint8_t g : packed.columnGroup) {
    if (g >= packed.groups.size()) continue;
    const ColumnGroup& group = packed.groups[g];
    if (group.huffman.empty()) {
      bitsPerRow += group.bits;
      continue;
    }
    std::uint32_t extreme = group.huffman.front().length;
    for (const HuffmanCode& h : group.huffman)
      extreme = longest ? std::max<std::uint32_t>(extreme, h.length) : std::min<std::uint32_t>(extreme, h.length);
    bitsPerRow += extreme;
  }
  return bitsPerRow;
}

}  // namespace

std::uint64_t PackedCodebook::MinRowBits() const { return RowBitsWith(*this, false); }
std::uint64_t PackedCodebook::MaxRowBits() const { return RowBitsWith(*this, true); }

std::uint64_t PackedBytes(std::uint64_t rows, std::uint64_t rowBits) { return (rows * rowBits + 7) / 8; }

std::vector<std::uint8_t> ColumnGroups(const NodeLayout& node) {
  // Key: (kind, channel) for values; (kind, position in the child token) otherwise.
  std::size_t period = node.entry.size();
  if (node.type == NodeType::kFindOrSplit && !node.entry.empty()) {
    // n copies of the child token.
    for (std::size_t p = 1; p <= node.entry.size(); ++p) {
      if (node.entry.size() % p == 0 &&
          std::equal(node.entry.begin() + static_cast<std::ptrdiff_t>(p), node.entry.end(), node.entry.begin())) {
        period = p;
        break;
      }
    }
  }
  std::map<std::pair<int, std::uint32_t>, std::uint8_t> ids;
  std::vector<std::uint8_t> groups;
  for (std::size_t i = 0; i < node.entry.size(); ++i) {
    const Field& f = node.entry[i];
    const std::pair<int, std::uint32_t> key =
        f.kind == FieldKind::kValue
            ? std::pair<int, std::uint32_t>{2, f.node}
            : std::pair<int, std::uint32_t>{static_cast<int>(f.kind), static_cast<std::uint32_t>(i % period)};
    auto [it, inserted] = ids.emplace(key, static_cast<std::uint8_t>(ids.size()));
    if (ids.size() > 255) throw InternalError("codebook: more than 255 column groups");
    groups.push_back(it->second);
  }
  return groups;
}

namespace {

class BitReader {
 public:
  explicit BitReader(std::span<const std::byte> in) : in_(in) {}
  std::uint64_t Get(unsigned bits) {
    std::uint64_t value = 0;
    for (unsigned i = 0; i < bits; ++i, ++bit_) {
      const auto byte = static_cast<unsigned>(in_[bit_ / 8]);
      value |= static_cast<std::uint64_t>((byte >> (bit_ % 8)) & 1u) << i;
    }
    return value;
  }
  std::uint64_t Position() const { return bit_; }

 private:
  std::span<const std::byte> in_;
  std::uint64_t bit_ = 0;
};

}  // namespace

Codebook Unpack(const PackedCodebook& packed) {
  const bool variable = packed.Variable();
  if (!variable && packed.bits.size() != PackedBytes(packed.rows, packed.RowBits())) {
    throw InternalError("Unpack: bit stream size differs from rows x row bits");
  }
  std::vector<std::optional<HuffmanCoder>> coders(packed.groups.size());
  for (std::size_t g = 0; g < packed.groups.size(); ++g) {
    if (packed.groups[g].huffman.empty()) continue;
    if (const auto why = CheckHuffmanTable(packed.groups[g].huffman))
      throw DataError("codebook", "Huffman table", *why);
    coders[g].emplace(packed.groups[g].huffman);
  }
  const std::uint64_t totalBits = std::uint64_t{packed.bits.size()} * 8;
  Codebook codebook;
  codebook.columns = static_cast<std::uint32_t>(packed.columnGroup.size());
  codebook.words.resize(packed.rows * codebook.columns);
  BitReader reader(packed.bits);
  for (std::uint64_t r = 0; r < packed.rows; ++r) {
    for (std::size_t c = 0; c < packed.columnGroup.size(); ++c) {
      const ColumnGroup& group = packed.groups[packed.columnGroup[c]];
      std::optional<HuffmanCoder>& coder = coders[packed.columnGroup[c]];
      std::uint32_t code = 0;
      if (coder) {
        coder->Start();
        bool done = false;
        while (!done) {
          if (reader.Position() >= totalBits)
            throw DataError("codebook", "Huffman stream", fmt::format("ends inside row {}", r));
          done = coder->Next(static_cast<unsigned>(reader.Get(1)), &code);
        }
        if (coder->Failed())
          throw DataError("codebook", "Huffman stream", fmt::format("holds no valid code in row {}", r));
        if (group.bits < 32 && code >= (std::uint64_t{1} << group.bits)) {
          throw DataError("codebook", "Huffman table", "a symbol is wider than its group's bits");
        }
      } else {
        if (reader.Position() + group.bits > totalBits)
          throw DataError("codebook", "bit stream", fmt::format("ends inside row {}", r));
        code = static_cast<std::uint32_t>(reader.Get(group.bits));
      }
      std::uint32_t& w = codebook.words[r * codebook.columns + c];
      switch (group.coding) {
        case GroupCoding::kRaw32:
          w = code;
          break;
        case GroupCoding::kMinBits:
          w = group.minInt + code;
          break;
        case GroupCoding::kQuantized: {
          if (group.bits == 0) {
            w = FloatToWord(group.minimum);
            break;
          }
          const double levels = static_cast<double>((1u << group.bits) - 1u);
          const double q = static_cast<double>(code);
          const double lo = group.minimum, hi = group.maximum;
          w = FloatToWord(static_cast<float>(lo + q / levels * (hi - lo)));
          break;
        }
      }
    }
  }
  if (variable) {
    // Exactly the bytes the codes need, and zero padding: one encoding per codebook.
    if (PackedBytes(1, reader.Position()) != packed.bits.size())
      throw DataError("codebook", "Huffman stream", "has bytes after the last row");
    while (reader.Position() < totalBits) {
      if (reader.Get(1) != 0) throw DataError("codebook", "Huffman stream", "padding bits are not zero");
    }
  }
  return codebook;
}

}  // namespace btf::mlvq
