// The reconstruction quality the Compressor reports (log and --report): exact for a lossless
// run, equal to an independent decode-and-compare for a lossy one, and below 1 / above 0 there.
#include "compress/compressor.h"

#include "btfcut/formats/code_btf.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

compress::CompressionResult CompressAndMeasure(const test::TempDir& dir, const std::string& body,
                                               test::SyntheticOnion& input) {
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  input = test::WriteSyntheticOnion(args[0], 8, 8, kCounts);
  const auto doc = test::CompressorDocument(body, args);
  compress::CpuBackend cpu;
  return compress::Compress(test::ParseCompressorConfig(doc, args), cpu);
}

TEST(Quality, LosslessRunReportsPerfectQuality) {
  test::TempDir dir;
  std::string stage = "<Stages><Stage texels=\"rest\">";
  for (const char* id : {"P4", "P3", "M", "P2", "P1", "I2", "I1"})
    stage += fmt::format("<Node id=\"{}\" search=\"none\"/>", id);
  stage +=
      "</Stage></Stages><WindowManager><Window size=\"3\"/></WindowManager><CodeBTF><Options "
      "optimizeCodebooks=\"false\"/></CodeBTF>";
  test::SyntheticOnion input;
  const auto r = CompressAndMeasure(dir, test::Hfm10Pipeline(0.9) + stage, input);
  // Only the colour transform's round trip stands between input and output.
  EXPECT_LT(r.rmse, 1e-5);
  EXPECT_NEAR(r.meanSsim, 1.0, 1e-6);
}

TEST(Quality, LossyRunMatchesAnIndependentComparison) {
  test::TempDir dir;
  test::SyntheticOnion input;
  const auto r = CompressAndMeasure(
      dir,
      test::Hfm10Pipeline(0.8) +
          "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>",
      input);
  const format::CodeBtf code = format::ReadCodeBtf(dir.File("out.codeBTF"));
  mlvq::TexelDecoder decoder(code, dir.File("out.codeBTF"));
  std::vector<float> texel(decoder.ValuesPerTexel());
  double error = 0;
  for (std::uint32_t t = 0; t < 64; ++t) {
    decoder.DecodeTexel(t % 8, t / 8, texel);
    for (std::size_t i = 0; i < texel.size(); ++i) {
      const double d = static_cast<double>(texel[i]) - input.values[t * texel.size() + i];
      error += d * d;
    }
  }
  const double rmse = std::sqrt(error / static_cast<double>(input.values.size()));
  EXPECT_GT(rmse, 1e-4);  // really lossy
  EXPECT_NEAR(r.rmse, rmse, 1e-9 + 1e-6 * rmse);
  EXPECT_LT(r.meanSsim, 0.9999);
  EXPECT_GT(r.meanSsim, 0.5);
  EXPECT_GT(r.relativeRmse, 0.0);
}

}  // namespace
}  // namespace btf
