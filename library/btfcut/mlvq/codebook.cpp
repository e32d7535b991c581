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

float WordToFloat(std::uint32_t word) { return std::bit_cast<float>(word); }
std::uint32_t FloatToWord(float value) { return std::bit_cast<std::uint32_t>(value); }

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
    for (const HuffmanCode& h : group.huffman) extreme = longest ? std::max<std::uint32_t>(extreme, h.length) : std::min<std::uint32_t>(extreme, h.length);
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
        f.kind == FieldKind::kValue ? std::pair<int, std::uint32_t>{2, f.node}
                                    : std::pair<int, std::uint32_t>{static_cast<int>(f.kind), static_cast<std::uint32_t>(i % period)};
    auto [it, inserted] = ids.emplace(key, static_cast<std::uint8_t>(ids.size()));
    if (ids.size() > 255) throw InternalError("codebook: more than 255 column groups");
    groups.push_back(it->second);
  }
  return groups;
}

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
        case GroupCoding::kRaw32: code = w; break;
        case GroupCoding::kMinBits: code = w - group.minInt; break;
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

Codebook Unpack(const PackedCodebook& packed) {
  const bool variable = packed.Variable();
  if (!variable && packed.bits.size() != PackedBytes(packed.rows, packed.RowBits())) {
    throw InternalError("Unpack: bit stream size differs from rows x row bits");
  }
  std::vector<std::optional<HuffmanCoder>> coders(packed.groups.size());
  for (std::size_t g = 0; g < packed.groups.size(); ++g) {
    if (packed.groups[g].huffman.empty()) continue;
    if (const auto why = CheckHuffmanTable(packed.groups[g].huffman)) throw DataError("codebook", "Huffman table", *why);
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
          if (reader.Position() >= totalBits) throw DataError("codebook", "Huffman stream", fmt::format("ends inside row {}", r));
          done = coder->Next(static_cast<unsigned>(reader.Get(1)), &code);
        }
        if (coder->Failed()) throw DataError("codebook", "Huffman stream", fmt::format("holds no valid code in row {}", r));
        if (group.bits < 32 && code >= (std::uint64_t{1} << group.bits)) {
          throw DataError("codebook", "Huffman table", "a symbol is wider than its group's bits");
        }
      } else {
        if (reader.Position() + group.bits > totalBits) throw DataError("codebook", "bit stream", fmt::format("ends inside row {}", r));
        code = static_cast<std::uint32_t>(reader.Get(group.bits));
      }
      std::uint32_t& w = codebook.words[r * codebook.columns + c];
      switch (group.coding) {
        case GroupCoding::kRaw32: w = code; break;
        case GroupCoding::kMinBits: w = group.minInt + code; break;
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
    if (PackedBytes(1, reader.Position()) != packed.bits.size()) throw DataError("codebook", "Huffman stream", "has bytes after the last row");
    while (reader.Position() < totalBits) {
      if (reader.Get(1) != 0) throw DataError("codebook", "Huffman stream", "padding bits are not zero");
    }
  }
  return codebook;
}

}  // namespace btf::mlvq
