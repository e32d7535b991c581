// pcaBTF: the PCA/SVD baseline's output (utils/PcaBaseline): per channel a mean over the texels,
// K basis vectors over the angular samples and K coefficients per texel, every vector quantized.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/formats/onion_btf.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::format {

inline constexpr std::uint32_t kPcaBtfVersion = 1;

// The value range of one quantized vector: code q of b bits decodes as
// minimum + q / (2^b - 1) * (maximum - minimum), as the codeBTF's quantized floats do.
struct QuantizedRange {
  float minimum = 0;
  float maximum = 0;
  bool operator==(const QuantizedRange&) const = default;
};

// One channel's factorization of the texel x sample matrix X ~ 1 mean^T + C B.
struct PcaChannel {
  std::uint32_t components = 0;  // K
  // The channel's input range (after the colour transform): decoders clamp to it, since a value
  // outside is reconstruction error, and LogLuv's exp2 would turn a large one into a huge one.
  QuantizedRange values;
  // 1 + 2K ranges: the mean, then the K basis vectors, then the K coefficient vectors.
  std::vector<QuantizedRange> ranges;
  // Codes in the same order: mean[samples], basis[K][samples], coefficients[K][texels].
  std::vector<std::uint16_t> codes;
  bool operator==(const PcaChannel&) const = default;
};

struct PcaBtf {
  MaterialInfo material;
  OnionDiscretization discretization;
  std::string compressor;            // provenance: tool, version and settings
  std::uint32_t sourceViews = 0;     // the measured directions of the source (0 = unknown), for the
  std::uint32_t sourceLights = 0;    // compression ratio's raw size (the Compressor's convention)
  std::uint32_t transform = 0;       // BTF_TRANSFORM_* (common/color_transforms.h) applied before the SVD
  std::uint8_t bits = 8;             // 8 or 16 bits per code
  std::vector<PcaChannel> channels;  // one per material channel (transformed channels when transform != 0)
  bool operator==(const PcaBtf&) const = default;

  std::uint64_t Samples() const { return discretization.ValuesPerChannel(); }
  std::uint64_t Texels() const { return material.TexelCount(); }
  // Codes of a channel with K components: samples + K (samples + texels).
  std::uint64_t ChannelCodes(std::uint32_t components) const { return Samples() + components * (Samples() + Texels()); }
};

// Writes atomically (io::AtomicFile). Throws InternalError when `pca` is inconsistent.
void WritePcaBtf(const std::string& path, const PcaBtf& pca);
// Bytes WritePcaBtf would write (the compression ratio's denominator); codes need not be filled.
std::uint64_t PcaBtfFileBytes(const PcaBtf& pca);

// Reads and validates everything (safe for untrusted input): magic, version, header checksum,
// every field and size against its limits and against the file size before allocating, every
// section's checksum, every range finite and ordered. Throws DataError naming file and field.
PcaBtf ReadPcaBtf(const std::string& path);

// The range of `values` (both 0 for an empty span). Values must be finite.
QuantizedRange RangeOf(std::span<const float> values);
// Nearest code of each value: |Dequantize(code) - value| <= (max - min) / (2 (2^bits - 1)) plus
// float rounding, for values inside `range`.
void Quantize(std::span<const float> values, QuantizedRange range, unsigned bits, std::span<std::uint16_t> codes);
inline float Dequantize(std::uint16_t code, QuantizedRange range, unsigned bits) {
  const float top = static_cast<float>((1u << bits) - 1u);
  return range.minimum + static_cast<float>(code) / top * (range.maximum - range.minimum);
}

}  // namespace btf::format
