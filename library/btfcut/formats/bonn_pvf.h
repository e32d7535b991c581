// Bonn PVF files ("!PVF06FCR", "!PVF06FC"): per view, a PCA of that view's BTF matrix - its mean,
// principal components and weights - either of the texels x (light, channel) matrix or of the
// lights x (texel, channel) one. Also the legacy PVF header (magic 301074, no meta data).
#pragma once

#include "btfcut/formats/bonn_btf.h"
#include "btfcut/formats/bonn_dfmf.h"

#include <optional>

namespace btf::format::bonn {

// The magic that follows the signature in legacy PVF files instead of the meta data size.
inline constexpr std::int32_t kLegacyPvfMagic = 301074;

// One view's factorisation (btflib's "view slot"): the stored value of row r and column j of the
// view's matrix is mean[r] + basis[r] . weights[j].
struct PvfView {
  std::uint8_t scalarBytes = 2;  // 2 (half), 4 (float), 8 (double) on disk
  std::uint32_t components = 0;
  // true ("light fields stacked"): the basis rows are (light, channel) pairs, channel fastest,
  // the weight rows the texels; false ("images stacked"): the basis rows are (texel, channel)
  // pairs, channel fastest, the weight rows the lights.
  bool texelsInWeights = true;
  std::vector<float> eigenvalues;  // informational
  // Per basis row (of the window's texels only when !texelsInWeights).
  std::vector<float> mean;
  std::vector<float> basis;    // rows x components, row-major (btflib's "coefficients" C)
  std::vector<float> weights;  // rows x components, row-major (btflib's W; window texels when texelsInWeights)
};

struct PvfFile {
  CommonHeader header;
  bool legacy = false;  // legacy header: no meta data (RGB, no cosine flag), no rotations
  std::uint32_t maxComponents = 0;
  std::vector<PvfView> views;  // one per view of the header, in its order
  TexelWindow window;          // the texels the texel-indexed factors hold
};

// Reads the header and every view's factors, of the texels only those inside `window` (default:
// all). Sizes are checked against the file before anything is allocated.
PvfFile ReadPvf(const std::string& path, std::optional<TexelWindow> window = std::nullopt);

// Writes `file` (window = the whole extent) atomically: "!PVF06FCR" with the common header, or
// with `legacy` the legacy header under "!PVF06FC".
void WritePvf(const std::string& path, const PvfFile& file);

}  // namespace btf::format::bonn
