// Scenes: silhouettes and frames of the analytic objects against closed-form geometry, the cosine
// handling of measured data (plane against the Synthesizer), environment lights converging to the
// analytic irradiance, and that a scene builds only the work it calls for.
#include "preview/data_samplers.h"
#include "preview/debug_sampler.h"
#include "preview/environment.h"
#include "preview/renderer.h"
#include "preview/scene_geometry.h"
#include "preview/scene_rasterizer.h"
#include "support/temp_dir.h"
#include "synth/directions.h"
#include "test_data.h"

#include "btfcut/errors.h"
#include "btfcut/image/image_file.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace btf::preview {
namespace {

using synth::Radians;

Scene OneLight(ObjectType type, Camera camera, int size, geometry::Spherical light) {
  Scene s;
  s.width = s.height = size;
  s.cameras = {camera};
  s.object.type = type;
  s.lightings = {{"one", {{light, 1.0, {1, 1, 1}}}, std::nullopt}};
  return s;
}

TEST(SceneGeometry, SphereSilhouetteAndFramesMatchGeometry) {
  Camera cam;
  cam.position = {0.3, -4.0, 1.1};
  cam.target = {0, 0, 0};
  cam.fovDeg = 35;
  const int size = 96;
  Scene scene = OneLight(ObjectType::kSphere, cam, size, {0, 0});
  SceneRasterizer r(scene, {64, 64});
  const LightPass pass = r.Pass(0, 0);
  int inside = 0;
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const Ray ray = CameraRay(cam, size, size, col, row);
      // Distance of the ray's line from the centre decides, independently of Intersect().
      const double along = -glm::dot(ray.origin, ray.direction);
      const double distance = glm::length(ray.origin + along * ray.direction);
      const std::size_t p = static_cast<std::size_t>(row) * size + col;
      if (std::abs(distance - 1.0) < 1e-9) continue;
      ASSERT_EQ(pass.raster.valid[p] != 0, distance < 1.0) << row << " " << col;
      if (!pass.raster.valid[p]) continue;
      ++inside;
      const BtfCoordinate& c = pass.raster.coords[p];
      const glm::dvec3 hit = ray.origin + (along - std::sqrt(1 - distance * distance)) * ray.direction;
      EXPECT_NEAR(glm::length(glm::dvec3(c.normal) - hit), 0.0, 1e-5);  // normal = position on a unit sphere
      EXPECT_NEAR(c.view.z, glm::dot(-ray.direction, hit), 1e-5);       // cos of the view angle
      EXPECT_NEAR(c.light.z, hit.z, 1e-5);                              // light along +z
      EXPECT_GT(c.view.z, 0.0f);
    }
  }
  // Projected area of the sphere: pi (r / (d tan(fov/2)))^2 of the image, roughly.
  const double d = glm::length(cam.position), halfAngle = std::asin(1.0 / d);
  const double expected =
      geometry::kPi * std::pow(std::tan(halfAngle) / std::tan(Radians(cam.fovDeg / 2)), 2) / 4 * size * size;
  EXPECT_NEAR(inside, expected, 0.03 * expected);
}

TEST(SceneGeometry, FramesAreRightHandedAndCylinderIsMaskedAtItsEnds) {
  Camera cam;
  cam.position = {0, -5, 2.5};
  cam.fovDeg = 45;
  Scene scene = OneLight(ObjectType::kCylinder, cam, 64, {0, 0});
  scene.object.radius = 0.7;
  scene.object.height = 1.5;
  const std::size_t n = 64 * 64;
  SceneRasterizer r(scene, {32, 32});
  const LightPass pass = r.Pass(0, 0);
  int valid = 0;
  for (int row = 0; row < 64; ++row) {
    for (int col = 0; col < 64; ++col) {
      const std::size_t p = static_cast<std::size_t>(row) * 64 + col;
      const Ray ray = CameraRay(cam, 64, 64, col, row);
      const auto hit = Intersect(scene.object, ray);
      ASSERT_EQ(hit.has_value(), pass.raster.valid[p] != 0);
      if (!hit) continue;
      ++valid;
      EXPECT_LE(std::abs(hit->position.z), 0.75 + 1e-9);
      EXPECT_NEAR(std::hypot(hit->position.x, hit->position.y), 0.7, 1e-9);
      EXPECT_NEAR(glm::length(glm::cross(hit->tangent, hit->bitangent) - hit->normal), 0.0, 1e-9);
      EXPECT_LT(glm::dot(ray.direction, hit->normal), 0.0);  // front side only
    }
  }
  EXPECT_GT(valid, static_cast<int>(n / 20));  // the cylinder covers about a tenth of the view
  // Tilted plane: the normal turns about +x, the frame stays right-handed.
  Object plane;
  plane.tiltDeg = 30;
  const auto h = Intersect(plane, {{0, -0.3, 3}, {0, 0, -1}});
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->normal.y, -0.5, 1e-12);
  EXPECT_NEAR(glm::length(glm::cross(h->tangent, h->bitangent) - h->normal), 0.0, 1e-12);
}

