// Debug sampler: every mode is a closed-form function of one coordinate, so an image of it shows
// where a rasterizer's coordinates go wrong (and the analytic modes are the renderer's test oracle).
#include "preview/debug_sampler.h"

#include "btfcut/geometry/onion_slices.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace btf::preview {
namespace {

constexpr float kInvPi = 0.31830988618379067f;

float Fraction(float v, int size) {
  const float t = v / static_cast<float>(size);
  return t - std::floor(t);
}

}  // namespace

DebugSampler::DebugSampler(DebugSamplerOptions options) : options_(options) {
  info_.name = "debug";
  info_.channelNames = {"R", "G", "B"};
  info_.texture = options_.texture;
  // The analytic materials include the foreshortening, like measured data, and are exact up to the
  // horizon: nothing to fade.
  info_.foreshortening = Foreshortening::kIncluded;
}

std::string DebugSampler::Describe() const {
  static const char* const kNames[] = {"texture",    "normal", "view",    "light",
                                       "elevations", "onion",  "lambert", "checker"};
  return fmt::format("debug ({})", kNames[static_cast<int>(options_.mode)]);
}

void DebugSampler::Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const {
  for (std::size_t q = 0; q < coords.size(); ++q) {
    const BtfCoordinate& c = coords[q];
    float* o = out.data() + q * 3;
    const auto put = [&](float r, float g, float b) { o[0] = r, o[1] = g, o[2] = b; };
    const auto half = [&](const glm::vec3& v) { put(v.x * 0.5f + 0.5f, v.y * 0.5f + 0.5f, v.z * 0.5f + 0.5f); };
    switch (options_.mode) {
      case DebugMode::kTexture:
        put(Fraction(c.x, info_.texture.width), Fraction(c.y, info_.texture.height), 0.0f);
        break;
      case DebugMode::kNormal:
        half(c.normal);
        break;
      case DebugMode::kView:
        half(c.view);
        break;
      case DebugMode::kLight:
        half(c.light);
        break;
      case DebugMode::kElevations: {
        const auto v = geometry::CartesianToSpherical(glm::dvec3(c.view));
        const auto l = geometry::CartesianToSpherical(glm::dvec3(c.light));
        put(static_cast<float>(v.elevation / geometry::kHalfPi), static_cast<float>(l.elevation / geometry::kHalfPi),
            0.0f);
        break;
      }
      case DebugMode::kOnion: {
        const auto v = geometry::CartesianToSpherical(glm::dvec3(c.view));
        const auto s = geometry::LightToOnionSlices(v.azimuth, glm::dvec3(c.light));
        put(static_cast<float>((s.alpha + geometry::kHalfPi) / geometry::kPi),
            static_cast<float>((s.beta + geometry::kHalfPi) / geometry::kPi),
            static_cast<float>(v.azimuth / geometry::kTwoPi));
        break;
      }
      case DebugMode::kLambert:
      case DebugMode::kChecker: {
        float albedo = 1.0f;
        if (options_.mode == DebugMode::kChecker) {
          const long cx = static_cast<long>(std::floor(c.x / static_cast<float>(options_.checkerSize)));
          const long cy = static_cast<long>(std::floor(c.y / static_cast<float>(options_.checkerSize)));
          albedo = ((cx + cy) % 2 == 0) ? 1.0f : 0.25f;
        }
        const float value = albedo * std::max(0.0f, c.light.z) * kInvPi;
        put(value, value, value);
        break;
      }
    }
  }
}

}  // namespace btf::preview
