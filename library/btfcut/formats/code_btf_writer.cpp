// codeBTF writing, the encoder's half of code_btf.cpp: the header in the order ReadCodeBtf reads
// it, then the packed codebooks back to back. Not linked into the Evaluator (decoders only read).
#include "btfcut/formats/code_btf_writer.h"

#include "btfcut/errors.h"
#include "btfcut/formats/checked_header.h"
#include "btfcut/formats/factor_section_writer.h"
#include "btfcut/formats/material_codec.h"
#include "btfcut/io/atomic_file.h"
#include "btfcut/io/byte_codec.h"
#include "btfcut/io/checksum.h"

#include <optional>

namespace btf::format {
namespace {

void PutFields(io::ByteWriter& out, const std::vector<mlvq::Field>& fields) {
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(fields.size()));
  for (const auto& f : fields) {
    out.Put<std::uint8_t>(static_cast<std::uint8_t>(f.kind));
    out.Put<std::uint32_t>(f.node);
  }
}

// A packed codebook's descriptor (its bit stream follows the header): rows, column groups with
// their Huffman tables, the group of each column, stream bytes and CRC.
void PutPacked(io::ByteWriter& out, const mlvq::PackedCodebook& cb, std::uint32_t version) {
  out.Put<std::uint64_t>(cb.rows);
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(cb.groups.size()));
  for (const auto& g : cb.groups) {
    out.Put<std::uint8_t>(static_cast<std::uint8_t>(g.coding));
    out.Put<std::uint8_t>(g.bits);
    out.Put<float>(g.minimum);
    out.Put<float>(g.maximum);
    out.Put<std::uint32_t>(g.minInt);
    if (version < 2) {  // version 1 had no Huffman coding
      if (!g.huffman.empty()) throw InternalError("codeBTF version 1 cannot hold Huffman-coded groups");
      continue;
    }
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(g.huffman.size()));
    for (const mlvq::HuffmanCode& h : g.huffman) {
      out.Put<std::uint32_t>(h.symbol);
      out.Put<std::uint8_t>(h.length);
    }
  }
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(cb.columnGroup.size()));
  for (std::uint8_t g : cb.columnGroup) out.Put<std::uint8_t>(g);
  out.Put<std::uint64_t>(cb.bits.size());
  out.Put<std::uint32_t>(io::Crc32(cb.bits));
}

// `streams`: the factor code's, deflated (factor-coded files only).
std::vector<std::byte> EncodeHeader(const CodeBtf& code, std::uint32_t version, const FactorStreams* streams) {
  io::ByteWriter out;
  PutMaterialAndDiscretization(out, code.material, code.discretization);
  out.PutString(code.compressor);
  out.Put<std::uint64_t>(code.sourceSamplesPerTexel);
  if (code.factor) {
    if (version < 4) throw InternalError("codeBTF versions before 4 cannot hold a factor code");
    if (!code.pipeline.nodes.empty() || !code.codebooks.empty() || !code.moreMaterials.empty()) {
      throw InternalError("a factor-coded codeBTF holds no pipeline, codebooks or further materials");
    }
    out.Put<std::uint8_t>(static_cast<std::uint8_t>(CodeBtfCodec::kFactor));
    PutFactorHeader(out, *code.factor, *streams);
    return out.Bytes();
  }
  if (version >= 4) out.Put<std::uint8_t>(static_cast<std::uint8_t>(CodeBtfCodec::kMlvq));
  const auto& p = code.pipeline;
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(p.nodes.size()));
  out.Put<std::uint32_t>(p.planes);
  for (const auto& n : p.nodes) {
    out.Put<std::uint8_t>(static_cast<std::uint8_t>(n.type));
    out.PutString(n.id);
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(n.children.size()));
    for (std::uint32_t c : n.children) out.Put<std::uint32_t>(c);
    for (std::uint32_t v : {n.depth, n.plane, n.planeChannels, n.channelFirst, n.channelCount, n.transform,
                            n.outputPlane, n.outputChannels}) {
      out.Put<std::uint32_t>(v);
    }
    out.Put<std::uint32_t>(static_cast<std::uint32_t>(n.outputs.size()));
    for (std::uint32_t c : n.outputs) out.Put<std::uint32_t>(c);
    out.Put<std::uint8_t>(static_cast<std::uint8_t>((n.scaling ? 1 : 0) | (n.rotate ? 2 : 0) | (n.mirror ? 4 : 0)));
    PutFields(out, n.token);
    PutFields(out, n.entry);
  }
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(code.codebooks.size()));
  for (const auto& s : code.codebooks) {
    out.Put<std::uint32_t>(s.node);
    PutPacked(out, s.codebook, version);
  }
  if (version < 3) {  // one material per file before version 3
    if (!code.moreMaterials.empty()) throw InternalError("codeBTF versions before 3 hold one material");
    return out.Bytes();
  }
  out.Put<std::uint32_t>(static_cast<std::uint32_t>(code.moreMaterials.size()));
  for (const auto& m : code.moreMaterials) {
    PutMaterial(out, m.material);
    PutPacked(out, m.root, version);
  }
  return out.Bytes();
}

}  // namespace

std::uint64_t CodeBtfFileBytes(const CodeBtf& code) {
  const std::optional<FactorStreams> streams =
      code.factor ? std::optional(DeflateFactorStreams(*code.factor)) : std::nullopt;
  std::uint64_t bytes = kPreambleBytes + EncodeHeader(code, kCodeBtfVersion, streams ? &*streams : nullptr).size();
  if (streams) {
    for (const auto& d : streams->data) bytes += d.size();
  }
  for (const auto& s : code.codebooks) bytes += s.codebook.bits.size();
  for (const auto& m : code.moreMaterials) bytes += m.root.bits.size();
  return bytes;
}

void WriteCodeBtf(const std::string& path, const CodeBtf& code, std::uint32_t version) {
  if (version < 1 || version > kCodeBtfVersion) throw InternalError(fmt::format("no codeBTF version {}", version));
  const std::optional<FactorStreams> streams =
      code.factor ? std::optional(DeflateFactorStreams(*code.factor)) : std::nullopt;
  const std::vector<std::byte> header = EncodeHeader(code, version, streams ? &*streams : nullptr);
  if (header.size() > kMaxHeaderBytes) throw InternalError("codeBTF header exceeds 64 MiB");
  io::AtomicFile file(path);
  WriteCheckedHeader(file, Magic(Kind::kCodeBtf), version, header);
  if (streams) {
    for (const auto& d : streams->data) file.Write(d);
  }
  for (const auto& s : code.codebooks) file.Write(s.codebook.bits);
  for (const auto& m : code.moreMaterials) file.Write(m.root.bits);
  file.Commit();
}

}  // namespace btf::format
