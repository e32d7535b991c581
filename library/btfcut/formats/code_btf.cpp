// codeBTF reading (the writer: code_btf_writer.cpp): one checksummed header (material, discretization, pipeline,
// section table, further materials), then the packed codebooks back to back, each with its CRC.
#include "btfcut/formats/code_btf.h"

#include "btfcut/errors.h"
#include "btfcut/formats/checked_header.h"
#include "btfcut/formats/factor_section.h"
#include "btfcut/formats/material_codec.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/checksum.h"
#include "btfcut/mlvq/decoded_bounds.h"
#include "btfcut/mlvq/symmetry.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace btf::format {
namespace {

constexpr std::uint32_t kMaxNodes = 4096;
constexpr std::uint32_t kMaxFields = 1u << 24;
constexpr std::uint64_t kMaxZeroBitRows = 1ull << 24;

std::vector<mlvq::Field> GetFields(io::ByteReader& in, const char* field) {
  const std::uint32_t count = in.GetU32InRange(field, 0, kMaxFields);
  if (std::uint64_t{count} * 5 > in.Remaining()) throw DataError(in.File(), field, "runs past the header");
  std::vector<mlvq::Field> fields(count);
  for (auto& f : fields) {
    const std::uint8_t kind = in.Get<std::uint8_t>(field);
    if (kind > mlvq::kLastFieldKind) throw DataError(in.File(), field, "unknown field kind");
    f.kind = static_cast<mlvq::FieldKind>(kind);
    f.node = in.Get<std::uint32_t>(field);
  }
  return fields;
}

struct SectionEntry {
  std::uint64_t bytes = 0;
  std::uint32_t crc = 0;
};

void ValidateGroup(const std::string& path, const mlvq::ColumnGroup& g, const std::string& field) {
  switch (g.coding) {
    case mlvq::GroupCoding::kRaw32:
      if (g.bits != 32) throw DataError(path, field, "raw groups have 32 bits");
      break;
    case mlvq::GroupCoding::kQuantized:
      if (g.bits > 16) throw DataError(path, field, "quantized groups have at most 16 bits");
      if (!(g.minimum <= g.maximum)) throw DataError(path, field, "quantization range is inverted");
      break;
    case mlvq::GroupCoding::kMinBits:
      if (g.bits > 32) throw DataError(path, field, "min-bits groups have at most 32 bits");
      break;
    default:
      throw DataError(path, field, "unknown coding");
  }
  if (g.huffman.empty()) return;
  if (g.coding == mlvq::GroupCoding::kRaw32) throw DataError(path, field, "raw groups are never Huffman coded");
  if (const auto why = mlvq::CheckHuffmanTable(g.huffman)) throw DataError(path, field, "Huffman table: " + *why);
  if (g.bits < 32 && g.huffman.back().symbol >= (std::uint64_t{1} << g.bits)) {
    throw DataError(path, field, "Huffman table: a symbol is wider than the group's bits");
  }
}

// The descriptor PutPacked wrote, checked against the node's entry layout (and, for a Materials
// root, against its material's texels) and against the `available` bytes left in the file.
SectionEntry GetPacked(io::ByteReader& in, const std::string& path, const std::string& field, std::uint32_t version,
                       const mlvq::NodeLayout& node, const MaterialInfo& material, std::uint64_t available,
                       mlvq::PackedCodebook& cb) {
  cb.rows = in.Get<std::uint64_t>("section rows");
  const std::uint32_t groups = in.GetU32InRange("section groups", 0, 255);
  cb.groups.resize(groups);
  for (auto& g : cb.groups) {
    const std::uint8_t coding = in.Get<std::uint8_t>("group coding");
    if (coding > static_cast<std::uint8_t>(mlvq::GroupCoding::kMinBits))
      throw DataError(path, field, "unknown group coding");
    g.coding = static_cast<mlvq::GroupCoding>(coding);
    g.bits = in.Get<std::uint8_t>("group bits");
    g.minimum = in.Get<float>("group minimum");
    g.maximum = in.Get<float>("group maximum");
    g.minInt = in.Get<std::uint32_t>("group minimum index");
    if (version >= 2) {
      const std::uint32_t symbols = in.GetU32InRange("group Huffman symbols", 0, 1u << mlvq::kMaxHuffmanLength);
      if (std::uint64_t{symbols} * mlvq::kHuffmanEntryBytes > in.Remaining())
        throw DataError(path, field, "Huffman table runs past the header");
      g.huffman.resize(symbols);
      for (auto& h : g.huffman) {
        h.symbol = in.Get<std::uint32_t>("Huffman symbol");
        h.length = in.Get<std::uint8_t>("Huffman length");
      }
    }
    ValidateGroup(path, g, field);
  }
  const std::uint32_t columns = in.GetU32InRange("section columns", 0, kMaxFields);
  if (columns != node.entry.size())
    throw DataError(path, field, fmt::format("has {} columns, the entry layout {}", columns, node.entry.size()));
  if (columns > in.Remaining()) throw DataError(path, field, "column groups run past the header");
  cb.columnGroup.resize(columns);
  for (auto& g : cb.columnGroup) {
    g = in.Get<std::uint8_t>("column group");
    if (g >= groups) throw DataError(path, field, "column group out of range");
  }
  for (std::size_t c = 0; c < columns; ++c) {
    const auto& g = cb.groups[cb.columnGroup[c]];
    const bool isIndex = mlvq::IsIntegerField(node.entry[c].kind);
    if (g.coding != mlvq::GroupCoding::kRaw32 && isIndex != (g.coding == mlvq::GroupCoding::kMinBits)) {
      throw DataError(path, field, "a column's coding does not fit its kind (indices min-bits, floats quantized)");
    }
  }
  const std::uint64_t bytes = in.Get<std::uint64_t>("section bytes");
  const std::uint32_t crc = in.Get<std::uint32_t>("section checksum");
  const std::uint64_t rowBits = cb.RowBits();
  if (node.type == mlvq::NodeType::kMaterials && cb.rows != material.TexelCount()) {
    throw DataError(path, field,
                    fmt::format("Materials has {} rows, the material {} texels", cb.rows, material.TexelCount()));
  }
  const std::uint64_t widestRow = std::max(rowBits, cb.MaxRowBits());
  if (widestRow == 0 ? cb.rows > kMaxZeroBitRows
                     : cb.rows > (std::numeric_limits<std::uint64_t>::max() - 7) / widestRow) {
    throw DataError(path, field, "too many rows");
  }
  if (cb.Variable()) {
    // Huffman rows vary in length: the stream lies between all-shortest and all-longest rows
    // (UnpackCodebooks checks that it decodes to exactly its bytes).
    const std::uint64_t lo = mlvq::PackedBytes(cb.rows, cb.MinRowBits()),
                        hi = mlvq::PackedBytes(cb.rows, cb.MaxRowBits());
    if (cb.rows == 0 || bytes < lo || bytes > hi) {
      throw DataError(path, field, fmt::format("{} bytes, {} Huffman-coded rows need {}..{}", bytes, cb.rows, lo, hi));
    }
  } else if (bytes != mlvq::PackedBytes(cb.rows, rowBits)) {
    throw DataError(path, field,
                    fmt::format("{} bytes, {} rows of {} bits need {}", bytes, cb.rows, rowBits,
                                mlvq::PackedBytes(cb.rows, rowBits)));
  }
  if (bytes > available) {
    throw DataError(path, field, "runs past the end of the file: truncated");
  }
  return {bytes, crc};
}

}  // namespace

