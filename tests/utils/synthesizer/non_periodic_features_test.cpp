// The Synthesizer features of the non-periodic materials (docs/synthesizer.md, "Materials that do
// not repeat"): the albedo drift ramps brightness across the sample as stated, per-texel roughness
// makes texels of one albedo differ in their specular lobe, and both are strict in XML.
#include "synth/material_xml.h"
#include "synth/renderer.h"
#include "test_helpers.h"

#include "btfcut/errors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf::synth {
namespace {

Material Parse(const std::string& body, int side = 8) {
  return ParseMaterialXml(fmt::format(R"(<BTFCut version="1.0"><Material name="t" width="{0}" height="{0}" channels="3">
{1}
</Material></BTFCut>)",
                                      side, body),
                          "np.xml", config::Markers::FromEnvironment({"/tmp/out"}));
}

// A constant albedo with drift 0.5 on a flat surface: texel (x, y) is the undrifted value times
// 1 + 0.5 (2 (x + y) / (2 side - 2) - 1), exactly (the renderer is linear in albedo; 1e-6 relative
// is float rounding).
TEST(NonPeriodicFeatures, DriftRampsBrightnessAcrossTheSample) {
  const Material plain = Parse(R"(<Albedo colorA="0.4"/>)");
  const Material drifted = Parse(R"(<Albedo colorA="0.4" drift="0.5"/>)");
  EXPECT_EQ(drifted.albedo.drift, 0.5);
  const std::vector<float> a = RenderImage(plain, test::Deg(30, 0), test::Deg(45, 120));
  const std::vector<float> b = RenderImage(drifted, test::Deg(30, 0), test::Deg(45, 120));
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const double factor = 1.0 + 0.5 * (2.0 * (x + y) / 14.0 - 1.0);
      const std::size_t k = (static_cast<std::size_t>(y) * 8 + x) * 3;
      EXPECT_NEAR(b[k], a[k] * factor, 1e-6 * a[k]) << x << "," << y;
    }
  }
  EXPECT_NEAR(b[0] / a[0], 0.5, 1e-6);              // 1 - drift at (0, 0)
  EXPECT_NEAR(b[(63) * 3] / a[63 * 3], 1.5, 1e-6);  // 1 + drift at the far corner
}

// A flat, black, uniformly glossy surface has the same specular value at every texel; with
// roughness variation the texels differ (a rougher lobe is lower at its peak), and more variation
// spreads them more. Seen at the mirror direction, where the lobe peaks.
TEST(NonPeriodicFeatures, RoughnessVariationMakesEveryTexelsLobeItsOwn) {
  const auto spread = [](const std::string& extra) {
    const Material m = Parse(R"(<Albedo colorA="0"/><Specular model="ggx" alpha="0.1" )" + extra + "/>");
    const std::vector<float> image = RenderImage(m, test::Deg(30, 0), test::Deg(30, 180));
    float lo = image[0], hi = image[0];
    for (std::size_t k = 0; k < image.size(); k += 3) {
      EXPECT_TRUE(std::isfinite(image[k]));
      lo = std::min(lo, image[k]);
      hi = std::max(hi, image[k]);
    }
    return static_cast<double>(hi) / static_cast<double>(lo);
  };
  EXPECT_NEAR(spread(""), 1.0, 1e-6);
  const double some = spread(R"(roughnessVariation="0.3" roughnessScale="2")");
  const double more = spread(R"(roughnessVariation="0.8" roughnessScale="2")");
  EXPECT_GT(some, 1.2);
  EXPECT_GT(more, some);
  // The drift alone: a ramp in x, so the first and last column differ, rows do not.
  const Material m = Parse(R"(<Albedo colorA="0"/><Specular model="ggx" alpha="0.1" roughnessDrift="0.5"/>)");
  const std::vector<float> image = RenderImage(m, test::Deg(30, 0), test::Deg(30, 180));
  EXPECT_GT(image[0], 1.5f * image[7 * 3]);     // smoother (x = 0) peaks higher than x = 7
  EXPECT_FLOAT_EQ(image[0], image[8 * 7 * 3]);  // same column, another row
}

TEST(NonPeriodicFeatures, OutOfRangeAndMisplacedAttributesAreConfigErrors) {
  const auto fails = [](const std::string& body, const std::string& needle) {
    try {
      Parse(body);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_GT(e.Line(), 0);
    }
  };
  fails(R"(<Albedo colorA="0.4" drift="1"/>)", "drift");
  fails(R"(<Specular model="ggx" roughnessVariation="-0.1"/>)", "roughnessVariation");
  fails(R"(<Specular model="lafortune" roughnessVariation="0.2"/>)", "roughnessVariation");
}

}  // namespace
}  // namespace btf::synth
