// Output images: sub-images tiled into one image, written as EXR (linear, every channel, HDR)
// and/or PNG (tone-mapped for display).
#pragma once

#include "preview/renderer.h"

#include <string>
#include <vector>

namespace btf::preview {

// PNG tone mapping: display = sRGB_OETF(clamp(linear * 2^exposure, 0, 1)) in 8 bits (IEC 61966-2-1
// piecewise curve, no other operator), so an exposure of 0 shows the BTF's values as measured
// LDR data would be shown. 1 channel: grey; 3: RGB; any other count: grey of the channel mean.
struct OutputOptions {
  std::string png;        // empty: none
  std::string exr;        // empty: none
  double exposure = 0.0;  // stops, PNG only
  int columns = 0;        // sub-images per row; 0: all in one row
};

struct TiledImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
};

// Row-major grid of the sub-images (left to right, then top to bottom), empty cells black.
TiledImage Tile(const RenderResult& result, int columns);
// Linear -> 8-bit display value as documented above.
std::uint8_t ToneMap(float linear, double exposure);
void WriteOutputs(const RenderResult& result, const OutputOptions& options);

}  // namespace btf::preview
