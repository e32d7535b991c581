// The Compressor's <Factor> mode (issue 11): the material factor-coded in one pass into a
// version-4 codeBTF (codec 1). Its figures are those of the written file, runs (and resumes) give
// the same bytes, and what it cannot do is refused at the config's line.
#include "btfcut/errors.h"
#include "btfcut/factor/factor_decoder.h"
#include "btfcut/formats/code_btf.h"
#include "btfcut/formats/factor_section.h"
#include "compress/backend.h"
#include "compress/compressor.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

std::string FactorBody(const std::string& attributes = "step=\"0.01\" maxComponents=\"8\"") {
  return fmt::format("<Factor {}/>", attributes);
}

compress::CompressorConfig Config(const test::TempDir& dir, const std::string& body, const std::string& output) {
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File(output)};
  static std::vector<config::Document> documents;  // the config's nodes point into their document
  documents.push_back(test::CompressorDocument(body, args));
  return test::ParseCompressorConfig(documents.back(), args);
}

std::string ConfigErrorOf(const test::TempDir& dir, const std::string& body) {
  try {
    Config(dir, body, "x.codeBTF");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(FactorMode, WritesAFactorCodeBtfWhoseFiguresAreTheFiles) {
  test::TempDir dir;
  const test::SyntheticOnion onion =
      test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, kCounts, 3, false, 81, 81);
  compress::CpuBackend cpu;
  const compress::CompressionResult r = compress::Compress(Config(dir, FactorBody(), "a.codeBTF"), cpu);
  const format::CodeBtf code = format::ReadCodeBtf(dir.File("a.codeBTF"));
  ASSERT_TRUE(code.factor.has_value());
  EXPECT_EQ(code.factor->domain, factor::ColourDomain::kYCbCr);  // LDR RGB: the default domain
  EXPECT_TRUE(code.pipeline.nodes.empty());
  EXPECT_EQ(r.codeBtfBytes, std::filesystem::file_size(dir.File("a.codeBTF")));
  EXPECT_EQ(r.rawBytes, 64ull * 81 * 81 * 3);  // views x lights x texels x channels, 1 byte (LDR)
  EXPECT_DOUBLE_EQ(r.ratio, double(r.rawBytes) / double(r.codeBtfBytes));
  // The reported error is the written file's against the input, recomputed here from the codes
  // (1e-9 relative: the same double sums in another order).
  const factor::FactorAxes axes = format::FactorAxesOf(code.material, code.discretization);
  const factor::FactorDecoder decoder(code.factor->channels, code.factor->domain, axes);
  const std::size_t perTexel = onion.values.size() / 64;
  std::vector<float> decoded(perTexel);
  double error = 0, energy = 0;
  for (std::uint32_t t = 0; t < 64; ++t) {
    decoder.DecodeTexelSamples(t, decoded);
    for (std::size_t i = 0; i < perTexel; ++i) {
      const double x = onion.values[t * perTexel + i], y = decoded[i];
      error += (x - y) * (x - y);
      energy += x * x;
    }
  }
  EXPECT_NEAR(r.relativeRmse, std::sqrt(error / energy), 1e-9 * r.relativeRmse);
  EXPECT_GT(r.relativeRmse, 0.0);
  EXPECT_LT(r.relativeRmse, 0.05);  // step 0.01 on values in [0, 1]: a wrong decode is far above
  EXPECT_GT(r.meanSsim, 0.9);
  EXPECT_LE(r.meanSsim, 1.0);
}

TEST(FactorMode, RunsAndResumesGiveTheSameBytes) {
  test::TempDir dir;
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, kCounts);
  compress::CpuBackend cpu;
  compress::Compress(Config(dir, FactorBody(), "a.codeBTF"), cpu);
  compress::Compress(Config(dir, FactorBody(), "b.codeBTF"), cpu);
  compress::CompressorConfig resumed = Config(dir, FactorBody(), "c.codeBTF");
  resumed.state.resume = dir.File("none.stateBTF");  // no snapshots: the material is coded again
  compress::Compress(resumed, cpu);
  EXPECT_EQ(test::Slurp(dir.File("a.codeBTF")), test::Slurp(dir.File("b.codeBTF")));
  EXPECT_EQ(test::Slurp(dir.File("a.codeBTF")), test::Slurp(dir.File("c.codeBTF")));
  // A larger step is a smaller file: the step is the rate knob.
  const compress::CompressionResult coarse =
      compress::Compress(Config(dir, FactorBody("step=\"0.2\""), "d.codeBTF"), cpu);
  EXPECT_LT(coarse.codeBtfBytes, test::Slurp(dir.File("a.codeBTF")).size());
}

TEST(FactorMode, WhatItCannotDoIsRefusedAtTheConfigsLine) {
  test::TempDir dir;
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 4, 4, kCounts, 4);  // 4 channels: no YCbCr
  EXPECT_NE(ConfigErrorOf(dir, FactorBody() + test::Hfm10Pipeline(0.9) + "<Stages><Stage texels=\"rest\"/></Stages>")
                .find("without a <Pipeline> or <Stages>"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf(dir, FactorBody("domain=\"lab\"")).find("attribute 'domain'"), std::string::npos);
  EXPECT_NE(ConfigErrorOf(dir, FactorBody("step=\"0\"")).find("step"), std::string::npos);
  EXPECT_NE(ConfigErrorOf(dir, FactorBody("maxComponents=\"0\"")).find("maxComponents"), std::string::npos);
  compress::CpuBackend cpu;
  // ycbcr on a 4-channel material: at the <Factor> line, before any work.
  try {
    compress::Compress(Config(dir, FactorBody("domain=\"ycbcr\""), "y.codeBTF"), cpu);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs 3 channels"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("y.codeBTF")));
  compress::CompressorConfig sharded = Config(dir, FactorBody(), "s.codeBTF");
  sharded.shard.mode = compress::ShardConfig::Mode::kSeedOnly;
  EXPECT_THROW(compress::Compress(sharded, cpu), UsageError);
  EXPECT_THROW(compress::Merge(Config(dir, FactorBody(), "m.codeBTF"), {}, false, cpu), UsageError);
  compress::CompressorConfig tight = Config(dir, FactorBody(), "t.codeBTF");
  tight.memoryBudget = 1024;
  EXPECT_THROW(compress::Compress(tight, cpu), UsageError);
}

}  // namespace
}  // namespace btf
