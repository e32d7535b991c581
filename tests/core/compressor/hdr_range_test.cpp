// range="auto" on HDR data (docs/compressor.md, "HDR"): a tiny synthetic onionBTF over 1e-4 .. 1e4
// through the bundled compress.xml keeps its quality where the former fixed range="1" lost it,
// LDR codeBTFs are byte-identical with auto and with 1, a range is a number or "auto", and what
// "auto" resolves to for each kind of node.
#include "common/color_transforms.h"
#include "compress/compare_range.h"
#include "compress/compressor.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <regex>

namespace btf {
namespace {

constexpr std::uint32_t kCounts[4] = {4, 3, 5, 5};

// Measured on this 8 x 8 input (OpenCL on PoCL) with the bundled pipeline: relative RMSE 0.0072 and
// mean SSIM 0.9998 with range="auto" (the levels above LogLuv on square roots), 0.1786 and 0.9673
// with the former range="1" (0.0069 / 0.9998 against 0.1655 / 0.9966 before the square roots, with
// the leaves at 0.99; with the leaves at 0.97, 0.015 / 0.9998 against 0.51 / 0.89). The RMSE bound leaves a
// factor 7 for other backends' float rounding and first-match order and fails with the old
// behaviour (a factor 3.3 above it); the SSIM bound guards the auto range only, since the strict
// leaves now keep even the old range's SSIM above it.
constexpr double kMaxHdrRelativeRmse = 0.05;
constexpr double kMinHdrSsim = 0.99;

std::string DataDir() {
  const char* dir = std::getenv("BTFCUT_DATA_DIR");
  return dir ? dir : "data";
}

// data/configs/compress.xml with its pipeline file's ranges replaced by `range` ("" keeps them),
// written into `dir`; returns the config's path.
std::string CompressConfig(const test::TempDir& dir, const std::string& range) {
  std::string config = test::Slurp(DataDir() + "/configs/compress.xml");
  config = std::regex_replace(config, std::regex("src=\"(pipelines|stages)/"), "src=\"" + DataDir() + "/configs/$1/");
  if (!range.empty()) {
    std::string pipeline = test::Slurp(DataDir() + "/configs/pipelines/hfm10.xml");
    pipeline = std::regex_replace(pipeline, std::regex("range=\"auto\""), "range=\"" + range + "\"");
    EXPECT_NE(pipeline.find("range=\"" + range + "\""), std::string::npos);
    std::ofstream(dir.File("pipeline.xml")) << pipeline;
    config = std::regex_replace(config, std::regex("src=\"[^\"]*pipelines/hfm10.xml\""),
                                "src=\"" + dir.File("pipeline.xml") + "\"");
  }
  const std::string path = dir.File("compress" + range + ".xml");
  std::ofstream(path) << config;
  return path;
}

// Compresses `input` with `config` into `output`; the report's quality.
nlohmann::json Compress(const test::TempDir& dir, const std::string& config, const std::string& input,
                        const std::string& output) {
  const std::string report = output + ".json";
  const test::ToolResult r =
      test::RunTool("compressor", fmt::format("'{}' '{}' '{}' --quiet --report '{}'", config, input, output, report),
                    dir.Path().string());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return r.exitCode == 0 ? nlohmann::json::parse(test::Slurp(report))["quality"] : nlohmann::json();
}

TEST(HdrRange, AutoRangeKeepsTheQualityOfHdrData) {
  test::TempDir dir;
  const std::string input = dir.File("hdr.onionBTF");
  test::WriteSyntheticOnion(input, 8, 8, kCounts, 3, true);
  const nlohmann::json automatic = Compress(dir, CompressConfig(dir, ""), input, dir.File("auto.codeBTF"));
  const nlohmann::json fixed = Compress(dir, CompressConfig(dir, "1"), input, dir.File("fixed.codeBTF"));
  ASSERT_FALSE(automatic.is_null());
  ASSERT_FALSE(fixed.is_null());
  const double a = automatic["relative_rmse"], f = fixed["relative_rmse"];
  std::printf("[ figures ] synthetic HDR 8x8: relative RMSE %.4f (auto), %.4f (range=\"1\"); mean SSIM %.4f, %.4f\n", a,
              f, automatic["mean_ssim"].get<double>(), fixed["mean_ssim"].get<double>());
  EXPECT_LT(a, kMaxHdrRelativeRmse);
  EXPECT_GT(automatic["mean_ssim"].get<double>(), kMinHdrSsim);
  // The old behaviour (an explicit numeric range still works) is what the RMSE bound catches.
  EXPECT_GT(f, kMaxHdrRelativeRmse);
}

TEST(HdrRange, LdrCodeBtfIsTheSameWithAutoAndWithOne) {
  test::TempDir dir;
  const std::string input = dir.File("ldr.onionBTF");
  test::WriteSyntheticOnion(input, 8, 8, kCounts);
  Compress(dir, CompressConfig(dir, ""), input, dir.File("auto.codeBTF"));
  Compress(dir, CompressConfig(dir, "1"), input, dir.File("one.codeBTF"));
  const std::string a = test::Slurp(dir.File("auto.codeBTF")), b = test::Slurp(dir.File("one.codeBTF"));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "codeBTF sizes " << a.size() << ", " << b.size();
}

// The bundled layout's kinds of node: P4 above the transform (plane 0), the transform, P1 on its
// first channel, I2 on the other two. Above LogLuv (an HDR input) the levels compare square
// roots with range 1; above YCbCr (LDR) the stored values, exactly as before (so LDR files keep
// their bytes); below LogLuv luminance and chroma offsets, below YCbCr the stored values.
TEST(HdrRange, AutoResolvesPerNodeFromTheTransformInFront) {
  const auto layout = [](std::uint32_t transform) {
    mlvq::PipelineLayout l;
    l.nodes.resize(5);
    l.nodes[1].type = mlvq::NodeType::kFindOrSplit;
    l.nodes[1].channelCount = 3;
    l.nodes[2].type = mlvq::NodeType::kTransform;
    l.nodes[2].transform = transform;
    l.nodes[2].outputPlane = 1;
    for (std::uint32_t leaf : {3u, 4u}) {
      l.nodes[leaf].type = mlvq::NodeType::kFindOrSave;
      l.nodes[leaf].plane = 1;
      l.nodes[leaf].channelFirst = leaf == 3 ? 0 : 1;
      l.nodes[leaf].channelCount = leaf == 3 ? 1 : 2;
    }
    return l;
  };
  using compress::CompareDomain;
  using compress::CompareRange;
  const mlvq::PipelineLayout hdr = layout(BTF_TRANSFORM_LOGLUV), ldr = layout(BTF_TRANSFORM_YCBCR);
  EXPECT_EQ(compress::AutoCompareRange(hdr, 1), (CompareRange{1.0, CompareDomain::kSquareRoot}));
  EXPECT_EQ(compress::AutoCompareRange(hdr, 3),
            (CompareRange{compress::kLinearLuminanceRange, CompareDomain::kLuminance}));
  EXPECT_EQ(compress::AutoCompareRange(hdr, 4),
            (CompareRange{compress::kLogLuvChromaRange, CompareDomain::kChromaOffset}));
  for (std::uint32_t node : {1u, 3u, 4u}) EXPECT_EQ(compress::AutoCompareRange(ldr, node), CompareRange{}) << node;
}

TEST(HdrRange, RangeIsANumberOrAuto) {
  test::TempDir dir;
  const std::vector<std::string> args = {dir.File("in.onionBTF"), dir.File("out.codeBTF")};
  const auto parse = [&](const std::string& range) {
    const std::string body =
        "<Pipeline root=\"A\"><CompareUnit id=\"s\" type=\"BlockSSIM\" range=\"" + range +
        "\"/><Node id=\"A\" type=\"FindOrSave\" compare=\"s\"/></Pipeline><Stages><Stage/></Stages>";
    return test::ParseCompressorConfig(test::CompressorDocument(body, args), args);
  };
  EXPECT_FALSE(parse("auto").pipeline.compareUnits.at(0).range.has_value());
  EXPECT_EQ(parse("0.25").pipeline.compareUnits.at(0).range.value_or(-1), 0.25);
  for (const std::string bad : {"wide", "0", "-1"}) {
    try {
      parse(bad);
      ADD_FAILURE() << "no error for range=\"" << bad << "\"";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("test.xml:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("range"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace btf