void CodeBtf::Counts(std::uint32_t (&counts)[mlvq::kDimensions]) const {
  counts[0] = static_cast<std::uint32_t>(discretization.viewAzimuths.size());
  counts[1] = static_cast<std::uint32_t>(discretization.viewElevations.size());
  counts[2] = static_cast<std::uint32_t>(discretization.alphas.size());
  counts[3] = static_cast<std::uint32_t>(discretization.betas.size());
}

const MaterialInfo& CodeBtf::MaterialAt(std::size_t index) const {
  if (index >= MaterialCount()) throw InternalError(fmt::format("material {} of a set of {}", index, MaterialCount()));
  return index == 0 ? material : moreMaterials[index - 1].material;
}

CodeBtf SelectMaterial(const CodeBtf& code, std::size_t index) {
  const MaterialInfo& chosen = code.MaterialAt(index);
  CodeBtf one;
  one.material = chosen;
  one.discretization = code.discretization;
  one.compressor = code.compressor;
  one.sourceSamplesPerTexel = code.sourceSamplesPerTexel;
  one.pipeline = code.pipeline;
  one.codebooks = code.codebooks;
  one.factor = code.factor;
  if (index > 0) {
    for (auto& s : one.codebooks) {
      if (s.node == 0) s.codebook = code.moreMaterials[index - 1].root;
    }
  }
  return one;
}

