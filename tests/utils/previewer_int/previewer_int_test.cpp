// previewer_int as users run it, under Xvfb: scripted frames, a screenshot compared with the offline
// previewer's image of the same view (analytic ray caster and OpenGL rasterizer), mode switches
// from the config, and config/usage errors.
#include "btfcut/image/image_file.h"
#include "btfcut/quality/image_quality.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "utils/previewer/test_data.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace btf::preview {
namespace {

// A sphere under one directional light, the texture tiled so that texels and their edges show.
const char* kScene = R"(
  <Scene width="160" height="128">
    <Camera label="front" position="0.4 -3.2 1.3" target="0 0 0" up="0 0 1" fovDeg="38"/>
    <Object type="sphere" radius="1"/>
    <Mapping tilesU="2" tilesV="1" tiling="repeat"/>
    <Lighting label="sun"><Directional direction="40 230" irradiance="1.2"/></Lighting>
    <Lighting label="sky"><Environment generate="sky" width="32" height="16" lights="24" scale="1"/></Lighting>
  </Scene>)";

std::string WriteConfig(const btf::test::TempDir& dir, const std::string& name, const std::string& body) {
  std::ofstream(dir.File(name)) << "<?xml version=\"1.0\"?>\n<BTFCut version=\"1.0\">\n" << body << "\n</BTFCut>\n";
  return dir.File(name);
}

std::string Sampler(const std::string& file, const char* spatial) {
  return fmt::format(R"(<Sampler type="onionBTF" file="{}" spatial="{}" angular="multilinear"/>)", file, spatial);
}

std::string OfflineConfig(const btf::test::TempDir& dir, const std::string& name, const std::string& onion,
                          const char* rasterizer, const std::string& png) {
  // Only the first lighting: the interactive view shows one lighting at a time.
  std::string scene = kScene;
  scene.erase(scene.find("    <Lighting label=\"sky\">"), std::string::npos);
  scene += "  </Scene>";
  return WriteConfig(dir, name,
                     fmt::format("<Previewer>{}<Rasterizer type=\"{}\">{}</Rasterizer><Output png=\"{}\"/></Previewer>",
                                 Sampler(onion, "bilinear"), rasterizer, scene, png));
}

struct Difference {
  double meanAbs = 0, maxAbs = 0, mssim = 0;
};

Difference Compare(const std::string& a, const std::string& b) {
  const image::FloatImage x = image::ReadFloat(a), y = image::ReadFloat(b);
  EXPECT_EQ(x.spec.width, y.spec.width);
  EXPECT_EQ(x.spec.height, y.spec.height);
  EXPECT_EQ(x.spec.channels, y.spec.channels);
  Difference d;
  if (x.pixels.size() != y.pixels.size()) return d;
  for (std::size_t i = 0; i < x.pixels.size(); ++i) {
    const double e = std::abs(static_cast<double>(x.pixels[i]) - y.pixels[i]);
    d.meanAbs += e;
    d.maxAbs = std::max(d.maxAbs, e);
  }
  d.meanAbs /= static_cast<double>(x.pixels.size());
  d.mssim = quality::Mssim(quality::Luminance(x.pixels, x.spec.width, x.spec.height, x.spec.channels),
                           quality::Luminance(y.pixels, y.spec.width, y.spec.height, y.spec.channels),
                           quality::SsimOptions{});
  return d;
}

class PreviewerInt : public ::testing::Test {
 protected:
  void SetUp() override {
    onion_ = dir_.File("m.onionBTF");
    const format::OnionDiscretization grid{
        {0.0, 1.5, 3.0, 4.5}, {0.0, 0.5, 1.0, 1.5}, {-1.5, -0.5, 0.5, 1.5}, {-1.5, 0.0, 1.5}};
    // A 16 x 16 checker of two materials whose brightness depends on view elevation and beta.
    test::WriteOnionBtf(onion_, 16, 16, 3, grid,
                        [](std::size_t t, std::size_t, std::size_t e, std::size_t, std::size_t b, std::uint32_t c) {
                          const bool dark = ((t % 16) / 4 + (t / 16) / 4) % 2 == 1;
                          return (dark ? 0.12f : 0.55f) + 0.06f * static_cast<float>(c) -
                                 0.04f * static_cast<float>(e) + 0.05f * static_cast<float>(b);
                        });
  }
  std::string InteractiveConfig(const std::string& name, const char* view, const char* spatial = "bilinear") {
    return WriteConfig(
        dir_, name,
        fmt::format("<PreviewerInteractive>{}{}{}</PreviewerInteractive>", Sampler(onion_, spatial), kScene, view));
  }
  btf::test::TempDir dir_;
  std::string onion_;
};