// The plane seen straight from above: every pixel looks along the normal (the nearest measured
// view is 0/0), so the image must be the texel values at the light's direction times the light's
// irradiance, with no extra cosine (the data include it), faded above the last measured ring and
// black below the horizon.
TEST(CosineHandling, PlaneReproducesTheMeasuredTexelsWithoutASecondCosine) {
  btf::test::TempDir dir;
  synth::Material m = synth::DefaultMaterial(8, 8, 3);
  m.albedo.pattern = synth::Pattern::kNoise;
  m.albedo.colorA = {0.2f, 0.6f, 0.9f};
  m.albedo.colorB = {0.8f, 0.3f, 0.1f};
  m.views = synth::MakeDirections({{0, 1, 0}, {45, 4, 0}});
  m.lights = synth::MakeDirections({{0, 1, 0}, {45, 4, 0}, {75, 4, 0}});
  const std::string path = dir.File("m.tempBTF");
  test::WriteSynthTempBtf(m, path);
  const synth::Renderer truth(m);
  Camera cam;
  cam.position = {0, 0, 40};
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.fovDeg = 2.0;  // sees about 1.4 x 1.4 of the 2 x 2 plane, views within 1.5 deg of the normal
  TempBtfSamplerOptions o;
  o.file = path;
  TempBtfSampler sampler(o);
  struct Case {
    geometry::Spherical light;
    int measuredLight;  // index into m.lights of the sample the image must show
    double factor;      // what multiplies it
  };
  const double fade = std::cos(Radians(85)) / std::cos(Radians(75));
  const Case cases[] = {{{0, 0}, 0, 1.0},
                        {{Radians(45), Radians(90)}, 2, 1.0},
                        {{Radians(85), Radians(0)}, 5, fade},
                        {{Radians(100), 0}, 0, 0.0}};
  for (const Case& c : cases) {
    Scene scene = OneLight(ObjectType::kPlane, cam, 32, c.light);
    scene.lightings[0].directional[0].irradiance = 2.0;
    SceneRasterizer r(scene, sampler.Info().texture);
    const RenderResult result = Render(r, sampler, {});
    const std::vector<float> texels = truth.Render(m.views[0], m.lights[static_cast<std::size_t>(c.measuredLight)]);
    const LightPass pass = r.Pass(0, 0);
    for (std::size_t p = 0; p < pass.raster.PixelCount(); ++p) {
      ASSERT_TRUE(pass.raster.valid[p]);
      const std::size_t texel = static_cast<std::size_t>(std::floor(pass.raster.coords[p].y)) * 8 +
                                static_cast<std::size_t>(std::floor(pass.raster.coords[p].x));
      for (int ch = 0; ch < 3; ++ch) {
        const double expected = 2.0 * c.factor * static_cast<double>(texels[texel * 3 + static_cast<std::size_t>(ch)]);
        ASSERT_NEAR(result.subImages[0].pixels[p * 3 + static_cast<std::size_t>(ch)], expected, 1e-5 * (1 + expected))
            << "light elevation " << c.light.elevation << " pixel " << p;
      }
    }
    if (c.factor == 0.0) {
      EXPECT_EQ(result.stats.evaluations, 0u);
    } else if (c.factor != 1.0) {
      EXPECT_EQ(result.stats.faded, result.stats.evaluations);
    }
  }
  // Measured at 45 deg, the value is already about cos 45 of the one at normal incidence.
  const double ratio = truth.Render(m.views[0], m.lights[2])[0] / truth.Render(m.views[0], m.lights[0])[0];
  EXPECT_NEAR(ratio, std::cos(Radians(45)), 1e-3);
}

TEST(CosineHandling, ExcludedForeshorteningMultipliesByTheCosine) {
  SamplerInfo info;
  info.foreshortening = Foreshortening::kExcluded;
  EXPECT_NEAR(LightFactor(info, {0, 0.6f, 0.8f}), 0.8f, 1e-7);
  info.foreshortening = Foreshortening::kIncluded;
  info.fadeAboveElevation = Radians(75);
  EXPECT_EQ(LightFactor(info, {0, 0.6f, 0.8f}), 1.0f);
  EXPECT_EQ(LightFactor(info, {0, 1.0f, -0.01f}), 0.0f);
}

