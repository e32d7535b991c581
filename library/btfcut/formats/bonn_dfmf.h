// Bonn DFMF files ("!DFMF08FCR"): per decorrelated colour channel, a truncated factorisation of the
// directions x texels matrix (U, singular values, S*V) in half, single or double floats; and FMF
// files ("!FMF12FCER", "!FMF06FCR", "!FMF06FC"): one factorisation with the channel folded into
// the rows of one of the two factors.
#pragma once

#include "btfcut/formats/bonn_btf.h"
#include "btfcut/formats/bonn_color.h"

#include <optional>

namespace btf::format::bonn {

// A rectangle of texels (x to the right, y down; the file's texel index is y * width + x).
struct TexelWindow {
  std::uint32_t x = 0, y = 0, width = 0, height = 0;
  std::uint64_t Texels() const { return std::uint64_t{width} * height; }
};
// Throws DataError (`path`, field "crop") unless the window lies inside `header`'s texels.
void CheckWindow(const std::string& path, const CommonHeader& header, const TexelWindow& window);
// `requested`, or every texel when it is empty; checked as above.
TexelWindow WindowOf(const std::string& path, const CommonHeader& header, const std::optional<TexelWindow>& requested);

struct DfmfChannel {
  std::uint8_t scalarBytes = 2;  // 2 (half), 4 (float), 8 (double) on disk
  std::uint32_t components = 0;
  // btflib accepts both orientations: U's rows are the directions (light fastest, then view)
  // and S*V's the texels, or the transpose.
  bool directionsInU = true;
  std::vector<float> singularValues;  // informational: S*V already holds them
  std::vector<float> directions;      // directions x components, row-major
  std::vector<float> texels;          // window texels (row-major in the window) x components
};

struct DfmfFile {
  CommonHeader header;
  std::uint32_t maxComponents = 0;
  std::int32_t colorModel = 0;
  std::array<float, 3> colorMean{0, 0, 0};
  std::array<float, 9> colorMatrix{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<DfmfChannel> channels;
  TexelWindow window;  // the texels `texels` holds
  // FMF: one entry in `channels`; its directions rows are (direction, channel) pairs, channel
  // fastest, when directionsInU, else its texel rows are (texel, channel) pairs.
  bool channelsInRows = false;
  bool logDynamicRange = false;  // FMF12 header version >= 1: a nonzero reduction method
};

// Reads the header and the factors, of the texels only those inside `window` (default: all).
// Sizes are checked against the file before anything is allocated.
DfmfFile ReadDfmf(const std::string& path, std::optional<TexelWindow> window = std::nullopt);

// Reads an FMF file the same way (channelsInRows set; colour model RGB).
DfmfFile ReadFmf(const std::string& path, std::optional<TexelWindow> window = std::nullopt);

// Writes `file` (window = the whole extent) atomically; each channel in its scalarBytes.
void WriteDfmf(const std::string& path, const DfmfFile& file);
// Writes `file` (channelsInRows, one channel) as "!FMF12FCER", header version 1.
void WriteFmf(const std::string& path, const DfmfFile& file);

}  // namespace btf::format::bonn