std::optional<std::size_t> FindMaterial(const CodeBtf& code, const std::string& name) {
  for (std::size_t i = 0; i < code.MaterialCount(); ++i) {
    if (code.MaterialAt(i).name == name) return i;
  }
  return std::nullopt;
}

CodeBtf ReadCodeBtf(const std::string& path) {
  CheckedFile file(path, Magic(Kind::kCodeBtf), "codeBTF", 1, kCodeBtfVersion);
  const std::vector<std::byte>& payload = file.Header();
  const std::uint64_t fileSize = file.FileSize();
  io::ByteReader in(payload, path);
  const std::uint32_t version = file.Version();
  CodeBtf code;
  GetMaterialAndDiscretization(in, path, code.material, code.discretization);
  code.compressor = in.GetString("compressor");
  code.sourceSamplesPerTexel = in.Get<std::uint64_t>("source samples per texel");
  const std::uint8_t codec = version >= 4 ? in.Get<std::uint8_t>("codec") : 0;
  if (codec > static_cast<std::uint8_t>(CodeBtfCodec::kFactor)) {
    throw DataError(path, "codec", fmt::format("{}: expected 0 (MLVQ pipeline) or 1 (factor)", codec));
  }
  if (codec == static_cast<std::uint8_t>(CodeBtfCodec::kFactor)) {
    std::uint32_t counts[mlvq::kDimensions];
    code.Counts(counts);
    const std::uint64_t samples = std::uint64_t{counts[0]} * counts[1] * counts[2] * counts[3];
    std::uint64_t available = fileSize - kPreambleBytes - payload.size();
    code.factor.emplace();
    const std::vector<FactorStreamEntry> entries =
        GetFactorHeader(in, path, code.material, samples, available, *code.factor);
    in.ExpectEnd();
    std::uint64_t expected = kPreambleBytes + payload.size();
    for (const FactorStreamEntry& e : entries) expected += e.bytes;
    if (expected != fileSize) {
      throw DataError(path, "file size",
                      fmt::format("file is {} bytes, its header implies {}{}", fileSize, expected,
                                  fileSize < expected ? ": truncated" : ": trailing bytes"));
    }
    ReadFactorStreams(file, path, entries, *code.factor);
    return code;
  }

  auto& p = code.pipeline;
  const std::uint32_t nodeCount = in.GetU32InRange("node count", 1, kMaxNodes);
  p.planes = in.GetU32InRange("planes", 1, kMaxNodes);
  p.nodes.resize(nodeCount);
  for (auto& n : p.nodes) {
    const std::uint8_t type = in.Get<std::uint8_t>("node type");
    if (type > static_cast<std::uint8_t>(mlvq::NodeType::kTransform))
      throw DataError(path, "node type", fmt::format("unknown node type {}", type));
    n.type = static_cast<mlvq::NodeType>(type);
    n.id = in.GetString("node id");
    const std::uint32_t children = in.GetU32InRange("node children", 0, nodeCount);
    for (std::uint32_t i = 0; i < children; ++i) n.children.push_back(in.Get<std::uint32_t>("node child"));
    for (std::uint32_t* v : {&n.depth, &n.plane, &n.planeChannels, &n.channelFirst, &n.channelCount, &n.transform,
                             &n.outputPlane, &n.outputChannels}) {
      *v = in.Get<std::uint32_t>("node region");
    }
    const std::uint32_t outputs = in.GetU32InRange("node outputs", 0, nodeCount);
    for (std::uint32_t i = 0; i < outputs; ++i) n.outputs.push_back(in.Get<std::uint32_t>("node output"));
    // Modifier bits: 1 scaling, 2 rotation, 4 mirror (a reader without modifiers refuses > 1).
    const std::uint8_t modifiers = in.Get<std::uint8_t>("node modifiers");
    if (modifiers > 7)
      throw DataError(path, "node modifiers", "must combine bits 1 (scaling), 2 (rotation), 4 (mirror)");
    n.scaling = (modifiers & 1) != 0;
    n.rotate = (modifiers & 2) != 0;
    n.mirror = (modifiers & 4) != 0;
    n.token = GetFields(in, "node token");
    n.entry = GetFields(in, "node entry");
  }
  std::uint32_t counts[mlvq::kDimensions];
  code.Counts(counts);
  mlvq::ValidatePipelineLayout(path, p, counts, code.material.Channels());
  for (const auto& n : p.nodes) {
    const std::string problem =
        mlvq::SymmetryGridProblem(n, code.discretization.viewAzimuths, code.discretization.alphas);
    if (!problem.empty()) throw DataError(path, fmt::format("node '{}' modifiers", n.id), problem);
  }

  // Section table: exactly one per node with a codebook, in node order.
  std::vector<SectionEntry> table;
  std::uint32_t expectedNode = 0;
  const std::uint32_t sectionCount = in.GetU32InRange("section count", 0, nodeCount);
  std::uint64_t dataBytes = 0;
  for (std::uint32_t s = 0; s < sectionCount; ++s) {
    CodeBtfSection section;
    section.node = in.Get<std::uint32_t>("section node");
    while (expectedNode < nodeCount && !mlvq::HasCodebook(p.nodes[expectedNode].type)) ++expectedNode;
    if (section.node != expectedNode) {
      throw DataError(path, fmt::format("section {}", s),
                      fmt::format("belongs to node {}, expected node {}", section.node, expectedNode));
    }
    ++expectedNode;
    const std::string field = fmt::format("section {} (node '{}')", s, p.nodes[section.node].id);
    const SectionEntry entry = GetPacked(in, path, field, version, p.nodes[section.node], code.material,
                                         fileSize - kPreambleBytes - payload.size() - dataBytes, section.codebook);
    dataBytes += entry.bytes;
    table.push_back(entry);
    code.codebooks.push_back(std::move(section));
  }
  while (expectedNode < nodeCount && !mlvq::HasCodebook(p.nodes[expectedNode].type)) ++expectedNode;
  if (expectedNode != nodeCount) throw DataError(path, "section count", "a node's codebook section is missing");
  if (version >= 3) {
    // Further materials of a set: same discretization and channels, names unique.
    const std::uint32_t more = in.GetU32InRange("material count", 0, kMaxCodeBtfMaterials - 1);
    for (std::uint32_t k = 1; k <= more; ++k) {
      const std::string field = fmt::format("material {}", k);
      CodeBtfMaterial m;
      m.material = GetMaterial(in);
      OnionBtfHeader check;
      check.material = m.material;
      check.discretization = code.discretization;
      check.texelsPerBlock = 1;
      ValidateOnionBtfHeader(path, check);
      if (m.material.Channels() != code.material.Channels()) {
        throw DataError(path, field,
                        fmt::format("has {} channels, material 0 {}: a set shares one pipeline", m.material.Channels(),
                                    code.material.Channels()));
      }
      if (m.material.dynamicRange != code.material.dynamicRange) {
        throw DataError(path, field, "dynamic range differs from material 0's: a set shares one pipeline");
      }
      if (m.material.name == code.material.name ||
          std::any_of(code.moreMaterials.begin(), code.moreMaterials.end(),
                      [&](const CodeBtfMaterial& o) { return o.material.name == m.material.name; })) {
        throw DataError(path, field, fmt::format("name '{}' is used twice in the set", m.material.name));
      }
      const SectionEntry entry = GetPacked(in, path, field + " (Materials)", version, p.nodes[0], m.material,
                                           fileSize - kPreambleBytes - payload.size() - dataBytes, m.root);
      dataBytes += entry.bytes;
      table.push_back(entry);
      code.moreMaterials.push_back(std::move(m));
    }
  }
  in.ExpectEnd();
  const std::uint64_t expected = kPreambleBytes + payload.size() + dataBytes;
  if (expected != fileSize) {
    throw DataError(path, "file size",
                    fmt::format("file is {} bytes, its header implies {}{}", fileSize, expected,
                                fileSize < expected ? ": truncated" : ": trailing bytes"));
  }
  // Bit streams in table order: the sections, then the further materials' roots.
  for (std::size_t s = 0; s < table.size(); ++s) {
    const bool section = s < code.codebooks.size();
    auto& bits = section ? code.codebooks[s].codebook.bits : code.moreMaterials[s - code.codebooks.size()].root.bits;
    bits.resize(table[s].bytes);
    file.Read(bits, "a codebook");
    if (io::ChecksumMismatch(io::Crc32(bits), table[s].crc)) {
      throw DataError(path,
                      section ? fmt::format("section {} (node '{}')", s, p.nodes[code.codebooks[s].node].id)
                              : fmt::format("material {} (Materials)", s - code.codebooks.size() + 1),
                      "checksum mismatch: the codebook is corrupt");
    }
  }
  return code;
}

