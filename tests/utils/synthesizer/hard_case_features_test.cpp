// The Synthesizer features the hard-case suite needs (docs/synthesizer.md): emission, the log mix
// of albedo colours, and direction sets restricted to an elevation band or with dropped directions;
// each with its strict XML checks.
#include "synth/material_xml.h"
#include "synth/renderer.h"
#include "test_helpers.h"

#include "btfcut/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace btf::synth {
namespace {

Material Parse(const std::string& body) {
  return ParseMaterialXml(fmt::format(R"(<BTFCut version="1.0"><Material name="t" width="4" height="4" channels="3">
{}
</Material></BTFCut>)",
                                      body),
                          "hard.xml", config::Markers::FromEnvironment({"/tmp/out"}));
}

void ExpectConfigError(const std::string& body, const std::string& needle) {
  try {
    Parse(body);
    ADD_FAILURE() << "accepted: " << body;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_GT(e.Line(), 0) << e.what();
  }
}

// A black albedo under emission is the same value in every sample, whatever the view and light
// (also at and below the horizon, where nothing else is lit). Exact: emission is added to 0.
TEST(HardCaseFeatures, EmissionOverBlackIsConstantEverywhere) {
  const Material m = Parse(R"(<Albedo colorA="0"/><Emission color="0.5 0.25 0.125"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="70" count="3"/></Views>
    <Lights><Ring elevation="0" count="1"/><Ring elevation="89" count="2"/><Ring elevation="90" count="1"/></Lights>)");
  ASSERT_EQ(m.emission, (std::vector<float>{0.5f, 0.25f, 0.125f}));
  const Renderer r(m);
  for (const Direction& v : m.views)
    for (const Direction& l : m.lights) {
      const std::vector<float> image = r.Render(v, l);
      for (std::size_t k = 0; k < image.size(); ++k) ASSERT_EQ(image[k], m.emission[k % 3]) << k;
    }
}

// Emission adds to the lit albedo: the difference of two renders is the emission (float rounding
// of values near 0.25: 1e-6 is ten ulps).
TEST(HardCaseFeatures, EmissionAddsToReflection) {
  Material lit = test::Tiny(4);
  Material glowing = lit;
  glowing.emission = {0.1f, 0.2f, 0.3f};
  const std::vector<float> a = RenderImage(lit, test::Deg(30, 0), test::Deg(45, 120));
  const std::vector<float> b = RenderImage(glowing, test::Deg(30, 0), test::Deg(45, 120));
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(b[k] - a[k], glowing.emission[k % 3], 1e-6) << k;
}

// mix="log" spreads a 1e-4 .. 1e4 noise albedo over the decades; the linear mix of the same colours
// puts almost every texel above 1e2. Both stay within the two colours.
TEST(HardCaseFeatures, LogMixCoversEveryDecade) {
  const auto albedo = [](const char* mix) {
    Material m = Parse(
        fmt::format(R"(<Albedo pattern="noise" scale="1" octaves="1" mix="{}" colorA="1e-4" colorB="1e4"/>)", mix));
    m.width = m.height = 16;
    return Renderer(m).Albedo();
  };
  const std::vector<float> log = albedo("log"), linear = albedo("linear");
  const auto [logMin, logMax] = std::minmax_element(log.begin(), log.end());
  EXPECT_GE(*logMin, 1e-4f * 0.999f);
  EXPECT_LE(*logMax, 1e4f * 1.001f);
  EXPECT_LT(*logMax / *logMin, 1e9f);
  EXPECT_GT(*logMax / *logMin, 1e4f) << "noise of one cell per texel should span most of the 8 decades";
  const auto below100 = [](const std::vector<float>& v) {
    return std::count_if(v.begin(), v.end(), [](float a) { return a < 1e2f; });
  };
  EXPECT_GT(below100(log), static_cast<long>(log.size() / 4));
  EXPECT_LT(below100(linear), static_cast<long>(linear.size() / 20));
}