// A constant environment L = 1 over a white Lambertian (BTF = cos / pi, foreshortening included):
// the radiance leaving every surface point is the integral of cos / pi over the hemisphere = 1.
TEST(Environment, HaltonLightsConvergeToTheAnalyticIrradiance) {
  const EnvironmentMap constant = GenerateEnvironment("constant", 8, 4, 1.0);
  std::vector<double> errors;
  for (int count : {16, 256, 4096}) {
    const auto lights = HaltonLights(constant, count, 0.0);
    double worst = 0.0;
    for (const glm::dvec3 normal :
         {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(1, 2, -0.5)), glm::dvec3(0, -1, 0)}) {
      double sum = 0.0;
      for (const auto& l : lights)
        sum += static_cast<double>(l.radiance[0]) * std::max(0.0, glm::dot(l.direction, normal)) / geometry::kPi;
      worst = std::max(worst, std::abs(sum - 1.0));
    }
    errors.push_back(worst);
  }
  EXPECT_LT(errors[2], 0.01);
  EXPECT_LT(errors[2], errors[0]);
  // Through the whole renderer: a sphere under the constant environment is 1 everywhere.
  Camera cam;
  cam.position = {0, -4, 0.5};
  Scene scene;
  scene.width = scene.height = 24;
  scene.cameras = {cam};
  scene.object.type = ObjectType::kSphere;
  EnvironmentLight env;
  env.generate = "constant";
  env.lights = 2048;
  scene.lightings = {{"env", {}, env}};
  SceneRasterizer r(scene, {16, 16});
  DebugSampler lambert(DebugSamplerOptions{DebugMode::kLambert, {}, 8});
  const RenderResult result = Render(r, lambert, {});
  int lit = 0;
  for (std::size_t p = 0; p < result.subImages[0].mask.size(); ++p) {
    if (!result.subImages[0].mask[p]) continue;
    ++lit;
    ASSERT_NEAR(result.subImages[0].pixels[p * 3], 1.0, 0.02) << p;
  }
  EXPECT_GT(lit, 50);
}

TEST(Environment, FileMapEqualsTheGeneratedOne) {
  btf::test::TempDir dir;
  const EnvironmentMap sky = GenerateEnvironment("sky", 32, 16, 1.0);
  image::Write(dir.File("sky.exr"), 32, 16, 3, image::PixelType::kF32, std::as_bytes(std::span(sky.rgb)));
  EnvironmentLight light;
  light.file = dir.File("sky.exr");
  const EnvironmentMap loaded = LoadEnvironment(light);
  ASSERT_EQ(loaded.rgb.size(), sky.rgb.size());
  for (std::size_t i = 0; i < sky.rgb.size(); ++i) ASSERT_EQ(loaded.rgb[i], sky.rgb[i]);
  // The zenith is blue, the ground dark, the sun bright.
  EXPECT_GT(sky.Radiance({0, 0, 1}).z, sky.Radiance({0, 0, 1}).x);
  EXPECT_LT(sky.Radiance({0, 0, -1}).x, 0.2);
  const glm::dvec3 sun = geometry::SphericalToCartesian({Radians(50), Radians(30)});
  EXPECT_GT(sky.Radiance(sun).x, 10.0);
}

TEST(SceneWork, OnlyWhatTheSceneCallsFor) {
  Camera cam;
  EnvironmentLight missing;
  missing.file = "/nonexistent/never-read.exr";
  Scene scene = OneLight(ObjectType::kPlane, cam, 16, {Radians(30), 0});
  scene.lightings.push_back({"env", {}, missing});
  SceneRasterizer r(scene, {16, 16});
  EXPECT_EQ(r.SubImageCount(), 2);
  EXPECT_EQ(r.PassCount(0), 1);
  EXPECT_EQ(r.Effects().directionalLights, 1);
  EXPECT_TRUE(r.Effects().environmentMap);
  // The directional sub-image renders without touching the environment (whose file is missing).
  EXPECT_NO_THROW(r.Pass(0, 0));
  EXPECT_EQ(r.EnvironmentSeconds(), 0.0);
  EXPECT_THROW(r.Pass(1, 0), Error);
  // And a directional-only scene reports no environment at all.
  SceneRasterizer plain(OneLight(ObjectType::kSphere, cam, 16, {0, 0}), {16, 16});
  EXPECT_FALSE(plain.Effects().environmentMap);
  EXPECT_EQ(plain.Effects().environmentLights, 0);
}

TEST(Environment, HaltonSequence) {
  EXPECT_DOUBLE_EQ(Halton(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(Halton(3, 2), 0.75);
  EXPECT_DOUBLE_EQ(Halton(5, 3), 2.0 / 3 + 1.0 / 9);
}

}  // namespace
}  // namespace btf::preview
