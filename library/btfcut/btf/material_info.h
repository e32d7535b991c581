// The BTF data model shared by every file format: texel grid, channels, dynamic range, and the
// measured view and light directions. Directions use the conventions of geometry/ (radians).
#pragma once

#include "btfcut/geometry/coordinates.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf {

// Measured directions follow geometry/coordinates.h: elevation from the surface normal
// (0 = normal, pi/2 = grazing), azimuth from +x (image columns) towards +y (image rows).
using SphericalDirection = geometry::Spherical;

enum class DynamicRange : std::uint8_t { kLdr = 0, kHdr = 1 };

// How samples are stored on disk; readers always hand out linear floats.
enum class SampleType : std::uint8_t { kU8 = 0, kF16 = 1, kF32 = 2 };
// The transfer function applied before storing (undone on reading). Only meaningful for kU8.
enum class Transfer : std::uint8_t { kLinear = 0, kGamma = 1, kSrgb = 2 };

struct SampleEncoding {
  SampleType type = SampleType::kF32;
  Transfer transfer = Transfer::kLinear;
  float gamma = 2.2f;  // used when transfer == kGamma
  bool operator==(const SampleEncoding&) const = default;
};

struct MaterialInfo {
  std::string name;                          // e.g. "wool"
  std::string source;                        // provenance: reader and input folder
  std::uint32_t width = 0;                   // texels along x
  std::uint32_t height = 0;                  // texels along y
  std::vector<std::string> channelNames;     // size = channel count: "R","G","B" or "band450", ...
  std::string colorSpace = "linear-rec709";  // "linear-rec709", "xyz", "spectral", ...
  DynamicRange dynamicRange = DynamicRange::kLdr;

  std::uint32_t Channels() const { return static_cast<std::uint32_t>(channelNames.size()); }
  std::uint64_t TexelCount() const { return std::uint64_t{width} * height; }
  bool operator==(const MaterialInfo&) const = default;
};

std::size_t BytesPerSample(SampleType type);
const char* ToString(SampleType type);
const char* ToString(Transfer transfer);
const char* ToString(DynamicRange range);

}  // namespace btf
