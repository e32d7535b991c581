// Packing a codebook for the file (the encoder's half of codebook.cpp): per column group the
// tightest fixed-width or Huffman coding, then one bit stream of all rows.
#include "btfcut/mlvq/codebook.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/huffman.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

namespace btf::mlvq {
namespace {

class BitWriter {
 public:
  explicit BitWriter(std::vector<std::byte>& out) : out_(out) {}
  void Put(std::uint64_t value, unsigned bits) {
    for (unsigned i = 0; i < bits; ++i, ++bit_) {
      if (bit_ % 8 == 0) out_.push_back(std::byte{0});
      if ((value >> i) & 1u) out_.back() |= std::byte{static_cast<unsigned char>(1u << (bit_ % 8))};
    }
  }

 private:
  std::vector<std::byte>& out_;
  std::uint64_t bit_ = 0;
};

unsigned BitsFor(std::uint64_t range) {  // ceil(log2(range + 1))
  unsigned bits = 0;
  while (bits < 64 && (range >> bits) != 0) ++bits;
  return bits;
}

}  // namespace

PackedCodebook Pack(const Codebook& codebook, const NodeLayout& node, const PackOptions& options) {
  if (codebook.columns != node.entry.size()) throw InternalError("Pack: codebook columns differ from the entry layout");
  PackedCodebook packed;
  packed.rows = codebook.Rows();
  packed.columnGroup = ColumnGroups(node);
  const std::size_t groupCount =
      packed.columnGroup.empty() ? 0 : *std::max_element(packed.columnGroup.begin(), packed.columnGroup.end()) + 1u;
  packed.groups.assign(groupCount, ColumnGroup{});
  for (std::size_t g = 0; g < groupCount; ++g) {
    // The group's kind and extent.
    FieldKind kind = FieldKind::kIndex;
    std::uint32_t channel = 0;
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    std::uint32_t ilo = std::numeric_limits<std::uint32_t>::max(), ihi = 0;
    for (std::size_t c = 0; c < packed.columnGroup.size(); ++c) {
      if (packed.columnGroup[c] != g) continue;
      kind = node.entry[c].kind;
      channel = node.entry[c].node;
      for (std::uint64_t r = 0; r < packed.rows; ++r) {
        const std::uint32_t w = codebook.words[r * codebook.columns + c];
        if (IsIntegerField(kind)) {
          ilo = std::min(ilo, w);
          ihi = std::max(ihi, w);
        } else {
          lo = std::min(lo, WordToFloat(w));
          hi = std::max(hi, WordToFloat(w));
        }
      }
    }
    ColumnGroup& group = packed.groups[g];
    if (IsIntegerField(kind)) {
      if (!options.packIndices) continue;
      group.coding = GroupCoding::kMinBits;
      group.minInt = packed.rows == 0 ? 0 : ilo;
      group.bits = static_cast<std::uint8_t>(packed.rows == 0 ? 0 : BitsFor(ihi - ilo));
    } else {
      if (!options.quantizeFloats) continue;
      std::uint32_t bits = options.floatBits;
      if (kind == FieldKind::kValue) {
        for (const auto& [ch, b] : options.valueBits) {
          if (ch == channel) bits = b;
        }
      }
      if (bits < 1 || bits > 16) throw InternalError("Pack: float bits must be 1..16");
      group.coding = GroupCoding::kQuantized;
      group.minimum = packed.rows == 0 ? 0.0f : lo;
      group.maximum = packed.rows == 0 ? 0.0f : hi;
      // A constant group needs no bits at all.
      group.bits = static_cast<std::uint8_t>(group.maximum > group.minimum ? bits : 0);
    }
  }
  // The fixed-width code of every cell, row by row.
  std::vector<std::uint32_t> codes(packed.rows * packed.columnGroup.size());
  for (std::uint64_t r = 0; r < packed.rows; ++r) {
    for (std::size_t c = 0; c < packed.columnGroup.size(); ++c) {
      const ColumnGroup& group = packed.groups[packed.columnGroup[c]];
      const std::uint32_t w = codebook.words[r * codebook.columns + c];
      std::uint32_t& code = codes[r * packed.columnGroup.size() + c];
      switch (group.coding) {
        case GroupCoding::kRaw32:
          code = w;
          break;
        case GroupCoding::kMinBits:
          code = w - group.minInt;
          break;
        case GroupCoding::kQuantized: {
          if (group.bits == 0) {
            code = 0;
            break;
          }
          const double levels = static_cast<double>((1u << group.bits) - 1u);
          const double lo = group.minimum, hi = group.maximum;
          const double t = (static_cast<double>(WordToFloat(w)) - lo) / (hi - lo);
          code = static_cast<std::uint32_t>(std::lround(std::clamp(t, 0.0, 1.0) * levels));
          break;
        }
      }
    }
  }
  // Huffman per group, where it pays for its table (or always, when asked).
  std::vector<HuffmanCoder> coders;
  std::vector<int> coderOf(groupCount, -1);
  if (options.huffman != HuffmanMode::kOff && packed.rows > 0) {
    for (std::size_t g = 0; g < groupCount; ++g) {
      ColumnGroup& group = packed.groups[g];
      if (group.coding == GroupCoding::kRaw32) continue;  // raw words stay raw: the "basic" form
      std::map<std::uint32_t, std::uint64_t> counts;
      std::uint64_t cells = 0;
      for (std::size_t c = 0; c < packed.columnGroup.size(); ++c) {
        if (packed.columnGroup[c] != g) continue;
        for (std::uint64_t r = 0; r < packed.rows; ++r) ++counts[codes[r * packed.columnGroup.size() + c]];
        cells += packed.rows;
      }
      std::vector<HuffmanCode> table = HuffmanLengths({counts.begin(), counts.end()});
      std::uint64_t codedBits = table.size() * kHuffmanEntryBytes * 8;
      for (const HuffmanCode& h : table) codedBits += h.length * counts[h.symbol];
      if (options.huffman == HuffmanMode::kAlways || codedBits < cells * group.bits) {
        group.huffman = std::move(table);
        coderOf[g] = static_cast<int>(coders.size());
        coders.emplace_back(group.huffman);
      }
    }
  }
  BitWriter writer(packed.bits);
  for (std::uint64_t r = 0; r < packed.rows; ++r) {
    for (std::size_t c = 0; c < packed.columnGroup.size(); ++c) {
      const std::uint8_t g = packed.columnGroup[c];
      const std::uint32_t code = codes[r * packed.columnGroup.size() + c];
      if (coderOf[g] < 0) {
        writer.Put(code, packed.groups[g].bits);
        continue;
      }
      const auto [value, length] = coders[static_cast<std::size_t>(coderOf[g])].Code(code);
      for (std::uint32_t b = length; b-- > 0;) writer.Put((value >> b) & 1u, 1);
    }
  }
  return packed;
}

}  // namespace btf::mlvq
