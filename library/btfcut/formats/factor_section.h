// The factor-coded payload of a codeBTF (version 4, codec 1; docs/formats.md, "Factor-coded
// codeBTF"): per channel the 8-bit mean, and per component a scale and two integer code vectors
// (basis over the angular samples, coefficients over the texels), each vector a zlib stream of
// little-endian codes of the narrowest width that holds them. The reader half (decoders link
// it); the writer half, which deflates, is factor_section_writer.cpp.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/factor/coded_channel.h"
#include "btfcut/factor/factor_decoder.h"
#include "btfcut/formats/checked_header.h"
#include "btfcut/formats/onion_btf.h"
#include "btfcut/io/byte_codec.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::format {

// codeBTF version 4's codec byte: what follows the provenance fields.
enum class CodeBtfCodec : std::uint8_t { kMlvq = 0, kFactor = 1 };

// More components than any channel of a real material needs (the encoder's default cap is 64).
inline constexpr std::uint32_t kMaxFactorComponents = 4096;

// One code vector's stream as the header describes it; the data follow the header in this order:
// per channel the mean, the K basis vectors, the K coefficient vectors.
struct FactorStreamEntry {
  std::uint8_t width = 1;   // bytes per code: 1 (the mean: unsigned), 1, 2 or 4 (signed)
  std::uint64_t codes = 0;  // samples (mean, basis) or texels (coefficients)
  std::uint64_t bytes = 0;  // of the zlib stream
  std::uint32_t crc = 0;    // CRC-32 of the zlib stream
};

// Reads the factor fields of the header into `code` (sizes only; no codes yet) and returns the
// streams' entries. Checks, before anything is allocated: the domain, the channel count against
// the material, every step, range, scale and component count, each stream's width and its size
// against the `available` bytes after the header and against what deflate can expand to.
std::vector<FactorStreamEntry> GetFactorHeader(io::ByteReader& in, const std::string& path,
                                               const MaterialInfo& material, std::uint64_t samples,
                                               std::uint64_t available, factor::FactorCode& code);

// Reads the streams that follow the header, checks each CRC-32, inflates each into exactly its
// codes, and checks that no decoded value can leave the float range (so no decode gives NaN).
void ReadFactorStreams(CheckedFile& file, const std::string& path, const std::vector<FactorStreamEntry>& entries,
                       factor::FactorCode& code);

// The decoder's grid of a material: its texels and the discretization's four axes (as floats).
factor::FactorAxes FactorAxesOf(const MaterialInfo& material, const OnionDiscretization& discretization);

}  // namespace btf::format
