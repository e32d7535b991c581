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

namespace btf::mlvq {

float WordToFloat(std::uint32_t word) { return std::bit_cast<float>(word); }
std::uint32_t FloatToWord(float value) { return std::bit_cast<std::uint32_t>(value); }

std::uint64_t PackedCodebook::RowBits() const {
  std::uint64_t bitsPerRow = 0;
  for (std::uint8_t g : columnGroup) bitsPerRow += g < groups.size() ? groups[g].bits : 0;
  return bitsPerRow;
}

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
        if (kind == FieldKind::kIndex) {
          ilo = std::min(ilo, w);
          ihi = std::max(ihi, w);
        } else {
          lo = std::min(lo, WordToFloat(w));
          hi = std::max(hi, WordToFloat(w));
        }
      }
    }
    ColumnGroup& group = packed.groups[g];
    if (kind == FieldKind::kIndex) {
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
  BitWriter writer(packed.bits);
  for (std::uint64_t r = 0; r < packed.rows; ++r) {
    for (std::size_t c = 0; c < packed.columnGroup.size(); ++c) {
      const ColumnGroup& group = packed.groups[packed.columnGroup[c]];
      const std::uint32_t w = codebook.words[r * codebook.columns + c];
      switch (group.coding) {
        case GroupCoding::kRaw32: writer.Put(w, 32); break;
        case GroupCoding::kMinBits: writer.Put(w - group.minInt, group.bits); break;
        case GroupCoding::kQuantized: {
          if (group.bits == 0) break;
          const double levels = static_cast<double>((1u << group.bits) - 1u);
          const double lo = group.minimum, hi = group.maximum;
          const double t = (static_cast<double>(WordToFloat(w)) - lo) / (hi - lo);
          writer.Put(static_cast<std::uint64_t>(std::lround(std::clamp(t, 0.0, 1.0) * levels)), group.bits);
          break;
        }
      }
    }
  }
  return packed;
}

Codebook Unpack(const PackedCodebook& packed) {
  if (packed.bits.size() != PackedBytes(packed.rows, packed.RowBits())) {
    throw InternalError("Unpack: bit stream size differs from rows x row bits");
  }
  Codebook codebook;
  codebook.columns = static_cast<std::uint32_t>(packed.columnGroup.size());
  codebook.words.resize(packed.rows * codebook.columns);
  BitReader reader(packed.bits);
  for (std::uint64_t r = 0; r < packed.rows; ++r) {
    for (std::size_t c = 0; c < packed.columnGroup.size(); ++c) {
      const ColumnGroup& group = packed.groups[packed.columnGroup[c]];
      std::uint32_t& w = codebook.words[r * codebook.columns + c];
      switch (group.coding) {
        case GroupCoding::kRaw32: w = static_cast<std::uint32_t>(reader.Get(32)); break;
        case GroupCoding::kMinBits: w = group.minInt + static_cast<std::uint32_t>(reader.Get(group.bits)); break;
        case GroupCoding::kQuantized: {
          if (group.bits == 0) {
            w = FloatToWord(group.minimum);
            break;
          }
          const double levels = static_cast<double>((1u << group.bits) - 1u);
          const double q = static_cast<double>(reader.Get(group.bits));
          const double lo = group.minimum, hi = group.maximum;
          w = FloatToWord(static_cast<float>(lo + q / levels * (hi - lo)));
          break;
        }
      }
    }
  }
  return codebook;
}

}  // namespace btf::mlvq
