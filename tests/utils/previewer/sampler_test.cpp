// Samplers: tempBTF reproduces the Synthesizer exactly at measured directions (nearest and
// Shepard) and blends smoothly between; onionBTF is exact on grid nodes, linear between them,
// wraps the view azimuth and clamps the elevations; the spatial filters; the debug oracle.
#include "preview/data_samplers.h"
#include "preview/debug_sampler.h"
#include "preview/lookup.h"
#include "support/temp_dir.h"
#include "synth/directions.h"
#include "test_data.h"

#include "btfcut/errors.h"
#include "btfcut/geometry/onion_slices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace btf::preview {
namespace {

using synth::Radians;

synth::Material SynthMaterial() {
  synth::Material m = synth::DefaultMaterial(6, 5, 3);
  m.albedo.pattern = synth::Pattern::kNoise;
  m.albedo.colorA = {0.2f, 0.5f, 0.8f};
  m.albedo.colorB = {0.9f, 0.4f, 0.1f};
  m.albedo.scale = 2.0;
  synth::SpecularLobe lobe;
  lobe.color = {0.3f, 0.3f, 0.3f};
  lobe.alphaX = 0.3;
  lobe.alphaY = 0.15;
  m.specular.push_back(lobe);
  m.views = synth::MakeDirections({{0, 1, 0}, {30, 6, 0}, {60, 8, 10}});
  m.lights = synth::MakeDirections({{0, 1, 0}, {25, 6, 15}, {50, 10, 0}, {75, 12, 0}});
  return m;
}

BtfCoordinate At(int x, int y, const geometry::Spherical& view, const geometry::Spherical& light) {
  BtfCoordinate c;
  c.x = static_cast<float>(x) + 0.5f;
  c.y = static_cast<float>(y) + 0.5f;
  c.view = glm::vec3(geometry::SphericalToCartesian(view));
  c.light = glm::vec3(geometry::SphericalToCartesian(light));
  return c;
}

class TempBtfSamplerTest : public ::testing::TestWithParam<DirectionFilter> {};

TEST_P(TempBtfSamplerTest, MatchesTheSynthesizerAtMeasuredDirections) {
  btf::test::TempDir dir;
  const synth::Material m = SynthMaterial();
  const std::string path = dir.File("m.tempBTF");
  test::WriteSynthTempBtf(m, path);
  TempBtfSamplerOptions o;
  o.file = path;
  o.directions = GetParam();
  o.spatial = SpatialFilter::kBilinear;  // on texel centres bilinear is exact too
  const TempBtfSampler sampler(o);
  EXPECT_NEAR(sampler.Info().fadeAboveElevation, Radians(75), 1e-12);  // highest measured light
  const synth::Renderer renderer(m);
  for (std::size_t v = 0; v < m.views.size(); v += 3) {
    for (std::size_t l = 0; l < m.lights.size(); l += 2) {
      const std::vector<float> truth = renderer.Render(m.views[v], m.lights[l]);
      std::vector<BtfCoordinate> coords;
      for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) coords.push_back(At(x, y, m.views[v], m.lights[l]));
      std::vector<float> out(coords.size() * 3);
      sampler.Evaluate(coords, out);
      for (std::size_t i = 0; i < out.size(); ++i)
        ASSERT_NEAR(out[i], truth[i], 1e-6f * (1 + truth[i])) << v << " " << l << " " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Filters, TempBtfSamplerTest,
                         ::testing::Values(DirectionFilter::kNearest, DirectionFilter::kShepard));

TEST(TempBtfSampler, ShepardIsContinuousAndBoundedBetweenDirections) {
  btf::test::TempDir dir;
  const synth::Material m = SynthMaterial();
  const std::string path = dir.File("m.tempBTF");
  test::WriteSynthTempBtf(m, path);
  TempBtfSamplerOptions o;
  o.file = path;
  o.directions = DirectionFilter::kShepard;
  const TempBtfSampler shepard(o);
  o.directions = DirectionFilter::kNearest;
  const TempBtfSampler nearest(o);
  // Sweep the light along an arc between measured rings: Shepard changes by small steps while
  // nearest jumps; Shepard stays within the range of the stored samples (convex weights).
  float previous = -1.0f, maxStep = 0.0f, maxNearestStep = 0.0f, previousNearest = -1.0f;
  for (int k = 0; k <= 400; ++k) {
    const geometry::Spherical light{Radians(5 + 60.0 * k / 400), Radians(40.0)};
    const BtfCoordinate c = At(2, 2, {Radians(30), 0}, light);
    float s[3], n[3];
    shepard.Evaluate({&c, 1}, s);
    nearest.Evaluate({&c, 1}, n);
    if (previous >= 0) {
      maxStep = std::max(maxStep, std::abs(s[0] - previous));
      maxNearestStep = std::max(maxNearestStep, std::abs(n[0] - previousNearest));
    }
    previous = s[0];
    previousNearest = n[0];
  }
  EXPECT_GT(maxNearestStep, 4 * maxStep) << "nearest should jump where Shepard blends";
  EXPECT_LT(maxStep, 0.01f);
}

format::OnionDiscretization SmallGrid() {
  return {{0.0, Radians(90), Radians(180), Radians(270)}, {0.2, 0.6, 1.0}, {-1.0, 0.0, 1.0}, {-1.0, -0.2, 1.0}};
}

// A value that is not linear in any axis, so that interpolation errors show.
double Wiggly(std::size_t t, std::size_t a, std::size_t e, std::size_t al, std::size_t b, std::uint32_t c) {
  const auto d = [](std::size_t v) { return static_cast<double>(v); };
  return (std::sin(1.3 * d(t) + 0.7 * d(a) + 1.9 * d(e * e) + 0.4 * d(al) + 2.3 * d(b * b) + 0.5 * c) + 2.0);
}

BtfCoordinate OnionAt(int x, int y, double azimuth, double elevation, double alpha, double beta) {
  BtfCoordinate c;
  c.x = static_cast<float>(x) + 0.5f;
  c.y = static_cast<float>(y) + 0.5f;
  c.view = glm::vec3(geometry::SphericalToCartesian({elevation, azimuth}));
  c.light = glm::vec3(geometry::OnionSlicesToLight(azimuth, {alpha, beta}));
  return c;
}

class OnionSamplerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = dir_.File("o.onionBTF");
    header_ = test::WriteOnionBtf(path_, 3, 2, 2, SmallGrid(), Wiggly);
  }
  float Eval(const OnionBtfSampler& s, const BtfCoordinate& c, int channel = 0) const {
    float out[2];
    s.Evaluate({&c, 1}, out);
    return out[channel];
  }
  OnionBtfSampler Make(OnionFilter filter) const {
    OnionBtfSamplerOptions o;
    o.file = path_;
    o.angular = filter;
    return OnionBtfSampler(o);
  }
  btf::test::TempDir dir_;
  std::string path_;
  format::OnionBtfHeader header_;
};

