// Samplers evaluate batches of BTF coordinates into linear values per channel (thesis 6.5.2.2).
// Implemented: Debug, TempBTF, OnionBTF, Dump. The CodeBTF sampler (Evaluator) implements the same
// interface: Evaluate() maps one to one onto an Evaluator batch decode.
#pragma once

#include "preview/raster.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace btf::preview {

// How the renderer treats the cosine of the light's incidence angle for this sampler's data.
//
// Measured BTFs (UBO2003, ATRIUM, UTIA; and our Synthesizer, which models them) are photographs of
// the sample under a lamp of fixed intensity: the recorded radiance already contains cos(theta_i),
// the foreshortening of the light on the surface. Multiplying by it again darkens grazing light
// twice. So for kIncluded the renderer multiplies by the light's radiance only. What the data lack
// is everything past the last measured light elevation (75 deg for the 81-direction sets): a
// sampler clamps there and would keep the 75-deg brightness all the way to the horizon, which is
// the missing attenuation 7.2 notes in the reference viewer. The renderer therefore scales lights
// above `fadeAboveElevation` by cos(theta_i) / cos(fadeAboveElevation): continuous at the last
// measured ring, zero at the horizon. Lights below the horizon contribute nothing and are not
// evaluated. kExcluded (data normalised by the cosine, BRDF-like): the renderer multiplies by
// max(0, cos theta_i) and does not fade.
enum class Foreshortening { kIncluded, kExcluded };

struct SamplerInfo {
  std::string name;                       // "tempBTF", "onionBTF", "debug", "dump"
  std::vector<std::string> channelNames;  // output channels
  TextureInfo texture;                    // texel grid, for the rasterizer's mapping
  Foreshortening foreshortening = Foreshortening::kIncluded;
  double fadeAboveElevation = 1.5707963267948966;  // radians; pi/2: no fade
  bool wantsRaster = false;                        // Dump: needs whole passes through ObservePass()
  std::uint32_t Channels() const { return static_cast<std::uint32_t>(channelNames.size()); }
};

class Sampler {
 public:
  virtual ~Sampler() = default;
  virtual const SamplerInfo& Info() const = 0;
  // out[i * Channels() + c] for coords[i]; every coordinate is a valid pixel. Thread-safe: the
  // renderer calls it from several threads on disjoint batches.
  virtual void Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const = 0;
  // Whole passes, before their evaluation, for samplers with Info().wantsRaster.
  virtual void ObservePass(int /*subImage*/, int /*pass*/, const LightPass& /*pass*/) {}
  // After the last pass: a sampler that writes files commits them here.
  virtual void Finish() {}
  // Short description of what it evaluated for the report ("nearest, bilinear").
  virtual std::string Describe() const { return Info().name; }
};

}  // namespace btf::preview
