// The Pattern rasterizer's scene form: a plane, tilted plane, sphere or cylinder under pinhole
// cameras and lights. Builds only what the scene asks for: environment maps are loaded and
// sampled only when a lighting has one; the surface of a camera is cast once for all its passes.
#pragma once

#include "preview/scene_lights.h"

#include "preview/environment.h"
#include "preview/rasterizer.h"
#include "preview/scene.h"

#include <optional>

namespace btf::preview {

// The local frame of one pixel's surface point (world vectors), kept to turn each light into it.
struct SurfaceFrame {
  glm::vec3 tangent, bitangent, normal;
};

class SceneRasterizer : public Rasterizer {
 public:
  SceneRasterizer(Scene scene, TextureInfo texture);
  std::string Name() const override { return "scene"; }
  int Width() const override { return scene_.width; }
  int Height() const override { return scene_.height; }
  int SubImageCount() const override;
  std::vector<std::string> SubImageLabels() const override;
  int PassCount(int subImage) const override;
  LightPass Pass(int subImage, int pass) override;
  RasterEffects Effects() const override { return effects_; }
  // Seconds spent casting rays (once per camera) and loading environment maps, for the report.
  double CastSeconds() const { return castSeconds_; }
  double EnvironmentSeconds() const { return environmentSeconds_; }

 private:
  const std::vector<SceneLight>& LightsOf(int lighting);
  void CastCamera(int camera);

  Scene scene_;
  TextureInfo texture_;
  RasterEffects effects_;
  std::vector<std::optional<std::vector<SceneLight>>> lights_;  // per lighting, built on first use
  int castCamera_ = -1;
  CoordinateRaster surface_;  // the cast camera's coordinates, light not yet filled in
  std::vector<SurfaceFrame> frames_;
  double castSeconds_ = 0.0, environmentSeconds_ = 0.0;
};

}  // namespace btf::preview
