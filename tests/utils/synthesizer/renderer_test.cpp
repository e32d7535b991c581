// Physics of the ground truth: Lambert energy, GGX normalisation, effects that are off change
// nothing, shadows darken grazing light, anisotropy shows under rotation, HDR range is reached.
#include "synth/renderer.h"
#include "synth/specular.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace btf::synth {
namespace {

using test::Deg;
using test::Tiny;

double Mean(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += static_cast<double>(x);
  return s / static_cast<double>(v.size());
}

Material Rough(std::uint32_t seed = 4) {
  Material m = Tiny(16);
  m.seed = seed;
  m.albedo.pattern = Pattern::kNoise;
  m.albedo.colorB.assign(3, 0.2f);
  m.heightField.enabled = true;
  m.heightField.amplitude = 2.0;
  m.heightField.scale = 6.0;
  return m;
}

// Lambert: L = albedo / pi * I * cos(light elevation), I = intensity * 2^exposure, for any view.
// Float arithmetic only: tolerance 1e-6 relative.
TEST(Renderer, DiffuseWhiteMatchesLambert) {
  Material m = Tiny();
  m.output.intensity = 2.0;
  m.output.exposure = 1.0;  // I = 4
  const Renderer r(m);
  for (const Direction light : {Deg(0, 0), Deg(60, 123)}) {
    const std::vector<float> image = r.Render(Deg(30, 40), light);
    const double expected = 0.8 / std::numbers::pi * 4.0 * std::cos(light.elevation);
    for (float v : image) EXPECT_NEAR(v, expected, 1e-6 * expected);
  }
  for (float v : RenderImage(m, Deg(0, 0), Deg(90, 0))) EXPECT_LT(v, 1e-12f);  // grazing: no light (cos 90 deg)
}

// GGX is normalised: the projected area of the microfacets is the macro surface, the integral of
// D(h) cos(h) over the hemisphere is 1 (anisotropic too; midpoint rule, 0.2 % tolerance).
TEST(Renderer, GgxDistributionIsNormalised) {
  const int nt = 4000, np = 400;
  double sum = 0.0;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * std::numbers::pi / 2 / nt;
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * std::numbers::pi / np;
      const glm::dvec3 h(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      sum += GgxDistribution(h, 0.1, 0.4) * h.z * std::sin(theta) * (std::numbers::pi / 2 / nt) *
             (2 * std::numbers::pi / np);
    }
  }
  EXPECT_NEAR(sum, 1.0, 2e-3);
}

// Directional albedo of a white GGX lobe (alpha 0.1, no Fresnel) viewed along the normal: the
// integral of the rendered BRDF * cos over the light hemisphere. Single scattering loses the
// microfacets whose reflection points below the horizon, about 1.2 % here (independent quadrature
// of the same formulas: 0.9883); it must never exceed 1. Midpoint rule, 400 x 64 cells.
TEST(Renderer, GgxDirectionalAlbedoIsBelowOneAndClose) {
  Material m = Tiny(1);
  m.albedo.colorA.assign(3, 0.0f);
  m.albedo.colorB = m.albedo.colorA;
  m.specular.push_back({.model = LobeModel::kGgx, .color = {1, 1, 1}, .alphaX = 0.1, .alphaY = 0.1, .fresnel = false});
  const Renderer r(m);
  const int nt = 400, np = 64;
  double sum = 0.0;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * std::numbers::pi / 2 / nt;
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * std::numbers::pi / np;
      const double dOmega = std::sin(theta) * (std::numbers::pi / 2 / nt) * (2 * std::numbers::pi / np);
      sum += static_cast<double>(r.Render({0.0, 0.0}, {theta, phi})[0]) * dOmega;
    }
  }
  EXPECT_LT(sum, 1.0);
  EXPECT_NEAR(sum, 0.9883, 0.003);
}

TEST(Renderer, SameMaterialSameImageOtherSeedOtherImage) {
  Material m = Rough();
  m.specular.push_back({.color = {0.04f, 0.04f, 0.04f}});
  m.subsurface.enabled = true;
  m.heightField.masking = true;
  const std::vector<float> a = Renderer(m).Render(Deg(45, 20), Deg(60, 200));
  EXPECT_EQ(a, Renderer(m).Render(Deg(45, 20), Deg(60, 200)));
  m.seed = 5;
  EXPECT_NE(a, Renderer(m).Render(Deg(45, 20), Deg(60, 200)));
}

// Switched-off effects leave the flat result bit for bit, whatever their other parameters say.
TEST(Renderer, DisabledEffectsChangeNothing) {
  const Material flat = Tiny();
  Material off = flat;
  off.heightField = {.enabled = false, .amplitude = 5.0, .masking = true};
  off.subsurface = {.enabled = false, .radius = 3.0, .fraction = 1.0};
  EXPECT_EQ(Renderer(flat).Render(Deg(60, 10), Deg(75, 100)), Renderer(off).Render(Deg(60, 10), Deg(75, 100)));
  // Subsurface on a flat surface blurs a constant irradiance: no change either.
  off.subsurface.enabled = true;
  EXPECT_EQ(Renderer(flat).Render(Deg(60, 10), Deg(75, 100)), Renderer(off).Render(Deg(60, 10), Deg(75, 100)));
}

