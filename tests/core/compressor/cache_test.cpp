// The comparison-order cache (6.3.6.1): a first-match search takes the most recently used row
// that reaches the threshold, compares fewer pairs, keeps decoded quality, and its order is part
// of the stateBTF (a resume with it on stays byte-identical).
#include "compress/compressor.h"

#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "compress/pipeline.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

compress::CompressionResult CompressBody(const test::TempDir& dir, const std::string& body, const std::string& out,
                                         std::uint32_t size = 8) {
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File(out)};
  test::WriteSyntheticOnion(args[0], size, size, kCounts);
  const auto doc = test::CompressorDocument(body, args);
  compress::CpuBackend cpu;
  return compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
}

// Materials -> one FindOrSave: stage "fill" adds a row for each of the first 4 texels without
// searching; stage "use" accepts any row (threshold -1), so only the search order decides.
std::string SingleLeaf(bool orderCache, int fill = 4, double threshold = -1) {
  return fmt::format(R"(<Pipeline root="L">
  <CompareUnit id="ssim" type="SSIM"/>
  <Node id="L" type="FindOrSave" compare="ssim" threshold="{}" orderCache="{}"/>
</Pipeline>
<Stages>
  <Stage name="fill" texels="{}"><Node id="L" search="none"/></Stage>
  <Stage name="use" texels="rest"/>
</Stages><WindowManager><Window size="3"/></WindowManager>)",
                     threshold, orderCache ? "true" : "false", fill);
}

std::vector<std::uint32_t> MaterialsRows(const std::string& path) {
  const format::CodeBtf code = format::ReadCodeBtf(path);
  const auto books = format::UnpackCodebooks(path, code);
  return books[0].words;  // one index per texel
}

TEST(OrderCache, FirstMatchTakesTheMostRecentlyUsedRow) {
  test::TempDir dir;
  CompressBody(dir, SingleLeaf(false), "plain.codeBTF");
  CompressBody(dir, SingleLeaf(true), "ordered.codeBTF");
  const auto plain = MaterialsRows(dir.File("plain.codeBTF"));
  const auto ordered = MaterialsRows(dir.File("ordered.codeBTF"));
  ASSERT_EQ(plain.size(), 64u);
  for (std::uint32_t t = 0; t < 4; ++t) {
    EXPECT_EQ(plain[t], t);  // one new row per texel while filling
    EXPECT_EQ(ordered[t], t);
  }
  for (std::uint32_t t = 4; t < 64; ++t) {
    EXPECT_EQ(plain[t], 0u) << t;    // the lowest row that reaches the threshold
    EXPECT_EQ(ordered[t], 3u) << t;  // the row used last (created for texel 3), again and again
  }
}

TEST(OrderCache, ComparesFewerPairsAndKeepsTheQuality) {
  // 48 rows from the first texels (the synthetic material repeats three albedos), then a search
  // at 0.97: in row order most tasks pass many rows first, in comparison order the last used.
  test::TempDir dir;
  const auto plain = CompressBody(dir, SingleLeaf(false, 48, 0.97), "plain.codeBTF", 12);
  const auto ordered = CompressBody(dir, SingleLeaf(true, 48, 0.97), "ordered.codeBTF", 12);
  EXPECT_LT(ordered.stages[1].comparisons * 2, plain.stages[1].comparisons);
  // Decoded data: both within the same bound of the input.
  const auto input = test::WriteSyntheticOnion(dir.File("again.onionBTF"), 12, 12, kCounts);
  for (const char* file : {"plain.codeBTF", "ordered.codeBTF"}) {
    const format::CodeBtf code = format::ReadCodeBtf(dir.File(file));
    mlvq::TexelDecoder decoder(code, dir.File(file));
    std::vector<float> texel(decoder.ValuesPerTexel());
    double error = 0, energy = 0;
    for (std::uint32_t t = 0; t < 144; ++t) {
      decoder.DecodeTexel(t % 12, t / 12, texel);
      for (std::size_t i = 0; i < texel.size(); ++i) {
        const double x = input.values[t * texel.size() + i], d = static_cast<double>(texel[i]) - x;
        error += d * d;
        energy += x * x;
      }
    }
    EXPECT_LT(std::sqrt(error / energy), 0.08) << file;
  }
}

}  // namespace
}  // namespace btf