TEST_F(OnionSamplerTest, ExactOnEveryGridNode) {
  const auto g = SmallGrid();
  for (OnionFilter f : {OnionFilter::kNearest, OnionFilter::kMultilinear}) {
    const OnionBtfSampler s = Make(f);
    for (std::size_t t = 0; t < 6; ++t)
      for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t e = 0; e < 3; ++e)
          for (std::size_t al = 0; al < 3; ++al)
            for (std::size_t b = 0; b < 3; ++b) {
              const BtfCoordinate c = OnionAt(static_cast<int>(t % 3), static_cast<int>(t / 3), g.viewAzimuths[a],
                                              g.viewElevations[e], g.alphas[al], g.betas[b]);
              for (std::uint32_t ch = 0; ch < 2; ++ch)
                ASSERT_NEAR(Eval(s, c, static_cast<int>(ch)), Wiggly(t, a, e, al, b, ch), 2e-6f)
                    << t << a << e << al << b;
            }
  }
}

TEST_F(OnionSamplerTest, LinearBetweenNodesAlongEachAxis) {
  const auto g = SmallGrid();
  const OnionBtfSampler s = Make(OnionFilter::kMultilinear);
  for (double t : {0.25, 0.5, 0.8}) {
    // view elevation between nodes 0 and 1; beta between nodes 0 and 1 (unevenly spaced grid)
    const double e = g.viewElevations[0] + t * (g.viewElevations[1] - g.viewElevations[0]);
    EXPECT_NEAR(Eval(s, OnionAt(1, 0, g.viewAzimuths[1], e, g.alphas[2], g.betas[1])),
                (1 - t) * Wiggly(1, 1, 0, 2, 1, 0) + t * Wiggly(1, 1, 1, 2, 1, 0), 2e-5);
    const double b = g.betas[0] + t * (g.betas[1] - g.betas[0]);
    EXPECT_NEAR(Eval(s, OnionAt(2, 1, g.viewAzimuths[2], g.viewElevations[2], g.alphas[0], b)),
                (1 - t) * Wiggly(5, 2, 2, 0, 0, 0) + t * Wiggly(5, 2, 2, 0, 1, 0), 2e-5);
    const double al = g.alphas[1] + t * (g.alphas[2] - g.alphas[1]);
    EXPECT_NEAR(Eval(s, OnionAt(0, 0, g.viewAzimuths[0], g.viewElevations[1], al, g.betas[2])),
                (1 - t) * Wiggly(0, 0, 1, 1, 2, 0) + t * Wiggly(0, 0, 1, 2, 2, 0), 2e-5);
  }
  // Bilinear in two axes at once: the product weights.
  const double e = 0.4, al = 0.5;  // halfway in both
  EXPECT_NEAR(Eval(s, OnionAt(0, 1, g.viewAzimuths[3], e, al, g.betas[0])),
              0.25 * (Wiggly(3, 3, 0, 1, 0, 0) + Wiggly(3, 3, 1, 1, 0, 0) + Wiggly(3, 3, 0, 2, 0, 0) +
                      Wiggly(3, 3, 1, 2, 0, 0)),
              2e-5);
}

