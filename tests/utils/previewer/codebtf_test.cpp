// The codeBTF sampler against the onionBTF sampler on the same data compressed without matching
// (every threshold 1: each block is stored), nearest vs 4D vs 6D, both Evaluator backends, and the
// `previewer` tool with the codeBTF config and --device.
#include "preview/codebtf_sampler.h"
#include "preview/data_samplers.h"
#include "preview/renderer.h"
#include "preview/scene_rasterizer.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace btf::preview {
namespace {

std::string DataDir() {
  const char* d = std::getenv("BTFCUT_DATA_DIR");
  return d ? d : "data";
}

// 4 x 4 texels, an asymmetric grid, values varying along every axis and texel (so that nearest,
// 4D and 6D all give different images), positive and below 1.
struct Fixture {
  btf::test::TempDir dir;
  std::string onion = dir.File("m.onionBTF");
  std::string code = dir.File("m.codeBTF");
  Fixture() {
    const format::OnionDiscretization grid{
        {0.0, 1.2, 2.5, 3.6, 5.0}, {0.0, 0.45, 0.9, 1.3}, {-1.5, -0.7, 0.0, 0.8, 1.5}, {-1.5, -0.6, 0.0, 0.7, 1.5}};
    test::WriteOnionBtf(
        onion, 4, 4, 3, grid,
        [](std::size_t t, std::size_t a, std::size_t e, std::size_t al, std::size_t b, std::uint32_t c) {
          return 0.15f + 0.08f * static_cast<float>((t * 7) % 5) + 0.03f * static_cast<float>(a) +
                 0.05f * static_cast<float>(e) + 0.04f * static_cast<float>(al) * (c == 1 ? -0.5f : 1.0f) +
                 0.025f * static_cast<float>(b) + 0.06f * static_cast<float>(c);
        });
    test::WriteLosslessConfig(dir.File("lossless.xml"));
    const auto r = btf::test::RunTool(
        "compressor", "'" + dir.File("lossless.xml") + "' '" + onion + "' '" + code + "' --quiet", dir.Path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
  }
};

Scene SmallScene() {
  Scene s;
  s.width = s.height = 48;
  s.cameras.push_back({"front", {0, -3.4, 1.2}, {0, 0, 0}, {0, 0, 1}, 40.0});
  s.object.type = ObjectType::kSphere;
  s.mapping.tilesU = 2;
  s.mapping.tilesV = 1;
  Lighting directional{"directional", {{{0.8, 3.5}, 1.0, {1, 1, 1}}}, std::nullopt};
  EnvironmentLight sky;
  sky.generate = "sky";
  sky.lights = 12;
  s.lightings = {directional, {"sky", {}, sky}};
  return s;
}

std::vector<float> RenderWith(Sampler& sampler) {
  SceneRasterizer rasterizer(SmallScene(), sampler.Info().texture);
  RenderResult r = Render(rasterizer, sampler, RenderOptions{});
  std::vector<float> all;
  for (const auto& s : r.subImages) all.insert(all.end(), s.pixels.begin(), s.pixels.end());
  return all;
}

double MaxAbsDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(static_cast<double>(a[i]) - b[i]));
  return m;
}

double MeanAbsDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(static_cast<double>(a[i]) - b[i]);
  return s / static_cast<double>(a.size());
}

OnionBtfSampler Onion(const Fixture& f, SpatialFilter spatial, OnionFilter angular) {
  OnionBtfSamplerOptions o;
  o.file = f.onion;
  o.spatial = spatial;
  o.angular = angular;
  return OnionBtfSampler(o);
}

CodeBtfSampler Code(const Fixture& f, eval::Interpolation mode, eval::Backend backend) {
  CodeBtfSamplerOptions o;
  o.file = f.code;
  o.interpolation = mode;
  o.backend = backend;
  return CodeBtfSampler(o);
}

