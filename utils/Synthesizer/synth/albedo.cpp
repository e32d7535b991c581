// Albedo baking. Patterns are evaluated at texel centres; the renderer samples the baked map
// bilinearly (parallax moves lookups between texels).
#include "synth/albedo.h"

#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"
#include "synth/pattern.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btf::synth {
namespace {

constexpr std::uint32_t kAlbedoSalt = 0xa1bed0u;

std::vector<float> FromImage(const Material& m) {
  const image::FloatImage img = image::ReadFloat(m.albedo.file);
  const int c = img.spec.channels;
  if (c != 1 && c != m.channels) {
    throw DataError(m.albedo.file, "channels",
                    fmt::format("albedo image has {} channels, the material {} (1 is also accepted)", c, m.channels));
  }
  std::vector<float> out(static_cast<std::size_t>(m.width) * m.height * m.channels);
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      const std::size_t src = (static_cast<std::size_t>(y % img.spec.height) * img.spec.width + x % img.spec.width) * c;
      for (int k = 0; k < m.channels; ++k) {
        const float stored = std::max(0.0f, img.pixels[src + (c == 1 ? 0 : k)]);
        out[(static_cast<std::size_t>(y) * m.width + x) * m.channels + k] =
            static_cast<float>(std::pow(stored, m.albedo.fileGamma));
      }
    }
  }
  return out;
}

// 1 - drift at (0, 0) up to 1 + drift at the far corner, linear in x + y.
double DriftFactor(double drift, int x, int y, int width, int height) {
  if (drift == 0.0) return 1.0;
  const int span = std::max(1, width + height - 2);
  return 1.0 + drift * (2.0 * (x + y) / span - 1.0);
}

}  // namespace

std::vector<float> BakeAlbedo(const Material& m) {
  const AlbedoParams& a = m.albedo;
  if (a.pattern == Pattern::kImage) return FromImage(m);
  const std::size_t texels = static_cast<std::size_t>(m.width) * m.height;
  std::vector<float> out(texels * m.channels);
  std::vector<float> noise;
  if (a.pattern == Pattern::kNoise)
    noise = PeriodicValueNoise(m.width, m.height, a.scale, a.octaves, m.seed ^ kAlbedoSalt);
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      const std::size_t t = static_cast<std::size_t>(y) * m.width + x;
      // Each pattern gives a mix weight between colour A and B and a brightness factor.
      double mix = 0.0, shade = 1.0;
      switch (a.pattern) {
        case Pattern::kConstant:
        case Pattern::kImage:
          break;
        case Pattern::kNoise:
          mix = noise[t];
          break;
        case Pattern::kWeave: {
          const WeaveSample s = Weave(x + 0.5, y + 0.5, a.scale);
          mix = s.warpOnTop ? 0.0 : 1.0;
          // Threads are darker at their edges, where they turn away from the light.
          shade = 0.55 + 0.45 * std::sin(std::numbers::pi * s.across);
          break;
        }
        case Pattern::kTiles: {
          const TileSample s = Tiles(x + 0.5, y + 0.5, a.scale, a.grout);
          mix = s.grout ? 1.0 : 0.0;
          if (!s.grout)
            shade = 0.75 + 0.5 * Hash01(m.seed ^ kAlbedoSalt, 7, static_cast<std::uint32_t>(s.tileX),
                                        static_cast<std::uint32_t>(s.tileY));
          break;
        }
      }
      for (int k = 0; k < m.channels; ++k) {
        const double ca = a.colorA[k], cb = a.colorB[k];
        const double base =
            a.logMix ? std::exp(std::log(ca) + (std::log(cb) - std::log(ca)) * mix) : ca + (cb - ca) * mix;
        const double value = base * shade * DriftFactor(a.drift, x, y, m.width, m.height);
        out[t * m.channels + k] = static_cast<float>(value);
      }
    }
  }
  return out;
}

}  // namespace btf::synth