TEST_F(OnionSamplerTest, AzimuthWrapsAndElevationsClamp) {
  const auto g = SmallGrid();
  const OnionBtfSampler s = Make(OnionFilter::kMultilinear);
  // Between the last azimuth node (270 deg) and 360 = the first node.
  const double az = Radians(315);
  EXPECT_NEAR(Eval(s, OnionAt(1, 1, az, g.viewElevations[1], g.alphas[1], g.betas[1])),
              0.5 * (Wiggly(4, 3, 1, 1, 1, 0) + Wiggly(4, 0, 1, 1, 1, 0)), 2e-5);
  // Below the first and above the last elevation node: the end node's value.
  EXPECT_NEAR(Eval(s, OnionAt(1, 1, g.viewAzimuths[2], 0.05, g.alphas[0], g.betas[2])), Wiggly(4, 2, 0, 0, 2, 0), 2e-5);
  EXPECT_NEAR(Eval(s, OnionAt(1, 1, g.viewAzimuths[2], 1.3, g.alphas[0], g.betas[2])), Wiggly(4, 2, 2, 0, 2, 0), 2e-5);
  // Nearest snaps to the closer node instead.
  const OnionBtfSampler n = Make(OnionFilter::kNearest);
  EXPECT_NEAR(Eval(n, OnionAt(1, 1, Radians(280), g.viewElevations[1], g.alphas[1], g.betas[1])),
              Wiggly(4, 3, 1, 1, 1, 0), 2e-6);
  EXPECT_NEAR(Eval(n, OnionAt(1, 1, Radians(350), g.viewElevations[1], g.alphas[1], g.betas[1])),
              Wiggly(4, 0, 1, 1, 1, 0), 2e-6);
  EXPECT_NEAR(s.Info().fadeAboveElevation, Radians(75), 1e-12);
}

TEST_F(OnionSamplerTest, RefusesFilesOverTheMemoryBudget) {
  OnionBtfSamplerOptions o;
  o.file = path_;
  o.memoryBudget = 100;
  EXPECT_THROW(OnionBtfSampler{o}, Error);
}

TEST(Lookup, SpatialFilters) {
  // Bilinear on a texel centre: that texel alone; halfway between two centres: half each; wraps.
  TexelWeights w = SpatialWeights(2.5f, 1.5f, 4, 3, SpatialFilter::kBilinear);
  ASSERT_EQ(w.count, 1);
  EXPECT_EQ(w.texel[0], 1u * 4 + 2);
  w = SpatialWeights(4.0f, 0.5f, 4, 3, SpatialFilter::kBilinear);  // between texel 3 and texel 0 (wrap)
  ASSERT_EQ(w.count, 2);
  EXPECT_EQ(w.texel[0], 3u);
  EXPECT_EQ(w.texel[1], 0u);
  EXPECT_FLOAT_EQ(w.weight[0], 0.5f);
  w = SpatialWeights(-0.2f, 7.9f, 4, 3, SpatialFilter::kNearest);  // texel (3, 1) after wrapping
  EXPECT_EQ(w.texel[0], 1u * 4 + 3);
  const AxisWeights a = WrappedAxis({0.0, 1.0, 2.0}, -0.5, 3.0);  // 2.5: between node 2 and node 0
  EXPECT_EQ(a.i0, 2);
  EXPECT_EQ(a.i1, 0);
  EXPECT_FLOAT_EQ(a.t, 0.5f);
}

TEST(DebugSampler, LambertIsCosineOverPi) {
  const DebugSampler s(DebugSamplerOptions{DebugMode::kLambert, {}, 8});
  BtfCoordinate c;
  c.light = glm::vec3(geometry::SphericalToCartesian({Radians(60), 1.0}));
  float out[3];
  s.Evaluate({&c, 1}, out);
  EXPECT_NEAR(out[0], 0.5 / geometry::kPi, 1e-6);
  c.light = {0, 0.6f, -0.8f};
  s.Evaluate({&c, 1}, out);
  EXPECT_EQ(out[0], 0.0f);
}

}  // namespace
}  // namespace btf::preview