// Rendered images (two sub-images, 12 environment lights + 1 directional) of the lossless codeBTF
// equal the onionBTF sampler's with the matching filters. Tolerance: 2e-4 absolute on values of
// about 0.2 .. 13 (sums over 13 lights): float rounding of the Evaluator's blend order and of
// the (alpha, beta) conversion (docs/evaluator.md allows 1e-5 + 1e-4 relative per evaluation).
TEST(CodeBtfSampler, LosslessCodeBtfMatchesTheOnionSampler) {
  Fixture f;
  if (HasFailure()) return;
  struct Mode {
    eval::Interpolation code;
    SpatialFilter spatial;
    OnionFilter angular;
  };
  for (const Mode m : {Mode{eval::Interpolation::kAngular4D, SpatialFilter::kNearest, OnionFilter::kMultilinear},
                       Mode{eval::Interpolation::kFull6D, SpatialFilter::kBilinear, OnionFilter::kMultilinear}}) {
    OnionBtfSampler onion = Onion(f, m.spatial, m.angular);
    const std::vector<float> reference = RenderWith(onion);
    for (const eval::Backend backend : {eval::Backend::kCpu, eval::Backend::kOpenCL}) {
      CodeBtfSampler code = Code(f, m.code, backend);
      EXPECT_EQ(code.UsesOpenCL(), backend == eval::Backend::kOpenCL);
      const std::vector<float> image = RenderWith(code);
      ASSERT_EQ(image.size(), reference.size());
      const double maxDiff = MaxAbsDifference(image, reference);
      std::printf("[ figures ] %s %s: max |codeBTF - onionBTF| = %.3g, %llu evaluations in %.3f s\n",
                  InterpolationName(m.code), backend == eval::Backend::kCpu ? "C++" : "OpenCL", maxDiff,
                  static_cast<unsigned long long>(code.EvaluatorQueries()), code.EvaluatorSeconds());
      EXPECT_LT(maxDiff, 2e-4) << InterpolationName(m.code);
      EXPECT_GT(code.EvaluatorQueries(), 1000u);
    }
  }
}

// Nearest equals the onion sampler's nearest, and differs visibly from 4D (which it must: the grid
// steps are 0.03 .. 0.05 per node); 6D differs from 4D by the texel blend.
TEST(CodeBtfSampler, NearestFourDAndSixDDifferWhereExpected) {
  Fixture f;
  if (HasFailure()) return;
  CodeBtfSampler nearest = Code(f, eval::Interpolation::kNearest, eval::Backend::kCpu);
  CodeBtfSampler four = Code(f, eval::Interpolation::kAngular4D, eval::Backend::kCpu);
  CodeBtfSampler six = Code(f, eval::Interpolation::kFull6D, eval::Backend::kCpu);
  const std::vector<float> n = RenderWith(nearest), a = RenderWith(four), b = RenderWith(six);
  OnionBtfSampler onionNearest = Onion(f, SpatialFilter::kNearest, OnionFilter::kNearest);
  const std::vector<float> on = RenderWith(onionNearest);
  // Nearest may pick the other node exactly halfway (rounding): compare on average, tight.
  EXPECT_LT(MeanAbsDifference(n, on), 1e-3);
  EXPECT_GT(MeanAbsDifference(n, a), 5e-3);
  EXPECT_GT(MeanAbsDifference(a, b), 5e-3);
  std::printf("[ figures ] mean |nearest - 4D| = %.4f, |4D - 6D| = %.4f, |nearest - onion nearest| = %.2g\n",
              MeanAbsDifference(n, a), MeanAbsDifference(a, b), MeanAbsDifference(n, on));
}

