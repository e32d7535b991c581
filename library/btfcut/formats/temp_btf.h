// tempBTF: the Preprocessor's output — raw measured samples in [x, y]-major layout (spec 6.2.1).
// Each texel record holds samples[view][light][channel] in the header's sample encoding.
#pragma once

#include "btfcut/btf/material_info.h"
#include "btfcut/formats/texel_file.h"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace btf::format {

inline constexpr std::uint32_t kTempBtfVersion = 1;

struct TempBtfHeader {
  MaterialInfo material;
  SampleEncoding encoding;
  std::vector<SphericalDirection> views;   // measured view directions
  std::vector<SphericalDirection> lights;  // the same light directions for every view
  std::uint32_t texelsPerBlock = 0;        // 0: the writer picks blocks of about 4 MiB

  std::uint64_t SamplesPerTexel() const { return std::uint64_t{views.size()} * lights.size() * material.Channels(); }
  std::uint64_t TexelBytes() const { return SamplesPerTexel() * BytesPerSample(encoding.type); }
  // Index of a sample within a texel record.
  std::uint64_t SampleIndex(std::uint64_t view, std::uint64_t light, std::uint32_t channel) const {
    return (view * lights.size() + light) * material.Channels() + channel;
  }
  bool operator==(const TempBtfHeader&) const = default;
};

// Streams texels in order (texel index = y * width + x). Validates the header on construction.
class TempBtfWriter {
 public:
  TempBtfWriter(const std::string& path, TempBtfHeader header);
  const TempBtfHeader& Header() const { return header_; }
  // Appends whole texel records already in the header's encoding.
  void AppendRaw(std::span<const std::byte> records);
  void Commit();

 private:
  TempBtfHeader header_;
  std::unique_ptr<TexelFileWriter> writer_;
};

// Random access to texels of a validated tempBTF file.
class TempBtfReader {
 public:
  explicit TempBtfReader(const std::string& path);
  const TempBtfHeader& Header() const { return header_; }
  // Raw records in the stored encoding: count * Header().TexelBytes() bytes.
  void ReadRaw(std::uint64_t firstTexel, std::uint64_t count, std::span<std::byte> out);
  // Linear floats (transfer function undone): count * SamplesPerTexel() values.
  void ReadLinear(std::uint64_t firstTexel, std::uint64_t count, std::span<float> out);
  TexelFileReader& Container() { return *reader_; }

 private:
  TempBtfHeader header_;
  std::unique_ptr<TexelFileReader> reader_;
  std::vector<std::byte> scratch_;
};

// Header (de)serialization, exposed for btfinfo and the tests.
std::vector<std::byte> EncodeTempBtfHeader(const TempBtfHeader& header);
TempBtfHeader DecodeTempBtfHeader(const std::string& path, std::span<const std::byte> payload);
// Throws DataError (file = `path`) when a header is not self-consistent or exceeds our limits.
void ValidateTempBtfHeader(const std::string& path, const TempBtfHeader& header);

}  // namespace btf::format
