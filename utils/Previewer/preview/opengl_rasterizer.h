// The OpenGL rasterizer (thesis 6.5.2.1, type="opengl"): a <Scene> with a mesh, or a plane, sphere
// or cylinder tessellated, drawn through components/RasterizerOpenGL into BTF coordinates.
#pragma once

#include "preview/scene_lights.h"

#include "preview/rasterizer.h"
#include "preview/scene.h"

#include <memory>
#include <optional>
#include <string>

namespace btf::gl {
class Context;
class GBufferRasterizer;
struct GBuffer;
}  // namespace btf::gl

namespace btf::preview {

// Same sub-images, passes and mapping as SceneRasterizer; only the surface comes from a G-buffer
// instead of ray casting. Owns a hidden GL context unless given one (previewer_int passes its
// window's), and must then be used on that context's thread. Camera and lighting may be replaced
// between frames (interactive use); the G-buffer is redrawn only when the camera changed.
class OpenGlRasterizer : public Rasterizer {
 public:
  OpenGlRasterizer(Scene scene, TextureInfo texture, gl::Context* context = nullptr);
  ~OpenGlRasterizer() override;
  std::string Name() const override { return "opengl"; }
  int Width() const override { return scene_.width; }
  int Height() const override { return scene_.height; }
  int SubImageCount() const override;
  std::vector<std::string> SubImageLabels() const override;
  int PassCount(int subImage) const override;
  LightPass Pass(int subImage, int pass) override;
  RasterEffects Effects() const override;

  void SetCamera(int camera, const Camera& value);
  void SetLighting(int lighting, const Lighting& value);
  const Scene& GetScene() const { return scene_; }
  // The coordinates of a camera with no light filled in (light = normal); casts if needed.
  const CoordinateRaster& Surface(int camera);
  double CastSeconds() const { return castSeconds_; }
  double LastCastSeconds() const { return lastCastSeconds_; }
  double EnvironmentSeconds() const { return environmentSeconds_; }
  std::string DriverDescription() const;
  std::size_t TriangleCount() const { return triangles_; }

 private:
  const std::vector<SceneLight>& LightsOf(int lighting);
  void CastCamera(int camera);

  Scene scene_;
  TextureInfo texture_;
  std::unique_ptr<gl::Context> ownContext_;
  gl::Context* context_ = nullptr;
  std::unique_ptr<gl::GBufferRasterizer> gbuffer_;
  std::unique_ptr<gl::GBuffer> frame_;
  std::vector<std::optional<std::vector<SceneLight>>> lights_;
  int castCamera_ = -1;
  CoordinateRaster surface_;
  std::size_t triangles_ = 0;
  double castSeconds_ = 0.0, lastCastSeconds_ = 0.0, environmentSeconds_ = 0.0;
};

// For MakeRasterizer: throws when the build has no OpenGL (components/RasterizerOpenGL skipped).
std::unique_ptr<Rasterizer> MakeOpenGlRasterizer(const Scene& scene, TextureInfo texture);

}  // namespace btf::preview