std::vector<mlvq::Codebook> UnpackCodebooks(const std::string& path, const CodeBtf& code) {
  if (code.factor) throw DataError(path, "codec", "factor-coded: it has no codebooks (decode it with the Evaluator)");
  const auto& nodes = code.pipeline.nodes;
  std::vector<mlvq::Codebook> books(nodes.size());
  for (const auto& s : code.codebooks) {
    if (s.node >= nodes.size()) throw DataError(path, "section node", "out of range");
    try {
      books[s.node] = mlvq::Unpack(s.codebook);
    } catch (const DataError& e) {
      throw DataError(path, fmt::format("codebook of node '{}'", nodes[s.node].id), e.what());
    }
    books[s.node].columns = static_cast<std::uint32_t>(nodes[s.node].entry.size());
  }
  for (const auto& s : code.codebooks) {
    const auto& node = nodes[s.node];
    const auto& book = books[s.node];
    for (std::uint64_t r = 0; r < book.Rows(); ++r) {
      const auto row = book.Row(r);
      for (std::size_t c = 0; c < row.size(); ++c) {
        const mlvq::Field& f = node.entry[c];
        if (f.kind == mlvq::FieldKind::kIndex) {
          if (f.node >= nodes.size() || row[c] >= books[f.node].Rows()) {
            throw DataError(path, fmt::format("codebook of node '{}' row {}", node.id, r),
                            fmt::format("index {} outside the {} rows of node {}", row[c],
                                        f.node < nodes.size() ? books[f.node].Rows() : 0, f.node));
          }
        } else if (f.kind == mlvq::FieldKind::kRotation || f.kind == mlvq::FieldKind::kMirror) {
          const bool mirror = f.kind == mlvq::FieldKind::kMirror;
          const std::uint64_t limit = mirror ? 2 : code.discretization.viewAzimuths.size();
          if (row[c] >= limit) {
            throw DataError(
                path, fmt::format("codebook of node '{}' row {}", node.id, r),
                fmt::format("{} {} of node {} is not below {}", mirror ? "mirror" : "rotation", row[c], f.node, limit));
          }
        } else if (!std::isfinite(mlvq::WordToFloat(row[c]))) {
          throw DataError(path, fmt::format("codebook of node '{}' row {}", node.id, r), "value is not finite");
        }
      }
    }
  }
  if (const auto problem = mlvq::CheckDecodedBounds(code, books)) {
    throw DataError(path, fmt::format("codebook of node '{}'", nodes[problem->node].id), problem->message);
  }
  return books;
}

}  // namespace btf::format
