// The `previewer` executable on the bundled configs, as users run it: images appear, the report
// says what was evaluated, config errors name file:line, and the quality path prints MSSIM.
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "synth/directions.h"
#include "test_data.h"

#include "btfcut/image/image_file.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace btf::preview {
namespace {

std::string DataDir() {
  const char* d = std::getenv("BTFCUT_DATA_DIR");
  return d ? d : "data";
}

std::string Config(const std::string& name) { return DataDir() + "/configs/" + name; }

nlohmann::json Report(const std::string& path) { return nlohmann::json::parse(btf::test::Slurp(path)); }

std::string SmallTempBtf(const btf::test::TempDir& dir) {
  synth::Material m = synth::DefaultMaterial(8, 8, 3);
  m.albedo.pattern = synth::Pattern::kWeave;
  m.albedo.scale = 4;
  m.views = synth::MakeDirections({{0, 1, 0}, {30, 6, 0}, {60, 8, 0}});
  m.lights = synth::MakeDirections({{0, 1, 0}, {30, 6, 0}, {60, 8, 0}, {75, 8, 0}});
  const std::string path = dir.File("m.tempBTF");
  test::WriteSynthTempBtf(m, path);
  return path;
}

TEST(PreviewerTool, PlaneConfigWritesImagesAndReport) {
  btf::test::TempDir dir;
  const std::string btf = SmallTempBtf(dir);
  const auto r = btf::test::RunTool(
      "previewer",
      Config("previewer_plane.xml") + " " + btf + " " + dir.File("plane") + " --report " + dir.File("r.json"),
      dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const image::ImageSpec png = image::ReadSpec(dir.File("plane.png"));
  EXPECT_EQ(png.width, 512);  // two 256-pixel sub-images side by side
  EXPECT_EQ(png.height, 256);
  EXPECT_EQ(image::ReadSpec(dir.File("plane.exr")).channels, 3);
  const nlohmann::json j = Report(dir.File("r.json"));
  EXPECT_EQ(j["effects"]["geometry"], "plane");
  EXPECT_EQ(j["effects"]["environmentMap"], false);
  EXPECT_EQ(j["effects"]["directionalLights"], 2);
  EXPECT_EQ(j["render"]["passes"], 2);
  EXPECT_GT(j["render"]["evaluations"].get<double>(), 1000);
  EXPECT_GT(j["render"]["evaluationsPerSecond"].get<double>(), 0);
  std::printf(
      "[ figures ] plane 2x256^2, tempBTF bilinear+Shepard: %.0f evaluations, %.3g evaluations/s, sample %.3f s\n",
      j["render"]["evaluations"].get<double>(), j["render"]["evaluationsPerSecond"].get<double>(),
      j["phases"]["sample"].get<double>());
}

TEST(PreviewerTool, TexelConfigLaysOutTheAngularData) {
  btf::test::TempDir dir;
  const std::string btf = SmallTempBtf(dir);
  const auto r = btf::test::RunTool("previewer", Config("previewer_texel.xml") + " " + btf + " " + dir.File("texel"),
                                    dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const image::FloatImage exr = image::ReadFloat(dir.File("texel.exr"));
  EXPECT_EQ(exr.spec.width, 23 * 4);       // 23 measured lights
  EXPECT_EQ(exr.spec.height, 2 * 15 * 4);  // two texels x 15 measured views
  // Cell (view 0, light 0) of texel (0, 0) is the stored sample: the diffuse weave at normal incidence.
  format::TempBtfReader reader(btf);
  std::vector<float> texel(reader.Header().SamplesPerTexel());
  reader.ReadLinear(0, 1, texel);
  EXPECT_NEAR(exr.pixels[0], texel[0], 1e-6);
  EXPECT_NEAR(exr.pixels[(5 * static_cast<std::size_t>(exr.spec.width) + 9) * 3 + 1], texel[(1 * 23 + 2) * 3 + 1],
              1e-6);
}

TEST(PreviewerTool, DebugEnvironmentSceneAndOnionSampler) {
  btf::test::TempDir dir;
  auto r = btf::test::RunTool(
      "previewer", Config("previewer_debug.xml") + " " + dir.File("debug") + " --report " + dir.File("r.json"),
      dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  nlohmann::json j = Report(dir.File("r.json"));
  EXPECT_EQ(j["effects"]["environmentMap"], true);
  EXPECT_EQ(j["effects"]["environmentLights"], 128);
  EXPECT_EQ(j["render"]["passes"], 129);
  // The onion config on a small synthetic onionBTF.
  const format::OnionDiscretization grid{{0.0, 1.5, 3.0, 4.5}, {0.0, 0.7, 1.4}, {-1.5, 0.0, 1.5}, {-1.5, 0.0, 1.5}};
  test::WriteOnionBtf(dir.File("o.onionBTF"), 4, 4, 3, grid,
                      [](std::size_t t, std::size_t, std::size_t e, std::size_t, std::size_t, std::uint32_t c) {
                        return 0.1f + 0.05f * static_cast<float>(t % 5) + 0.1f * static_cast<float>(c) -
                               0.02f * static_cast<float>(e);
                      });
  r = btf::test::RunTool("previewer",
                         Config("previewer_sphere_env.xml") + " " + dir.File("o.onionBTF") + " " + dir.File("sphere") +
                             " --report " + dir.File("o.json"),
                         dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  j = Report(dir.File("o.json"));
  EXPECT_EQ(j["sampler"]["type"], "onionBTF");
  EXPECT_NEAR(j["sampler"]["fadeAboveDeg"].get<double>(), 75.0, 1e-9);
  std::printf(
      "[ figures ] sphere 2x192^2 (128 env lights + 1), onionBTF multilinear+bilinear: %.0f evaluations, %.3g "
      "evaluations/s, sample %.3f s\n",
      j["render"]["evaluations"].get<double>(), j["render"]["evaluationsPerSecond"].get<double>(),
      j["phases"]["sample"].get<double>());
  // The quality path: identical images -> MSSIM 1, and a difference image.
  r = btf::test::RunTool("previewer",
                         Config("previewer_quality.xml") + " " + dir.File("sphere.png") + " " + dir.File("sphere.png") +
                             " " + dir.File("diff.png") + " --report " + dir.File("q.json"),
                         dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("mssim 1.000000"), std::string::npos) << r.out;
  EXPECT_EQ(Report(dir.File("q.json"))["quality"]["mssim"], 1.0);
  EXPECT_TRUE(std::filesystem::exists(dir.File("diff.png")));
  r = btf::test::RunTool("previewer",
                         Config("previewer_quality.xml") + " " + dir.File("sphere.png") + " " + dir.File("debug.png") +
                             " " + dir.File("diff2.png"),
                         dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.find("mssim 1.000000"), std::string::npos) << r.out;
}

TEST(PreviewerTool, ConfigErrorsNameFileAndLine) {
  btf::test::TempDir dir;
  const std::string config = dir.File("bad.xml");
  std::ofstream(config)
      << "<BTFCut version=\"1.0\">\n<Previewer>\n<Sampler type=\"debug\" mode=\"lambert\" gama=\"2\"/>\n"
         "<Rasterizer type=\"pattern\" kind=\"texels\"><Directions view=\"0 0\" light=\"0 0\"/></Rasterizer>\n"
         "<Output png=\"x.png\"/>\n</Previewer>\n</BTFCut>\n";
  auto r = btf::test::RunTool("previewer", config, dir.Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("bad.xml:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gama"), std::string::npos) << r.err;
  // A codeBTF sampler parses now (codebtf_test.cpp); a missing file is the Evaluator's I/O error.
  std::ofstream(config)
      << "<BTFCut version=\"1.0\">\n<Previewer>\n<Sampler type=\"codeBTF\" file=\"missing.codeBTF\"/>\n"
         "<Rasterizer type=\"pattern\" kind=\"texels\"><Directions view=\"0 0\" light=\"0 0\"/></Rasterizer>\n"
         "<Output png=\"x.png\"/>\n</Previewer>\n</BTFCut>\n";
  r = btf::test::RunTool("previewer", config, dir.Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("missing.codeBTF"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Evaluator"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace btf::preview
