// The codeBTF sampler's material choice (material= / materialIndex=) on a codeBTF holding two
// materials compressed losslessly together: each choice shows its own material, as the onionBTF
// sampler of that material does; a missing material or both attributes fail clearly.
#include "preview/codebtf_sampler.h"
#include "preview/data_samplers.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>

namespace btf::preview {
namespace {

struct TwoMaterials {
  btf::test::TempDir dir;
  std::string a = dir.File("a.onionBTF"), b = dir.File("b.onionBTF"), code = dir.File("set.codeBTF");
  TwoMaterials() {
    const format::OnionDiscretization grid{{0.0, 2.0, 4.0}, {0.0, 0.7, 1.3}, {-1.2, 0.0, 1.2}, {-1.2, 0.0, 1.2}};
    test::WriteOnionBtf(
        a, 4, 4, 3, grid,
        [](std::size_t t, std::size_t az, std::size_t e, std::size_t al, std::size_t be, std::uint32_t c) {
          return 0.1f + 0.05f * static_cast<float>(t % 5) + 0.02f * static_cast<float>(az + e + al + be) +
                 0.03f * static_cast<float>(c);
        });
    test::WriteOnionBtf(
        b, 2, 2, 3, grid,
        [](std::size_t t, std::size_t az, std::size_t e, std::size_t al, std::size_t be, std::uint32_t c) {
          return 0.9f - 0.1f * static_cast<float>(t) - 0.03f * static_cast<float>(az + 2 * e + al * be) -
                 0.05f * static_cast<float>(c);
        });
    // The lossless config of test_data.h with the two materials instead of one onionBTF.
    test::WriteLosslessConfig(dir.File("lossless.xml"));
    std::string xml = btf::test::Slurp(dir.File("lossless.xml"));
    const std::string one = "<OnionBTF><Source>BTFCUT_ARG1</Source></OnionBTF>";
    xml.replace(xml.find(one), one.size(),
                "<Materials><Material name=\"first\" file=\"BTFCUT_ARG1\"/><Material name=\"second\" "
                "file=\"BTFCUT_ARG2\"/></Materials>");
    const std::string target = "BTFCUT_ARG2</Target>";
    xml.replace(xml.find(target), target.size(), "BTFCUT_ARG3</Target>");
    std::ofstream(dir.File("set.xml")) << xml;
    const auto r =
        btf::test::RunTool("compressor", "'" + dir.File("set.xml") + "' '" + a + "' '" + b + "' '" + code + "' --quiet",
                           dir.Path().string());
    EXPECT_EQ(r.exitCode, 0) << r.err;
  }
};

TEST(CodeBtfSamplerMaterials, EachChoiceShowsItsOwnMaterial) {
  TwoMaterials f;
  if (HasFailure()) return;
  std::vector<BtfCoordinate> coords;
  for (int i = 0; i < 48; ++i) {
    BtfCoordinate c;
    c.x = 0.31f * static_cast<float>(i);
    c.y = 0.5f + 0.43f * static_cast<float>(i % 7);
    const float t = 0.13f * static_cast<float>(i);
    c.view = glm::normalize(glm::vec3(std::cos(t) * 0.5f, std::sin(t) * 0.5f, 0.8f));
    c.light = glm::normalize(glm::vec3(std::sin(2 * t) * 0.4f, std::cos(3 * t) * 0.4f, 0.8f));
    coords.push_back(c);
  }
  for (int which : {0, 1}) {
    CodeBtfSamplerOptions o;
    o.file = f.code;
    o.backend = eval::Backend::kCpu;
    if (which == 1) o.materialName = "second";
    CodeBtfSampler code(o);
    EXPECT_EQ(code.Info().texture.width, which == 0 ? 4 : 2);
    OnionBtfSamplerOptions onionOptions;
    onionOptions.file = which == 0 ? f.a : f.b;
    onionOptions.spatial = SpatialFilter::kNearest;
    onionOptions.angular = OnionFilter::kMultilinear;
    OnionBtfSampler onion(onionOptions);
    std::vector<float> expected(coords.size() * 3), got(coords.size() * 3);
    onion.Evaluate(coords, expected);
    code.Evaluate(coords, got);
    // codebtf_test.cpp's tolerance for the lossless codeBTF against the onionBTF sampler.
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_NEAR(got[i], expected[i], 1e-5 + 1e-4 * std::abs(expected[i])) << which << " " << i;
  }
  CodeBtfSamplerOptions byIndex;
  byIndex.file = f.code;
  byIndex.backend = eval::Backend::kCpu;
  byIndex.materialIndex = 1;
  EXPECT_EQ(CodeBtfSampler(byIndex).Info().texture.width, 2);
}

TEST(CodeBtfSamplerMaterials, AMissingMaterialOrBothAttributesFail) {
  TwoMaterials f;
  if (HasFailure()) return;
  const std::string d = f.dir.Path().string();
  const auto config = [&](const std::string& attributes) {
    std::ofstream(f.dir.File("p.xml")) << "<BTFCut version=\"1.0\"><Previewer>\n<Sampler type=\"codeBTF\" file=\""
                                       << f.code << "\" backend=\"cpu\" " << attributes
                                       << "/>\n<Rasterizer type=\"pattern\" kind=\"texels\"><Directions view=\"0 0\" "
                                          "light=\"30 0\"/></Rasterizer>\n<Output png=\""
                                       << f.dir.File("u.png") << "\"/>\n</Previewer></BTFCut>\n";
    return btf::test::RunTool("previewer", "'" + f.dir.File("p.xml") + "'", d);
  };
  auto r = config("material=\"second\"");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = config("material=\"third\"");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("first, second"), std::string::npos) << r.err;
  r = config("material=\"second\" materialIndex=\"1\"");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("p.xml:2"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace btf::preview
