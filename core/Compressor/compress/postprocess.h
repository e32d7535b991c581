// Postprocessing (6.3.7) and the codeBTF assembly: packs every codebook and measures entry counts
// and sizes before and after each step, as the thesis' Table 7.2 reports them.
#pragma once

#include "btfcut/formats/code_btf.h"
#include "compress/compressor_config.h"
#include "compress/pipeline.h"

#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <vector>

namespace btf::compress {

struct CodebookSizes {
  std::string node;
  std::string type;
  std::uint64_t entries = 0;
  std::uint64_t columns = 0;
  std::uint64_t basicBytes = 0;      // 32-bit words
  std::uint64_t quantizedBytes = 0;  // after float quantization (indices still 32-bit)
  std::uint64_t optimizedBytes = 0;  // after minimum-bits index packing as well
  std::uint64_t huffmanBytes = 0;    // after Huffman coding where smaller, tables included
  std::uint32_t huffmanGroups = 0;   // column groups that are Huffman coded
  std::uint64_t storedBytes = 0;     // what the codeBTF holds: bit stream plus Huffman tables
};

// The pack options of node `node` (float bits, and 16-bit HDR luminance leaves: values of channel
// 0 of a LogLuv plane, or of an untransformed HDR plane, get `hdrLuminanceBits`).
mlvq::PackOptions PackOptionsFor(const mlvq::PipelineLayout& layout, std::uint32_t node, const OutputConfig& output,
                                 bool hdr, std::optional<std::uint32_t> nodeValueBits);

// `materials`: the MaterialInfo of each material of the set in the pipeline's Materials node (one
// root codebook each; sizes name them "Materials/<name>" when there are several). `replaced`, by
// node index, and `replacedRoots`, by material: a codebook with columns stands in for the
// pipeline's (the refined codebooks, compress/leaf_refinement.h).
format::CodeBtf BuildCodeBtf(const Pipeline& pipeline, const PipelineConfig& pipelineConfig,
                             const format::OnionBtfHeader& header, const std::vector<MaterialInfo>& materials,
                             const OutputConfig& output, std::uint64_t sourceSamplesPerTexel,
                             std::vector<CodebookSizes>& sizes, std::span<const mlvq::Codebook> replaced = {},
                             std::span<const mlvq::Codebook> replacedRoots = {});

nlohmann::json SizesJson(const std::vector<CodebookSizes>& sizes);
// A fixed-width table for the log.
std::string SizesTable(const std::vector<CodebookSizes>& sizes);

}  // namespace btf::compress