TEST(HardCaseFeatures, ElevationBandAndDroppedDirections) {
  Material m =
      Parse(R"(<Lights preset="ubo81" minElevation="75"/><Views preset="ubo81" maxElevation="30" drop="0 3"/>)");
  ASSERT_EQ(m.lights.size(), 24u);  // the 75-degree ring of the 81 set
  for (const Direction& l : m.lights) EXPECT_NEAR(Degrees(l.elevation), 75, 1e-9);
  ASSERT_EQ(m.views.size(), 1u + 6 + 12 - 2);  // elevations 0, 15, 30 without indices 0 and 3
  EXPECT_NEAR(Degrees(m.views[0].elevation), 15, 1e-9);
  EXPECT_NEAR(Degrees(m.views[0].azimuth), 0, 1e-9);
  EXPECT_NEAR(Degrees(m.views[1].azimuth), 60, 1e-9);
  EXPECT_NEAR(Degrees(m.views[2].azimuth), 180, 1e-9);  // 120 was index 3
  // Missing/Duplicate indices refer to the set after the band and the drops.
  m = Parse(
      R"(<Lights drop="1"><Ring elevation="80" count="3"/></Lights><Defects><Missing view="0" light="1"/></Defects>)");
  ASSERT_EQ(m.lights.size(), 2u);
  EXPECT_NEAR(Degrees(m.lights[1].azimuth), 240, 1e-9);
}

TEST(HardCaseFeatures, MistakesAreConfigErrorsWithLines) {
  ExpectConfigError(R"(<Emission/>)", "color");
  ExpectConfigError(R"(<Emission color="0.1 0.2"/>)", "color");
  ExpectConfigError(R"(<Emission color="-1"/>)", "color");
  ExpectConfigError(R"(<Emission color="0.1" glow="2"/>)", "glow");
  ExpectConfigError(R"(<Emission color="0.1"/><Emission color="0.2"/>)", "Emission");
  ExpectConfigError(R"(<Albedo colorA="0.5" mix="log"/>)", "mix");  // constant: nothing to mix
  ExpectConfigError(R"(<Albedo pattern="noise" mix="log" colorA="0" colorB="1"/>)", "colorA and colorB > 0");
  ExpectConfigError(R"(<Albedo pattern="noise" mix="exp"/>)", "mix");
  ExpectConfigError(R"(<Lights preset="ubo81" minElevation="60" maxElevation="30"/>)", "minElevation");
  ExpectConfigError(R"(<Lights preset="ubo81" minElevation="76" maxElevation="89"/>)", "no direction");
  ExpectConfigError(R"(<Lights preset="ubo81" minElevation="91"/>)", "minElevation");
  ExpectConfigError(R"(<Lights drop="3"><Ring elevation="80" count="3"/></Lights>)", "0..2");
  ExpectConfigError(R"(<Lights drop="1 x"><Ring elevation="80" count="3"/></Lights>)", "'x'");
  ExpectConfigError(R"(<Lights drop="1 1"><Ring elevation="80" count="3"/></Lights>)", "twice");
  ExpectConfigError(R"(<Lights drop="0 1 2"><Ring elevation="80" count="3"/></Lights>)", "every direction");
  ExpectConfigError(R"(<Lights drop=""><Ring elevation="80" count="3"/></Lights>)", "at least one");
  ExpectConfigError(
      R"(<Lights drop="0"><Ring elevation="80" count="3"/></Lights><Defects><Missing view="0" light="2"/></Defects>)",
      "light");
}

// Code-built materials go through the same checks (Validate), without a file.
TEST(HardCaseFeatures, ValidateRejectsWhatTheXmlRejects) {
  Material m = test::Tiny(4);
  m.emission = {0.1f};
  EXPECT_THROW(Validate(m), Error);
  m.emission = {0.1f, std::nanf(""), 0.1f};
  EXPECT_THROW(Validate(m), Error);
  m = test::Tiny(4);
  m.albedo.logMix = true;
  EXPECT_THROW(Validate(m), Error);  // constant pattern
  m.albedo.pattern = Pattern::kNoise;
  Validate(m);
  m.albedo.colorB[1] = 0.0f;
  EXPECT_THROW(Validate(m), Error);
}

}  // namespace
}  // namespace btf::synth
