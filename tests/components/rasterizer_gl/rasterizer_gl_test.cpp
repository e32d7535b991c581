// The OpenGL rasterizer against the Previewer's analytic ray caster for the same scene and camera:
// mask agreement away from silhouettes, per-pixel view/light direction and texture-position error.
#include "preview/opengl_rasterizer.h"
#include "preview/previewer.h"
#include "preview/scene_rasterizer.h"
#include "rasterizer_gl/gl_context.h"
#include "rasterizer_gl/mesh.h"
#include "support/temp_dir.h"

#include "btfcut/errors.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>

namespace btf::preview {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct Agreement {
  int interior = 0;      // pixels with the same mask as all 8 neighbours in the analytic image
  int maskMismatch = 0;  // of those, where the two rasterizers disagree
  int silhouette = 0;    // the rest, not compared
  double maxViewDeg = 0, meanViewDeg = 0;
  double maxLightDeg = 0;
  double maxTexel = 0, meanTexel = 0;  // |texture position| difference in texels
};

double AngleDeg(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kDeg;
}

// Texel distance modulo whole tiles' worth of repetition is not wanted: the mapping is the same,
// so the positions must agree directly (seams excepted, where u jumps from 1 to 0).
Agreement Compare(const LightPass& reference, const LightPass& test, int tileTexelsU) {
  const CoordinateRaster& a = reference.raster;
  const CoordinateRaster& b = test.raster;
  Agreement r;
  int compared = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * a.width + x;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= a.width || ny >= a.height) continue;
          if (a.valid[static_cast<std::size_t>(ny) * a.width + nx] != a.valid[p]) edge = true;
        }
      if (edge) {
        ++r.silhouette;
        continue;
      }
      ++r.interior;
      if (a.valid[p] != b.valid[p]) {
        ++r.maskMismatch;
        continue;
      }
      if (!a.valid[p]) continue;
      const BtfCoordinate &ca = a.coords[p], &cb = b.coords[p];
      const double view = AngleDeg(ca.view, cb.view);
      r.maxViewDeg = std::max(r.maxViewDeg, view);
      r.meanViewDeg += view;
      r.maxLightDeg = std::max(r.maxLightDeg, AngleDeg(ca.light, cb.light));
      double du = std::abs(ca.x - cb.x);
      if (tileTexelsU > 0) du = std::min(du, std::abs(du - tileTexelsU));  // the u = 0/1 seam
      const double texel = std::hypot(du, static_cast<double>(ca.y - cb.y));
      r.maxTexel = std::max(r.maxTexel, texel);
      r.meanTexel += texel;
      ++compared;
    }
  }
  if (compared > 0) {
    r.meanViewDeg /= compared;
    r.meanTexel /= compared;
  }
  return r;
}

Scene BaseScene(ObjectType type) {
  Scene s;
  s.width = s.height = 160;
  s.cameras.push_back({"front", {0.3, -3.2, 1.4}, {0, 0, 0}, {0, 0, 1}, 40.0});
  s.object.type = type;
  s.mapping.tilesU = 2;
  s.mapping.tilesV = 1;
  Lighting l;
  l.label = "two";
  l.directional.push_back({{0.7, 4.0}, 1.0, {1, 1, 1}});
  l.directional.push_back({{1.2, 5.5}, 0.5, {1, 1, 1}});
  s.lightings.push_back(l);
  return s;
}

void Report(const char* name, const Agreement& r) {
  std::printf(
      "%s: %d interior pixels, %d mask mismatches, %d silhouette; view error max %.4f mean %.5f deg; "
      "light error max %.4f deg; texel error max %.4f mean %.5f\n",
      name, r.interior, r.maskMismatch, r.silhouette, r.maxViewDeg, r.meanViewDeg, r.maxLightDeg, r.maxTexel,
      r.meanTexel);
}

constexpr TextureInfo kTexture{64, 64};

Agreement RunBoth(const Scene& scene, int pass = 0) {
  SceneRasterizer analytic(scene, kTexture);
  OpenGlRasterizer opengl(scene, kTexture);
  EXPECT_EQ(opengl.SubImageCount(), analytic.SubImageCount());
  EXPECT_EQ(opengl.PassCount(0), analytic.PassCount(0));
  return Compare(analytic.Pass(0, pass), opengl.Pass(0, pass), static_cast<int>(scene.mapping.tilesU * kTexture.width));
}

