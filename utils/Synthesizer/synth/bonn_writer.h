// Writes a synthetic material as a Bonn BTF database file (DFMF through the PCA baseline's
// truncated SVD, FMF likewise for all channels at once, or BDI), so that the Preprocessor's Bonn readers meet files with a known truth.
#pragma once

#include "synth/material.h"

#include "btfcut/formats/bonn_color.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::synth {

enum class BonnVariant { kDfmf, kFmf, kBdi };

struct BonnOptions {
  BonnVariant variant = BonnVariant::kDfmf;
  // DFMF: components per channel, 0 = full rank (min(texels, directions): lossless but for the
  // scalars' rounding).
  std::uint32_t components = 0;
  format::bonn::ColorModel colorModel = format::bonn::ColorModel::kRgb;
  double logEpsilon = format::bonn::kDefaultLogEpsilon;
  std::uint8_t scalarBytes = 2;  // DFMF factors: 2 (half, as btflib writes), 4 or 8
  bool directionsInU = true;     // (D)FMF: which factor holds the directions (btflib reads both)
  bool logDynamicRange = false;  // FMF: factorise log(x + logEpsilon), reduction method set
  bool cosineFlag = false;       // store radiance times the light's cos(theta), flag set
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
