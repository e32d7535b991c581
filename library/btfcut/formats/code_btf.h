// codeBTF: the Compressor's output and the Evaluator's only input (thesis 6.3.3.6, 6.4.1): the
// discretization, material, pipeline layout and every (packed) codebook. See docs/formats.md.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/mlvq/codebook.h"
#include "btfcut/mlvq/pipeline_layout.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::format {

// 2: column groups carry a Huffman table (empty for fixed-width groups). 1 still reads.
inline constexpr std::uint32_t kCodeBtfVersion = 2;

struct CodeBtfSection {
  std::uint32_t node = 0;  // the pipeline node whose codebook this is
  mlvq::PackedCodebook codebook;
  bool operator==(const CodeBtfSection&) const = default;
};

struct CodeBtf {
  MaterialInfo material;
  OnionDiscretization discretization;
  std::string compressor;                   // provenance: tool version and configuration name
  std::uint64_t sourceSamplesPerTexel = 0;  // views x lights of the measured data; 0 = unknown
  mlvq::PipelineLayout pipeline;
  std::vector<CodeBtfSection> codebooks;    // one per node with a codebook, in node order
  bool operator==(const CodeBtf&) const = default;

  void Counts(std::uint32_t (&counts)[mlvq::kDimensions]) const;
};

// Writes atomically (io::AtomicFile). Throws InternalError when `code` is inconsistent.
void WriteCodeBtf(const std::string& path, const CodeBtf& code);
// Bytes WriteCodeBtf would write (the compression ratio's denominator).
std::uint64_t CodeBtfFileBytes(const CodeBtf& code);

// Reads and validates everything (safe for untrusted input): magic, version, header checksum,
// every field and size against its limits and against the file size before allocating, the
// pipeline's structure, every section's checksum. Throws DataError naming file and field.
CodeBtf ReadCodeBtf(const std::string& path);

// Unpacks every codebook (indexed by node; nodes without a codebook get an empty one) and checks
// what a decoder relies on: indices inside their target codebooks, floats finite. DataError.
std::vector<mlvq::Codebook> UnpackCodebooks(const std::string& path, const CodeBtf& code);

}  // namespace btf::format