// Shadows only darken, never brighten; along the normal nothing can cast one; grazing light is
// shadowed more than steep light.
TEST(Renderer, ShadowsDarkenOnlyAndGrowTowardsGrazing) {
  Material lit = Rough();
  lit.heightField.shadows = false;
  Material shadowed = Rough();
  const Renderer a(lit), b(shadowed);
  EXPECT_EQ(a.Render(Deg(30, 0), Deg(0, 0)), b.Render(Deg(30, 0), Deg(0, 0)));
  const auto shadowedFraction = [&](double elevation) {
    const std::vector<float> on = b.Render(Deg(0, 0), Deg(elevation, 30));
    const std::vector<float> offImage = a.Render(Deg(0, 0), Deg(elevation, 30));
    int darker = 0;
    for (std::size_t k = 0; k < on.size(); ++k) {
      EXPECT_LE(on[k], offImage[k] + 1e-6f);
      if (on[k] < 0.99f * offImage[k]) ++darker;
    }
    return darker / static_cast<double>(on.size());
  };
  const double steep = shadowedFraction(15), grazing = shadowedFraction(75);
  // This seed gives 0 % at 15 deg and 12 % at 75 deg (deterministic); the bounds leave margin.
  EXPECT_GT(grazing, 0.05);
  EXPECT_GT(grazing, steep + 0.05);
  const LightState light = b.PrepareLight(Deg(75, 30));
  EXPECT_GT(std::count(light.shadow.begin(), light.shadow.end(), 0.0f), 0);
}

// Parallax and masking move lookups only for oblique views; masking differs from the offset form
// only where the view is oblique enough for occlusion.
TEST(Renderer, ParallaxAndMaskingActOnlyForObliqueViews) {
  Material none = Rough();
  none.heightField.parallax = false;
  Material offset = Rough();
  Material exact = Rough();
  exact.heightField.masking = true;
  const Renderer rn(none), ro(offset), rx(exact);
  EXPECT_EQ(rn.Render(Deg(0, 0), Deg(30, 0)), ro.Render(Deg(0, 0), Deg(30, 0)));
  EXPECT_EQ(ro.Render(Deg(0, 0), Deg(30, 0)), rx.Render(Deg(0, 0), Deg(30, 0)));
  EXPECT_NE(rn.Render(Deg(60, 0), Deg(30, 0)), ro.Render(Deg(60, 0), Deg(30, 0)));
  EXPECT_NE(ro.Render(Deg(75, 0), Deg(30, 0)), rx.Render(Deg(75, 0), Deg(30, 0)));
}

// Rotating view and light together about the normal leaves an isotropic flat material unchanged
// and changes an anisotropic one (alphaX != alphaY) at an off-specular configuration.
TEST(Renderer, AnisotropyShowsUnderRotation) {
  const auto rotated = [](const SpecularLobe& lobe) {
    Material m = Tiny(2);
    m.specular.push_back(lobe);
    const Renderer r(m);
    // Half vector tilted mostly along y: cheap for alphaY = 0.5, expensive once rotated onto x.
    const double a = r.Render(Deg(45, 0), Deg(45, 210))[0];
    const double b = r.Render(Deg(45, 90), Deg(45, 300))[0];
    return std::abs(a - b) / std::max(a, b);
  };
  EXPECT_LT(rotated({.color = {1, 1, 1}, .alphaX = 0.2, .alphaY = 0.2}), 1e-5);
  EXPECT_GT(rotated({.color = {1, 1, 1}, .alphaX = 0.1, .alphaY = 0.5}), 0.2);
  EXPECT_GT(rotated({.model = LobeModel::kLafortune, .color = {1, 1, 1}, .cx = -1.0, .cy = -0.3, .exponent = 10}), 0.2);
  EXPECT_LT(rotated({.model = LobeModel::kLafortune, .color = {1, 1, 1}, .cx = -1.0, .cy = -1.0, .exponent = 10}),
            1e-5);
}

// Light bleeding smooths the shadowed irradiance: less spatial variance, same mean within 2 %.
TEST(Renderer, SubsurfaceBlursIrradiance) {
  Material sharp = Rough();
  sharp.albedo.pattern = Pattern::kConstant;
  sharp.albedo.colorB = sharp.albedo.colorA;
  Material bled = sharp;
  bled.subsurface = {.enabled = true, .radius = 2.0, .fraction = 1.0};
  const std::vector<float> a = Renderer(sharp).Render(Deg(0, 0), Deg(70, 45));
  const std::vector<float> b = Renderer(bled).Render(Deg(0, 0), Deg(70, 45));
  const auto variance = [](const std::vector<float>& v) {
    const double mean = Mean(v);
    double s = 0;
    for (float x : v) s += (static_cast<double>(x) - mean) * (static_cast<double>(x) - mean);
    return s / static_cast<double>(v.size());
  };
  EXPECT_LT(variance(b), 0.5 * variance(a));
  EXPECT_NEAR(Mean(b), Mean(a), 0.02 * Mean(a));
}

// An HDR material (sharp lobe, dark base, intensity 4) spans at least 1e-3 .. 1e3 over a few views.
TEST(Renderer, HdrRangeIsReached) {
  Material m = Tiny(16);
  m.albedo.pattern = Pattern::kNoise;
  m.albedo.colorA.assign(3, 0.6f);
  m.albedo.colorB.assign(3, 0.002f);
  m.heightField = {.enabled = true, .amplitude = 1.0};
  m.specular.push_back({.color = {0.95f, 0.95f, 0.95f}, .alphaX = 0.01, .alphaY = 0.01});
  m.output.intensity = 4.0;
  const Renderer r(m);
  float lo = 1e30f, hi = 0.0f;
  for (const Direction view : MakeDirections({{0, 1, 0}, {45, 4, 0}}))
    for (const Direction light : MakeDirections(Ubo81Rings()))
      for (float v : r.Render(view, light)) {
        hi = std::max(hi, v);
        if (v > 0) lo = std::min(lo, v);
      }
  EXPECT_GT(hi, 1e3f);
  EXPECT_LT(lo, 1e-3f);
}

}  // namespace
}  // namespace btf::synth
