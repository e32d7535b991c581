// Procedural patterns of the synthesizer. Integer hashing instead of std:: random engines because
// the distributions of <random> differ between standard libraries (same XML must give same bytes).
#include "synth/pattern.h"

#include <algorithm>
#include <cmath>

namespace btf::synth {

std::uint32_t HashMix(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  // Each word is folded in and avalanched by multiply / xor-shift rounds.
  std::uint32_t h = 0x9e3779b9u;
  for (std::uint32_t word : {a, b, c, d}) {
    h ^= word + 0x7f4a7c15u + (h << 6) + (h >> 2);
    h ^= h >> 16;
    h *= 0x21f0aaadu;
    h ^= h >> 15;
    h *= 0x735a2d97u;
    h ^= h >> 15;
  }
  return h;
}

double Hash01(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  return (HashMix(a, b, c, d) >> 8) * (1.0 / 16777216.0);
}

namespace {

double Smooth(double t) { return t * t * (3.0 - 2.0 * t); }

int Wrap(long i, int n) {
  const long r = i % n;
  return static_cast<int>(r < 0 ? r + n : r);
}

}  // namespace

std::vector<float> PeriodicValueNoise(int width, int height, double scale, int octaves, std::uint32_t seed) {
  std::vector<double> sum(static_cast<std::size_t>(width) * height, 0.0);
  double amplitude = 1.0;
  for (int octave = 0; octave < octaves; ++octave) {
    const int cellsX = std::max(1, static_cast<int>(std::lround(width / scale))) << octave;
    const int cellsY = std::max(1, static_cast<int>(std::lround(height / scale))) << octave;
    for (int y = 0; y < height; ++y) {
      const double v = (y + 0.5) * cellsY / height;
      const long j = static_cast<long>(std::floor(v));
      const double fy = Smooth(v - static_cast<double>(j));
      for (int x = 0; x < width; ++x) {
        const double u = (x + 0.5) * cellsX / width;
        const long i = static_cast<long>(std::floor(u));
        const double fx = Smooth(u - static_cast<double>(i));
        const auto at = [&](long a, long b) {
          return Hash01(seed, static_cast<std::uint32_t>(octave), Wrap(a, cellsX), Wrap(b, cellsY));
        };
        const double top = at(i, j) + (at(i + 1, j) - at(i, j)) * fx;
        const double bottom = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * fx;
        sum[static_cast<std::size_t>(y) * width + x] += amplitude * (top + (bottom - top) * fy);
      }
    }
    amplitude *= 0.5;
  }
  // fBm clusters around its mean; stretching to [0, 1] gives every seed the full contrast.
  const auto [lo, hi] = std::minmax_element(sum.begin(), sum.end());
  const double low = *lo, range = *hi - *lo;
  std::vector<float> out(sum.size());
  for (std::size_t k = 0; k < sum.size(); ++k) out[k] = range > 0 ? static_cast<float>((sum[k] - low) / range) : 0.5f;
  return out;
}

WeaveSample Weave(double x, double y, double period) {
  const double w = period / 2.0;
  const double u = x / w, v = y / w;
  const double fu = std::floor(u), fv = std::floor(v);
  WeaveSample s;
  s.warpOnTop = ((static_cast<long>(fu) + static_cast<long>(fv)) & 1) == 0;
  s.across = s.warpOnTop ? u - fu : v - fv;
  s.along = s.warpOnTop ? v - fv : u - fu;
  return s;
}

TileSample Tiles(double x, double y, double size, double grout) {
  TileSample s;
  s.tileX = static_cast<int>(std::floor(x / size));
  s.tileY = static_cast<int>(std::floor(y / size));
  const double lx = x - s.tileX * size, ly = y - s.tileY * size;
  s.grout = lx < grout || ly < grout;
  s.edgeDistance = s.grout ? 0.0 : std::min({lx - grout, size - lx, ly - grout, size - ly});
  return s;
}

}  // namespace btf::synth
