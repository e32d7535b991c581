// The material XML: every bundled material loads and renders; typos, wrong values and
// inconsistent settings are ConfigErrors naming file:line.
#include "synth/material_xml.h"
#include "synth/renderer.h"

#include "btfcut/errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace btf::synth {
namespace {

config::Markers TestMarkers() { return config::Markers::FromEnvironment({"/tmp/out"}); }

Material Parse(const std::string& body, int channels = 3) {
  return ParseMaterialXml(fmt::format(R"(<BTFCut version="1.0"><Material name="t" width="4" height="4" channels="{}">
{}
</Material></BTFCut>)",
                                      channels, body),
                          "test.xml", TestMarkers());
}

TEST(MaterialXml, BundledMaterialsLoadAndRender) {
  const std::filesystem::path dir = std::filesystem::path(TestMarkers().dataDir) / "materials";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".xml") continue;
    SCOPED_TRACE(entry.path().string());
    const Material m = LoadMaterial(entry.path().string(), TestMarkers());
    EXPECT_LE(m.width * m.height, 64 * 64);  // bundled materials stay small
    const std::vector<float> image = Renderer(m).Render(m.views.back(), m.lights[3]);
    EXPECT_EQ(image.size(), static_cast<std::size_t>(m.width) * m.height * m.channels);
    ++count;
  }
  EXPECT_GE(count, 7);
  const Material def = LoadMaterial((dir / "default.xml").string(), TestMarkers());
  EXPECT_EQ(def.views.size(), 81u);
  EXPECT_EQ(def.lights.size(), 81u);
  EXPECT_EQ(def.output.layout, Layout::kUbo2003);
  EXPECT_EQ(LoadMaterial((dir / "multispectral.xml").string(), TestMarkers()).channels, 5);
}

// The bundled ATRIUM material keeps its promise: values span at least 1e-3 .. 1e3 (views at 0 and
// 45 deg, all lights).
TEST(MaterialXml, BundledHdrMaterialSpansItsRange) {
  const std::filesystem::path dir = std::filesystem::path(TestMarkers().dataDir) / "materials";
  const Renderer r(LoadMaterial((dir / "hdr_atrium.xml").string(), TestMarkers()));
  float lo = 1e30f, hi = 0.0f;
  for (const Direction view : MakeDirections({{0, 1, 0}, {45, 6, 0}}))
    for (const Direction light : r.GetMaterial().lights)
      for (float v : r.Render(view, light)) {
        hi = std::max(hi, v);
        if (v > 0) lo = std::min(lo, v);
      }
  EXPECT_GT(hi, 1e3f);
  EXPECT_LT(lo, 1e-3f);
}

TEST(MaterialXml, ElementsBecomeTypedValues) {
  const Material m = Parse(R"(<Albedo pattern="noise" colorA="0.1 0.2 0.3" colorB="0.5"/>
    <HeightField amplitude="2" masking="true"/>
    <Specular model="ggx" alphaX="0.1" alphaY="0.4" rotation="90" color="0.04"/>
    <Specular enabled="false" model="lafortune" exponent="3"/>
    <Output layout="utia" format="exr" colorSpace="xyz" exposure="2"/>
    <Views><Ring elevation="0" count="1"/><Ring elevation="15" count="6" azimuthOffset="30"/></Views>
    <Lights><Ring elevation="45" count="2"/></Lights>
    <Defects noise="0.01"><Missing view="1" light="0"/><Duplicate view="6" light="1"/></Defects>)");
  EXPECT_EQ(m.albedo.colorA, (std::vector<float>{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(m.albedo.colorB, (std::vector<float>{0.5f, 0.5f, 0.5f}));
  EXPECT_TRUE(m.heightField.enabled && m.heightField.masking && m.heightField.parallax);
  ASSERT_EQ(m.specular.size(), 1u);
  EXPECT_NEAR(m.specular[0].rotation, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(m.output.colorSpace, ColorSpace::kXyz);
  EXPECT_DOUBLE_EQ(m.output.LightScale(), 4.0);
  ASSERT_EQ(m.views.size(), 7u);
  EXPECT_NEAR(m.views[1].azimuth, Radians(30), 1e-12);
  EXPECT_NEAR(m.views[1].elevation, Radians(15), 1e-12);
  EXPECT_EQ(m.lights.size(), 2u);
  EXPECT_EQ(m.defects.duplicates[0].view, 6);
}

TEST(MaterialXml, MistakesAreConfigErrorsWithLines) {
  const auto fails = [](const std::string& body, const std::string& needle, int channels = 3) {
    try {
      Parse(body, channels);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_GT(e.Line(), 0);
    }
  };
  fails(R"(<Albedo colourA="0.5"/>)", "colourA");                    // typo
  fails(R"(<Sparkles/>)", "Sparkles");                               // unknown element
  fails(R"(<Albedo colorA="0.1 0.2"/>)", "colorA");                  // wrong count
  fails(R"(<Specular alphaX="0"/>)", "alphaX");                      // out of range
  fails(R"(<Specular model="lafortune" alphaX="0.2"/>)", "alphaX");  // not a Lafortune attribute
  fails(R"(<HeightField parallax="false" masking="true"/>)", "masking");
  fails(R"(<Output layout="utia" format="png"/>)", "EXR", 5);  // multispectral PNG
  fails(R"(<Output layout="ubo2003" format="png"/>)", "layout");
  fails(R"(<Output layout="utia" format="png" colorSpace="xyz"/>)", "colorSpace");
  fails(R"(<Views preset="ubo81"/><Defects><Missing view="81" light="0"/></Defects>)", "view");
  fails(R"(<Views preset="bonn"/>)", "preset");
}

}  // namespace
}  // namespace btf::synth
