// The bundled Fig. 8.2 configs (compress_split1d.xml .. compress_split4d.xml): each runs through
// the real executable, separates luminance and chrominance at its level and decodes close to the
// input.
#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace btf {
namespace {

std::string DataDir() {
  const char* dir = std::getenv("BTFCUT_DATA_DIR");
  return dir ? dir : "data";
}

TEST(SplitLayouts, BundledConfigsSeparateAtTheirLevelAndDecode) {
  test::TempDir dir;
  const std::uint32_t counts[4] = {4, 3, 5, 5};
  const auto input = test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, counts);
  for (std::uint32_t k = 1; k <= 4; ++k) {
    const std::string out = dir.File(fmt::format("split{}d.codeBTF", k));
    const test::ToolResult r = test::RunTool(
        "compressor",
        fmt::format("{}/configs/compress_split{}d.xml '{}' '{}' --quiet", DataDir(), k, dir.File("in.onionBTF"), out),
        dir.Path().string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const format::CodeBtf code = format::ReadCodeBtf(out);
    std::uint32_t splitDepth = 99, splits = 0;
    for (const auto& n : code.pipeline.nodes) {
      if (n.type == mlvq::NodeType::kSplitChannels) splitDepth = n.depth, ++splits;
    }
    ASSERT_EQ(splits, 1u);
    EXPECT_EQ(splitDepth, 4 - k) << "split" << k << "d: blocks with " << k << " dimensions left";
    mlvq::TexelDecoder decoder(code, out);
    std::vector<float> texel(decoder.ValuesPerTexel());
    double error = 0, energy = 0;
    for (std::uint32_t t = 0; t < 64; ++t) {
      decoder.DecodeTexel(t % 8, t / 8, texel);
      for (std::size_t i = 0; i < texel.size(); ++i) {
        const double x = input.values[t * texel.size() + i], d = static_cast<double>(texel[i]) - x;
        error += d * d;
        energy += x * x;
      }
    }
    // The 7.1 stages lock every codebook after 5 % of the texels (4 of these 64): a coarse bound,
    // the same the hfm10 config reaches here (about 0.21).
    EXPECT_LT(std::sqrt(error / energy), 0.3) << "split" << k << "d";
  }
}

}  // namespace
}  // namespace btf
