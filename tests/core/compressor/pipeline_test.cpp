// End to end on synthetic onionBTFs: decode(compress(x)) against x, the decoder against the
// compressor's own reconstruction, codebook growth against the threshold, stages and locking,
// HDR and multispectral data, the OpenCL backend, and config errors before any work.
#include "compress/compressor.h"

#include "btfcut/errors.h"
#include "btfcut/mlvq/reference_decoder.h"
#include "btfcut/opencl/context.h"
#include "compress/pipeline.h"
#include "library/formats/format_fixtures.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

struct RunResult {
  compress::CompressionResult result;
  test::SyntheticOnion input;
  std::vector<float> decoded;                           // all texels, from the codeBTF
  std::map<std::uint64_t, std::vector<float>> rebuilt;  // the pipeline's reconstruction per texel
  std::vector<std::uint64_t> order;
};

RunResult CompressSynthetic(const test::TempDir& dir, const std::string& body, compress::Backend& backend,
                            std::uint32_t size = 8, std::uint32_t channels = 3, bool hdr = false) {
  RunResult run;
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  run.input = test::WriteSyntheticOnion(args[0], size, size, kCounts, channels, hdr);
  const auto doc = test::CompressorDocument(body, args);
  const compress::CompressorConfig config = test::ParseCompressorConfig(doc, args);
  const std::uint64_t perTexel = run.input.header.ValuesPerTexel();
  run.result = compress::Compress(config, backend, nullptr, [&](compress::Pipeline& p, std::uint64_t texel) {
    std::vector<float> values(perTexel);
    p.ReconstructTexel(texel, values);
    run.rebuilt[texel] = values;
    run.order.push_back(texel);
  });
  const format::CodeBtf code = format::ReadCodeBtf(args[1]);
  mlvq::TexelDecoder decoder(code, args[1]);
  run.decoded.resize(run.input.values.size());
  for (std::uint32_t y = 0; y < size; ++y)
    for (std::uint32_t x = 0; x < size; ++x)
      decoder.DecodeTexel(x, y,
                          std::span<float>(run.decoded).subspan((std::uint64_t{y} * size + x) * perTexel, perTexel));
  return run;
}

double RelativeRms(const std::vector<float>& a, const std::vector<float>& b) {
  double error = 0, energy = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    error += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
    energy += double(b[i]) * b[i];
  }
  return std::sqrt(error / energy);
}

std::uint64_t TotalEntries(const compress::CompressionResult& r) {
  std::uint64_t total = 0;
  for (const auto& c : r.codebooks) total += c.type == "Materials" ? 0 : c.entries;
  return total;
}

const std::string kOneStage =
    "<Stages><Stage texels=\"rest\"/></Stages><WindowManager><Window size=\"3\"/></WindowManager>";
const std::string kRaw = "<CodeBTF><Options optimizeCodebooks=\"false\"/></CodeBTF>";

std::string AllNoSearch() {
  std::string stage = "<Stages><Stage texels=\"rest\">";
  for (const char* id : {"P4", "P3", "M", "P2", "P1", "I2", "I1"})
    stage += fmt::format("<Node id=\"{}\" search=\"none\"/>", id);
  return stage + "</Stage></Stages>";
}

TEST(Pipeline, WithoutMatchingTheDataComeBackExactly) {
  test::TempDir dir;
  compress::CpuBackend cpu;
  const RunResult run = CompressSynthetic(dir, test::Hfm10Pipeline(0.9) + AllNoSearch() + kRaw, cpu);
  // Only the YCbCr round trip (1e-6) separates the decoded values from the input.
  for (std::size_t i = 0; i < run.decoded.size(); ++i) ASSERT_NEAR(run.decoded[i], run.input.values[i], 3e-6f) << i;
  // Every texel got its own P4 entry.
  EXPECT_EQ(run.result.codebooks[1].entries, 64u);
}

TEST(Pipeline, DecoderReproducesTheCompressorsReconstructionBitForBit) {
  test::TempDir dir;
  compress::CpuBackend cpu;
  const RunResult run = CompressSynthetic(dir, test::Hfm10Pipeline(0.95) + kOneStage + kRaw, cpu);
  const std::uint64_t perTexel = run.input.header.ValuesPerTexel();
  ASSERT_EQ(run.rebuilt.size(), 64u);
  for (const auto& [texel, values] : run.rebuilt) {
    for (std::uint64_t i = 0; i < perTexel; ++i)
      ASSERT_EQ(run.decoded[texel * perTexel + i], values[i]) << texel << " " << i;
  }
}

