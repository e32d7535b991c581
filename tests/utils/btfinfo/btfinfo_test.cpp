// btfinfo as users run it: header text and JSON, texel CSV for tempBTF and onionBTF, exit codes,
// and the --report file of the common tool front end.
#include "library/formats/format_fixtures.h"
#include "support/run_tool.h"
#include "support/temp_dir.h"

#include "btfcut/formats/code_btf.h"
#include "btfcut/geometry/onion_slices.h"
#include "btfcut/mlvq/reference_decoder.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

namespace btf {
namespace {

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  return parts;
}

class BtfinfoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    header_ = test::SmallTempHeader(SampleType::kF32);
    values_ = test::RandomValues(header_.SamplesPerTexel() * header_.material.TexelCount(), 0.0f, 4.0f);
    format::TempBtfWriter writer(tempPath_, header_);
    writer.AppendRaw(std::as_bytes(std::span(values_)));
    writer.Commit();
  }
  test::TempDir dir_;
  std::string tempPath_ = dir_.File("small.tempBTF");
  format::TempBtfHeader header_;
  std::vector<float> values_;
};

TEST_F(BtfinfoTest, PrintsTheHeaderAsJsonWithEveryField) {
  const test::ToolResult r = test::RunTool("btfinfo", tempPath_ + " --json --verify", dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "tempBTF");
  EXPECT_EQ(j["material"]["width"], 5);
  EXPECT_EQ(j["material"]["height"], 3);
  EXPECT_EQ(j["material"]["channel_names"], (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(j["views"]["count"], 2);
  EXPECT_EQ(j["lights"]["count"], 3);
  EXPECT_NEAR(j["lights"]["directions_deg"][2][0].get<double>(), 1.2 * 180 / M_PI, 1e-9);
  EXPECT_EQ(j["container"]["blocks"], 4);
  EXPECT_EQ(j["verified"], true);
}

TEST_F(BtfinfoTest, PrintsReadableText) {
  const test::ToolResult r = test::RunTool("btfinfo", tempPath_, dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("format:"), std::string::npos);
  EXPECT_NE(r.out.find("tempBTF"), std::string::npos);
  EXPECT_NE(r.out.find("5 x 3"), std::string::npos);
  EXPECT_NE(r.out.find("3 (R,G,B)"), std::string::npos);
}

TEST_F(BtfinfoTest, DumpsATempBtfTexelWithOneRowPerSample) {
  const std::string csv = dir_.File("texel.csv");
  const test::ToolResult r = test::RunTool("btfinfo", tempPath_ + " --texel 4 2 --out " + csv, dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::vector<std::string> lines = Split(test::Slurp(csv), '\n');
  ASSERT_EQ(lines.size(), 1u + 2 * 3);
  EXPECT_EQ(lines[0], "view_elevation_deg,view_azimuth_deg,light_elevation_deg,light_azimuth_deg,R,G,B");
  const std::uint64_t texel = 2 * 5 + 4;
  // Row for view 1, light 2: directions in degrees, then the three linear values.
  const std::vector<std::string> row = Split(lines[1 + 1 * 3 + 2], ',');
  ASSERT_EQ(row.size(), 7u);
  EXPECT_NEAR(std::stod(row[0]), 0.5 * 180 / M_PI, 1e-3);
  EXPECT_NEAR(std::stod(row[3]), 6.0 * 180 / M_PI, 1e-3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(std::stof(row[4 + c]), values_[texel * header_.SamplesPerTexel() + header_.SampleIndex(1, 2, c)]);
  }
}

TEST_F(BtfinfoTest, DumpsAnOnionBtfTexelWithAlphaBetaAndTheLightTheyStandFor) {
  const format::OnionBtfHeader h = test::SmallOnionHeader(SampleType::kF32);
  const std::vector<float> values = test::RandomValues(h.ValuesPerTexel() * h.material.TexelCount(), 0.0f, 1.0f);
  const std::string onion = dir_.File("small.onionBTF");
  {
    format::OnionBtfWriter writer(onion, h);
    writer.AppendLinear(values);
    writer.Commit();
  }
  const test::ToolResult r = test::RunTool("btfinfo", onion + " --texel 1 1", dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::vector<std::string> lines = Split(r.out, '\n');
  ASSERT_EQ(lines.size(), 1u + h.discretization.ValuesPerChannel());
  EXPECT_EQ(lines[0],
            "view_elevation_deg,view_azimuth_deg,light_elevation_deg,light_azimuth_deg,alpha_deg,beta_deg,Y,Cb,Cr,IR");
  // The row of (view azimuth 1, view elevation 2, alpha 0, beta 1).
  const std::size_t rowIndex = ((1 * 3 + 2) * 3 + 0) * 2 + 1;
  const std::vector<std::string> row = Split(lines[1 + rowIndex], ',');
  EXPECT_NEAR(std::stod(row[1]), 3.0 * 180 / M_PI, 1e-3);
  EXPECT_NEAR(std::stod(row[4]), -1.0 * 180 / M_PI, 1e-3);
  EXPECT_NEAR(std::stod(row[5]), 0.5 * 180 / M_PI, 1e-3);
  const geometry::Spherical light = geometry::OnionSlicesToSpherical(3.0, geometry::OnionSlices{-1.0, 0.5});
  EXPECT_NEAR(std::stod(row[2]), light.elevation * 180 / M_PI, 1e-3);
  EXPECT_NEAR(std::stod(row[3]), light.azimuth * 180 / M_PI, 1e-3);
  const std::uint64_t texel = 1 * 3 + 1;
  EXPECT_FLOAT_EQ(std::stof(row[9]), values[texel * h.ValuesPerTexel() + h.ValueIndex(1, 2, 0, 1, 3)]);
}

TEST_F(BtfinfoTest, DumpsACodeBtfTexelAsTheDecodeReferenceGivesIt) {
  const std::string code = std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/hdr_hfm10.codeBTF";  // HDR: LogLuv inverse
  const format::CodeBtf file = format::ReadCodeBtf(code);
  const std::uint32_t x = file.material.width - 1, y = file.material.height / 2;
  mlvq::TexelDecoder decoder(file, code);
  std::vector<float> decoded(decoder.ValuesPerTexel());
  decoder.DecodeTexel(x, y, decoded);
  const test::ToolResult r =
      test::RunTool("btfinfo", fmt::format("{} --texel {} {}", code, x, y), dir_.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::vector<std::string> lines = Split(r.out, '\n');
  const std::uint32_t channels = file.material.Channels();
  ASSERT_EQ(lines.size(), 1u + decoded.size() / channels);
  EXPECT_EQ(lines[0].rfind(
                "view_elevation_deg,view_azimuth_deg,light_elevation_deg,light_azimuth_deg,alpha_deg,beta_deg,", 0),
            0u)
      << lines[0];
  // %.9g round-trips a float: every value is the decoder's exactly, row by row in grid order.
  std::size_t nonzero = 0;
  for (std::size_t s = 0; s + 1 < lines.size(); ++s) {
    const std::vector<std::string> row = Split(lines[1 + s], ',');
    ASSERT_EQ(row.size(), 6u + channels) << s;
    for (std::uint32_t c = 0; c < channels; ++c) {
      ASSERT_EQ(std::stof(row[6 + c]), decoded[s * channels + c]) << "sample " << s << " channel " << c;
      nonzero += decoded[s * channels + c] != 0.0f;
    }
  }
  EXPECT_GT(nonzero, decoded.size() / 2);
  // The set has one material: another is a usage error naming the count; --material on an onionBTF too.
  const test::ToolResult other =
      test::RunTool("btfinfo", fmt::format("{} --texel 0 0 --material 1", code), dir_.Path().string());
  EXPECT_EQ(other.exitCode, 2);
  EXPECT_NE(other.err.find("holds 1 material"), std::string::npos) << other.err;
  EXPECT_EQ(test::RunTool("btfinfo", tempPath_ + " --texel 0 0 --material 1", dir_.Path().string()).exitCode, 2);
}

TEST_F(BtfinfoTest, KnowsAPcaBtfAndVerifiesIt) {
  const std::string pca = dir_.File("small.pcaBTF");
  format::WritePcaBtf(pca, test::SmallPcaBtf(16));
  const test::ToolResult json = test::RunTool("btfinfo", pca + " --json --verify", dir_.Path().string());
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["format"], "pcaBTF");
  EXPECT_EQ(j["container"]["version"], format::kPcaBtfVersion);
  EXPECT_EQ(j["container"]["file_bytes"], std::filesystem::file_size(pca));
  EXPECT_EQ(j["material"]["channel_names"], (std::vector<std::string>{"Y", "Cb", "Cr", "IR"}));
  EXPECT_EQ(j["discretization"]["counts"], (std::vector<int>{2, 3, 3, 2}));
  EXPECT_EQ(j["bits"], 16);
  EXPECT_EQ(j["channels"][3]["components"], 3);
  EXPECT_EQ(j["verified"], true);
  const test::ToolResult text = test::RunTool("btfinfo", pca, dir_.Path().string());
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("pcaBTF"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("channel IR"), std::string::npos) << text.out;
  // A damaged code section: --verify (reading already checks every section) fails naming it.
  std::vector<char> bytes = test::ReadAll(pca);
  bytes.back() ^= 0x10;
  test::WriteAll(pca, bytes);
  const test::ToolResult bad = test::RunTool("btfinfo", pca + " --verify", dir_.Path().string());
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.err.find("channel 3 section"), std::string::npos) << bad.err;
}

// The version each file states, not the newest this build writes: the golden files of every
// version we read (tests/library/formats/golden, and the Evaluator's codeBTF version 2).
TEST_F(BtfinfoTest, PrintsEachFilesOwnVersion) {
  const std::string golden = BTFCUT_FORMATS_GOLDEN_DIR;
  const std::pair<std::string, int> files[] = {
      {golden + "/small_v1.tempBTF", 1},     {golden + "/small_v1.onionBTF", 1},
      {golden + "/small_v1.pcaBTF", 1},      {golden + "/ldr_hfm10_v1.codeBTF", 1},
      {golden + "/ldr_hfm10_v3.codeBTF", 3}, {std::string(BTFCUT_EVALUATOR_GOLDEN_DIR) + "/ldr_hfm10.codeBTF", 2},
      {golden + "/ldr_hfm10_v4.codeBTF", 4}, {golden + "/small_factor_v4.codeBTF", 4},
      {golden + "/state_v2.stateBTF", 2},    {golden + "/state_v3.stateBTF", 3},
      {golden + "/state_v4.stateBTF", 4}};
  for (const auto& [path, version] : files) {
    const test::ToolResult json = test::RunTool("btfinfo", path + " --json", dir_.Path().string());
    ASSERT_EQ(json.exitCode, 0) << path << ": " << json.err;
    const auto summary = nlohmann::json::parse(json.out);
    EXPECT_EQ(summary["container"]["version"], version) << path;
    // The file's own size (a codeBTF's was once today's layout's size of its content: 2,020 bytes
    // for the 1,960-byte version-1 file).
    if (summary["container"].contains("file_bytes")) {
      EXPECT_EQ(summary["container"]["file_bytes"].get<std::uint64_t>(), std::filesystem::file_size(path)) << path;
    }
    const test::ToolResult text = test::RunTool("btfinfo", path, dir_.Path().string());
    EXPECT_NE(text.out.find(fmt::format("version:               {}\n", version)), std::string::npos) << text.out;
  }
  // A factor-coded file shows its codec and channels, not a pipeline.
  const test::ToolResult factorText =
      test::RunTool("btfinfo", golden + "/small_factor_v4.codeBTF --verify", dir_.Path().string());
  ASSERT_EQ(factorText.exitCode, 0) << factorText.err;
  EXPECT_NE(factorText.out.find("codec:                 factor (identity domain)"), std::string::npos)
      << factorText.out;
  EXPECT_NE(factorText.out.find("channel 3:             3 components"), std::string::npos) << factorText.out;
  // The codeBTF's modifiers (here scaling only; rotation and mirror: tests/core/compressor/modifiers_test.cpp).
  const test::ToolResult code = test::RunTool("btfinfo", golden + "/ldr_hfm10_v3.codeBTF", dir_.Path().string());
  EXPECT_NE(code.out.find("modifiers:             scaling on "), std::string::npos) << code.out;
}

TEST_F(BtfinfoTest, ExitCodesSeparateUsageFromFailure) {
  EXPECT_EQ(test::RunTool("btfinfo", "--help", dir_.Path().string()).exitCode, 0);
  EXPECT_EQ(test::RunTool("btfinfo", "", dir_.Path().string()).exitCode, 2) << "missing FILE";
  EXPECT_EQ(test::RunTool("btfinfo", tempPath_ + " --bogus", dir_.Path().string()).exitCode, 2);
  const test::ToolResult outside = test::RunTool("btfinfo", tempPath_ + " --texel 5 0", dir_.Path().string());
  EXPECT_EQ(outside.exitCode, 2);
  EXPECT_NE(outside.err.find("outside"), std::string::npos) << outside.err;
  const test::ToolResult missing = test::RunTool("btfinfo", dir_.File("nope.tempBTF"), dir_.Path().string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("nope.tempBTF"), std::string::npos) << missing.err;
}

TEST_F(BtfinfoTest, ACorruptFileFailsAndTheReportSaysWhy) {
  std::vector<char> bytes = test::ReadAll(tempPath_);
  bytes[30] ^= 0x10;  // inside the header payload
  test::WriteAll(tempPath_, bytes);
  const std::string report = dir_.File("report.json");
  const test::ToolResult r = test::RunTool("btfinfo", tempPath_ + " --report " + report, dir_.Path().string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("header checksum"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::Slurp(report));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["error"].get<std::string>().find("small.tempBTF"), std::string::npos);
  EXPECT_GT(j["peak_rss_bytes"].get<std::uint64_t>(), 0u);
}

}  // namespace
}  // namespace btf
