// codeBTF: the Compressor's output and the Evaluator's only input (thesis 6.3.3.6, 6.4.1): the
// discretization, material, pipeline layout and every (packed) codebook. See docs/formats.md.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/factor/coded_channel.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/mlvq/codebook.h"
#include "btfcut/mlvq/pipeline_layout.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace btf::format {

// 4: a codec byte; codec 1 holds a factor code (factor_section.h) instead of a pipeline. 3: a table
// of further materials sharing the codebooks (thesis 3.6). 2: column groups carry a Huffman table
// (empty for fixed-width groups). 1 to 3 still read.
inline constexpr std::uint32_t kCodeBtfVersion = 4;
inline constexpr std::uint32_t kMaxCodeBtfMaterials = 4096;

struct CodeBtfSection {
  std::uint32_t node = 0;  // the pipeline node whose codebook this is
  mlvq::PackedCodebook codebook;
  bool operator==(const CodeBtfSection&) const = default;
};

// A further material of a set compressed into the same codebooks (3.6): only its own Materials
// (root) codebook, one token per texel, indexing the shared codebook of the root's child.
struct CodeBtfMaterial {
  MaterialInfo material;      // material.name tells the materials of a set apart (unique)
  mlvq::PackedCodebook root;  // what the Materials section holds for material 0
  bool operator==(const CodeBtfMaterial&) const = default;
};

struct CodeBtf {
  // Material 0 of the set: `material`, and its root codebook is the Materials section below.
  // Decoders see one material at a time: SelectMaterial gives any other in the same places.
  MaterialInfo material;
  OnionDiscretization discretization;
  std::string compressor;                   // provenance: tool version and configuration name
  std::uint64_t sourceSamplesPerTexel = 0;  // views x lights of the measured data; 0 = unknown
  // An MLVQ file holds a pipeline and its codebooks (and maybe further materials); a factor-coded
  // one (version 4, codec 1) holds `factor` instead, with `pipeline` and the lists empty.
  mlvq::PipelineLayout pipeline;
  std::vector<CodeBtfSection> codebooks;       // one per node with a codebook, in node order
  std::vector<CodeBtfMaterial> moreMaterials;  // materials 1.. of a set (version 3), same discretization
  std::optional<factor::FactorCode> factor;
  bool operator==(const CodeBtf&) const = default;

  void Counts(std::uint32_t (&counts)[mlvq::kDimensions]) const;
  std::size_t MaterialCount() const { return 1 + moreMaterials.size(); }
  const MaterialInfo& MaterialAt(std::size_t index) const;  // InternalError when out of range
};

// The file as a single-material codeBTF of material `index` (0-based): its MaterialInfo in
// `material`, its root codebook in the Materials section, no further materials. What decoders
// (TexelDecoder, the Evaluator) read; UnpackCodebooks of the result checks that material's roots.
CodeBtf SelectMaterial(const CodeBtf& code, std::size_t index);
// The index of the material called `name`; nullopt when none is.
std::optional<std::size_t> FindMaterial(const CodeBtf& code, const std::string& name);

// Reads and validates everything (safe for untrusted input): magic, version, header checksum,
// every field and size against its limits and against the file size before allocating, the
// pipeline's structure, every section's checksum. Throws DataError naming file and field.
CodeBtf ReadCodeBtf(const std::string& path);

// Unpacks every codebook (indexed by node; nodes without a codebook get an empty one) and checks
// what a decoder relies on: indices inside their target codebooks, floats finite. DataError, also
// for a factor-coded file (it has no codebooks: the Evaluator decodes it).
// Material 0's root only: SelectMaterial first for another (btfinfo --verify checks each).
std::vector<mlvq::Codebook> UnpackCodebooks(const std::string& path, const CodeBtf& code);

}  // namespace btf::format
