// Codebook packing per node and the size bookkeeping of each postprocessing step.
#include "compress/postprocess.h"

#include "btfcut/errors.h"
#include "common/color_transforms.h"

namespace btf::compress {

mlvq::PackOptions PackOptionsFor(const mlvq::PipelineLayout& layout, std::uint32_t node, const OutputConfig& output,
                                 bool hdr, std::optional<std::uint32_t> nodeValueBits) {
  mlvq::PackOptions options;
  options.floatBits = output.floatBits;
  const mlvq::NodeLayout& n = layout.nodes[node];
  if (n.type != mlvq::NodeType::kFindOrSave) return options;
  // Which transform produced this node's plane?
  std::uint32_t planeTransform = BTF_TRANSFORM_IDENTITY;
  for (const auto& other : layout.nodes) {
    if (other.type == mlvq::NodeType::kTransform && other.outputPlane == n.plane && n.plane != 0)
      planeTransform = other.transform;
  }
  for (std::uint32_t c = n.channelFirst; c < n.channelFirst + n.channelCount; ++c) {
    std::uint32_t bits = output.floatBits;
    if (hdr && ((planeTransform == BTF_TRANSFORM_LOGLUV && c == 0) || planeTransform == BTF_TRANSFORM_IDENTITY)) {
      bits = output.hdrLuminanceBits;
    }
    if (nodeValueBits) bits = *nodeValueBits;
    options.valueBits.emplace_back(c, bits);
  }
  return options;
}

format::CodeBtf BuildCodeBtf(const Pipeline& pipeline, const PipelineConfig& pipelineConfig,
                             const format::OnionBtfHeader& header, const std::vector<MaterialInfo>& materials,
                             const OutputConfig& output, std::uint64_t sourceSamplesPerTexel,
                             std::vector<CodebookSizes>& sizes, std::span<const mlvq::Codebook> replaced,
                             std::span<const mlvq::Codebook> replacedRoots) {
  const auto& root = dynamic_cast<const MaterialsNode&>(pipeline.GetNode(0));
  if (materials.size() != root.MaterialCount()) throw InternalError("BuildCodeBtf: one MaterialInfo per material");
  format::CodeBtf code;
  code.material = materials[0];
  code.discretization = header.discretization;
  code.compressor = "btfcut compressor " BTFCUT_VERSION;
  code.sourceSamplesPerTexel = sourceSamplesPerTexel;
  code.pipeline = pipeline.Layout();
  const bool hdr = header.material.dynamicRange == DynamicRange::kHdr;
  sizes.clear();
  // Packs one codebook of node i, measuring each step.
  const auto pack = [&](const mlvq::Codebook* book, std::uint32_t i, const std::string& name) {
    const mlvq::NodeLayout& node = code.pipeline.nodes[i];
    std::optional<std::uint32_t> valueBits;
    for (const NodeConfig& n : pipelineConfig.nodes) {
      if (n.id == node.id) valueBits = n.valueBits;
    }
    mlvq::PackOptions options = PackOptionsFor(code.pipeline, i, output, hdr, valueBits);
    CodebookSizes s;
    s.node = name;
    s.type = mlvq::ToString(node.type);
    s.entries = book->Rows();
    s.columns = book->columns;
    s.basicBytes = s.entries * s.columns * 4;
    options.packIndices = false;
    s.quantizedBytes = mlvq::Pack(*book, node, options).bits.size();
    options.packIndices = true;
    mlvq::PackedCodebook optimized = mlvq::Pack(*book, node, options);
    s.optimizedBytes = optimized.bits.size();
    const auto tableBytes = [](const mlvq::PackedCodebook& p) {
      std::uint64_t bytes = 0;
      for (const auto& g : p.groups) bytes += g.huffman.size() * mlvq::kHuffmanEntryBytes;
      return bytes;
    };
    if (!output.optimize) {
      options.packIndices = false;
      options.quantizeFloats = false;
      optimized = mlvq::Pack(*book, node, options);
      s.huffmanBytes = s.optimizedBytes;
    } else {
      options.huffman = output.huffman;
      optimized = mlvq::Pack(*book, node, options);
      s.huffmanBytes = optimized.bits.size() + tableBytes(optimized);
      for (const auto& g : optimized.groups) s.huffmanGroups += g.huffman.empty() ? 0 : 1;
    }
    s.storedBytes = optimized.bits.size() + tableBytes(optimized);
    sizes.push_back(s);
    return optimized;
  };
  for (std::uint32_t i = 0; i < pipeline.NodeCount(); ++i) {
    const mlvq::Codebook* book = pipeline.GetNode(i).GetCodebook();
    const mlvq::NodeLayout& node = code.pipeline.nodes[i];
    if (mlvq::HasCodebook(node.type) != (book != nullptr))
      throw InternalError("codebook presence differs from the node type");
    if (!book) continue;
    if (i != 0 && i < replaced.size() && replaced[i].columns != 0) {
      if (replaced[i].columns != book->columns || replaced[i].Rows() != book->Rows())
        throw InternalError("BuildCodeBtf: a replaced codebook differs in shape");
      book = &replaced[i];
    }
    if (i != 0) {
      code.codebooks.push_back({i, pack(book, i, node.id)});
      continue;
    }
    // The Materials root: one codebook per material of the set (3.6).
    for (std::size_t m = 0; m < materials.size(); ++m) {
      mlvq::Codebook own = root.MaterialCodebook(m);
      if (m < replacedRoots.size() && replacedRoots[m].columns != 0) {
        if (replacedRoots[m].columns != own.columns || replacedRoots[m].Rows() != own.Rows())
          throw InternalError("BuildCodeBtf: a replaced root differs in shape");
        own = replacedRoots[m];
      }
      mlvq::PackedCodebook packed = pack(&own, 0, materials.size() > 1 ? node.id + "/" + materials[m].name : node.id);
      if (m == 0) {
        code.codebooks.push_back({0, std::move(packed)});
      } else {
        code.moreMaterials.push_back({materials[m], std::move(packed)});
      }
    }
  }
  return code;
}

nlohmann::json SizesJson(const std::vector<CodebookSizes>& sizes) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& s : sizes) {
    list.push_back({{"node", s.node},
                    {"type", s.type},
                    {"entries", s.entries},
                    {"columns", s.columns},
                    {"basic_bytes", s.basicBytes},
                    {"quantized_bytes", s.quantizedBytes},
                    {"optimized_bytes", s.optimizedBytes},
                    {"huffman_bytes", s.huffmanBytes},
                    {"huffman_groups", s.huffmanGroups},
                    {"stored_bytes", s.storedBytes}});
  }
  return list;
}

std::string SizesTable(const std::vector<CodebookSizes>& sizes) {
  std::string text = fmt::format("{:<16} {:<13} {:>9} {:>8} {:>12} {:>12} {:>12} {:>12}\n", "codebook", "type",
                                 "entries", "columns", "basic B", "quantized B", "optimized B", "huffman B");
  std::uint64_t basic = 0, quantized = 0, optimized = 0, huffman = 0;
  for (const auto& s : sizes) {
    text += fmt::format("{:<16} {:<13} {:>9} {:>8} {:>12} {:>12} {:>12} {:>12}\n", s.node, s.type, s.entries, s.columns,
                        s.basicBytes, s.quantizedBytes, s.optimizedBytes, s.huffmanBytes);
    basic += s.basicBytes;
    quantized += s.quantizedBytes;
    optimized += s.optimizedBytes;
    huffman += s.huffmanBytes;
  }
  text += fmt::format("{:<16} {:<13} {:>9} {:>8} {:>12} {:>12} {:>12} {:>12}\n", "total", "", "", "", basic, quantized,
                      optimized, huffman);
  return text;
}

}  // namespace btf::compress