// hdrThreshold (the bundled pipeline's leaves: 0.99, 0.97 for HDR inputs) is the threshold of HDR
// inputs only: with it, an HDR input compresses to the bytes of a pipeline whose leaves say that
// threshold, and an LDR input to the bytes of one without the attribute.
TEST(Pipeline, HdrThresholdIsTheThresholdOfHdrInputsOnly) {
  const auto leaves = [](const std::string& attributes) {
    std::string p = test::Hfm10Pipeline(0.95);
    for (const char* id : {"P2", "P1", "I2", "I1"}) {
      const std::size_t node = p.find(fmt::format("<Node id=\"{}\"", id));
      const std::size_t at = p.find("threshold=\"0.95\"", node);
      p.replace(at, std::string("threshold=\"0.95\"").size(), attributes);
    }
    return p;
  };
  for (const bool hdr : {true, false}) {
    SCOPED_TRACE(hdr ? "HDR input" : "LDR input");
    std::map<std::string, std::vector<char>> files;
    for (const char* attributes :
         {"threshold=\"0.99\" hdrThreshold=\"0.9\"", "threshold=\"0.99\"", "threshold=\"0.9\""}) {
      test::TempDir dir;
      compress::CpuBackend cpu;
      CompressSynthetic(dir, leaves(attributes) + kOneStage + kRaw, cpu, 8, 3, hdr);
      files[attributes] = test::ReadAll(dir.File("out.codeBTF"));
    }
    const std::vector<char>& both = files["threshold=\"0.99\" hdrThreshold=\"0.9\""];
    ASSERT_NE(files["threshold=\"0.99\""], files["threshold=\"0.9\""])
        << "the two thresholds must give different files";
    EXPECT_TRUE(both == files[hdr ? "threshold=\"0.9\"" : "threshold=\"0.99\""]);
  }
}

TEST(Pipeline, GenerousThresholdStaysCloseAndCodebooksShrinkAsTheThresholdDrops) {
  test::TempDir dir;
  compress::CpuBackend cpu;
  std::vector<std::uint64_t> totals;
  for (double threshold : {0.9999, 0.99, 0.9}) {
    const RunResult run = CompressSynthetic(dir, test::Hfm10Pipeline(threshold) + kOneStage, cpu);
    totals.push_back(TotalEntries(run.result));
    const double error = RelativeRms(run.decoded, run.input.values);
    std::printf("threshold %.4f: %llu entries, relative RMS error %.5f, ratio 1:%.2f\n", threshold,
                static_cast<unsigned long long>(totals.back()), error, run.result.ratio);
    // Measured 0.003, 0.028, 0.114 (8-bit quantization included): bounds with margin.
    EXPECT_LT(error, threshold > 0.999 ? 0.01 : threshold > 0.95 ? 0.05 : 0.2) << threshold;
    EXPECT_GT(run.result.ratio, 1.0);
  }
  EXPECT_GE(totals[0], totals[1]);
  EXPECT_GE(totals[1], totals[2]);
  EXPECT_GT(totals[0], totals[2]);
}

TEST(Pipeline, ThesisStagesCompressEveryTexelOnceAndLockedCodebooksDoNotGrow) {
  test::TempDir dir;
  compress::CpuBackend cpu;
  const std::string stages = R"(<Stages>
      <Stage name="strict" texels="1.25%" order="halton"><Node id="P4" threshold="0.999"/></Stage>
      <Stage name="relaxed" texels="4%" order="halton"/>
      <Stage name="locked" texels="rest" lock="true"/></Stages>)";
  const RunResult run = CompressSynthetic(dir, test::Hfm10Pipeline(0.97) + stages, cpu);
  ASSERT_EQ(run.result.stages.size(), 3u);
  EXPECT_EQ(run.result.stages[0].texels, 1u);  // ceil(0.8)
  EXPECT_EQ(run.result.stages[1].texels, 3u);  // ceil(2.56)
  EXPECT_EQ(run.result.stages[2].texels, 60u);
  EXPECT_EQ(std::set<std::uint64_t>(run.order.begin(), run.order.end()).size(), 64u);
  EXPECT_EQ(run.order.size(), 64u);
  for (std::size_t i = 0; i < run.result.stages[2].entries.size(); ++i) {
    if (run.result.stages[2].entries[i].first == "Materials") continue;
    EXPECT_EQ(run.result.stages[2].entries[i], run.result.stages[1].entries[i]);
  }
  EXPECT_LT(RelativeRms(run.decoded, run.input.values), 0.25);  // 4 texels stand for all 64
}

