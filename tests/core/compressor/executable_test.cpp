// The `compressor` executable with the bundled compress_hfm10.xml: exit codes, the report's
// figures, and btfinfo's summary of the codeBTF it wrote.
#include "support/run_tool.h"
#include "support/temp_dir.h"
#include "test_data.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>

namespace btf {
namespace {

std::string DataDir() {
  const char* dir = std::getenv("BTFCUT_DATA_DIR");
  return dir ? dir : "data";
}

TEST(CompressorExecutable, BundledHfm10ConfigCompressesAndReports) {
  test::TempDir dir;
  const std::uint32_t counts[4] = {4, 3, 5, 5};
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, counts);
  const std::string args = DataDir() + "/configs/compress_hfm10.xml '" + dir.File("in.onionBTF") + "' '" +
                           dir.File("out.codeBTF") + "' --report '" + dir.File("report.json") + "' --quiet";
  const test::ToolResult r = test::RunTool("compressor", args, dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(dir.File("out.codeBTF")));
  const auto report = nlohmann::json::parse(test::Slurp(dir.File("report.json")));
  EXPECT_EQ(report["stages"].size(), 3u);
  EXPECT_EQ(report["output"]["bytes"].get<std::uint64_t>(), std::filesystem::file_size(dir.File("out.codeBTF")));
  EXPECT_EQ(report["raw"]["bytes"].get<std::uint64_t>(), 300u * 64 * 3);  // onion samples stand in, 1 byte LDR
  EXPECT_NE(report["raw"]["basis"].get<std::string>().find("does not record"), std::string::npos);
  EXPECT_GT(report["compression_ratio"].get<double>(), 1.0);
  EXPECT_EQ(report["codebooks"].size(), 8u);

  const test::ToolResult info =
      test::RunTool("btfinfo", "'" + dir.File("out.codeBTF") + "' --json", dir.Path().string());
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto summary = nlohmann::json::parse(info.out);
  EXPECT_EQ(summary["format"], "codeBTF");
  EXPECT_EQ(summary["codebooks"].size(), 8u);
}

TEST(CompressorExecutable, RawSizeUsesTheMeasuredDirectionsTheOnionBtfRecords) {
  test::TempDir dir;
  const std::uint32_t counts[4] = {4, 3, 5, 5};
  test::WriteSyntheticOnion(dir.File("in.onionBTF"), 8, 8, counts, 3, false, 81, 80);
  const std::string args = DataDir() + "/configs/compress_hfm10.xml '" + dir.File("in.onionBTF") + "' '" +
                           dir.File("out.codeBTF") + "' --report '" + dir.File("report.json") + "' --quiet";
  const test::ToolResult r = test::RunTool("compressor", args, dir.Path().string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto report = nlohmann::json::parse(test::Slurp(dir.File("report.json")));
  EXPECT_EQ(report["raw"]["bytes"].get<std::uint64_t>(),
            81u * 80 * 64 * 3);  // views x lights x texels x channels x 1 B
  EXPECT_NE(report["raw"]["basis"].get<std::string>().find("measured"), std::string::npos);
}

TEST(CompressorExecutable, UsageAndInputErrors) {
  test::TempDir dir;
  EXPECT_EQ(test::RunTool("compressor", "--help", dir.Path().string()).exitCode, 0);
  EXPECT_EQ(test::RunTool("compressor", "--no-such-option", dir.Path().string()).exitCode, 2);
  const test::ToolResult missing = test::RunTool(
      "compressor",
      DataDir() + "/configs/compress.xml '" + dir.File("none.onionBTF") + "' '" + dir.File("o.codeBTF") + "'",
      dir.Path().string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_FALSE(std::filesystem::exists(dir.File("o.codeBTF")));
}

}  // namespace
}  // namespace btf
