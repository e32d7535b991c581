// The Debug sampler: shows the coordinates themselves (thesis 6.5.2.2), and two analytic
// materials whose images are known in closed form, so the renderer can be tested without data.
#pragma once

#include "preview/sampler.h"

namespace btf::preview {

enum class DebugMode {
  kTexture,     // R, G = x / width, y / height within the tile; B = 0
  kNormal,      // world normal * 0.5 + 0.5
  kView,        // local view vector * 0.5 + 0.5
  kLight,       // local light vector * 0.5 + 0.5
  kElevations,  // R = view elevation / 90 deg, G = light elevation / 90 deg, B = 0
  kOnion,       // R = (alpha + 90) / 180, G = (beta + 90) / 180, B = view azimuth / 360 (degrees)
  kLambert,     // white Lambertian BTF with the foreshortening included: max(0, cos theta_i) / pi
  kChecker,     // kLambert times a checkerboard albedo (1 and 0.25, squares of `checkerSize` texels)
};

struct DebugSamplerOptions {
  DebugMode mode = DebugMode::kTexture;
  TextureInfo texture;  // the texel grid the rasterizer maps (no data to take it from)
  int checkerSize = 8;
};

class DebugSampler : public Sampler {
 public:
  explicit DebugSampler(DebugSamplerOptions options);
  const SamplerInfo& Info() const override { return info_; }
  void Evaluate(std::span<const BtfCoordinate> coords, std::span<float> out) const override;
  std::string Describe() const override;

 private:
  DebugSamplerOptions options_;
  SamplerInfo info_;
};

}  // namespace btf::preview