TEST(Pipeline, HdrThroughLogLuvAndMultispectralDataWork) {
  test::TempDir dir;
  compress::CpuBackend cpu;
  // The LogLuv path itself is exact to float rounding over 1e-4..1e4 (no matching, raw floats).
  const RunResult exact = CompressSynthetic(dir, test::Hfm10Pipeline(0.99) + AllNoSearch() + kRaw, cpu, 4, 3, true);
  double worst = 0;
  for (std::size_t i = 0; i < exact.decoded.size(); ++i) {
    worst = std::max(worst, std::abs(std::log(double(exact.decoded[i]) / double(exact.input.values[i]))));
  }
  EXPECT_LT(worst, 2e-3);  // measured 7e-4: the inverse matrix cancels on the smallest channel
  // With matching and 8/16-bit quantization: finite everywhere, error measured (SSIM in linear
  // HDR RGB at P4/P3/M weighs the bright samples; tuning HDR thresholds is open work).
  const RunResult hdr = CompressSynthetic(dir, test::Hfm10Pipeline(0.99, 1.0 / 256) + kOneStage, cpu, 4, 3, true);
  for (float v : hdr.decoded) ASSERT_TRUE(std::isfinite(v));
  const double error = RelativeRms(hdr.decoded, hdr.input.values);
  std::printf("HDR relative RMS error %.5f\n", error);
  EXPECT_LT(error, 0.2);  // measured 0.12

  const std::string spectral = R"(<Pipeline root="A">
      <CompareUnit id="s" type="SSIMScaling"/>
      <Node id="A" type="FindOrSplit" compare="s" child="B" threshold="0.99"/>
      <Node id="B" type="FindOrSplit" compare="s" child="C" threshold="0.99"/>
      <Node id="C" type="Lookup" child="D"/>
      <Node id="D" type="FindOrSplit" compare="s" child="E" threshold="0.99"/>
      <Node id="E" type="FindOrSave" compare="s" threshold="0.99"/></Pipeline>)";
  const RunResult bands = CompressSynthetic(dir, spectral + kOneStage, cpu, 4, 5);
  EXPECT_LT(RelativeRms(bands.decoded, bands.input.values), 0.03);
}

TEST(Pipeline, OpenCLBackendAgreesWithTheReference) {
  test::TempDir dir;
  opencl::Context context;
  const auto gpu = compress::MakeOpenCLBackend(context, 0);  // every call on the kernels
  compress::CpuBackend cpu;
  const RunResult a = CompressSynthetic(dir, test::Hfm10Pipeline(0.98) + kOneStage, *gpu, 4);
  const RunResult b = CompressSynthetic(dir, test::Hfm10Pipeline(0.98) + kOneStage, cpu, 4);
  EXPECT_EQ(TotalEntries(a.result), TotalEntries(b.result));
  EXPECT_NEAR(RelativeRms(a.decoded, a.input.values), RelativeRms(b.decoded, b.input.values), 1e-3);
}

void ExpectConfigError(const std::string& body, const std::string& fragment) {
  test::TempDir dir;
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  test::WriteSyntheticOnion(args[0], 4, 4, kCounts);
  try {
    const auto doc = test::CompressorDocument(body, args);
    compress::CheckConfig(test::ParseCompressorConfig(doc, args));
    ADD_FAILURE() << "no error for: " << fragment;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("test.xml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(args[1]));  // nothing was written
}

TEST(Pipeline, BadConfigsFailWithFileAndLineBeforeAnyWork) {
  const std::string stages = "<Stages><Stage/></Stages>";
  ExpectConfigError("<Pipeline root=\"A\"><Node id=\"A\" type=\"FindOrGuess\" child=\"A\"/></Pipeline>" + stages,
                    "FindOrGuess");
  ExpectConfigError(
      "<Pipeline root=\"A\"><Node id=\"A\" type=\"Lookup\" child=\"B\"/><Node id=\"B\" type=\"Lookup\" "
      "child=\"A\"/></Pipeline>" +
          stages,
      "reached twice");
  ExpectConfigError("<Pipeline root=\"A\"><Node id=\"A\" type=\"Lookup\" child=\"Nowhere\"/></Pipeline>" + stages,
                    "Nowhere");
  ExpectConfigError(
      "<Pipeline root=\"A\"><CompareUnit id=\"s\" type=\"SSIM\"/><Node id=\"A\" type=\"FindOrSave\" compare=\"s\" "
      "threshold=\"1.5\"/></Pipeline>" +
          stages,
      "threshold");
  ExpectConfigError(
      "<Pipeline root=\"A\"><CompareUnit id=\"s\" type=\"PSNR\"/><Node id=\"A\" type=\"FindOrSave\" "
      "compare=\"s\"/></Pipeline>" +
          stages,
      "PSNR");
  ExpectConfigError(
      "<Pipeline root=\"A\"><CompareUnit id=\"s\" type=\"SSIM\"/><Node id=\"A\" type=\"FindOrSave\" compare=\"s\"/>"
      "<Node id=\"B\" type=\"FindOrSave\" compare=\"s\"/></Pipeline>" +
          stages,
      "not reachable");
  ExpectConfigError(
      "<Pipeline root=\"A\"><CompareUnit id=\"s\" type=\"SSIM\"/><Node id=\"A\" type=\"FindOrSave\" "
      "compare=\"s\"/></Pipeline>"
      "<Stages><Stage><Node id=\"Z\" threshold=\"0.5\"/></Stage></Stages>",
      "'Z'");
  ExpectConfigError(
      "<Pipeline root=\"A\"><Node id=\"A\" type=\"Transform\" transform=\"ycbcr\" child=\"B\"/>"
      "<Node id=\"B\" type=\"SplitChannels\"><Output channels=\"2\" target=\"C\"/></Node><Node id=\"C\" "
      "type=\"Lookup\" child=\"D\"/>"
      "<CompareUnit id=\"s\" type=\"SSIM\"/><Node id=\"D\" type=\"FindOrSave\" compare=\"s\"/></Pipeline>" +
          stages,
      "cover 2 channels");
}

}  // namespace
}  // namespace btf