TEST(CodeBtfSampler, EvaluatesTexelsAsTheOnionSamplerDoes) {
  Fixture f;
  if (HasFailure()) return;
  OnionBtfSampler onion = Onion(f, SpatialFilter::kNearest, OnionFilter::kMultilinear);
  CodeBtfSampler code = Code(f, eval::Interpolation::kAngular4D, eval::Backend::kCpu);
  EXPECT_EQ(code.Info().texture.width, 4);
  EXPECT_EQ(code.Info().Channels(), 3u);
  // Coordinates beyond the texture tile in both samplers (texel x + 4 k).
  std::vector<BtfCoordinate> coords;
  for (int i = 0; i < 64; ++i) {
    BtfCoordinate c;
    c.x = -6.0f + 0.37f * static_cast<float>(i);
    c.y = 0.5f + 0.61f * static_cast<float>(i % 13);
    const float t = 0.1f * static_cast<float>(i);
    c.view = glm::normalize(glm::vec3(std::cos(t) * 0.6f, std::sin(t) * 0.6f, 0.8f));
    c.light = glm::normalize(glm::vec3(std::sin(2 * t) * 0.5f, std::cos(3 * t) * 0.5f, 0.7f));
    coords.push_back(c);
  }
  std::vector<float> a(coords.size() * 3), b(coords.size() * 3);
  onion.Evaluate(coords, a);
  code.Evaluate(coords, b);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], a[i], 1e-5 + 1e-4 * std::abs(a[i])) << i;
}

TEST(CodeBtfSampler, ToolRendersTheCodeBtfConfigOnTheChosenDevice) {
  Fixture f;
  if (HasFailure()) return;
  const std::string d = f.dir.Path().string();
  auto r = btf::test::RunTool("previewer",
                              DataDir() + "/configs/previewer_codebtf.xml '" + f.code + "' '" + f.dir.File("s") +
                                  "' --device 0 --report '" + f.dir.File("r.json") + "'",
                              d);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(btf::test::Slurp(f.dir.File("r.json")));
  EXPECT_EQ(j["sampler"]["type"], "codeBTF");
  EXPECT_EQ(j["evaluator"]["backend"], "opencl");
  EXPECT_GT(j["evaluator"]["evaluationsPerSecond"].get<double>(), 0);
  EXPECT_EQ(j["render"]["evaluations"], j["evaluator"]["queries"]);
  std::printf(
      "[ figures ] previewer_codebtf.xml (2x192^2, 129 passes): %.0f evaluations, Evaluator %.3g evaluations/s (build "
      "%.2f s)\n",
      j["render"]["evaluations"].get<double>(), j["evaluator"]["evaluationsPerSecond"].get<double>(),
      j["evaluator"]["buildSeconds"].get<double>());
  // --device reaches the Evaluator: under backend="auto" a device that does not exist falls back to
  // the C++ path (the Evaluator's documented behaviour), under backend="opencl" it is an error.
  r = btf::test::RunTool("previewer",
                         DataDir() + "/configs/previewer_codebtf.xml '" + f.code + "' '" + f.dir.File("t") +
                             "' --device no-such-device --report '" + f.dir.File("t.json") + "'",
                         d);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(btf::test::Slurp(f.dir.File("t.json")))["evaluator"]["backend"], "cpu");
  std::ofstream(f.dir.File("cl.xml"))
      << "<BTFCut version=\"1.0\"><Previewer>\n<Sampler type=\"codeBTF\" file=\"" << f.code
      << "\" backend=\"opencl\"/>\n<Rasterizer type=\"pattern\" kind=\"texels\"><Directions view=\"0 0\" "
         "light=\"30 0\"/></Rasterizer>\n<Output png=\""
      << f.dir.File("u.png") << "\"/>\n</Previewer></BTFCut>\n";
  r = btf::test::RunTool("previewer", "'" + f.dir.File("cl.xml") + "' --device no-such-device", d);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("no-such-device"), std::string::npos) << r.err;
  r = btf::test::RunTool("previewer", "'" + f.dir.File("cl.xml") + "' --device 0", d);
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

}  // namespace
}  // namespace btf::preview
