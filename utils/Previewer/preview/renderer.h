// Renders every sub-image of a rasterizer through a sampler: the sum over light passes of
// radiance * BTF, with the cosine handling of sampler.h, and counts of what was evaluated.
#pragma once

#include "preview/rasterizer.h"
#include "preview/sampler.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::preview {

struct RenderOptions {
  int threads = 2;           // evaluation threads (the machines are shared: 2 by default)
  std::size_t batch = 4096;  // coordinates per Evaluate() call
  // A progress bar on stderr (cli::Progress). previewer_int renders a frame at a time and turns it
  // off: a bar per frame would be a log line per frame.
  bool progress = true;
};

struct SubImage {
  std::string label;
  std::vector<float> pixels;       // width * height * channels, linear
  std::vector<std::uint8_t> mask;  // 1 where any pass had a valid pixel
};

struct RenderStats {
  std::uint64_t passes = 0;
  std::uint64_t passesSkipped = 0;  // no pixel had the light above its horizon
  std::uint64_t evaluations = 0;    // coordinates the sampler evaluated
  std::uint64_t belowHorizon = 0;   // valid pixels whose light was below the horizon (not evaluated)
  std::uint64_t faded = 0;          // evaluations scaled by the horizon fade
  double rasterSeconds = 0.0;       // building passes
  double sampleSeconds = 0.0;       // Evaluate() and accumulation
  double EvaluationsPerSecond() const {
    return sampleSeconds > 0 ? static_cast<double>(evaluations) / sampleSeconds : 0.0;
  }
};

struct RenderResult {
  int width = 0, height = 0;
  std::vector<std::string> channelNames;
  std::vector<SubImage> subImages;
  RenderStats stats;
};

// The factor the renderer applies on top of the light's radiance for a local light direction
// (sampler.h explains why): kIncluded: 1 up to fadeAboveElevation, then cos(theta) / cos(fade);
// kExcluded: cos(theta); 0 at and below the horizon in both cases.
float LightFactor(const SamplerInfo& info, const glm::vec3& localLight);

RenderResult Render(Rasterizer& rasterizer, Sampler& sampler, const RenderOptions& options);

}  // namespace btf::preview