TEST_F(PreviewerInt, ScreenshotMatchesTheOfflinePreviewer) {
  const std::string config = InteractiveConfig("int.xml", R"(<View lighting="directional" interpolation="6D"/>)");
  auto r = btf::test::RunTool(
      "previewer_int",
      config + " --frames 4 --screenshot " + dir_.File("shot.png") + " --no-progress --report " + dir_.File("r.json"),
      dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(btf::test::Slurp(dir_.File("r.json")));
  EXPECT_EQ(report["viewer"]["frames"], 4);
  EXPECT_GT(report["viewer"]["evaluationsPerFrame"].get<double>(), 5000);
  std::printf(
      "[ figures ] previewer_int 160x128 sphere, onionBTF 6D, 1 light: %.1f ms/frame (G-buffer %.1f ms, sampling %.1f "
      "ms), "
      "%.3g evaluations/s on %s\n",
      report["viewer"]["meanFrameSeconds"].get<double>() * 1e3,
      report["viewer"]["meanRasterSeconds"].get<double>() * 1e3,
      report["viewer"]["meanSampleSeconds"].get<double>() * 1e3, report["viewer"]["evaluationsPerSecond"].get<double>(),
      report["viewer"]["driver"].get<std::string>().c_str());

  // The same view through the offline previewer: OpenGL rasterizer (the identical path: the
  // window must show exactly the PNG) and the analytic ray caster (tessellation only differs).
  for (const char* rasterizer : {"opengl", "scene"}) {
    const std::string png = dir_.File(std::string(rasterizer) + ".png");
    r = btf::test::RunTool(
        "previewer", OfflineConfig(dir_, std::string(rasterizer) + ".xml", onion_, rasterizer, png) + " --no-progress",
        dir_.Path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Difference d = Compare(png, dir_.File("shot.png"));
    std::printf("[ figures ] screenshot vs offline %s: mean abs %.5f, max abs %.4f, MSSIM %.5f\n", rasterizer,
                d.meanAbs, d.maxAbs, d.mssim);
    if (std::string(rasterizer) == "opengl") {
      EXPECT_LE(d.maxAbs, 1.0 / 255 + 1e-6);
      EXPECT_GT(d.mssim, 0.999);
    } else {
      // Silhouette pixels may flip and texel edges move by < 0.2 texel (rasterizer_gl tests).
      EXPECT_LT(d.meanAbs, 0.001);
      EXPECT_GT(d.mssim, 0.995);
    }
  }
}

TEST_F(PreviewerInt, EnvironmentLightingAnd4DFromTheConfig) {
  const std::string config =
      InteractiveConfig("env.xml", R"(<View lighting="environment" interpolation="4D" orbitDegPerFrame="10"/>)");
  const auto r = btf::test::RunTool(
      "previewer_int",
      config + " --frames 2 --screenshot " + dir_.File("env.png") + " --no-progress --report " + dir_.File("r.json"),
      dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(btf::test::Slurp(dir_.File("r.json")));
  EXPECT_EQ(report["viewer"]["frames"], 2);
  // 24 virtual lights per pixel (those above each pixel's horizon): far more than one light's worth.
  EXPECT_GT(report["viewer"]["evaluationsPerFrame"].get<double>(), 24000);
  EXPECT_NE(report["viewer"]["sampler"].get<std::string>().find("nearest"), std::string::npos)
      << report["viewer"]["sampler"];
  std::printf("[ figures ] previewer_int environment (24 lights), 4D: %.1f ms/frame, %.3g evaluations/s\n",
              report["viewer"]["meanFrameSeconds"].get<double>() * 1e3,
              report["viewer"]["evaluationsPerSecond"].get<double>());
  EXPECT_TRUE(image::ReadFloat(dir_.File("env.png")).spec.width == 160);
}

TEST_F(PreviewerInt, ConfigAndUsageErrors) {
  const std::string noEnv =
      WriteConfig(dir_, "noenv.xml",
                  fmt::format("<PreviewerInteractive>{}<Scene><Camera/><Object type=\"plane\"/><Lighting>"
                              "<Directional direction=\"0 0\"/></Lighting></Scene>\n"
                              "<View lighting=\"environment\"/></PreviewerInteractive>",
                              Sampler(onion_, "nearest")));
  auto r = btf::test::RunTool("previewer_int", noEnv + " --frames 1", dir_.Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("noenv.xml:4"), std::string::npos) << r.err;
  const std::string typo = InteractiveConfig("typo.xml", R"(<View lighting="directional" interpolaton="4D"/>)");
  r = btf::test::RunTool("previewer_int", typo + " --frames 1", dir_.Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("interpolaton"), std::string::npos) << r.err;
  r = btf::test::RunTool("previewer_int", InteractiveConfig("ok.xml", "") + " --screenshot x.png",
                         dir_.Path().string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
}

// The bundled codeBTF config on a real codeBTF, run as users run it (progress on): it renders, and
// a frame is not a log line (each frame's Render used to finish a "rendering" progress bar).
TEST_F(PreviewerInt, BundledCodeBtfConfigRendersWithoutAProgressLinePerFrame) {
  const std::string config = std::string(std::getenv("BTFCUT_DATA_DIR")) + "/configs/previewer_int_codebtf.xml";
  const std::string code = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF";
  const auto r = btf::test::RunTool(
      "previewer_int",
      config + " " + code + " --frames 3 --screenshot " + dir_.File("code.png") + " --report " + dir_.File("r.json"),
      dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(btf::test::Slurp(dir_.File("r.json")));
  EXPECT_EQ(report["viewer"]["frames"], 3);
  EXPECT_GT(report["viewer"]["evaluationsPerFrame"].get<double>(), 5000);
  EXPECT_NE(report["viewer"]["sampler"].get<std::string>().find("codeBTF"), std::string::npos)
      << report["viewer"]["sampler"];
  EXPECT_EQ(r.err.find("rendering"), std::string::npos) << r.err;
  EXPECT_EQ(image::ReadFloat(dir_.File("code.png")).spec.width, 192);
}

}  // namespace
}  // namespace btf::preview
