// Writes a synthetic material as a Bonn BTF database file (DFMF through the PCA baseline's
// truncated SVD, FMF likewise for all channels at once, PVF as a centred PCA per view, or BDI), so
// that the Preprocessor's Bonn readers meet files with a known truth.
#pragma once

#include "synth/material.h"

#include "btfcut/formats/bonn_color.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::synth {

enum class BonnVariant { kDfmf, kFmf, kPvf, kBdi };

struct BonnOptions {
  BonnVariant variant = BonnVariant::kDfmf;
  // DFMF: components per channel, FMF in all, PVF per view; 0 = full rank (lossless but for the
  // scalars' rounding).
  std::uint32_t components = 0;
  format::bonn::ColorModel colorModel = format::bonn::ColorModel::kRgb;
  double logEpsilon = format::bonn::kDefaultLogEpsilon;
  std::uint8_t scalarBytes = 2;  // (D)FMF, PVF factors: 2 (half, as btflib writes), 4 or 8
  // (D)FMF: which factor holds the directions (btflib reads both). PVF: true = each view's
  // principal components span (light, channel) and the weights are per texel, false = the
  // components span (texel, channel) and the weights are per light.
  bool directionsInU = true;
  bool legacyHeader = false;            // PVF: the legacy header (magic 301074, no meta data; RGB only)
  bool logDynamicRange = false;         // FMF: factorise log(x + logEpsilon), reduction method set
  bool cosineFlag = false;              // store radiance times the light's cos(theta), flag set
  std::uint32_t scanLinesPerChunk = 4;  // BDI
  std::vector<std::uint8_t> mask;       // BDI: width*height, 0 = texel left out; empty = all stored
};

// The ground truth in the tempBTF order: texel-major (y * width + x), then view, light, channel.
// Radiance as the renderer gives it times the output's light scale (what the image writers store).
std::vector<float> RenderTensor(const Material& material, int threads = 2);

// Renders `material` and writes `path` atomically. Throws btf::Error on options the format cannot
// hold (a colour model on other than 3 channels, more components than the rank).
void WriteBonnFile(const Material& material, const BonnOptions& options, const std::string& path, int threads = 2);

}  // namespace btf::synth