// A plane is exact in GL (affine (u, v), one flat frame): only float rounding differs.
TEST(RasterizerGl, PlaneMatchesTheRayCaster) {
  for (const double tilt : {0.0, 30.0}) {
    Scene s = BaseScene(ObjectType::kPlane);
    s.object.size = 2.0;
    s.object.tiltDeg = tilt;
    const Agreement r = RunBoth(s, 1);
    Report(tilt == 0 ? "plane" : "tilted plane", r);
    EXPECT_GT(r.interior, 5000);
    EXPECT_EQ(r.maskMismatch, 0);
    EXPECT_LT(r.maxViewDeg, 0.01);
    EXPECT_LT(r.maxLightDeg, 0.01);
    EXPECT_LT(r.maxTexel, 0.002);
  }
}

// A tessellated sphere: facets sit inside the true sphere by r (1 - cos(pi / segments)), so a
// pixel sees a slightly different point; 256 segments keep that far below a texel and a degree.
TEST(RasterizerGl, SphereMatchesTheRayCasterWithinTessellationError) {
  Scene s = BaseScene(ObjectType::kSphere);
  s.object.segments = 256;
  const Agreement r = RunBoth(s);
  Report("sphere", r);
  EXPECT_GT(r.interior, 5000);
  EXPECT_LE(r.maskMismatch, r.interior / 1000);
  EXPECT_LT(r.maxViewDeg, 0.5);
  EXPECT_LT(r.meanViewDeg, 0.03);
  EXPECT_LT(r.maxLightDeg, 0.3);
  EXPECT_LT(r.maxTexel, 0.2);
  EXPECT_LT(r.meanTexel, 0.01);
}

TEST(RasterizerGl, CylinderMatchesTheRayCasterAndHidesItsInside) {
  Scene s = BaseScene(ObjectType::kCylinder);
  s.object.radius = 0.8;
  s.object.height = 1.6;
  s.cameras[0].position = {0.2, -3.0, 2.2};  // looking in through the top opening
  const Agreement r = RunBoth(s);
  Report("cylinder", r);
  EXPECT_GT(r.interior, 4000);
  EXPECT_LE(r.maskMismatch, r.interior / 1000);
  EXPECT_LT(r.maxViewDeg, 0.1);
  EXPECT_LT(r.maxTexel, 0.05);
}

// The same sphere read from an OBJ file (tangents from (u, v), not analytic) through the config.
TEST(RasterizerGl, ObjMeshThroughTheConfigMatchesTheSphere) {
  btf::test::TempDir dir;
  {
    std::ofstream out(dir.File("sphere.obj"));
    out << gl::FormatObj(gl::MakeSphere(1.0, 256));
  }
  Scene s = BaseScene(ObjectType::kMesh);
  s.object.file = dir.File("sphere.obj");
  Scene reference = BaseScene(ObjectType::kSphere);
  SceneRasterizer analytic(reference, kTexture);
  const std::unique_ptr<Rasterizer> opengl = MakeRasterizer(OpenGlSceneConfig{s}, kTexture);
  EXPECT_EQ(opengl->Name(), "opengl");
  EXPECT_EQ(opengl->Effects().geometry, "mesh");
  const Agreement r = Compare(analytic.Pass(0, 0), opengl->Pass(0, 0), 2 * kTexture.width);
  Report("obj sphere", r);
  EXPECT_LE(r.maskMismatch, r.interior / 1000);
  EXPECT_LT(r.meanViewDeg, 0.03);
  EXPECT_LT(r.maxTexel, 0.2);
  EXPECT_THROW(SceneRasterizer(s, kTexture), Error);  // the ray caster has no meshes
}

// A moved camera redraws; an unchanged one is served from the last G-buffer.
TEST(RasterizerGl, CameraChangesRedraw) {
  Scene s = BaseScene(ObjectType::kSphere);
  OpenGlRasterizer opengl(s, kTexture);
  const LightPass first = opengl.Pass(0, 0);
  const double cast = opengl.CastSeconds();
  opengl.Pass(0, 1);
  EXPECT_EQ(opengl.CastSeconds(), cast);
  Camera moved = s.cameras[0];
  moved.position = {3.2, 0.3, 1.4};
  opengl.SetCamera(0, moved);
  s.cameras[0] = moved;
  SceneRasterizer analytic(s, kTexture);
  const Agreement r = Compare(analytic.Pass(0, 0), opengl.Pass(0, 0), 2 * kTexture.width);
  EXPECT_GT(opengl.CastSeconds(), cast);
  EXPECT_LT(r.meanViewDeg, 0.1);
  std::printf("driver: %s\n", opengl.DriverDescription().c_str());
}

}  // namespace
}  // namespace btf::preview
