// Seeded procedural patterns (periodic value noise, plain weave, tiles) behind albedo and height.
// Pure functions of (seed, position): no global state, so every image of a set is reproducible.
#pragma once

#include <cstdint>
#include <vector>

namespace btf::synth {

// Uniform in [0, 1) from integers; a stateless hash so that threads and call order do not matter.
std::uint32_t HashMix(std::uint32_t a, std::uint32_t b = 0, std::uint32_t c = 0, std::uint32_t d = 0);
double Hash01(std::uint32_t a, std::uint32_t b = 0, std::uint32_t c = 0, std::uint32_t d = 0);

// width*height values stretched to [0, 1]; fBm of value noise whose lattice wraps around the
// image (period = image size), so tiled images show no seams. `scale`: lattice cell in texels.
std::vector<float> PeriodicValueNoise(int width, int height, double scale, int octaves, std::uint32_t seed);

// Plain weave of period `period` texels: warp threads run along y, weft along x, each period/2 wide.
struct WeaveSample {
  bool warpOnTop = true;
  double across = 0.0;  // [0, 1) across the visible thread
  double along = 0.0;   // [0, 1) along it, within one crossing
};
WeaveSample Weave(double x, double y, double period);

// Square tiles of `size` texels separated by `grout` texels.
struct TileSample {
  bool grout = false;
  int tileX = 0, tileY = 0;
  double edgeDistance = 0.0;  // texels from the tile's border (0 in the grout)
};
TileSample Tiles(double x, double y, double size, double grout);

}  // namespace btf::synth
