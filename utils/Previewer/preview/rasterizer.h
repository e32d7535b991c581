// Rasterizers turn a scene or a pattern into BTF coordinate rasters, one set of light passes per
// sub-image (thesis 6.5.2.1). Implemented: Pattern, Scene (analytic objects), File.
#pragma once

#include "preview/raster.h"

#include <cstdint>
#include <string>
#include <vector>

namespace btf::preview {

// Which work a rasterizer's scene calls for, reported with --report (so one can check that a scene
// with one directional light does no environment sampling, etc.).
struct RasterEffects {
  int directionalLights = 0;
  int environmentLights = 0;  // virtual lights placed on an environment map
  bool environmentMap = false;
  std::string geometry;  // "plane", "sphere", "cylinder", "texels", "angular", "file"
};

// The OpenGL (mesh) rasterizer of the thesis is not written yet; it will implement this interface
// too: rasterize the mesh once per camera into a G-buffer of (x, y, local view, local frame) and
// emit one LightPass per light, exactly like SceneRasterizer does for analytic objects.
class Rasterizer {
 public:
  virtual ~Rasterizer() = default;
  virtual std::string Name() const = 0;
  virtual int Width() const = 0;  // every sub-image has the same size
  virtual int Height() const = 0;
  virtual int SubImageCount() const = 0;
  virtual std::vector<std::string> SubImageLabels() const = 0;
  virtual int PassCount(int subImage) const = 0;
  // Built on demand so that many passes (environment lights) never sit in memory together.
  virtual LightPass Pass(int subImage, int pass) = 0;
  virtual RasterEffects Effects() const = 0;
};

}  // namespace btf::preview
