// Tiling and writing through btf::image::Write (temporary file + rename, so no half image).
#include "preview/output.h"

#include "btfcut/image/image_file.h"

#include <algorithm>
#include <cmath>

namespace btf::preview {

TiledImage Tile(const RenderResult& result, int columns) {
  const int count = static_cast<int>(result.subImages.size());
  const int cols = columns > 0 ? std::min(columns, count) : count;
  const int rows = (count + cols - 1) / cols;
  TiledImage out{cols * result.width, rows * result.height, static_cast<int>(result.channelNames.size()), {}};
  out.pixels.assign(static_cast<std::size_t>(out.width) * out.height * out.channels, 0.0f);
  for (int s = 0; s < count; ++s) {
    const int ox = (s % cols) * result.width, oy = (s / cols) * result.height;
    for (int y = 0; y < result.height; ++y) {
      const float* src = result.subImages[static_cast<std::size_t>(s)].pixels.data() +
                         static_cast<std::size_t>(y) * result.width * out.channels;
      float* dst = out.pixels.data() + (static_cast<std::size_t>(oy + y) * out.width + ox) * out.channels;
      std::copy(src, src + static_cast<std::size_t>(result.width) * out.channels, dst);
    }
  }
  return out;
}

std::uint8_t ToneMap(float linear, double exposure) {
  const double v = std::clamp(static_cast<double>(linear) * std::exp2(exposure), 0.0, 1.0);
  const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0));
}

void WriteOutputs(const RenderResult& result, const OutputOptions& options) {
  const TiledImage tiled = Tile(result, options.columns);
  const std::size_t pixels = static_cast<std::size_t>(tiled.width) * tiled.height;
  if (!options.exr.empty()) {
    image::WriteOptions names;
    names.channelNames = result.channelNames;
    image::Write(options.exr, tiled.width, tiled.height, tiled.channels, image::PixelType::kF32,
                 std::as_bytes(std::span(tiled.pixels)), names);
  }
  if (!options.png.empty()) {
    const int outChannels = tiled.channels == 3 ? 3 : 1;
    std::vector<std::uint8_t> bytes(pixels * outChannels);
    for (std::size_t p = 0; p < pixels; ++p) {
      const float* v = tiled.pixels.data() + p * tiled.channels;
      if (outChannels == 3) {
        for (int c = 0; c < 3; ++c) bytes[p * 3 + c] = ToneMap(v[c], options.exposure);
      } else {
        float sum = 0.0f;
        for (int c = 0; c < tiled.channels; ++c) sum += v[c];
        bytes[p] = ToneMap(sum / static_cast<float>(tiled.channels), options.exposure);
      }
    }
    image::Write(options.png, tiled.width, tiled.height, outChannels, image::PixelType::kU8,
                 std::as_bytes(std::span(bytes)));
  }
}

}  // namespace btf::preview
